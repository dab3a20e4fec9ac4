//! Design studies end to end: `output.objective`, `weights` and `zip` against hand computations
//! from results.csv.

use common::{read_csv, run_quiet, write_config, SMALL_SWEEP};

mod common;

/// Column `name` of a CSV read with its header in row 0.
fn column_of(rows: &[csv::StringRecord], name: &str) -> usize {
    rows[0]
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", &rows[0]))
}

#[test]
fn output_objective_ranks_the_optima_and_means_by_the_named_column() {
    let tmp = tempfile::tempdir().unwrap();
    let objective = "body_pitch_acc_rms_rad_s2";
    let config = write_config(
        tmp.path(),
        "pitch.yaml",
        &format!(
            "vehicle: {{battery: {{position_m: {{from: -0.4, to: 3.1, step: 0.5}}}}}}\n\
             road: {{count: 2, obstacle_length_m: 10, length_m: 20}}\nspeed_kmh: [30, 60, 90]\n\
             output: {{objective: {objective}}}\n"
        ),
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let results = read_csv(&out.join("results.csv"));
    let optimum = read_csv(&out.join("optimum.csv"));
    let mean = read_csv(&out.join("position_mean.csv"));
    let (position, speed, value) = (
        column_of(&results, "vehicle.battery.position_m"),
        column_of(&results, "speed_kmh"),
        column_of(&results, objective),
    );
    let number = |row: &csv::StringRecord, k: usize| row[k].parse::<f64>().unwrap();
    // By hand from results.csv: each speed's least pitch RMS and where it is.
    for row in optimum.iter().skip(1) {
        let at_speed: Vec<&csv::StringRecord> = results
            .iter()
            .skip(1)
            .filter(|r| r[speed] == row[column_of(&optimum, "speed_kmh")])
            .collect();
        let best = at_speed
            .iter()
            .min_by(|a, b| number(a, value).total_cmp(&number(b, value)))
            .unwrap();
        assert_eq!(&row[column_of(&optimum, "battery_opt_m")], &best[position]);
        assert_eq!(
            number(row, column_of(&optimum, &format!("{objective}_min"))),
            number(best, value)
        );
        let refined = number(row, column_of(&optimum, &format!("{objective}_refined")));
        assert!(refined <= number(best, value));
        assert_eq!(&row[column_of(&optimum, "objective")], objective);
    }
    // The mean over the speeds of each position, by hand.
    for row in mean.iter().skip(1) {
        let values: Vec<f64> = results
            .iter()
            .skip(1)
            .filter(|r| r[position] == row[column_of(&mean, "vehicle.battery.position_m")])
            .map(|r| number(r, value))
            .collect();
        let by_hand = values.iter().sum::<f64>() / values.len() as f64;
        let written = number(row, column_of(&mean, &format!("{objective}_mean")));
        assert!(
            (written - by_hand).abs() <= 1e-15 * by_hand,
            "{written} vs {by_hand}"
        );
    }
    // The default ranks by the seat RMS, with its columns named as ever.
    let plain = tmp.path().join("plain");
    run_quiet(&write_config(tmp.path(), "plain.yaml", SMALL_SWEEP), &plain).code(0);
    let optimum = read_csv(&plain.join("optimum.csv"));
    column_of(&optimum, "seat_acc_rms_min_m_s2");
    assert_eq!(
        &optimum[1][column_of(&optimum, "objective")],
        "seat_acc_rms_m_s2"
    );
}

#[test]
fn weights_make_position_mean_the_duty_cycles_weighted_mean() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "duty.yaml",
        "vehicle: {battery: {position_m: [-0.4, 0.6, 1.6]}}\n\
         road: [{name: humps, count: 2, obstacle_length_m: 10, length_m: 20}, {name: waves, kind: sine, amplitude_m: 0.02, wavelength_m: 4, length_m: 20}]\n\
         speed_kmh: [30, 60, 90]\nweights: {road: [3, 1], speed_kmh: [1, 2, 1]}\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let results = read_csv(&out.join("results.csv"));
    let mean = read_csv(&out.join("position_mean.csv"));
    // Roads and speeds are both averaged over: one row per position.
    assert_eq!(
        mean[0].iter().collect::<Vec<_>>(),
        [
            "vehicle.battery.position_m",
            "seat_acc_rms_mean_m_s2",
            "best",
            "seat_offset"
        ]
    );
    assert_eq!(mean.len(), 1 + 3);
    let (position, road, speed, rms) = (
        column_of(&results, "vehicle.battery.position_m"),
        column_of(&results, "road.name"),
        column_of(&results, "speed_kmh"),
        column_of(&results, "seat_acc_rms_m_s2"),
    );
    let weight = |r: &csv::StringRecord| {
        let w_road = if &r[road] == "humps" { 3.0 } else { 1.0 };
        let w_speed = if &r[speed] == "60" { 2.0 } else { 1.0 };
        w_road * w_speed
    };
    let mut by_hand = Vec::new();
    for row in mean.iter().skip(1) {
        let (mut sum, mut total) = (0.0, 0.0);
        for r in results.iter().skip(1).filter(|r| r[position] == row[0]) {
            sum += weight(r) * r[rms].parse::<f64>().unwrap();
            total += weight(r);
        }
        let expected = sum / total;
        let written: f64 = row[1].parse().unwrap();
        assert!(
            (written - expected).abs() <= 1e-14 * expected,
            "{written} vs {expected}"
        );
        by_hand.push(expected);
    }
    let best = (0..3)
        .min_by(|&a, &b| by_hand[a].total_cmp(&by_hand[b]))
        .unwrap();
    for (k, row) in mean.iter().skip(1).enumerate() {
        assert_eq!(&row[2], if k == best { "true" } else { "false" });
    }
}

#[test]
fn zip_runs_the_listed_keys_together_as_the_diagonal_of_their_product() {
    let tmp = tempfile::tempdir().unwrap();
    let body = "vehicle:\n  battery: {position_m: [0.5, 1.5]}\n  \
                front: {suspension: {spring: {linear: [20000, 30000, 40000]}}}\n  \
                rear: {suspension: {spring: {linear: [25000, 35000, 45000]}}}\n\
                road: {count: 2, obstacle_length_m: 10, length_m: 20}\nspeed_kmh: 40\n";
    let front = "vehicle.front.suspension.spring.linear";
    let rear = "vehicle.rear.suspension.spring.linear";
    let zipped = tmp.path().join("zipped");
    run_quiet(
        &write_config(
            tmp.path(),
            "zipped.yaml",
            &format!("{body}zip: [[{rear}, {front}]]\n"),
        ),
        &zipped,
    )
    .code(0);
    let product = tmp.path().join("product");
    run_quiet(&write_config(tmp.path(), "product.yaml", body), &product).code(0);
    let results = read_csv(&zipped.join("results.csv"));
    let every = read_csv(&product.join("results.csv"));
    // Three tunes × two positions, not nine × two; the zip's keys in the zip's order, at the place
    // of the first in the file.
    assert_eq!(results.len(), 1 + 3 * 2);
    assert_eq!(every.len(), 1 + 9 * 2);
    assert_eq!(
        results[0].iter().take(3).collect::<Vec<_>>(),
        ["vehicle.battery.position_m", rear, front]
    );
    let (f, r) = (column_of(&results, front), column_of(&results, rear));
    let (ef, er) = (column_of(&every, front), column_of(&every, rear));
    let rms = column_of(&results, "seat_acc_rms_m_s2");
    for (k, row) in results.iter().skip(1).enumerate() {
        // The i-th front stiffness with the i-th rear one, the last axis fastest.
        let tune = k % 3;
        assert_eq!(&row[f], ["20000", "30000", "40000"][tune]);
        assert_eq!(&row[r], ["25000", "35000", "45000"][tune]);
        // Each case is the product's case of the same values, to the last digit.
        let same = every
            .iter()
            .skip(1)
            .find(|e| e[0] == row[0] && e[ef] == row[f] && e[er] == row[r])
            .unwrap();
        assert_eq!(&row[rms], &same[column_of(&every, "seat_acc_rms_m_s2")]);
    }
    // optimum.csv has a row per tune, both stiffnesses named, each the best of its two positions.
    let optimum = read_csv(&zipped.join("optimum.csv"));
    assert_eq!(optimum.len(), 1 + 3);
    assert_eq!(optimum[0].iter().take(2).collect::<Vec<_>>(), [rear, front]);
    for row in optimum.iter().skip(1) {
        let best = results
            .iter()
            .skip(1)
            .filter(|x| x[r] == row[0] && x[f] == row[1])
            .min_by(|a, b| {
                let v = |x: &csv::StringRecord| x[rms].parse::<f64>().unwrap();
                v(a).total_cmp(&v(b))
            })
            .unwrap();
        assert_eq!(&row[column_of(&optimum, "battery_opt_m")], &best[0]);
    }
}
