//! OpenCRG surfaces read in every format, cut at an offset, and driven exactly like a profile.

use std::f64::consts::PI;
use std::path::PathBuf;

use halfcar_core::road::describe::describe;
use halfcar_core::Road;
use halfcar_study::crg::{self, Surface};
use halfcar_study::Study;

fn sample(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/crg")
        .join(name)
}

/// The road the four `sine-*.crg` samples hold (written by an independent OpenCRG writer): a 5 m,
/// 10 mm sinusoid, a 2 mm/m cross fall and a 4 mm bump at u = 6 m on the left half.
fn sine_sample(u: f64, v: f64) -> f64 {
    let bump = |v: f64| {
        if v > 0.0 {
            0.004 * (-((u - 6.0) / 0.5).powi(2)).exp()
        } else {
            0.0
        }
    };
    // linear across v between the long sections at 0 and 0.5 m, where the bump starts
    let grid_bump = if v > 0.0 && v < 0.5 {
        bump(0.5) * v / 0.5
    } else {
        bump(v)
    };
    0.01 * (2.0 * PI * u / 5.0).sin() + 0.002 * v + grid_bump
}

#[test]
fn every_format_of_one_road_cuts_to_its_heights_within_the_formats_precision() {
    // The precision each format holds the heights to, m: 7 decimals in LRFI's 10 characters,
    // single precision in KRBI, double in LDFI (17 digits in 20 characters) and KDBI.
    for (format, tolerance) in [
        ("LRFI", 1e-7),
        ("LDFI", 1e-15),
        ("KRBI", 1e-9),
        ("KDBI", 1e-17),
    ] {
        let name = format!("sine-{format}.crg");
        let surface = crg::read(&sample(&name), &name).unwrap();
        assert_eq!(surface.format(), format);
        assert_eq!(surface.v_span(), (-1.0, 1.0));
        for v in [-1.0, -0.3, 0.0, 0.25, 0.5, 1.0] {
            let cut = surface.cut(v, &name).unwrap();
            assert_eq!(cut.len(), 41, "{name}");
            for (i, &(u, h)) in cut.iter().enumerate() {
                assert!((u - 0.25 * i as f64).abs() < 1e-15, "{name}: u = {u}");
                let want = sine_sample(u, v);
                assert!(
                    (h - want).abs() <= tolerance,
                    "{name} at u = {u}, v = {v}: {h} against {want}"
                );
            }
        }
        let e = surface.cut(1.01, &name).unwrap_err();
        assert!(
            e.contains("the cut at v = 1.01 m lies outside the surface"),
            "{e}"
        );
        assert!(e.contains("v = -1 … 1 m"), "{e}");
    }
}

#[test]
fn a_hand_made_file_honours_positions_u_and_slope_channels_banking_scaling_and_missing_values() {
    let name = "handmade-LRFI.crg";
    let surface = crg::read(&sample(name), name).unwrap();
    assert_eq!(surface.v_span(), (-1.5, 1.5));
    // The file's grid is 0.001 (i + 1)(1 + k) for long section k counted from the left
    // (v = 1.5 − 0.5 k), doubled by SCALE_Z_GRID; the slope 0.02 over each 0.5 m raises the
    // reference line 0.01 m a station; the banking adds 0.01 v.
    let grid = |i: usize, k: usize| 2.0 * 0.001 * (i + 1) as f64 * (1 + k) as f64;
    let height = |i: usize, v: f64, z: f64| 0.01 * i as f64 + z + 0.01 * v;
    let cut = |v: f64| surface.cut(v, name).unwrap();
    // On the reference line (k = 3): record 4's missing value lies between two, so it is the
    // line through them — here the grid's own value.
    for (i, &(u, h)) in cut(0.0).iter().enumerate() {
        assert!((u - 0.5 * i as f64).abs() < 1e-12);
        assert!(
            (h - height(i, 0.0, grid(i, 3))).abs() < 1e-12,
            "record {}",
            i + 1
        );
    }
    // On the left border (k = 0): record 2's missing value is its neighbour's plus 1 mm.
    for (i, &(_, h)) in cut(1.5).iter().enumerate() {
        let z = if i == 1 {
            grid(1, 1) + 0.001
        } else {
            grid(i, 0)
        };
        assert!((h - height(i, 1.5, z)).abs() < 1e-12, "record {}", i + 1);
    }
    // Halfway between the two rightmost sections (k = 5, 6): record 3 lacks both, so both are
    // its last value (k = 4) plus 1 mm.
    for (i, &(_, h)) in cut(-1.25).iter().enumerate() {
        let z = if i == 2 {
            grid(2, 4) + 0.001
        } else {
            0.5 * (grid(i, 5) + grid(i, 6))
        };
        assert!((h - height(i, -1.25, z)).abs() < 1e-12, "record {}", i + 1);
    }
}

#[test]
fn a_modifier_block_without_a_nan_mode_keeps_missing_values_and_a_cut_through_one_is_refused() {
    let text = std::fs::read_to_string(sample("handmade-LRFI.crg"))
        .unwrap()
        .replace("GRID_NAN_MODE   = 2", "* no mode")
        .replace("GRID_NAN_OFFSET = 0.001", "* no offset");
    let surface = Surface::parse(text.as_bytes(), "kept.crg").unwrap();
    assert!(surface.cut(0.5, "kept.crg").is_ok());
    let e = surface.cut(0.0, "kept.crg").unwrap_err();
    assert!(
        e.starts_with("kept.crg, record 4 (u = 1.5 m): the cut at v = 0 m meets a missing height"),
        "{e}"
    );
}

#[test]
fn inconsistent_headers_are_refused_with_the_keyword_and_line() {
    let text = std::fs::read_to_string(sample("sine-LRFI.crg")).unwrap();
    let bad = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        Surface::parse(text.replace(from, to).as_bytes(), "s.crg").unwrap_err()
    };
    let e = bad(
        "reference_line_end_u      =   1.0000000000000000e+01",
        "reference_line_end_u      =   12.0",
    );
    assert!(
        e.contains("line 6: REFERENCE_LINE_END_U = 12 m, but the data's 41 records"),
        "{e}"
    );
    let e = bad(
        "reference_line_end_s      =   0.0000000000000000e+00",
        "reference_line_end_s      =   0.01",
    );
    assert!(
        e.contains("REFERENCE_LINE_END_S = 0.01 differs from REFERENCE_LINE_START_S = 0"),
        "{e}"
    );
    let e = bad(
        "$ROAD_CRG\n",
        "$ROAD_CRG_MODS\nGRID_NAN_MODE = 3\n$\n$ROAD_CRG\n",
    );
    assert!(e.contains("line 5: GRID_NAN_MODE = 3; valid: 0"), "{e}");
    let e = bad("D:long section 5,m", "D:long section 6,m");
    assert!(e.contains("long section 6 out of sequence"), "{e}");
}

#[test]
fn a_crg_cut_drives_and_describes_exactly_as_the_same_heights_given_as_a_profile() {
    let dir = std::env::temp_dir().join(format!("halfcar-crg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let surface = crg::read(&sample("sine-KDBI.crg"), "sine-KDBI.crg").unwrap();
    let mut csv = String::from("x_m,height_m\n");
    for (u, h) in surface.cut(0.25, "sine").unwrap() {
        csv.push_str(&format!("{u:?},{h:?}\n"));
    }
    let profile = dir.join("cut.csv");
    std::fs::write(&profile, csv).unwrap();
    let road = |yaml: String| -> Road {
        Study::from_yaml(&yaml, "<test>")
            .unwrap()
            .first_case()
            .road
            .clone()
    };
    let crg_road = road(format!(
        "road: {{kind: crg, file: '{}', v_m: 0.25}}",
        sample("sine-KDBI.crg").display()
    ));
    let csv_road = road(format!(
        "road: {{kind: profile, file: '{}'}}",
        profile.display()
    ));
    let (Road::Crg(c), Road::Profile(p)) = (&crg_road, &csv_road) else {
        panic!("{crg_road:?}, {csv_road:?}");
    };
    assert_eq!(c.stations, p.stations);
    assert_eq!(describe(&crg_road), describe(&csv_road));
    std::fs::remove_dir_all(&dir).ok();
}
