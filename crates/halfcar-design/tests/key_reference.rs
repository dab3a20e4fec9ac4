//! `halfcar keys` lists every key of `design:` with the defaults the search uses.

use halfcar_design::settings::{
    DEFAULT_GENERATIONS, DEFAULT_ITERATIONS, DEFAULT_POPULATION, DEFAULT_SCAN_POINTS, DESIGN_KEYS,
};
use halfcar_study::key_reference::key_reference;
use serde_json::Value;

#[test]
fn every_design_key_is_in_the_reference_with_its_default() {
    let keys = key_reference();
    let listed = |key: &str| {
        keys.iter()
            .find(|k| {
                k.key == format!("design.{key}") || k.key.starts_with(&format!("design.{key}."))
            })
            .unwrap_or_else(|| panic!("`halfcar keys` does not list `design.{key}`"))
    };
    for key in DESIGN_KEYS {
        let reference = listed(key);
        assert!(!reference.description.is_empty(), "design.{key}");
    }
    for (key, default) in [
        ("population", DEFAULT_POPULATION),
        ("generations", DEFAULT_GENERATIONS),
        ("scan_points", DEFAULT_SCAN_POINTS),
        ("iterations", DEFAULT_ITERATIONS),
        ("seed", 1),
    ] {
        assert_eq!(
            listed(key).default,
            Value::from(default as u64),
            "design.{key}"
        );
    }
    // Nothing listed under `design.` that the search does not read.
    for k in keys.iter().filter(|k| k.key.starts_with("design.")) {
        let group = k.key.split('.').nth(1).unwrap();
        assert!(
            DESIGN_KEYS.contains(&group),
            "`{}` is listed but not read",
            k.key
        );
    }
}

#[test]
fn every_sensitivity_key_is_in_the_reference_with_its_default() {
    use halfcar_design::sensitivity::settings::{
        DEFAULT_BOOTSTRAP, DEFAULT_LEVELS, DEFAULT_SAMPLES, DEFAULT_TRAJECTORIES,
    };
    use halfcar_design::sensitivity::SENSITIVITY_KEYS;
    let keys = key_reference();
    let listed = |key: &str| {
        keys.iter()
            .find(|k| {
                k.key == format!("sensitivity.{key}")
                    || k.key.starts_with(&format!("sensitivity.{key}."))
            })
            .unwrap_or_else(|| panic!("`halfcar keys` does not list `sensitivity.{key}`"))
    };
    for key in SENSITIVITY_KEYS {
        assert!(!listed(key).description.is_empty(), "sensitivity.{key}");
    }
    for (key, default) in [
        ("samples", Value::from(DEFAULT_SAMPLES as u64)),
        ("trajectories", Value::from(DEFAULT_TRAJECTORIES as u64)),
        ("levels", Value::from(DEFAULT_LEVELS as u64)),
        ("bootstrap", Value::from(DEFAULT_BOOTSTRAP as u64)),
        ("seed", Value::from(1u64)),
        ("second_order", Value::from(false)),
        ("confidence", Value::from(0.95)),
        ("method", Value::from("sobol")),
        ("aggregate", Value::from("mean")),
    ] {
        assert_eq!(listed(key).default, default, "sensitivity.{key}");
    }
    for k in keys.iter().filter(|k| k.key.starts_with("sensitivity.")) {
        let group = k.key.split('.').nth(1).unwrap();
        assert!(
            SENSITIVITY_KEYS.contains(&group),
            "`{}` is listed but not read",
            k.key
        );
    }
}
