//! The battery's own ride from the command line: `battery_fds.csv`, the duty cycle's damage in
//! `position_mean.csv` and `battery_fds.svg`, the same for any thread count and after an
//! interrupted run is resumed; a design that minimises the pack's damage. (The spectra against
//! FatigueDS: python/tests/test_battery_fds.py.)

mod common;

use std::fs;
use std::path::Path;

use common::{command_with, interrupted_run, read_csv, run_quiet, run_with, write_config};

/// NAVMAT P-9492's random vibration screen.
const NAVMAT: &str = "frequency_hz,psd_g2_hz\n20,0.01\n80,0.04\n350,0.04\n2000,0.007\n";

/// A duty cycle of humps and an ISO road, the battery swept, with a test to compare.
fn duty_cycle(positions: &str, points: usize) -> String {
    format!(
        "vehicle: {{battery: {{position_m: {positions}}}}}
road:
  - {{name: city, kind: sine_squared, height_m: 0.075, count: 4, obstacle_length_m: 16, length_m: 100}}
  - {{name: rural, kind: iso8608, class: C, length_m: 300}}
speed_kmh: [30, 60]
zip: [[road, speed_kmh]]
weights: {{road: [0.6, 0.4]}}
solver: {{method: dopri5}}
metrics:
  battery_fds: {{f_min_hz: 2, f_max_hz: 80, points: {points}, distance_km: 160000, test: {{file: navmat.csv, duration_h: 1}}}}
"
    )
}

fn read(dir: &Path, name: &str) -> String {
    fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn a_duty_cycle_writes_its_spectra_and_damage_alike_for_any_threads() {
    let tmp = tempfile::tempdir().unwrap();
    write_config(tmp.path(), "navmat.csv", NAVMAT);
    let config = write_config(tmp.path(), "duty.yaml", &duty_cycle("[0.0, 1.2, 2.4]", 16));
    let (one, two) = (tmp.path().join("one"), tmp.path().join("two"));
    run_with(&["-q", "--threads", "1"], &config, &one).code(0);
    run_with(&["-q", "--threads", "2"], &config, &two).code(0);
    for name in ["battery_fds.csv", "position_mean.csv", "results.csv"] {
        assert_eq!(read(&one, name), read(&two, name), "{name}");
    }
    let spectra = read_csv(&one.join("battery_fds.csv"));
    let header: Vec<&str> = spectra[0].iter().collect();
    assert_eq!(
        header,
        [
            "vehicle.battery.position_m",
            "road.name",
            "speed_kmh",
            "f0_hz",
            "fds",
            "ers_m_s2"
        ]
    );
    assert_eq!(spectra.len() - 1, 6 * 16);
    let f0: Vec<f64> = spectra[1..17]
        .iter()
        .map(|r| r[3].parse().unwrap())
        .collect();
    assert_eq!((f0[0], f0[15]), (2.0, 80.0));
    assert!(f0.windows(2).all(|w| w[1] > w[0]));
    let mean = read_csv(&one.join("position_mean.csv"));
    let header: Vec<&str> = mean[0].iter().collect();
    for column in [
        "battery_fds_max",
        "battery_damage_ratio",
        "battery_test_equivalent_h",
        "battery_damage_worst_f0_hz",
        "battery_test_covers",
    ] {
        assert!(header.contains(&column), "{column} missing from {header:?}");
    }
    let results = read_csv(&one.join("results.csv"));
    let header: Vec<&str> = results[0].iter().collect();
    assert!(header.contains(&"battery_acc_rms_m_s2") && header.contains(&"battery_acc_peak_m_s2"));
    let run: serde_json::Value = serde_json::from_str(&read(&one, "run.json")).unwrap();
    assert_eq!(run["battery_duty"]["life"]["distance_km"], 160000.0);
    assert_eq!(run["battery_duty"]["test"]["psd_g2_hz"][1], 0.04);
    let svg = read(&one, "battery_fds.svg");
    assert!(svg.contains("battery position = 1.2 m") && svg.contains("test navmat.csv"));
}

#[test]
fn an_interrupted_duty_cycle_resumes_to_the_same_spectra() {
    let tmp = tempfile::tempdir().unwrap();
    write_config(tmp.path(), "navmat.csv", NAVMAT);
    // Some five seconds of work on two cores: long enough to interrupt midway.
    let config = write_config(
        tmp.path(),
        "long.yaml",
        &duty_cycle("{from: -0.4, to: 3.1, step: 0.01}", 40),
    );
    let whole = tmp.path().join("whole");
    run_quiet(&config, &whole).code(0);
    let cut = tmp.path().join("cut");
    let (status, _) = interrupted_run(&config, &cut, std::time::Duration::from_millis(1500));
    assert_eq!(status.code(), Some(130));
    assert!(!cut.join("battery_fds.csv").exists());
    let kept = read_csv(&cut.join("results.partial.csv")).len() - 1;
    assert!(kept > 0 && kept < 702, "{kept} cases kept");
    run_with(&["-q", "--resume"], &config, &cut).code(0);
    for name in ["battery_fds.csv", "position_mean.csv", "results.csv"] {
        assert_eq!(read(&cut, name), read(&whole, name), "{name}");
    }
}

#[test]
fn a_design_minimises_the_packs_damage_against_the_test_as_position_mean_reports_it() {
    let tmp = tempfile::tempdir().unwrap();
    write_config(tmp.path(), "navmat.csv", NAVMAT);
    let design = format!(
        "{}design:\n  variables: {{vehicle.battery.position_m: {{min: 0.3, max: 2.7}}}}\n  objectives: [battery_damage_ratio]\n  scan_points: 3\n  method: brent\n",
        duty_cycle("0.3", 16)
    );
    let config = write_config(tmp.path(), "design.yaml", &design);
    let out = tmp.path().join("design");
    command_with("optimize", &["-q"], &config, &out).code(0);
    let designs = read_csv(&out.join("design.csv"));
    let at = |name: &str| designs[0].iter().position(|c| c == name).unwrap();
    let (position_at, objective_at) =
        (at("vehicle.battery.position_m"), at("battery_damage_ratio"));
    let scanned: Vec<&csv::StringRecord> = designs[1..]
        .iter()
        .filter(|d| &d[at("generation")] == "0")
        .collect();
    assert_eq!(scanned.len(), 3);
    // The scan's designs swept as battery positions: position_mean.csv's damage ratio of each is
    // the design's objective, to the last digit.
    let positions: Vec<&str> = scanned.iter().map(|d| &d[position_at]).collect();
    let sweep = write_config(
        tmp.path(),
        "sweep.yaml",
        &duty_cycle(&format!("[{}]", positions.join(", ")), 16),
    );
    run_quiet(&sweep, &tmp.path().join("sweep")).code(0);
    let mean = read_csv(&tmp.path().join("sweep/position_mean.csv"));
    let ratio_at = mean[0]
        .iter()
        .position(|c| c == "battery_damage_ratio")
        .unwrap();
    for (row, design) in mean[1..].iter().zip(&scanned) {
        assert_eq!(&row[0], &design[position_at]);
        assert_eq!(&row[ratio_at], &design[objective_at], "at {} m", &row[0]);
    }
    // Brent's minimum is no worse than the scan's best.
    let best = designs[1..]
        .iter()
        .map(|d| d[objective_at].parse::<f64>().unwrap())
        .fold(f64::INFINITY, f64::min);
    let scan_best = scanned
        .iter()
        .map(|d| d[objective_at].parse::<f64>().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert!(best <= scan_best);
}

#[test]
fn the_damage_ratio_needs_a_test_and_the_spectrum() {
    let tmp = tempfile::tempdir().unwrap();
    let without = write_config(
        tmp.path(),
        "without.yaml",
        "design:\n  variables: {vehicle.battery.position_m: {min: 0.3, max: 2.7}}\n  objectives: [battery_fds_max]\n",
    );
    let refused = command_with("optimize", &["-q"], &without, &tmp.path().join("a")).code(2);
    let message = String::from_utf8_lossy(&refused.get_output().stderr).to_string();
    assert!(message.contains("battery_fds: {}"), "{message}");
    let no_test = write_config(
        tmp.path(),
        "no-test.yaml",
        "metrics: {battery_fds: {}}\ndesign:\n  variables: {vehicle.battery.position_m: {min: 0.3, max: 2.7}}\n  objectives: [battery_damage_ratio]\n",
    );
    let refused = command_with("optimize", &["-q"], &no_test, &tmp.path().join("b")).code(2);
    let message = String::from_utf8_lossy(&refused.get_output().stderr).to_string();
    assert!(message.contains("metrics.battery_fds.test"), "{message}");
}
