//! The binary under hostile use: signals inside one long case, kills at any moment, edited road
//! profiles, two runs into one directory, and directories left by an earlier run.

use std::fs;
use std::path::Path;
use std::process::{Child, Command as Process};
use std::time::{Duration, Instant};

use common::{halfcar, read_csv, run_quiet, run_with, write_config, SMALL_SWEEP};

mod common;

/// One Dormand–Prince case of many seconds: a long, rough sinusoid at tight tolerances, with a
/// step budget no machine spends within the tests' waits (the default one a fast core spends in
/// under a second).
const ONE_LONG_CASE: &str = "\
speed_kmh: 96
model: {motor_unbalance: false}
road: {kind: sine, amplitude_m: 0.05, wavelength_m: 0.5, length_m: 40000}
solver: {method: dopri5, rtol: 1.0e-9, atol: 1.0e-12, max_steps: 1000000000}
";

fn spawn_run(config: &Path, out: &Path) -> Child {
    Process::new(env!("CARGO_BIN_EXE_halfcar"))
        .args(["run", "-q", "--config"])
        .arg(config)
        .arg("--out")
        .arg(out)
        .spawn()
        .unwrap()
}

fn signal(child: &Child, name: &str) {
    Process::new("kill")
        .args([name, &child.id().to_string()])
        .status()
        .unwrap();
}

#[test]
fn sigint_stops_one_long_case_within_a_second_and_exits_130() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "long.yaml", ONE_LONG_CASE);
    let out = tmp.path().join("out");
    for name in ["-INT", "-TERM"] {
        let mut child = spawn_run(&config, &out);
        std::thread::sleep(Duration::from_millis(1000));
        let sent = Instant::now();
        signal(&child, name);
        let status = child.wait().unwrap();
        assert!(
            sent.elapsed() < Duration::from_secs(1),
            "{name}: took {:?}",
            sent.elapsed()
        );
        assert_eq!(status.code(), Some(130), "{name}");
        // The stopped case left no row: nothing of it can be mistaken for a result.
        assert!(!out.join("results.csv").exists());
        assert_eq!(
            read_csv(&out.join("results.partial.csv")).len(),
            1,
            "the header alone"
        );
    }
}

#[test]
fn a_run_killed_at_once_can_be_resumed() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "sweep.yaml",
        "vehicle: {battery: {position_m: {from: -0.4, to: 3.1, step: 0.05}}}\nspeed_kmh: [30, 60, 90]\n",
    );
    let whole = tmp.path().join("whole");
    run_quiet(&config, &whole).code(0);
    let cut = tmp.path().join("cut");
    let mut child = spawn_run(&config, &cut);
    // Killed as soon as the run has begun, well before its first ten-second checkpoint.
    let started = Instant::now();
    while !cut.join("run.partial.json").exists() {
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "no checkpoint to resume from"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !cut.join("results.csv").exists(),
        "the run finished before it was killed"
    );
    run_with(&["-q", "--resume"], &config, &cut).code(0);
    assert_eq!(
        fs::read(cut.join("results.csv")).unwrap(),
        fs::read(whole.join("results.csv")).unwrap()
    );
}

#[test]
fn resume_refuses_rows_of_a_profile_whose_contents_changed() {
    let tmp = tempfile::tempdir().unwrap();
    // 2 km of a 7 m wave, stations every 10 cm: with RK4 at 0.01 ms, one case of many seconds.
    let profile = |amplitude: f64| {
        let rows: Vec<String> = (0..=20_000)
            .map(|i| {
                let x = f64::from(i) * 0.1;
                format!(
                    "{x:.1},{}",
                    amplitude * (x / 7.0 * std::f64::consts::TAU).sin()
                )
            })
            .collect();
        let text = format!("x_m,height_m\n{}\n", rows.join("\n"));
        fs::write(tmp.path().join("p.csv"), text).unwrap();
    };
    profile(0.02);
    let config = write_config(
        tmp.path(),
        "p.yaml",
        "road: {kind: profile, file: p.csv}\nspeed_kmh: 30\nsolver: {step_s: 1.0e-5, max_steps: 100000000}\n",
    );
    let out = tmp.path().join("out");
    let mut child = spawn_run(&config, &out);
    std::thread::sleep(Duration::from_millis(1000));
    signal(&child, "-INT");
    assert_eq!(child.wait().unwrap().code(), Some(130));
    // The same file name, other heights: rows kept so far would be of another road.
    profile(0.05);
    let refused = halfcar()
        .args(["run", "-q", "--resume", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&refused.get_output().stderr).into_owned();
    assert!(stderr.contains("road profiles"), "{stderr}");
}

#[test]
fn a_second_run_into_the_same_directory_is_refused_at_once() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "long.yaml", ONE_LONG_CASE);
    let out = tmp.path().join("out");
    let mut first = spawn_run(&config, &out);
    // The first run holds the lock once its rows file exists.
    let begun = Instant::now();
    while !out.join("results.partial.csv").exists() {
        assert!(
            begun.elapsed() < Duration::from_secs(10),
            "the first run did not begin"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    let started = Instant::now();
    let second = halfcar()
        .args(["run", "-q", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(2);
    assert!(started.elapsed() < Duration::from_secs(2));
    let stderr = String::from_utf8_lossy(&second.get_output().stderr).into_owned();
    assert!(
        stderr.contains("another halfcar run is writing to"),
        "{stderr}"
    );
    // Every other command that writes files respects the lock too (a sweep, so that modes and
    // equilibrium write files rather than print).
    let sweep = write_config(tmp.path(), "sweep.yaml", "speed_kmh: [30, 40]\n");
    for name in ["modes", "equilibrium", "frf"] {
        let refused = halfcar()
            .args([name, "--config"])
            .arg(&sweep)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8_lossy(&refused.get_output().stderr).into_owned();
        assert!(
            stderr.contains("another halfcar run is writing to"),
            "{name}: {stderr}"
        );
    }
    first.kill().unwrap();
    first.wait().unwrap();
}

#[test]
fn a_run_leaves_no_file_of_an_earlier_run_beside_its_own() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let sweep = write_config(tmp.path(), "sweep.yaml", SMALL_SWEEP);
    run_quiet(&sweep, &out).code(0);
    assert!(out.join("optimum.csv").exists() && out.join("rms_vs_position.svg").exists());
    let single = write_config(
        tmp.path(),
        "single.yaml",
        "road: {kind: sine_squared, count: 2, obstacle_length_m: 10, length_m: 20}\n",
    );
    run_quiet(&single, &out).code(0);
    let mut names: Vec<String> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.'))
        .collect();
    names.sort();
    assert_eq!(names, ["results.csv", "run.json"]);
}

/// The files in `dir` but hidden ones, sorted.
fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.'))
        .collect();
    names.sort();
    names
}

#[test]
fn every_command_leaves_no_file_of_another_command_beside_its_own() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let config = write_config(
        tmp.path(),
        "design.yaml",
        "road: {kind: sine_squared, count: 2, obstacle_length_m: 10, length_m: 20}\n\
         speed_kmh: [30, 40]\n\
         output: {figures: false}\n\
         frf: {points: 20}\n\
         design: {variables: {vehicle.battery.position_m: {min: 0.5, max: 1.5}}, objectives: [seat_acc_rms_m_s2], scan_points: 3, iterations: 2}\n",
    );
    let command = |name: &str| {
        halfcar()
            .args([name, "-q", "--config"])
            .arg(&config)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(0);
        files_in(&out)
    };
    assert_eq!(
        command("optimize"),
        ["design.csv", "design.memo.json", "pareto.csv", "run.json"]
    );
    assert_eq!(command("run"), ["results.csv", "run.json"]);
    assert_eq!(command("frf"), ["frf.csv", "run.json"]);
    for (name, file) in [("modes", "modes.csv"), ("equilibrium", "equilibrium.csv")] {
        let left = halfcar()
            .args([name, "--config"])
            .arg(&config)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(0);
        drop(left);
        assert_eq!(files_in(&out), [file]);
    }
    assert_eq!(command("run"), ["results.csv", "run.json"]);
}

#[test]
fn a_pipe_named_as_a_road_profile_is_refused_at_once() {
    let tmp = tempfile::tempdir().unwrap();
    let fifo = tmp.path().join("road.csv");
    let made = Process::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let config = write_config(
        tmp.path(),
        "pipe.yaml",
        "road: {kind: profile, file: road.csv}\n",
    );
    let started = Instant::now();
    halfcar()
        .args(["check", "--config"])
        .arg(&config)
        .timeout(Duration::from_secs(20))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("not a regular file"));
    assert!(started.elapsed() < Duration::from_secs(20));
}

#[test]
fn a_step_too_coarse_for_some_speeds_fails_those_cases_alone() {
    let tmp = tempfile::tempdir().unwrap();
    // Ten steps of 0.1 ms per 1 cm wavelength hold up to 36 km/h.
    let config = write_config(
        tmp.path(),
        "coarse.yaml",
        "road: {kind: sine, wavelength_m: 0.01, length_m: 2}\nspeed_kmh: [30, 120]\n",
    );
    halfcar()
        .args(["road", "--config"])
        .arg(&config)
        .assert()
        .code(0);
    let out = tmp.path().join("run");
    run_quiet(&config, &out).code(3);
    let rows = read_csv(&out.join("results.csv"));
    let status = rows[0].iter().position(|c| c == "status").unwrap();
    let statuses: Vec<&str> = rows[1..].iter().map(|r| &r[status]).collect();
    assert_eq!(statuses, ["ok", "invalid"], "{rows:?}");
    let run = fs::read_to_string(out.join("run.json")).unwrap();
    assert!(run.contains("too coarse for this road"), "{run}");
}

#[test]
fn a_step_too_fine_to_ride_fails_its_case_when_ridden_and_nothing_that_takes_no_step() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "fine.yaml",
        "vehicle: {battery: {position_m: [0.5, 1.1]}}\nsolver: {method: rk4, step_s: 1.0e-300}\n",
    );
    // The road, the modes and the equilibrium take no step: nothing to refuse.
    for command in ["road", "modes", "equilibrium"] {
        let mut call = halfcar();
        call.args([command, "--config"]).arg(&config);
        if command != "road" {
            call.arg("--out").arg(tmp.path().join(command));
        }
        let output = call.output().unwrap();
        assert_eq!(output.status.code(), Some(0), "{command}: {output:?}");
    }
    // A ride would: each case fails alone, saying why, and the run exits 3.
    let out = tmp.path().join("run");
    run_quiet(&config, &out).code(3);
    let rows = read_csv(&out.join("results.csv"));
    let status = rows[0].iter().position(|c| c == "status").unwrap();
    assert_eq!(rows.len(), 3, "{rows:?}");
    for row in &rows[1..] {
        assert_eq!(&row[status], "invalid", "{row:?}");
    }
    let run: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    let text = run.to_string();
    assert!(text.contains("RK4 steps"), "{text}");
}
