//! `halfcar fmu` from the command line: the archive it writes, and what it refuses. (The FMU
//! against FMPy and its C functions through ctypes: python/tests/test_fmu*.py.)

mod common;

use std::fs;

use common::{halfcar, repo_root, write_config};

/// A stand-in for the FMU's binary: the command line packs whatever file it is given.
fn stand_in(dir: &std::path::Path) -> std::path::PathBuf {
    let path = dir.join("libhalfcar_fmi.so");
    fs::write(&path, b"\x7fELF stand-in for the test").unwrap();
    path
}

#[test]
fn the_shipped_fmu_configurations_become_archives_with_every_part() {
    let tmp = tempfile::tempdir().unwrap();
    let binary = stand_in(tmp.path());
    for (config, kinds) in [
        ("fmu.yaml", "co-simulation"),
        ("fmu-external.yaml", "model-exchange"),
    ] {
        let out = tmp.path().join(config.replace(".yaml", ".fmu"));
        halfcar()
            .env("HALFCAR_FMI_LIBRARY", &binary)
            .args(["fmu", "--kind", kinds, "--out"])
            .arg(&out)
            .arg("--config")
            .arg(repo_root().join("configs").join(config))
            .assert()
            .code(0)
            .stderr(predicates::str::contains("written"));
        let mut archive = zip::ZipArchive::new(fs::File::open(&out).unwrap()).unwrap();
        let mut description = String::new();
        std::io::Read::read_to_string(
            &mut archive.by_name("modelDescription.xml").unwrap(),
            &mut description,
        )
        .unwrap();
        assert_eq!(
            description.contains("<CoSimulation "),
            kinds == "co-simulation"
        );
        assert_eq!(
            description.contains("<ModelExchange "),
            kinds == "model-exchange"
        );
        let external = config == "fmu-external.yaml";
        let road = description
            .lines()
            .find(|line| line.contains("name=\"u_front_m\""))
            .unwrap();
        assert_eq!(
            road.contains("causality=\"input\""),
            external,
            "the road is an input only when external: {road}"
        );
        assert!(archive.by_name("binaries/linux64/halfcar.so").is_ok());
        assert!(archive.by_name("resources/halfcar.yaml").is_ok());
    }
}

#[test]
fn a_sweep_a_bad_kind_and_a_missing_binary_are_refused_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let binary = stand_in(tmp.path());
    let out = tmp.path().join("x.fmu");
    let sweep = write_config(tmp.path(), "sweep.yaml", "speed_kmh: [30, 60]\n");
    halfcar()
        .env("HALFCAR_FMI_LIBRARY", &binary)
        .args(["fmu", "--config"])
        .arg(&sweep)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("one vehicle"));
    let single = write_config(tmp.path(), "one.yaml", "speed_kmh: 30\n");
    halfcar()
        .env("HALFCAR_FMI_LIBRARY", &binary)
        .args(["fmu", "--kind", "hybrid", "--config"])
        .arg(&single)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("co-simulation"));
    halfcar()
        .env("HALFCAR_FMI_LIBRARY", tmp.path().join("absent.so"))
        .args(["fmu", "--config"])
        .arg(&single)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(1)
        .stderr(predicates::str::contains("absent.so"));
    assert!(!out.exists());
    // halfcar run refuses the external road, naming the command that takes it.
    halfcar()
        .args(["run", "--quiet", "--config"])
        .arg(repo_root().join("configs").join("fmu-external.yaml"))
        .arg("--out")
        .arg(tmp.path().join("run"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("halfcar fmu"));
}
