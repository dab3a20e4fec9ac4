//! Design studies end to end: `output.objective`, `weights` and `zip` against hand computations
//! from results.csv.

use std::fs;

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

/// `halfcar optimize -q --config CONFIG --out OUT` with `flags`, asserted on.
fn optimize(
    config: &std::path::Path,
    out: &std::path::Path,
    flags: &[&str],
) -> assert_cmd::assert::Assert {
    let flags: Vec<&str> = ["-q"].iter().chain(flags).copied().collect();
    common::command_with("optimize", &flags, config, out)
}

/// The thesis' humps (model spec §10) at 30 km/h, signed seat geometry, RK4 at 0.1 ms.
const HUMPS_30: &str = "model: {seat_offset: signed, motor_unbalance: true}\n\
    road: {kind: sine_squared, height_m: 0.12, count: 14, obstacle_length_m: 70, length_m: 140}\n\
    speed_kmh: 30\nsolver: {method: rk4, step_s: 1.0e-4}\n";

#[test]
fn one_variable_finds_the_refined_optimum_of_the_humps_within_three_millimetres() {
    let tmp = tempfile::tempdir().unwrap();
    let swept = write_config(
        tmp.path(),
        "swept.yaml",
        &format!(
            "{HUMPS_30}vehicle: {{battery: {{position_m: [3.1, 2.9, 2.7, 2.5, 2.3, 2.1, 1.9, 1.7, 1.5, 1.3, 1.1, 0.9, 0.7, 0.5, 0.3, 0.1, 0.0, -0.2, -0.4]}}}}\n"
        ),
    );
    run_quiet(&swept, &tmp.path().join("run")).code(0);
    let optimum = read_csv(&tmp.path().join("run/optimum.csv"));
    let refined: f64 = optimum[1][column_of(&optimum, "battery_opt_refined_m")]
        .parse()
        .unwrap();
    let design = write_config(
        tmp.path(),
        "design.yaml",
        &format!(
            "{HUMPS_30}design:\n  variables: {{vehicle.battery.position_m: {{min: -0.4, max: 3.1}}}}\n  objectives: [seat_acc_rms_m_s2]\n"
        ),
    );
    let out = tmp.path().join("optimize");
    optimize(&design, &out, &[]).code(0);
    let pareto = read_csv(&out.join("pareto.csv"));
    assert_eq!(pareto.len(), 2, "one optimum");
    let found: f64 = pareto[1][0].parse().unwrap();
    assert!(
        (found - refined).abs() <= 3e-3,
        "optimize {found} m, run's refinement {refined} m"
    );
    // It is the least of every design it rode.
    let designs = read_csv(&out.join("design.csv"));
    let rms = column_of(&designs, "seat_acc_rms_m_s2");
    let least = designs
        .iter()
        .skip(1)
        .map(|r| r[rms].parse::<f64>().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(pareto[1][rms].parse::<f64>().unwrap(), least);
    for name in ["pareto.svg", "run.json"] {
        assert!(out.join(name).is_file(), "{name}");
    }
}

/// Two speeds over four humps; the design's two objectives pull the battery opposite ways.
const TWO_OBJECTIVES: &str = "model: {seat_offset: signed, motor_unbalance: true}\n\
    road: {kind: sine_squared, height_m: 0.12, count: 4, obstacle_length_m: 20, length_m: 40}\n\
    speed_kmh: [30, 60]\nsolver: {method: rk4, step_s: 1.0e-4}\n";

/// The front's objectives from `rows` of design.csv or pareto.csv.
fn objectives(rows: &[csv::StringRecord]) -> Vec<[f64; 2]> {
    let (a, b) = (
        column_of(rows, "seat_acc_rms_m_s2"),
        column_of(rows, "body_pitch_acc_rms_rad_s2"),
    );
    rows.iter()
        .skip(1)
        .map(|r| [r[a].parse().unwrap(), r[b].parse().unwrap()])
        .collect()
}

/// The area `points` dominate up to `reference` (two objectives, minimised).
fn hypervolume(points: &[[f64; 2]], reference: [f64; 2]) -> f64 {
    let mut inside: Vec<[f64; 2]> = points
        .iter()
        .copied()
        .filter(|p| p[0] < reference[0] && p[1] < reference[1])
        .collect();
    inside.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let (mut area, mut ceiling) = (0.0, reference[1]);
    for p in inside {
        if p[1] < ceiling {
            area += (reference[0] - p[0]) * (ceiling - p[1]);
            ceiling = p[1];
        }
    }
    area
}

#[test]
fn two_objectives_reach_the_dense_grids_front_and_keep_the_constraint() {
    let tmp = tempfile::tempdir().unwrap();
    let limit = 0.108;
    // The dense grid, by hand from results.csv: each position's mean over the speeds, its worst
    // front travel, feasible where that stays within the limit.
    let grid = write_config(
        tmp.path(),
        "grid.yaml",
        &format!(
            "{TWO_OBJECTIVES}vehicle: {{battery: {{position_m: {{from: -0.4, to: 3.1, step: 0.005}}}}}}\noutput: {{figures: false, refine_optimum: false}}\n"
        ),
    );
    run_quiet(&grid, &tmp.path().join("grid")).code(0);
    let results = read_csv(&tmp.path().join("grid/results.csv"));
    let (position, travel) = (
        column_of(&results, "vehicle.battery.position_m"),
        column_of(&results, "front_suspension_travel_max_m"),
    );
    let per_case = objectives(&results);
    let mut by_position: Vec<(String, [f64; 2], f64, usize)> = Vec::new();
    for (row, f) in results.iter().skip(1).zip(&per_case) {
        let t: f64 = row[travel].parse().unwrap();
        match by_position.iter_mut().find(|p| p.0 == row[position]) {
            Some(p) => {
                p.1 = [p.1[0] + f[0], p.1[1] + f[1]];
                p.2 = p.2.max(t);
                p.3 += 1;
            }
            None => by_position.push((row[position].to_string(), *f, t, 1)),
        }
    }
    let feasible: Vec<[f64; 2]> = by_position
        .iter()
        .filter(|p| p.2 <= limit)
        .map(|p| [p.1[0] / p.3 as f64, p.1[1] / p.3 as f64])
        .collect();
    assert!(feasible.len() < by_position.len(), "the constraint binds");
    let reference = [
        feasible
            .iter()
            .map(|p| p[0])
            .fold(f64::NEG_INFINITY, f64::max),
        feasible
            .iter()
            .map(|p| p[1])
            .fold(f64::NEG_INFINITY, f64::max),
    ];
    let grid_volume = hypervolume(&feasible, reference);

    let design = write_config(
        tmp.path(),
        "design.yaml",
        &format!(
            "{TWO_OBJECTIVES}design:\n  variables: {{vehicle.battery.position_m: {{min: -0.4, max: 3.1}}}}\n  \
             objectives: [seat_acc_rms_m_s2, body_pitch_acc_rms_rad_s2]\n  \
             constraints: {{front_suspension_travel_max_m: {{max: {limit}}}}}\n  population: 20\n  generations: 10\n"
        ),
    );
    let out = tmp.path().join("optimize");
    optimize(&design, &out, &[]).code(0);
    let pareto = read_csv(&out.join("pareto.csv"));
    let front = objectives(&pareto);
    let volume = hypervolume(&front, reference);
    assert!(
        volume >= 0.98 * grid_volume,
        "the front dominates {volume}, the dense grid's {grid_volume}"
    );
    let (travel, feasible_column) = (
        column_of(&pareto, "front_suspension_travel_max_m"),
        column_of(&pareto, "feasible"),
    );
    for row in pareto.iter().skip(1) {
        assert!(row[travel].parse::<f64>().unwrap() <= limit, "{row:?}");
        assert_eq!(&row[feasible_column], "true");
    }
    // Every design is flagged as its constraint says.
    let designs = read_csv(&out.join("design.csv"));
    let flagged = designs
        .iter()
        .skip(1)
        .filter(|r| (r[travel].parse::<f64>().unwrap() <= limit) != (&r[feasible_column] == "true"))
        .count();
    assert_eq!(flagged, 0);
}

#[test]
fn a_search_is_the_same_for_any_thread_count_and_when_resumed() {
    let tmp = tempfile::tempdir().unwrap();
    let design = write_config(
        tmp.path(),
        "design.yaml",
        &format!(
            "{TWO_OBJECTIVES}design:\n  variables: {{vehicle.battery.position_m: {{min: -0.4, max: 3.1}}, \
             vehicle.front.motor.isolator.spring.linear: {{min: 1.0e4, max: 1.0e5}}}}\n  \
             objectives: [seat_acc_rms_m_s2, front_tire_load_rms_ratio]\n  population: 12\n  generations: 4\n  seed: 7\n"
        ),
    );
    let (one, two) = (tmp.path().join("one"), tmp.path().join("two"));
    optimize(&design, &one, &["--threads", "1"]).code(0);
    optimize(&design, &two, &["--threads", "2"]).code(0);
    let read = |dir: &std::path::Path, name: &str| fs::read_to_string(dir.join(name)).unwrap();
    for name in ["design.csv", "pareto.csv"] {
        assert_eq!(read(&one, name), read(&two, name), "{name}");
    }
    // An interrupted search keeps design.csv: cut it short, resume, and the search ends as it
    // would have.
    let full = read(&one, "design.csv");
    let lines: Vec<&str> = full.lines().collect();
    assert!(lines.len() > 30);
    let cut = lines[..30].join("\n") + "\n";
    fs::write(two.join("design.csv"), &cut).unwrap();
    fs::remove_file(two.join("pareto.csv")).unwrap();
    // A file cut by hand is not believed …
    optimize(&design, &two, &["--resume"])
        .code(2)
        .stderr(predicates::str::contains(
            "was changed since halfcar wrote it",
        ));
    // … but the same rows as a checkpoint halfcar vouched for are resumed.
    vouch_for(&two, &cut);
    optimize(&design, &two, &["--resume"]).code(0);
    for name in ["design.csv", "pareto.csv"] {
        assert_eq!(read(&one, name), read(&two, name), "{name} after resuming");
    }
    let run: serde_json::Value = serde_json::from_str(&read(&two, "run.json")).unwrap();
    assert_eq!(run["resumed_designs"], 29);
}

/// Makes `design.memo.json` in `dir` vouch for `designs` as `design.csv`, as a checkpoint of the
/// same search would have: what an interrupt at that point leaves.
fn vouch_for(dir: &std::path::Path, designs: &str) {
    let path = dir.join("design.memo.json");
    let mut memo: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(&path).unwrap()).unwrap();
    memo["design_csv"] = serde_json::json!([common::fnv1a(designs.as_bytes())]);
    fs::write(&path, memo.to_string()).unwrap();
}

#[test]
fn a_resume_refuses_designs_of_another_configuration_or_an_edited_file() {
    let tmp = tempfile::tempdir().unwrap();
    let base = "model: {seat_offset: signed, motor_unbalance: true}\n\
        road: {kind: sine_squared, height_m: 0.12, count: 2, obstacle_length_m: 10, length_m: 20}\n\
        speed_kmh: 30\nsolver: {method: rk4, step_s: 1.0e-4}\n\
        design:\n  variables: {vehicle.battery.position_m: {min: 0.5, max: 1.5}}\n  \
        objectives: [seat_acc_rms_m_s2, front_tire_load_rms_ratio]\n  population: 8\n  generations: 1\n  \
        constraints: {front_suspension_travel_max_m: {max: 0.2}}\n  seed: 1\n"
        .to_owned();
    let out = tmp.path().join("out");
    let first = write_config(tmp.path(), "first.yaml", &base);
    optimize(&first, &out, &[]).code(0);
    let designs = fs::read_to_string(out.join("design.csv")).unwrap();
    let changes = [
        base.replace("length_m: 20", "length_m: 24"),
        base.replace("seed: 1", "seed: 2"),
        base.replace("population: 8", "population: 10"),
        base.replace("max: 0.2", "max: 0.3"),
        format!("{base}weights: {{speed_kmh: [1]}}\n").replace("speed_kmh: 30", "speed_kmh: [30]"),
    ];
    for (i, changed) in changes.iter().enumerate() {
        let path = write_config(tmp.path(), &format!("changed-{i}.yaml"), changed);
        optimize(&path, &out, &["--resume"])
            .code(2)
            .stderr(predicates::str::contains("the configuration changed"));
        assert_eq!(
            fs::read_to_string(out.join("design.csv")).unwrap(),
            designs,
            "{changed}"
        );
    }
    // One number edited in the file: refused, and the file left as it was.
    let lines: Vec<&str> = designs.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    let objective = header
        .iter()
        .position(|c| *c == "seat_acc_rms_m_s2")
        .unwrap();
    let mut row: Vec<String> = lines[1].split(',').map(str::to_owned).collect();
    row[objective] = "0.001".into();
    let edited = [lines[0].to_owned(), row.join(",")]
        .into_iter()
        .chain(lines[2..].iter().map(|l| l.to_string()))
        .collect::<Vec<_>>()
        .join("\n")
        + "\n";
    fs::write(out.join("design.csv"), &edited).unwrap();
    optimize(&first, &out, &["--resume"])
        .code(2)
        .stderr(predicates::str::contains(
            "was changed since halfcar wrote it",
        ));
    assert_eq!(fs::read_to_string(out.join("design.csv")).unwrap(), edited);
}

#[test]
fn huge_or_tiny_equal_weights_give_exactly_the_plain_mean() {
    let tmp = tempfile::tempdir().unwrap();
    let base = "vehicle: {battery: {position_m: [0.6, 1.6]}}\n\
        road: {count: 2, obstacle_length_m: 10, length_m: 20}\n\
        speed_kmh: [30, 60]\noutput: {figures: false}\n";
    let plain = write_config(tmp.path(), "plain.yaml", base);
    run_quiet(&plain, &tmp.path().join("plain")).code(0);
    let expected = fs::read_to_string(tmp.path().join("plain/position_mean.csv")).unwrap();
    for weights in ["[1.0e308, 1.0e308]", "[5.0e-324, 5.0e-324]", "[3, 3]"] {
        let config = write_config(
            tmp.path(),
            "weighted.yaml",
            &format!("{base}weights: {{speed_kmh: {weights}}}\n"),
        );
        let out = tmp.path().join("weighted");
        run_quiet(&config, &out).code(0);
        let got = fs::read_to_string(out.join("position_mean.csv")).unwrap();
        assert_eq!(got, expected, "weights {weights}");
    }
}

#[test]
fn a_search_whose_every_case_fails_says_why_and_exits_three() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "failing.yaml",
        "road: {count: 2, obstacle_length_m: 10, length_m: 20}\n\
         solver: {method: dopri5, max_steps: 10}\noutput: {figures: false}\n\
         design: {variables: {vehicle.battery.position_m: {min: 0.5, max: 1.5}}, objectives: [seat_acc_rms_m_s2], scan_points: 3, iterations: 2}\n",
    );
    let out = tmp.path().join("out");
    optimize(&config, &out, &[])
        .code(3)
        .stderr(predicates::str::contains("no design of the"))
        .stderr(predicates::str::contains("step budget of 10 steps"));
    let run: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert!(
        run["failure"].as_str().unwrap().contains("step budget"),
        "{run}"
    );
}

#[test]
fn an_objective_that_is_also_constrained_has_a_column_of_its_own() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "both.yaml",
        "road: {count: 2, obstacle_length_m: 10, length_m: 20}\noutput: {figures: false}\n\
         design: {variables: {vehicle.battery.position_m: {min: 0.5, max: 1.5}}, objectives: [seat_acc_rms_m_s2], \
         constraints: {seat_acc_rms_m_s2: {max: 100}}, scan_points: 3, iterations: 2}\n",
    );
    let out = tmp.path().join("out");
    optimize(&config, &out, &[]).code(0);
    let rows = read_csv(&out.join("design.csv"));
    let header: Vec<&str> = rows[0].iter().collect();
    assert!(
        header.contains(&"seat_acc_rms_m_s2") && header.contains(&"seat_acc_rms_m_s2_worst"),
        "{header:?}"
    );
    let unique: std::collections::BTreeSet<&&str> = header.iter().collect();
    assert_eq!(unique.len(), header.len());
}
