//! `halfcar sensitivity`: its files, the same for any thread count, an interrupted study resumed
//! to the same numbers, and a resume refused for another configuration. (Its indices against
//! SALib's: python/tests/test_sensitivity.py.)

mod common;

use std::fs;
use std::path::Path;

use common::{command_with, fnv1a, halfcar, read_csv, write_config};

/// A duty cycle of two ISO roads from their spectra: fast, so a study of hundreds of samples
/// takes a second.
const DUTY_CYCLE: &str = "\
model: {seat_offset: signed, motor_unbalance: true}
road:
  - {name: rural, kind: iso8608, class: C, length_m: 300}
  - {name: highway, kind: iso8608, class: B, length_m: 500}
speed_kmh: [60, 100]
zip: [[road, speed_kmh]]
weights: {road: [0.6, 0.4]}
solver: {method: spectral}
metrics: {iso2631: true}
";

const FACTORS: &str = "  factors:
    vehicle.battery.position_m: {min: 0.0, max: 2.7}
    vehicle.chassis.mass_kg: {distribution: normal, mean: 725, sd: 25}
    vehicle.front.suspension.damper.linear: {min: 2800, max: 4400}
";

fn study(method: &str, extra: &str) -> String {
    format!(
        "{DUTY_CYCLE}sensitivity:\n  method: {method}\n{FACTORS}  outputs: [seat_acc_wk_rms_m_s2, front_tire_load_rms_ratio]\n{extra}"
    )
}

fn sensitivity(config: &Path, out: &Path, flags: &[&str]) -> assert_cmd::assert::Assert {
    let flags: Vec<&str> = ["-q"].iter().chain(flags).copied().collect();
    command_with("sensitivity", &flags, config, out)
}

fn read(dir: &Path, name: &str) -> String {
    fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn a_sobol_study_writes_its_tables_alike_for_any_threads_and_resumes_to_the_same_numbers() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "sobol.yaml",
        &study(
            "sobol",
            "  samples: 64\n  second_order: true\n  bootstrap: 20\n",
        ),
    );
    let (one, two) = (tmp.path().join("one"), tmp.path().join("two"));
    sensitivity(&config, &one, &["--threads", "1"]).code(0);
    sensitivity(&config, &two, &["--threads", "2"]).code(0);
    for name in ["samples.csv", "sensitivity.csv", "sensitivity_s2.csv"] {
        assert_eq!(read(&one, name), read(&two, name), "{name}");
    }
    assert!(one.join("sensitivity.svg").is_file());
    // Saltelli's layout with the second order: N·(2D + 2) samples, factors first, then outputs.
    let samples = read_csv(&one.join("samples.csv"));
    assert_eq!(samples.len() - 1, 64 * 8);
    let header: Vec<&str> = samples[0].iter().collect();
    assert_eq!(
        header[..5],
        [
            "vehicle.battery.position_m",
            "vehicle.chassis.mass_kg",
            "vehicle.front.suspension.damper.linear",
            "seat_acc_wk_rms_m_s2",
            "front_tire_load_rms_ratio"
        ]
    );
    let indices = read_csv(&one.join("sensitivity.csv"));
    assert_eq!(
        indices[0].iter().collect::<Vec<_>>(),
        ["output", "factor", "S1", "S1_conf", "ST", "ST_conf"]
    );
    assert_eq!(indices.len() - 1, 2 * 3);
    assert_eq!(read_csv(&one.join("sensitivity_s2.csv")).len() - 1, 2 * 3);

    // Interrupted after 100 samples: the checkpoint halfcar vouched for is resumed, and the
    // study ends as an uninterrupted one.
    let full = read(&one, "samples.csv");
    let cut = full.lines().take(101).collect::<Vec<_>>().join("\n") + "\n";
    fs::write(two.join("samples.csv"), &cut).unwrap();
    fs::remove_file(two.join("sensitivity.csv")).unwrap();
    sensitivity(&config, &two, &["--resume"])
        .code(2)
        .stderr(predicates::str::contains(
            "was changed since halfcar wrote it",
        ));
    let memo_path = two.join("samples.memo.json");
    let mut memo: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(&memo_path).unwrap()).unwrap();
    memo["samples_csv"] = serde_json::json!([fnv1a(cut.as_bytes())]);
    fs::write(&memo_path, memo.to_string()).unwrap();
    sensitivity(&config, &two, &["--resume"]).code(0);
    for name in ["samples.csv", "sensitivity.csv", "sensitivity_s2.csv"] {
        assert_eq!(read(&one, name), read(&two, name), "{name} after resuming");
    }
    let run: serde_json::Value = serde_json::from_str(&read(&two, "run.json")).unwrap();
    assert_eq!(run["resumed_samples"], 100);
    assert_eq!(run["samples_ridden"], 512);

    // Another seed is another study: its samples are not resumed.
    let reseeded = write_config(
        tmp.path(),
        "reseeded.yaml",
        &study(
            "sobol",
            "  samples: 64\n  second_order: true\n  bootstrap: 20\n  seed: 2\n",
        ),
    );
    sensitivity(&reseeded, &two, &["--resume"])
        .code(2)
        .stderr(predicates::str::contains("the configuration changed"));
    assert_eq!(read(&two, "samples.csv"), full);
}

#[test]
fn a_morris_screening_and_a_monte_carlo_spread_write_their_own_tables() {
    let tmp = tempfile::tempdir().unwrap();
    let morris_factors = FACTORS.replace(
        "{distribution: normal, mean: 725, sd: 25}",
        "{min: 675, max: 775}",
    );
    let morris = write_config(
        tmp.path(),
        "morris.yaml",
        &study("morris", "  trajectories: 8\n  levels: 4\n").replace(FACTORS, &morris_factors),
    );
    let out = tmp.path().join("morris");
    sensitivity(&morris, &out, &[]).code(0);
    let indices = read_csv(&out.join("sensitivity.csv"));
    assert_eq!(
        indices[0].iter().collect::<Vec<_>>(),
        ["output", "factor", "mu", "mu_star", "mu_star_conf", "sigma"]
    );
    assert_eq!(read_csv(&out.join("samples.csv")).len() - 1, 8 * 4);
    assert!(!out.join("uncertainty.csv").exists());

    // Monte Carlo over the same directory: the Morris files are cleared, and the fraction of
    // samples breaking the constraint is the count in samples.csv.
    let mc = write_config(
        tmp.path(),
        "mc.yaml",
        &format!(
            "{}design:\n  variables: {{vehicle.seat.damper.linear: {{min: 400, max: 800}}}}\n  objectives: [seat_acc_wk_rms_m_s2]\n  constraints: {{front_tire_load_rms_ratio: {{max: 0.2}}}}\n",
            study("monte_carlo", "  samples: 200\n")
        ),
    );
    sensitivity(&mc, &out, &[]).code(0);
    assert!(!out.join("sensitivity.csv").exists());
    assert!(out.join("uncertainty.svg").is_file());
    let samples = read_csv(&out.join("samples.csv"));
    let header: Vec<&str> = samples[0].iter().collect();
    let worst = header
        .iter()
        .position(|c| *c == "front_tire_load_rms_ratio_worst")
        .unwrap();
    let breaking = samples[1..]
        .iter()
        .filter(|r| r[worst].parse::<f64>().unwrap() > 0.2)
        .count();
    let spread = read_csv(&out.join("uncertainty.csv"));
    let row = spread
        .iter()
        .find(|r| &r[0] == "front_tire_load_rms_ratio_worst")
        .unwrap();
    assert_eq!(row[8].parse::<f64>().unwrap(), breaking as f64 / 200.0);
    assert!(breaking > 0 && breaking < 200, "{breaking}");
}

#[test]
fn a_bad_sensitivity_group_is_refused_by_key_before_anything_rides() {
    let tmp = tempfile::tempdir().unwrap();
    for (extra_factor, method, says) in [
        (
            "    vehicle.seat.mass_kg: {distribution: normal, mean: 85, sd: 30}\n",
            "sobol",
            "`sensitivity.factors.vehicle.seat.mass_kg`: its least value sampled (at the quantile 3e-8 of its distribution) is invalid",
        ),
        (
            "    speed_kmh: {min: 30, max: 60}\n",
            "sobol",
            "`speed_kmh` is swept",
        ),
        (
            "    vehicle.seat.mass_kg: {distribution: normal, mean: 85, sd: 3}\n",
            "morris",
            "Morris screens each factor over a grid between bounds",
        ),
        (
            "    vehicle.seat.mass_kg: {min: 80, max: 90, sd: 3}\n",
            "sobol",
            "unknown key `sd`: a uniform factor has `min` and `max`",
        ),
    ] {
        let text = study(method, "  samples: 64\n")
            .replace(FACTORS, &format!("{FACTORS}{extra_factor}"));
        let config = write_config(tmp.path(), "bad.yaml", &text);
        let out = tmp.path().join("bad");
        sensitivity(&config, &out, &[])
            .code(2)
            .stderr(predicates::str::contains(says));
        assert!(!out.join("samples.csv").exists());
        // `check` says the same.
        halfcar()
            .args(["check", "--config"])
            .arg(&config)
            .assert()
            .code(2)
            .stderr(predicates::str::contains(says));
    }
    let config = write_config(
        tmp.path(),
        "power.yaml",
        &study("sobol", "  samples: 100\n"),
    );
    sensitivity(&config, &tmp.path().join("power"), &[])
        .code(2)
        .stderr(predicates::str::contains("give 64 or 128"));
}
