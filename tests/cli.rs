//! The `halfcar` binary end to end: exit statuses, outputs, determinism, and bad input.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;

fn halfcar() -> Command {
    Command::new(env!("CARGO_BIN_EXE_halfcar"))
}

fn repo_root() -> PathBuf {
    // These tests belong to crates/halfcar-cli (see its Cargo.toml).
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn write_config(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    fs::write(&path, text).unwrap();
    path
}

/// A small, fast sweep: two positions × two speeds over the humps, shortened road.
const SMALL_SWEEP: &str = "\
vehicle:
  battery:
    position_m: [0.5, 1.9]
road: { kind: sine_squared, height_m: 0.12, count: 2, obstacle_length_m: 10, length_m: 20 }
speed_kmh: [30, 60]
";

/// `halfcar run -q --config CONFIG --out OUT`, asserted on.
fn run_quiet(config: &Path, out: &Path) -> assert_cmd::assert::Assert {
    run_with(&["-q"], config, out)
}

/// `halfcar run FLAGS… --config CONFIG --out OUT`, asserted on.
fn run_with(flags: &[&str], config: &Path, out: &Path) -> assert_cmd::assert::Assert {
    halfcar()
        .arg("run")
        .args(flags)
        .arg("--config")
        .arg(config)
        .arg("--out")
        .arg(out)
        .assert()
}

fn read_csv(path: &Path) -> Vec<csv::StringRecord> {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let mut rows = vec![reader.headers().unwrap().clone()];
    rows.extend(reader.records().map(Result::unwrap));
    rows
}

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
    assert_eq!(&rows[1][1], "ok");
    assert_eq!(&rows[2][1], "diverged");
    assert_eq!(&rows[2][2], "");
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
            "> 0",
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
fn equilibrium_of_a_sweep_is_bad_input() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "sweep.yaml", "speed_kmh: [30, 40]\n");
    halfcar()
        .args(["equilibrium", "--config"])
        .arg(&config)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("single case"));
}

#[test]
fn check_counts_the_shipped_studies_without_running_them() {
    let expected = [
        ("humps.yaml", "190 cases"),
        ("humps-thesis.yaml", "190 cases"),
        ("bumps.yaml", "190 cases"),
        ("obstacle-study.yaml", "380 cases"),
        ("sine-sweep.yaml", "5184 cases"),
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
    assert_eq!(rows[0].len(), 1 + 14 + 7 + 4);
    assert_eq!(&rows[0][0], "t_s");
    // 2 m at 10 m/s = 0.2 s at 0.1 ms: 2001 samples, t = 0 and t = 0.2 included.
    assert_eq!(rows.len(), 1 + 2001);
    assert_eq!(&rows[2001][0], "0.2");
}

#[test]
fn an_interrupted_sweep_keeps_its_rows_exits_130_and_resumes_to_the_uninterrupted_result() {
    let tmp = tempfile::tempdir().unwrap();
    // About ten seconds of work on two cores: long enough to interrupt midway.
    let config = write_config(
        tmp.path(),
        "long.yaml",
        "vehicle: {battery: {position_m: {from: -0.4, to: 3.1, step: 0.05}}}\nspeed_kmh: [30, 45, 60, 75, 90, 105, 120]\n",
    );
    let whole = tmp.path().join("whole");
    run_quiet(&config, &whole).code(0);

    let cut = tmp.path().join("cut");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_halfcar"))
        .args(["run", "-q", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(&cut)
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let sent = std::time::Instant::now();
    std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    let status = child.wait().unwrap();
    assert!(
        sent.elapsed() < std::time::Duration::from_secs(1),
        "took {:?} to stop",
        sent.elapsed()
    );
    assert_eq!(status.code(), Some(130));
    assert!(!cut.join("results.csv").exists());
    let kept = read_csv(&cut.join("results.partial.csv"));
    assert!(
        kept.len() > 1 && kept.len() < 71 * 7 + 1,
        "{} rows kept",
        kept.len() - 1
    );
    assert_eq!(&kept[0][0], "case");
    // The rows kept are the first cases, in order.
    for (k, row) in kept.iter().skip(1).enumerate() {
        assert_eq!(&row[0], k.to_string().as_str());
    }
    // A crash between checkpoints leaves a torn row after the vouched-for prefix: it is ignored.
    let mut torn = fs::OpenOptions::new()
        .append(true)
        .open(cut.join("results.partial.csv"))
        .unwrap();
    std::io::Write::write_all(&mut torn, b"99999,0.5,ok,1.2").unwrap();
    drop(torn);

    run_with(&["-q", "--resume"], &config, &cut).code(0);
    assert_eq!(
        fs::read(cut.join("results.csv")).unwrap(),
        fs::read(whole.join("results.csv")).unwrap()
    );
    assert_eq!(
        fs::read(cut.join("optimum.csv")).unwrap(),
        fs::read(whole.join("optimum.csv")).unwrap()
    );
    assert!(!cut.join("results.partial.csv").exists());
}

#[test]
fn resume_refuses_another_configurations_rows_and_an_empty_directory() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "a.yaml", SMALL_SWEEP);
    let out = tmp.path().join("out");
    run_with(&["--resume"], &config, &out)
        .code(2)
        .stderr(predicates::str::contains("nothing to resume"));
    fs::create_dir_all(&out).unwrap();
    fs::write(out.join("results.partial.csv"), "case\n").unwrap();
    fs::write(out.join("run.partial.json"), "{\"fingerprint\": \"other\"}").unwrap();
    run_with(&["--resume"], &config, &out)
        .code(2)
        .stderr(predicates::str::contains("another configuration"));
}

#[test]
fn rows_kept_after_a_failed_write_resume_without_rerunning_and_a_cut_file_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "a.yaml", SMALL_SWEEP);
    let whole = tmp.path().join("whole");
    run_quiet(&config, &whole).code(0);

    // results.csv cannot be replaced: the run fails after its cases, which stay on disk.
    let out = tmp.path().join("out");
    fs::create_dir_all(out.join("results.csv/blocker")).unwrap();
    run_quiet(&config, &out).code(1);
    let kept = fs::read(out.join("results.partial.csv")).unwrap();
    let checkpoint = fs::read(out.join("run.partial.json")).unwrap();
    fs::remove_dir_all(out.join("results.csv")).unwrap();

    run_with(&["-q", "--resume"], &config, &out).code(0);
    assert_eq!(
        fs::read(out.join("results.csv")).unwrap(),
        fs::read(whole.join("results.csv")).unwrap()
    );
    let run: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(run["resumed_cases"], run["case_count"]);

    // A partial file shorter than its checkpoint says is refused.
    assert!(!out.join("results.partial.csv").exists());
    fs::write(out.join("results.partial.csv"), &kept[..kept.len() / 2]).unwrap();
    fs::write(out.join("run.partial.json"), &checkpoint).unwrap();
    run_with(&["--resume"], &config, &out)
        .code(2)
        .stderr(predicates::str::contains("fewer than the"));
}

#[test]
fn completions_are_printed_for_bash_zsh_and_fish() {
    for shell in ["bash", "zsh", "fish"] {
        halfcar()
            .args(["completions", shell])
            .assert()
            .code(0)
            .stdout(predicates::str::contains("halfcar"));
    }
}

fn assert_svg(path: &Path) {
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
        "{}",
        path.display()
    );
    assert!(
        text.contains("<text"),
        "{} has no axis labels",
        path.display()
    );
}

#[test]
fn a_position_sweep_draws_its_figures_and_figures_false_turns_them_off() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "small.yaml", SMALL_SWEEP);
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    assert_svg(&out.join("rms_vs_position.svg"));
    assert_svg(&out.join("optimum.svg"));
    assert!(fs::read_to_string(out.join("rms_vs_position.svg"))
        .unwrap()
        .contains("battery position"));

    let off = write_config(
        tmp.path(),
        "off.yaml",
        &format!("{SMALL_SWEEP}output: {{figures: false}}\n"),
    );
    let out = tmp.path().join("off");
    run_quiet(&off, &out).code(0);
    assert!(!out.join("rms_vs_position.svg").exists());
    assert!(out.join("results.csv").exists());
}

#[test]
fn a_wavelength_sweep_draws_the_optimum_histogram_and_a_history_draws_history_svg() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "waves.yaml",
        "road: {kind: sine, amplitude_m: 0.02, wavelength_m: [1, 5], length_m: 10}\n\
         vehicle: {battery: {position_m: [0.5, 1.5]}}\nmodel: {motor_unbalance: false}\nsolver: {method: dopri5}\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    assert_svg(&out.join("optimum_histogram.svg"));
    let single = write_config(
        tmp.path(),
        "one.yaml",
        "road: {length_m: 2, obstacle_length_m: 2, count: 1}\noutput: {time_history: true}\n",
    );
    let out = tmp.path().join("one");
    run_quiet(&single, &out).code(0);
    assert_svg(&out.join("history.svg"));
}

#[test]
fn an_output_directory_that_cannot_be_created_is_bad_input_and_nothing_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "small.yaml", SMALL_SWEEP);
    let blocker = tmp.path().join("a-file");
    fs::write(&blocker, "not a directory").unwrap();
    run_with(&[], &config, &blocker.join("out"))
        .code(2)
        .stderr(predicates::str::contains(
            "`--out`: cannot write to the output directory",
        ));
}

#[test]
fn modes_json_lists_seven_underdamped_modes_sorted_by_frequency() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(tmp.path(), "one.yaml", "");
    let assert = halfcar()
        .args(["modes", "--json", "--config"])
        .arg(&config)
        .assert()
        .code(0);
    let json: serde_json::Value = serde_json::from_slice(&assert.get_output().stdout).unwrap();
    let modes = json["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 7);
    let f: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[0] <= w[1]));
    assert!(
        (f[0] - 1.4).abs() < 0.15 && (f[6] - 12.8).abs() < 0.3,
        "{f:?}"
    );
    assert!(modes
        .iter()
        .all(|m| m["damping_ratio"].as_f64().unwrap() < 1.0));
    assert!(modes.iter().any(|m| m["dominant"] == "body_heave"));
}

#[test]
fn modes_of_a_position_sweep_are_written_to_modes_csv() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "sweep.yaml",
        "vehicle: {battery: {position_m: [0, 1.5, 3]}}\n",
    );
    let out = tmp.path().join("out");
    halfcar()
        .args(["modes", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(0);
    let rows = read_csv(&out.join("modes.csv"));
    assert_eq!(&rows[0][0], "vehicle.battery.position_m");
    assert_eq!(rows.len(), 1 + 3 * 7);
}

#[test]
fn the_refined_optimum_lies_between_the_grid_neighbours_and_is_no_worse() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "humps30.yaml",
        "vehicle: {battery: {position_m: [0.7, 0.9, 1.1, 1.3, 1.5, 1.7]}}\nspeed_kmh: 30\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let rows = read_csv(&out.join("optimum.csv"));
    let column = |name: &str| rows[0].iter().position(|c| c == name).unwrap();
    let grid: f64 = rows[1][column("battery_opt_m")].parse().unwrap();
    let grid_rms: f64 = rows[1][column("seat_acc_rms_min_m_s2")].parse().unwrap();
    let refined: f64 = rows[1][column("battery_opt_refined_m")].parse().unwrap();
    let refined_rms: f64 = rows[1][column("seat_acc_rms_refined_m_s2")]
        .parse()
        .unwrap();
    assert_eq!(grid, 1.3);
    assert!((1.1..=1.5).contains(&refined), "{refined}");
    assert!(refined_rms <= grid_rms, "{refined_rms} > {grid_rms}");
    // the reported RMS is that of a real simulation at the refined position
    let mut case = halfcar_core::Case::default();
    case.speed_kmh = 30.0;
    case.vehicle.battery.position_m = refined;
    let direct = halfcar_core::simulate(&case)
        .unwrap()
        .metrics
        .seat_acc_rms_m_s2;
    assert_eq!(direct, refined_rms);
}

fn write_humps_profile(dir: &Path, spacing_m: f64) -> PathBuf {
    // The default humps (h = 0.12 m, N = 14 over 70 m, then flat to 140 m) sampled as stations.
    let mut text = String::from("x_m,height_m\n");
    let n = (140.0 / spacing_m).round() as usize;
    for k in 0..=n {
        let x = k as f64 * spacing_m;
        let h = if x < 70.0 {
            0.12 * (14.0 * std::f64::consts::PI * x / 70.0).sin().powi(2)
        } else {
            0.0
        };
        text.push_str(&format!("{x},{h}\n"));
    }
    let path = dir.join("humps.csv");
    fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_measured_profile_of_the_humps_rides_like_the_humps() {
    let tmp = tempfile::tempdir().unwrap();
    write_humps_profile(tmp.path(), 0.01);
    let config = write_config(
        tmp.path(),
        "profile.yaml",
        "road: [{name: measured, kind: profile, file: humps.csv}, {name: exact, kind: sine_squared}]\nspeed_kmh: 30\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let rows = read_csv(&out.join("results.csv"));
    let rms: Vec<f64> = rows[1..].iter().map(|r| r[2].parse().unwrap()).collect();
    assert!((rms[0] - rms[1]).abs() / rms[1] < 1e-3, "{rms:?}");
}

#[test]
fn a_bad_profile_is_bad_input_naming_its_row() {
    let tmp = tempfile::tempdir().unwrap();
    fs::write(
        tmp.path().join("p.csv"),
        "x_m,height_m\n0,0\n1,0.01\n0.5,0\n",
    )
    .unwrap();
    let config = write_config(tmp.path(), "p.yaml", "road: {kind: profile, file: p.csv}\n");
    halfcar()
        .args(["check", "--config"])
        .arg(&config)
        .assert()
        .code(2)
        .stderr(predicates::str::contains(
            "`road.file`: p.csv, data row 3: x_m = 0.5 comes after 1",
        ));
    let missing = write_config(
        tmp.path(),
        "q.yaml",
        "road: {kind: profile, file: nowhere.csv}\n",
    );
    halfcar()
        .args(["check", "--config"])
        .arg(&missing)
        .assert()
        .code(2)
        .stderr(predicates::str::contains(
            "cannot read the road profile nowhere.csv",
        ));
    fs::write(tmp.path().join("h.csv"), "x,y\n0,0\n").unwrap();
    let header = write_config(tmp.path(), "h.yaml", "road: {kind: profile, file: h.csv}\n");
    halfcar()
        .args(["check", "--config"])
        .arg(&header)
        .assert()
        .code(2)
        .stderr(predicates::str::contains(
            "the header must be `x_m,height_m`",
        ));
}
