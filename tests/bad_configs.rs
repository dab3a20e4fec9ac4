//! The corpus of bad configurations in `tests/bad-configs/`: each one exits with status 2 and exactly
//! the message in its `.expected` file (run with HALFCAR_BLESS=1 to rewrite them after a deliberate
//! change of wording), and `run` writes nothing for any of them.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;

fn corpus() -> PathBuf {
    // These tests belong to crates/halfcar-cli (see its Cargo.toml).
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/bad-configs")
}

fn configs() -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(corpus())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".yaml"))
        .collect();
    names.sort();
    names
}

#[test]
fn every_bad_config_exits_two_with_its_expected_message() {
    let bless = std::env::var_os("HALFCAR_BLESS").is_some();
    let names = configs();
    assert!(names.len() >= 25, "the corpus shrank to {}", names.len());
    let mut mismatches = Vec::new();
    for name in &names {
        let output = Command::new(env!("CARGO_BIN_EXE_halfcar"))
            .current_dir(corpus())
            .args(["check", "--config", name])
            .output()
            .unwrap();
        assert_eq!(output.status.code(), Some(2), "{name}: {output:?}");
        let message = String::from_utf8(output.stderr).unwrap();
        assert!(
            message.starts_with(&format!("error: {name}:")),
            "{name}: {message}"
        );
        let expected_path = corpus().join(name.replace(".yaml", ".expected"));
        if bless {
            fs::write(&expected_path, &message).unwrap();
            continue;
        }
        let expected = fs::read_to_string(&expected_path)
            .unwrap_or_else(|_| panic!("{} is missing", expected_path.display()));
        if message != expected {
            mismatches.push(format!(
                "{name}\n  expected: {expected}  got:      {message}"
            ));
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

#[test]
fn no_bad_config_writes_a_file() {
    let tmp = tempfile::tempdir().unwrap();
    for name in configs() {
        let out = tmp.path().join(&name);
        Command::new(env!("CARGO_BIN_EXE_halfcar"))
            .current_dir(corpus())
            .args(["run", "--config", &name, "--out"])
            .arg(&out)
            .assert()
            .code(2);
        assert!(!out.exists(), "{name} wrote {}", out.display());
    }
}
