//! Controlled suspensions end to end through the command line: a control gain swept by
//! `halfcar run` and searched by `halfcar optimize`.

use common::{read_csv, run_quiet, write_config};

mod common;

/// Column `name` of a CSV read with its header in row 0.
fn column_of(rows: &[csv::StringRecord], name: &str) -> usize {
    rows[0]
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", &rows[0]))
}

#[test]
fn a_control_gain_is_a_design_variable_ridden_as_the_sweep_rides_it() {
    let tmp = tempfile::tempdir().unwrap();
    let base = "road: {kind: sine_squared, height_m: 0.075, count: 4, obstacle_length_m: 16, length_m: 40}\n\
        speed_kmh: 40\nsolver: {method: rk4, step_s: 1.0e-4}\noutput: {figures: false}\n";
    let swept = write_config(
        tmp.path(),
        "swept.yaml",
        &format!("{base}control: {{law: active_skyhook, c_sky: [0, 2000, 4000, 6000, 8000]}}\n"),
    );
    run_quiet(&swept, &tmp.path().join("run")).code(0);
    let results = read_csv(&tmp.path().join("run/results.csv"));
    let (gain, rms) = (
        column_of(&results, "control.c_sky"),
        column_of(&results, "seat_acc_rms_m_s2"),
    );
    let grid: Vec<(f64, String)> = results
        .iter()
        .skip(1)
        .map(|r| (r[gain].parse().unwrap(), r[rms].to_string()))
        .collect();
    assert_eq!(grid.len(), 5);
    let design = write_config(
        tmp.path(),
        "design.yaml",
        &format!(
            "{base}control: {{law: active_skyhook}}\ndesign:\n  variables: {{control.c_sky: {{min: 0, max: 8000}}}}\n  \
             objectives: [seat_acc_rms_m_s2]\n  scan_points: 5\n  iterations: 8\n"
        ),
    );
    let out = tmp.path().join("optimize");
    common::command_with("optimize", &["-q"], &design, &out).code(0);
    // The scan rides the sweep's five gains, each exactly as `halfcar run` rode it.
    let designs = read_csv(&out.join("design.csv"));
    let design_rms = column_of(&designs, "seat_acc_rms_m_s2");
    for (c_sky, expected) in &grid {
        let row = designs
            .iter()
            .skip(1)
            .find(|r| r[0].parse::<f64>().unwrap() == *c_sky)
            .unwrap_or_else(|| panic!("no design at c_sky = {c_sky}"));
        assert_eq!(&row[design_rms], expected, "c_sky = {c_sky}");
    }
    // The optimum is the least of them and inside the bounds; skyhook helps the seat.
    let pareto = read_csv(&out.join("pareto.csv"));
    assert_eq!(pareto.len(), 2, "one optimum");
    let found: f64 = pareto[1][0].parse().unwrap();
    assert!((0.0..=8000.0).contains(&found), "{found}");
    let best: f64 = pareto[1][design_rms].parse().unwrap();
    let grid_rms: Vec<f64> = grid.iter().map(|(_, r)| r.parse().unwrap()).collect();
    assert!(
        grid_rms.iter().all(|&r| best <= r),
        "{best} vs {grid_rms:?}"
    );
    assert!(
        best < grid_rms[0],
        "skyhook {best}, passive {}",
        grid_rms[0]
    );
}
