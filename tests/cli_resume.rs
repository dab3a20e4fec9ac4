//! Interrupting a run and resuming it: the rows kept, the refusals, the uninterrupted result.

use std::fs;

use common::{interrupted_run, read_csv, run_quiet, run_with, write_config, SMALL_SWEEP};

mod common;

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
    let (status, stopping) = interrupted_run(&config, &cut, std::time::Duration::from_millis(1500));
    assert!(
        stopping < std::time::Duration::from_secs(1),
        "took {stopping:?} to stop"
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
