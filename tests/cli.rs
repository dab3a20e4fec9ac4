//! The `halfcar` binary end to end: exit statuses, outputs, determinism, and bad input.

use std::fs;

use common::{halfcar, read_csv, repo_root, run_quiet, run_with, write_config, SMALL_SWEEP};

mod common;

#[test]
fn run_writes_results_optimum_mean_and_run_json_and_exits_zero() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "small.yaml", SMALL_SWEEP);
    let out = tmp.path().join("out");
    run_with(&["--quiet"], &config, &out).code(0);
    let results = read_csv(&out.join("results.csv"));
    assert_eq!(&results[0][0], "vehicle.battery.position_m");
    assert_eq!(&results[0][1], "speed_kmh");
    assert_eq!(&results[0][2], "status");
    assert_eq!(&results[0][3], "seat_acc_rms_m_s2");
    assert_eq!(results.len(), 5);
    assert_eq!(
        (&results[2][0], &results[2][1], &results[2][2]),
        ("0.5", "60", "ok")
    );
    let optimum = read_csv(&out.join("optimum.csv"));
    assert_eq!(&optimum[0][0], "speed_kmh");
    assert_eq!(&optimum[0][1], "battery_opt_m");
    assert_eq!(&optimum[0][2], "seat_acc_rms_min_m_s2");
    assert_eq!(optimum.len(), 3);
    let mean = read_csv(&out.join("position_mean.csv"));
    assert_eq!(mean.len(), 3);
    assert_eq!(mean.iter().skip(1).filter(|r| &r[2] == "true").count(), 1);
    let run: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(run["case_count"], 4);
    assert_eq!(run["seat_offset"], "signed");
    assert_eq!(run["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(run["resolved"]["vehicle"]["seat"]["mass_kg"], 85.0);
    assert!(run["wall_time_s"].as_f64().unwrap() > 0.0);
}

#[test]
fn results_are_byte_identical_with_one_two_and_eight_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "sweep.yaml",
        "vehicle: {battery: {position_m: {from: -0.4, to: 3.1, step: 0.5}}}\n\
         road: {kind: sine, amplitude_m: [0.01, 0.05], wavelength_m: [0.5, 5], length_m: 10}\n\
         speed_kmh: [30, 96]\nmodel: {motor_unbalance: false}\nsolver: {method: dopri5}\n",
    );
    let mut files = Vec::new();
    for threads in ["1", "2", "8"] {
        let out = tmp.path().join(format!("out{threads}"));
        run_with(&["--quiet", "--threads", threads], &config, &out).code(0);
        files.push(fs::read(out.join("results.csv")).unwrap());
    }
    assert_eq!(
        read_csv(&tmp.path().join("out1/results.csv")).len(),
        8 * 2 * 2 * 2 + 1
    );
    assert_eq!(files[0], files[1]);
    assert_eq!(files[0], files[2]);
}

#[test]
fn the_published_humps_column_comes_out_of_the_thesis_config() {
    // spec §11, 30 km/h, thesis seat mode, through the shipped configuration.
    let tmp = tempfile::tempdir().unwrap();
    let text = fs::read_to_string(repo_root().join("configs/humps-thesis.yaml"))
        .unwrap()
        .replace(
            "speed_kmh: { from: 30, to: 120, step: 10 }",
            "speed_kmh: 30",
        );
    let config = write_config(tmp.path(), "humps30.yaml", &text);
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let reference = [
        ("-0.4", 3.0937),
        ("0", 2.6933),
        ("0.5", 1.9533),
        ("0.9", 1.3201),
        ("1.1", 1.1189),
        ("1.3", 1.1226),
        ("1.5", 1.5450),
        ("1.9", 2.7335),
        ("2.5", 4.0939),
        ("3.1", 4.6877),
    ];
    let rows = read_csv(&out.join("results.csv"));
    for (position, expected) in reference {
        let row = rows
            .iter()
            .find(|r| &r[0] == position)
            .expect("position in results");
        let rms: f64 = row[2].parse().unwrap();
        assert!(
            (rms - expected).abs() / expected < 1e-3,
            "{position}: {rms} vs {expected}"
        );
    }
    let optimum = read_csv(&out.join("optimum.csv"));
    assert_eq!(&optimum[1][0], "1.1");
}

#[test]
fn a_diverging_case_is_a_row_with_its_status_and_exit_three() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "harsh.yaml",
        "road: {kind: sine, amplitude_m: [0.01, 0.1], wavelength_m: 0.2, length_m: 60}\n\
         speed_kmh: 96\nmodel: {motor_unbalance: false}\nvehicle: {battery: {position_m: 1.5}}\n",
    );
    let out = tmp.path().join("out");
    run_with(&[], &config, &out)
        .code(3)
        .stderr(predicates::str::contains("dopri5"));
    let rows = read_csv(&out.join("results.csv"));
    // The swept road key, its road's IRI, then the status and the metrics.
    let header: Vec<&str> = rows[0].iter().collect();
    assert_eq!(
        &header[..4],
        [
            "road.amplitude_m",
            "iri_m_km",
            "status",
            "seat_acc_rms_m_s2"
        ]
    );
    assert_eq!(&rows[1][2], "ok");
    assert_eq!(&rows[2][2], "diverged");
    assert_eq!(&rows[2][3], "");
    let run: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(run["failed_count"], 1);
    assert_eq!(run["failures"][0]["status"], "diverged");
}

#[test]
fn bad_configs_exit_two_name_the_key_and_write_nothing() {
    let cases = [
        (
            "unknown.yaml",
            "vehicle:\n  wheelbase: 2.7\n",
            "vehicle.wheelbase",
            "did you mean `wheelbase_m`?",
        ),
        (
            "type.yaml",
            "speed_kmh: fast\n",
            "speed_kmh",
            "expected a number",
        ),
        (
            "nan.yaml",
            "vehicle:\n  seat:\n    mass_kg: .nan\n",
            "3:14: `vehicle.seat.mass_kg`",
            "not a finite number",
        ),
        (
            "mass.yaml",
            "vehicle:\n  seat: {mass_kg: 0}\n",
            "vehicle.seat.mass_kg",
            "0 is outside 0.001 … 1000000",
        ),
        (
            "damping.yaml",
            "vehicle:\n  front:\n    tire: {damper: {linear: -1, cubic: 0}}\n",
            "vehicle.front.tire.damper.linear",
            ">= 0",
        ),
        ("speed.yaml", "speed_kmh: 0\n", "speed_kmh", "> 0"),
        (
            "step.yaml",
            "solver: {step_s: -1e-4}\n",
            "solver.step_s",
            "> 0",
        ),
        (
            "range.yaml",
            "speed_kmh: {from: 30, to: 60, step: 0}\n",
            "speed_kmh.step",
            "must not be 0",
        ),
        (
            "sign.yaml",
            "speed_kmh: {from: 30, to: 60, step: -10}\n",
            "speed_kmh.step",
            "positive",
        ),
        (
            "empty-list.yaml",
            "speed_kmh: []\n",
            "speed_kmh",
            "empty list",
        ),
        ("syntax.yaml", "speed_kmh: [30, 40\n", "syntax.yaml:", ""),
    ];
    for (name, text, key, words) in cases {
        let tmp = tempfile::tempdir().unwrap();
        let config = write_config(tmp.path(), name, text);
        let out = tmp.path().join("out");
        let assert = run_with(&[], &config, &out).code(2);
        let stderr = String::from_utf8_lossy(&assert.get_output().stderr).into_owned();
        assert!(
            stderr.contains(key) && stderr.contains(words),
            "{name}: {stderr}"
        );
        assert!(!out.exists(), "{name} wrote {}", out.display());
    }
}

#[test]
fn a_missing_config_file_exits_two() {
    halfcar()
        .args(["run", "--config", "no/such/file.yaml"])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("no/such/file.yaml"));
}

#[test]
fn a_usage_error_exits_two_and_help_exits_zero() {
    halfcar().args(["run"]).assert().code(2);
    halfcar().args(["frobnicate"]).assert().code(2);
    halfcar().args(["--help"]).assert().code(0);
    halfcar()
        .args(["--version"])
        .assert()
        .code(0)
        .stdout(predicates::str::contains(env!("CARGO_PKG_VERSION")));
}

#[test]
fn an_unwritable_output_exits_one_after_the_run() {
    // results.csv exists as a non-empty directory: the final rename cannot replace it.
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "one.yaml",
        "road: {length_m: 5, obstacle_length_m: 5, count: 1}\n",
    );
    let out = tmp.path().join("out");
    fs::create_dir_all(out.join("results.csv/blocker")).unwrap();
    run_quiet(&config, &out)
        .code(1)
        .stderr(predicates::str::contains("cannot write"));
    let leftovers: Vec<_> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn equilibrium_json_has_the_contract_keys_and_the_spec_values() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "eq.yaml",
        "vehicle: {battery: {position_m: 0.5}}\n",
    );
    let assert = halfcar()
        .args(["equilibrium", "--json", "--config"])
        .arg(&config)
        .assert()
        .code(0);
    let eq: serde_json::Value = serde_json::from_slice(&assert.get_output().stdout).unwrap();
    let expect = [
        ("theta_rad", -0.0025),
        ("y_body_m", -0.1011),
        ("y_front_motor_m", -0.0326),
        ("y_rear_motor_m", -0.0338),
        ("y_seat_m", -0.1445),
        ("y_front_unsprung_m", -0.0198),
        ("y_rear_unsprung_m", -0.0210),
        ("l_cg_m", 1.2902),
    ];
    for (key, value) in expect {
        let got = eq[key].as_f64().unwrap_or_else(|| panic!("{key} missing"));
        assert_eq!((got * 1e4).round() / 1e4, value, "{key}");
    }
    assert!(eq["pitch_inertia_kg_m2"].as_f64().unwrap() > 2200.0);
}

#[test]
fn equilibrium_of_a_sweep_writes_one_row_per_vehicle_as_modes_does() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "sweep.yaml",
        "speed_kmh: [30, 40]\nvehicle: {battery: {position_m: [0.5, 1.5, 2.5]}}\n",
    );
    let out = tmp.path().join("out");
    for command in ["modes", "equilibrium"] {
        halfcar()
            .args([command, "--config"])
            .arg(&config)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(0)
            .stderr(predicates::str::contains("3 vehicles (6 cases)"));
        if command == "modes" {
            assert_eq!(read_csv(&out.join("modes.csv")).len(), 1 + 3 * 7);
        }
    }
    // A directory holds the last command's files alone.
    assert!(!out.join("modes.csv").exists());
    let rows = read_csv(&out.join("equilibrium.csv"));
    assert_eq!(&rows[0][0], "vehicle.battery.position_m");
    assert_eq!(&rows[0][1], "status");
    assert_eq!(rows.len(), 1 + 3);
    // The single case at the middle position: the same equilibrium as its row.
    let single = write_config(
        tmp.path(),
        "one.yaml",
        "vehicle: {battery: {position_m: 1.5}}\n",
    );
    let output = halfcar()
        .args(["equilibrium", "--json", "--config"])
        .arg(&single)
        .output()
        .unwrap();
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let theta_at = rows[0].iter().position(|c| c == "theta_rad").unwrap();
    assert_eq!(
        rows[2][theta_at].parse::<f64>().unwrap(),
        json["theta_rad"].as_f64().unwrap()
    );
}

#[test]
fn check_counts_the_shipped_studies_without_running_them() {
    let expected = [
        ("humps.yaml", "190 cases"),
        ("humps-thesis.yaml", "190 cases"),
        ("bumps.yaml", "190 cases"),
        ("obstacle-study.yaml", "380 cases"),
        ("sine-sweep.yaml", "5184 cases"),
        ("sine-footprint.yaml", "2592 cases"),
        ("humps-footprint.yaml", "380 cases"),
        ("humps-stops.yaml", "190 cases"),
    ];
    for (file, count) in expected {
        halfcar()
            .args(["check", "--config"])
            .arg(repo_root().join("configs").join(file))
            .assert()
            .code(0)
            .stdout(predicates::str::contains(count));
    }
}

#[test]
fn a_single_case_with_time_history_writes_history_csv() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "one.yaml",
        "road: {length_m: 2, obstacle_length_m: 2, count: 1}\nspeed_kmh: 36\noutput: {time_history: true}\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let rows = read_csv(&out.join("history.csv"));
    assert_eq!(rows[0].len(), 1 + 14 + 7 + 4 + 1);
    assert_eq!(&rows[0][0], "t_s");
    assert_eq!(&rows[0][26], "a_battery_m_s2");
    // 2 m at 10 m/s = 0.2 s at 0.1 ms: 2001 samples, t = 0 and t = 0.2 included.
    assert_eq!(rows.len(), 1 + 2001);
    assert_eq!(&rows[2001][0], "0.2");
}

#[test]
fn a_sweep_with_time_history_writes_one_history_per_case_and_an_index() {
    let tmp = tempfile::tempdir().unwrap();
    let road = "road: {length_m: 2, obstacle_length_m: 2, count: 1}\n";
    let thinned = "output: {time_history: true, history_every_s: 0.01}\n";
    let config = write_config(
        tmp.path(),
        "sweep.yaml",
        &format!("{road}speed_kmh: [36, 72]\nvehicle: {{battery: {{position_m: [0.5, 1.5]}}}}\n{thinned}"),
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let results = read_csv(&out.join("results.csv"));
    let index = read_csv(&out.join("history").join("index.csv"));
    assert_eq!(
        index[0].iter().collect::<Vec<_>>(),
        ["file", "speed_kmh", "vehicle.battery.position_m"]
    );
    assert_eq!(index.len(), results.len());
    for (case, (entry, result)) in index.iter().zip(&results).enumerate().skip(1) {
        assert_eq!(&entry[0], format!("case-{case:04}.csv"));
        // The swept values, as results.csv gives them in the same row.
        assert_eq!(&entry[1], &result[0]);
        assert_eq!(&entry[2], &result[1]);
        // 2 m at 36 km/h is 0.2 s, at 72 km/h 0.1 s: a row every 10 ms from 0 to the end.
        let history = read_csv(&out.join("history").join(&entry[0]));
        let (rows, end) = if &entry[1] == "36" {
            (21, "0.2")
        } else {
            (11, "0.1")
        };
        assert_eq!(history.len(), 1 + rows, "{}", &entry[0]);
        assert_eq!(&history[rows][0], end);
        assert_eq!(&history[2][0], "0.01");
    }

    // Each history is its case's: the last case run alone writes the same file.
    let single = write_config(
        tmp.path(),
        "single.yaml",
        &format!("{road}speed_kmh: 72\nvehicle: {{battery: {{position_m: 1.5}}}}\n{thinned}"),
    );
    let alone = tmp.path().join("alone");
    run_quiet(&single, &alone).code(0);
    assert_eq!(
        fs::read(alone.join("history.csv")).unwrap(),
        fs::read(out.join("history").join("case-0004.csv")).unwrap()
    );

    // A later run into the same directory without histories removes the earlier ones, and only
    // those.
    fs::write(out.join("history").join("notes.txt"), "mine").unwrap();
    let plain = write_config(
        tmp.path(),
        "plain.yaml",
        &format!("{road}speed_kmh: [36, 72]\n"),
    );
    run_quiet(&plain, &out).code(0);
    let left: Vec<String> = fs::read_dir(out.join("history"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(left, ["notes.txt"]);
}

#[test]
fn a_history_is_written_compactly() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "one.yaml",
        "road: {length_m: 2, obstacle_length_m: 2, count: 1}\nspeed_kmh: 36\noutput: {time_history: true}\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    for row in read_csv(&out.join("history.csv")).iter().skip(1) {
        for (i, field) in row.iter().enumerate() {
            let mantissa = field.split('e').next().unwrap();
            let digits = mantissa
                .trim_start_matches(['-', '0', '.'])
                .replace('.', "");
            let most = if i == 0 { 10 } else { 7 };
            assert!(digits.len() <= most, "column {i}: {field}");
            assert!(field.parse::<f64>().is_ok(), "column {i}: {field}");
        }
    }
}
