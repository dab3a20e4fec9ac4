//! What the end-to-end tests of the binary share: running it, writing configurations, reading CSV.
// Each test binary uses its own part of these.
#![allow(dead_code)]

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;

pub fn halfcar() -> Command {
    Command::new(env!("CARGO_BIN_EXE_halfcar"))
}

pub fn repo_root() -> PathBuf {
    // These tests belong to crates/halfcar-cli (see its Cargo.toml).
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub fn write_config(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    fs::write(&path, text).unwrap();
    path
}

/// A small, fast sweep: two positions × two speeds over the humps, shortened road.
pub const SMALL_SWEEP: &str = "\
vehicle:
  battery:
    position_m: [0.5, 1.9]
road: { kind: sine_squared, height_m: 0.12, count: 2, obstacle_length_m: 10, length_m: 20 }
speed_kmh: [30, 60]
";

/// `halfcar run -q --config CONFIG --out OUT`, asserted on.
pub fn run_quiet(config: &Path, out: &Path) -> assert_cmd::assert::Assert {
    run_with(&["-q"], config, out)
}

/// `halfcar run FLAGS… --config CONFIG --out OUT`, asserted on.
pub fn run_with(flags: &[&str], config: &Path, out: &Path) -> assert_cmd::assert::Assert {
    command_with("run", flags, config, out)
}

/// `halfcar COMMAND FLAGS… --config CONFIG --out OUT`, asserted on.
pub fn command_with(
    command: &str,
    flags: &[&str],
    config: &Path,
    out: &Path,
) -> assert_cmd::assert::Assert {
    halfcar()
        .arg(command)
        .args(flags)
        .arg("--config")
        .arg(config)
        .arg("--out")
        .arg(out)
        .assert()
}

/// FNV-1a of `bytes`, as a memo (`design.memo.json`, `samples.memo.json`) records a file.
pub fn fnv1a(bytes: &[u8]) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &byte in bytes {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{hash:016x}")
}

pub fn read_csv(path: &Path) -> Vec<csv::StringRecord> {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let mut rows = vec![reader.headers().unwrap().clone()];
    rows.extend(reader.records().map(Result::unwrap));
    rows
}

/// `halfcar run -q --config CONFIG --out OUT` sent SIGINT after `after`: its exit status, and how
/// long it took to stop once asked.
pub fn interrupted_run(
    config: &Path,
    out: &Path,
    after: std::time::Duration,
) -> (std::process::ExitStatus, std::time::Duration) {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_halfcar"))
        .args(["run", "-q", "--config"])
        .arg(config)
        .arg("--out")
        .arg(out)
        .spawn()
        .unwrap();
    std::thread::sleep(after);
    let sent = std::time::Instant::now();
    std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    let status = child.wait().unwrap();
    (status, sent.elapsed())
}
