//! What a run draws and writes beyond results.csv: figures, modes, the refined optimum, measured
//! profiles, shell completions.

use std::fs;
use std::path::{Path, PathBuf};

use common::{halfcar, read_csv, run_quiet, run_with, write_config, SMALL_SWEEP};

mod common;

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
    assert_svg(&out.join("position_mean.svg"));
    let rms = fs::read_to_string(out.join("rms_vs_position.svg")).unwrap();
    assert!(rms.contains("battery position"));
    // The curves are told apart by the swept key's name and unit.
    assert!(rms.contains("speed = 30 km/h") && rms.contains("speed = 60 km/h"));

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

/// The text of every `<text>` element of an SVG file.
fn svg_texts(path: &Path) -> Vec<String> {
    let svg = fs::read_to_string(path).unwrap();
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let start = t.find('>')? + 1;
            let end = t.find("</text>")?;
            Some(t[start..end].trim().to_string())
        })
        .collect()
}

#[test]
fn figures_read_at_a_glance_round_ticks_units_in_titles_and_optima_at_the_edge_flagged() {
    let tmp = tempfile::tempdir().unwrap();
    // A stiffness sweep over three speeds and five positions; at 30 km/h over these humps the
    // best lies inside the range, at 90 km/h at its rear end.
    let config = write_config(
        tmp.path(),
        "stiffness.yaml",
        "vehicle: {battery: {position_m: {from: -0.4, to: 1.6, step: 0.5}}, front: {suspension: {spring: {linear: [40000, 61000]}}}}\n\
         road: {count: 2, obstacle_length_m: 10, length_m: 20}\nspeed_kmh: [30, 60, 90]\n",
    );
    let out = tmp.path().join("out");
    run_quiet(&config, &out).code(0);
    let texts = svg_texts(&out.join("rms_vs_position.svg"));
    assert!(
        texts
            .iter()
            .any(|t| t == "front suspension spring linear = 40000 N/m"),
        "{texts:?}"
    );
    for t in &texts {
        let number = t.trim();
        if let Ok(v) = number.parse::<f64>() {
            // No "30.000", no "-0.0": ticks carry the decimals their step needs.
            assert!(
                !number.ends_with(".000") && number != "-0.0" && number != "-0",
                "tick {number}"
            );
            assert!(v.is_finite());
        }
    }
    let optimum = read_csv(&out.join("optimum.csv"));
    let best = optimum[0]
        .iter()
        .position(|c| c == "battery_opt_m")
        .unwrap();
    let at_edge = optimum
        .iter()
        .skip(1)
        .any(|row| &row[best] == "-0.4" || &row[best] == "1.6");
    let flagged = texts
        .iter()
        .any(|t| t.contains("at an end of the swept positions"));
    assert_eq!(
        at_edge, flagged,
        "an optimum at the range's end is flagged, and only then"
    );
    assert!(texts.iter().any(|t| t == "least of each curve") || at_edge);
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
fn modes_of_a_sweep_are_written_to_modes_csv_once_per_vehicle() {
    let tmp = tempfile::tempdir().unwrap();
    let config = write_config(
        tmp.path(),
        "sweep.yaml",
        "vehicle: {battery: {position_m: [0, 1.5, 3]}}\nspeed_kmh: [40, 80]\n",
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
    // One row per vehicle and mode: the speed changes no mode, so it is no column.
    assert_eq!(&rows[0][0], "vehicle.battery.position_m");
    assert_eq!(&rows[0][1], "status");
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
    let at = rows[0]
        .iter()
        .position(|c| c == "seat_acc_rms_m_s2")
        .unwrap();
    let rms: Vec<f64> = rows[1..].iter().map(|r| r[at].parse().unwrap()).collect();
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

fn road_json(config: &Path) -> serde_json::Value {
    let output = halfcar()
        .args(["road", "--json", "--config"])
        .arg(config)
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(0), "{output:?}");
    serde_json::from_slice(&output.stdout).unwrap()
}

#[test]
fn road_describes_one_road_as_an_object_and_a_road_list_as_a_list_and_a_table() {
    let single = road_json(&common::repo_root().join("configs/humps.yaml"));
    assert_eq!(single["kind"], "sine_squared");
    assert_eq!(single["length_m"], 140.0);
    for key in ["rms_height_m", "iri_m_km", "psd_gd0_m3"] {
        assert!(
            single[key].as_f64().is_some_and(|x| x > 0.0),
            "{key}: {single}"
        );
    }
    let list = road_json(&common::repo_root().join("configs/obstacle-study.yaml"));
    let names: Vec<&str> = list
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["road.name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["bumps", "humps"]);
    // The humps of the obstacle study are the humps study's road: the same description.
    assert_eq!(list[1]["iri_m_km"], single["iri_m_km"]);
    halfcar()
        .args(["road", "--config"])
        .arg(common::repo_root().join("configs/iso-roads.yaml"))
        .assert()
        .code(0)
        .stdout(predicates::str::contains(
            "road.class     kind  length_m  rms_height_m  iri_m_km  iso8608_class  psd_gd0_m3",
        ))
        .stdout(predicates::str::is_match(r"\n +D +iso8608 +1000\.00 .* D ").unwrap());
}

#[test]
fn results_carry_each_roads_iri_where_roads_are_swept_and_a_crg_road_runs_as_its_profile() {
    let dir = tempfile::tempdir().unwrap();
    let sample = common::repo_root().join("tests/data/crg/sine-KRBI.crg");
    let config = write_config(
        dir.path(),
        "roads.yaml",
        &format!(
            "road:\n  - {{ name: left, kind: crg, file: '{0}', v_m: 0.5 }}\n  - {{ name: right, kind: crg, file: '{0}', v_m: -0.5 }}\n\
             speed_kmh: [20, 40]\nvehicle:\n  battery:\n    position_m: [0.5, 1.5]\n",
            sample.display()
        ),
    );
    run_quiet(&config, dir.path()).code(0);
    let rows = read_csv(&dir.path().join("results.csv"));
    let header: Vec<&str> = rows[0].iter().collect();
    assert_eq!(
        &header[..5],
        [
            "road.name",
            "speed_kmh",
            "vehicle.battery.position_m",
            "iri_m_km",
            "status"
        ]
    );
    let described = road_json(&config);
    for row in &rows[1..] {
        assert_eq!(&row[4], "ok");
        let road = if &row[0] == "left" { 0 } else { 1 };
        let iri: f64 = row[3].parse().unwrap();
        assert_eq!(
            iri,
            described[road]["iri_m_km"].as_f64().unwrap(),
            "{row:?}"
        );
    }
    // The bump on the left half makes the left track rougher.
    assert!(described[0]["iri_m_km"].as_f64() > described[1]["iri_m_km"].as_f64());
    // A study of one road has no IRI column.
    let single = write_config(dir.path(), "one.yaml", SMALL_SWEEP);
    let out = dir.path().join("one");
    run_quiet(&single, &out).code(0);
    assert!(!read_csv(&out.join("results.csv"))[0]
        .iter()
        .any(|c| c == "iri_m_km"));
}

#[test]
fn the_guides_key_table_is_what_halfcar_keys_prints() {
    let output = halfcar().arg("keys").output().unwrap();
    assert_eq!(output.status.code(), Some(0), "{output:?}");
    let table = String::from_utf8(output.stdout).unwrap();
    let readme_path = common::repo_root().join("docs/configuration.md");
    let readme = fs::read_to_string(&readme_path).unwrap();
    let (begin, end) = (
        "<!-- halfcar keys: begin -->\n",
        "<!-- halfcar keys: end -->",
    );
    let start = readme.find(begin).expect("the guide's key table begins") + begin.len();
    let stop = readme.find(end).expect("the guide's key table ends");
    if std::env::var_os("HALFCAR_BLESS").is_some() {
        fs::write(
            &readme_path,
            format!("{}{table}{}", &readme[..start], &readme[stop..]),
        )
        .unwrap();
        return;
    }
    assert_eq!(
        &readme[start..stop],
        table,
        "the key table of docs/configuration.md is stale: run the tests with HALFCAR_BLESS=1 to rewrite it"
    );
    // The JSON has the same keys, each with the fields a tool reads.
    let output = halfcar().args(["keys", "--json"]).output().unwrap();
    let keys: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let keys = keys.as_array().unwrap();
    assert_eq!(keys.len() + 2, table.lines().count());
    for k in keys {
        for field in [
            "key",
            "road_kind",
            "unit",
            "default",
            "allowed",
            "description",
        ] {
            assert!(k.get(field).is_some(), "{k}: no {field}");
        }
    }
    let battery = keys
        .iter()
        .find(|k| k["key"] == "vehicle.battery.position_m")
        .unwrap();
    assert_eq!(battery["unit"], "m");
    assert_eq!(battery["default"], 0.5);
}
