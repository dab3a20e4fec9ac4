//! The frequency domain from the command line: `halfcar frf` and `solver.method: spectral`.

use std::fs;

use common::{halfcar, read_csv, run_quiet, write_config, SMALL_SWEEP};

mod common;

const OUTPUTS: [&str; 9] = [
    "seat_acc",
    "seat_acc_wk",
    "body_acc",
    "body_pitch_acc",
    "front_suspension_travel",
    "rear_suspension_travel",
    "front_tire_load",
    "rear_tire_load",
    "battery_acc",
];

#[test]
fn frf_writes_one_block_per_case_with_the_named_columns() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "frf.yaml",
        &format!("{SMALL_SWEEP}frf: {{ min_hz: 0.5, max_hz: 40, points: 50 }}\n"),
    );
    let out = tmp.path().join("out");
    halfcar()
        .args(["frf", "--quiet", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(0);
    let rows = read_csv(&out.join("frf.csv"));
    let mut expected = vec![
        "vehicle.battery.position_m".to_owned(),
        "speed_kmh".to_owned(),
        "frequency_hz".to_owned(),
    ];
    for name in OUTPUTS {
        expected.push(format!("{name}_gain"));
        expected.push(format!("{name}_phase_deg"));
    }
    assert_eq!(rows[0].iter().collect::<Vec<_>>(), expected);
    // Four cases of fifty frequencies, log-spaced from 0.5 to 40 Hz, in case order.
    assert_eq!(rows.len(), 1 + 4 * 50);
    let f = |r: usize| rows[r][2].parse::<f64>().unwrap();
    assert_eq!((f(1), f(50), f(51)), (0.5, 40.0, 0.5));
    assert!((f(2) / f(1) - (80f64).powf(1.0 / 49.0)).abs() < 1e-12);
    assert_eq!(&rows[51][0], "0.5");
    assert_eq!(&rows[51][1], "60");
    for (r, row) in rows.iter().enumerate().skip(1) {
        for (c, cell) in row.iter().enumerate().skip(3) {
            assert!(
                cell.parse::<f64>().unwrap().is_finite(),
                "row {r} column {c}"
            );
        }
    }
    let svg = fs::read_to_string(out.join("frf.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("seat acc"));
    let run: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(run["command"], "frf");
    assert_eq!(run["frf"]["points"], 50);
    assert_eq!(run["frf"]["input"], "wheelbase");
    assert_eq!(run["case_count"], 4);
}

#[test]
fn a_single_axle_input_does_not_depend_on_speed() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "front.yaml",
        "speed_kmh: [30, 90]\nfrf: { input: front, points: 40 }\n",
    );
    let out = tmp.path().join("out");
    halfcar()
        .args(["frf", "-q", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(0);
    let rows = read_csv(&out.join("frf.csv"));
    for k in 1..=40 {
        let slow: Vec<&str> = rows[k].iter().skip(1).collect();
        let fast: Vec<&str> = rows[k + 40].iter().skip(1).collect();
        assert_eq!(slow, fast, "frequency {k}");
    }
}

#[test]
fn bad_frf_settings_name_the_key_and_what_is_valid() {
    let tmp = tempfile::tempdir().unwrap();
    for (text, expected) in [
        ("frf: { points: 0 }\n", "`frf.points`"),
        ("frf: { min_hz: 10, max_hz: 5 }\n", "`frf.max_hz`"),
        ("frf: { input: sideways }\n", "wheelbase"),
        ("frf: { points: [10, 20] }\n", "cannot be swept"),
        ("frf: { pionts: 10 }\n", "points"),
    ] {
        let config = write_config(tmp.path(), "bad.yaml", text);
        halfcar()
            .args(["frf", "--config"])
            .arg(&config)
            .arg("--out")
            .arg(tmp.path().join("out"))
            .assert()
            .code(2)
            .stderr(predicates::str::contains(expected));
    }
}

#[test]
fn a_spectral_run_fills_the_rms_columns_and_leaves_the_time_history_ones_empty() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "spectral.yaml",
        "vehicle: { battery: { position_m: [0.3, 1.1, 1.9, 2.7] } }\nroad: { kind: iso8608, class: [A, C] }\nspeed_kmh: [40, 80]\nsolver: { method: spectral }\nmetrics: { iso2631: true }\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let rows = read_csv(&out.join("results.csv"));
    let column = |name: &str| rows[0].iter().position(|c| c == name).unwrap();
    assert_eq!(rows.len(), 1 + 16);
    for row in &rows[1..] {
        assert_eq!(&row[column("status")], "ok");
        assert_eq!(&row[column("method")], "spectral");
        for filled in [
            "seat_acc_rms_m_s2",
            "seat_acc_wk_rms_m_s2",
            "body_pitch_acc_rms_rad_s2",
            "front_suspension_travel_rms_m",
            "rear_tire_load_rms_ratio",
            "comfort",
        ] {
            assert!(!row[column(filled)].is_empty(), "{filled}");
        }
        for empty in [
            "seat_acc_peak_m_s2",
            "front_suspension_travel_max_m",
            "front_tire_lift_off_s",
            "seat_vdv_m_s1_75",
            "seat_mtvv_m_s2",
            "seat_crest_factor",
        ] {
            assert!(row[column(empty)].is_empty(), "{empty}");
        }
    }
    assert!(out.join("optimum.csv").exists());
}

#[test]
fn the_spectral_method_refuses_roads_without_a_spectrum_and_time_histories() {
    let tmp = tempfile::tempdir().unwrap();
    for (text, expected) in [
        ("solver: { method: spectral }\n", "road.kind: iso8608"),
        (
            "road: { kind: iso8608 }\nsolver: { method: spectral }\noutput: { time_history: true }\n",
            "no time history",
        ),
    ] {
        let config = write_config(tmp.path(), "bad.yaml", text);
        halfcar()
            .args(["run", "--config"])
            .arg(&config)
            .arg("--out")
            .arg(tmp.path().join("out"))
            .assert()
            .code(2)
            .stderr(predicates::str::contains(expected));
    }
}

#[test]
fn the_frequency_domain_gives_a_linear_laws_closed_loop_and_refuses_a_switching_one() {
    let tmp = tempfile::tempdir().unwrap();
    let frf = |name: &str, control: &str| {
        let config = write_config(
            tmp.path(),
            &format!("{name}.yaml"),
            &format!("frf: {{ min_hz: 0.5, max_hz: 20, points: 30 }}\n{control}"),
        );
        let out = tmp.path().join(name);
        let assert = halfcar()
            .args(["frf", "--quiet", "--config"])
            .arg(&config)
            .arg("--out")
            .arg(&out)
            .assert();
        (assert, out)
    };
    let (passive, passive_out) = frf("passive", "");
    passive.code(0);
    let (sky, sky_out) = frf("sky", "control: { law: active_skyhook, c_sky: 4000 }\n");
    sky.code(0);
    // The gain at frequencies up to `below_hz`.
    let gain = |out: &std::path::Path, column: &str, below_hz: f64| -> Vec<f64> {
        let rows = read_csv(&out.join("frf.csv"));
        let at = |name: &str| rows[0].iter().position(|n| n == name).unwrap();
        let (f, c) = (at("frequency_hz"), at(column));
        rows[1..]
            .iter()
            .filter(|r| r[f].parse::<f64>().unwrap() <= below_hz)
            .map(|r| r[c].parse().unwrap())
            .collect()
    };
    let peak = |v: Vec<f64>| v.into_iter().fold(0.0, f64::max);
    // Hooked to the sky, the body hardly resonates: its peak heave gain at the body's modes
    // (below 3 Hz) falls; the wheels' modes above, which skyhook does not damp, stay.
    let passive_peak = peak(gain(&passive_out, "body_acc_gain", 3.0));
    let sky_peak = peak(gain(&sky_out, "body_acc_gain", 3.0));
    assert!(
        sky_peak < 0.8 * passive_peak,
        "{sky_peak} vs {passive_peak}"
    );
    let passive_wheel = peak(gain(&passive_out, "body_acc_gain", 20.0));
    let sky_wheel = peak(gain(&sky_out, "body_acc_gain", 20.0));
    assert!(
        (sky_wheel / passive_wheel - 1.0).abs() < 0.1,
        "{sky_wheel} vs {passive_wheel}"
    );
    for (law, why) in [
        ("skyhook", "it switches its damper's coefficient"),
        ("{ law: active_skyhook, force_max_n: 500 }", "saturate"),
    ] {
        let control = if law.starts_with('{') {
            format!("control: {law}\n")
        } else {
            format!("control: {{ law: {law} }}\n")
        };
        let (refused, _) = frf("refused", &control);
        refused
            .code(2)
            .stderr(predicates::str::contains("refused.yaml:2:"))
            .stderr(predicates::str::contains("`control.law`"))
            .stderr(predicates::str::contains(why));
    }
    // In a sweep that mixes laws, the switching one fails alone and the linear one is written.
    let (mixed, mixed_out) = frf(
        "mixed",
        "control: { law: [skyhook, active_skyhook] }
",
    );
    mixed
        .code(3)
        .stderr(predicates::str::contains("control.law = skyhook"));
    let rows = read_csv(&mixed_out.join("frf.csv"));
    let law = rows[0].iter().position(|n| n == "control.law").unwrap();
    assert_eq!(rows.len(), 31);
    assert!(rows[1..].iter().all(|r| &r[law] == "active_skyhook"));
}

#[test]
fn halfcar_control_prints_one_lqr_design_per_vehicle_and_refuses_other_laws() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "lqr.yaml",
        "vehicle: { battery: { position_m: [0.5, 2.0] } }\nspeed_kmh: [40, 80]\ncontrol: { law: lqr, lqr: { weights: { seat_acc: 1, suspension_travel: 1.0e4 } } }\n",
    );
    let output = halfcar()
        .args(["control", "--json", "--config"])
        .arg(&config)
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(0), "{output:?}");
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let designs = json["designs"].as_array().unwrap();
    assert_eq!(designs.len(), 2);
    for design in designs {
        for (key, rows, cols) in [
            ("a", 14, 14),
            ("b", 14, 2),
            ("c", 7, 14),
            ("d", 7, 2),
            ("q", 14, 14),
            ("r", 2, 2),
            ("n", 14, 2),
            ("p", 14, 14),
            ("k", 2, 14),
        ] {
            let m = design[key].as_array().unwrap();
            assert_eq!(m.len(), rows, "{key}");
            assert!(
                m.iter().all(|r| r.as_array().unwrap().len() == cols),
                "{key}"
            );
        }
        let poles = design["poles"].as_array().unwrap();
        assert_eq!(poles.len(), 14);
        assert!(poles.iter().all(|p| p["re"].as_f64().unwrap() < 0.0));
    }
    // The table: the gain by state and the poles.
    halfcar()
        .args(["control", "--config"])
        .arg(&config)
        .assert()
        .code(0)
        .stdout(predicates::str::contains("pitch_rate_rad_s"))
        .stdout(predicates::str::contains("closed-loop poles"));
    let passive = write_config(tmp.path(), "passive.yaml", "control: { law: groundhook }\n");
    halfcar()
        .args(["control", "--config"])
        .arg(&passive)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("control.law"))
        .stderr(predicates::str::contains("groundhook"));
}

#[test]
fn a_controlled_run_adds_its_damper_and_actuator_columns_and_histories() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "controlled.yaml",
        "road: { kind: sine, amplitude_m: 0.01, wavelength_m: 5, length_m: 30 }\ncontrol: { law: [passive, skyhook, active_skyhook] }\noutput: { time_history: true }\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let rows = read_csv(&out.join("results.csv"));
    let column = |name: &str| {
        rows[0]
            .iter()
            .position(|c| c == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    let value = |r: usize, name: &str| -> Option<f64> { rows[r][column(name)].parse().ok() };
    // Passive, skyhook, active skyhook: every damper dissipates, only the active law has
    // actuators.
    for r in 1..=3 {
        assert!(value(r, "front_damper_power_mean_w").unwrap() > 0.0);
        assert!(value(r, "rear_damper_force_rms_n").unwrap() > 0.0);
    }
    assert_eq!(value(1, "front_actuator_power_mean_w"), None);
    assert_eq!(value(2, "front_actuator_power_mean_w"), None);
    assert!(value(3, "front_actuator_power_mean_w").unwrap() > 0.0);
    assert!(value(3, "rear_actuator_force_max_n").unwrap() > 0.0);
    let header = |case: usize| {
        let history = read_csv(&out.join(format!("history/case-{:04}.csv", case + 1)));
        history[0].iter().map(str::to_owned).collect::<Vec<_>>()
    };
    assert_eq!(header(0).len(), 27);
    assert_eq!(
        &header(1)[27..],
        [
            "front_damper_coefficient_n_s_m",
            "rear_damper_coefficient_n_s_m"
        ]
    );
    assert_eq!(
        &header(2)[27..],
        ["front_actuator_force_n", "rear_actuator_force_n"]
    );
}
