//! Loading a configuration: defaults, sweeps, and errors that name the key, the line and what would
//! be valid.

use halfcar_core::Case;
use halfcar_study::config::node::Location;
use halfcar_study::Study;

#[test]
fn an_empty_file_runs_the_default_case() {
    let study = Study::from_yaml("", "empty.yaml").unwrap();
    assert_eq!(study.case_count(), 1);
    assert_eq!(study.case(0), Case::default());
    assert!(study.axes().is_empty());
}

#[test]
fn unknown_key_is_rejected_with_its_line_and_a_suggestion() {
    let err = Study::from_yaml("vehicle:\n  seat:\n    mass_gk: 80\n", "c.yaml").unwrap_err();
    assert_eq!(err.path, "vehicle.seat.mass_gk");
    assert_eq!(err.location, Some(Location { line: 3, column: 5 }));
    assert!(err.message.contains("did you mean `mass_kg`?"), "{err}");
    assert!(
        err.to_string()
            .starts_with("c.yaml:3:5: `vehicle.seat.mass_gk`: unknown key"),
        "{err}"
    );
}

#[test]
fn a_negative_mass_is_named_with_its_position() {
    let err = Study::from_yaml("vehicle:\n  seat: {mass_kg: -85}\n", "c.yaml").unwrap_err();
    assert_eq!(err.path, "vehicle.seat.mass_kg");
    assert_eq!(err.location.map(|l| l.line), Some(2));
    assert!(
        err.message.contains("-85 is outside 0.001 … 1000000"),
        "{err}"
    );
}

#[test]
fn a_wrong_type_names_the_key() {
    let err = Study::from_yaml("speed_kmh: fast\n", "c.yaml").unwrap_err();
    assert_eq!(err.path, "speed_kmh");
    assert!(err.message.contains("expected a number"), "{err}");
}

#[test]
fn an_unknown_road_kind_points_at_kind() {
    let err = Study::from_yaml("road:\n  kind: sinus\n", "c.yaml").unwrap_err();
    assert_eq!(err.path, "road.kind");
    assert_eq!(err.location.map(|l| l.line), Some(2));
    assert!(err.message.contains("did you mean `sine`?"), "{err}");
}

#[test]
fn a_misspelt_road_key_is_found_inside_the_tagged_road() {
    let err = Study::from_yaml("road:\n  kind: sine\n  amplitud_m: 0.1\n", "c.yaml").unwrap_err();
    assert_eq!(err.path, "road.amplitud_m");
    assert_eq!(err.location.map(|l| l.line), Some(3));
}

#[test]
fn a_bad_value_in_a_sweep_names_its_case() {
    let err = Study::from_yaml("speed_kmh: [30, -5, 60]\n", "c.yaml").unwrap_err();
    assert_eq!(err.path, "speed_kmh");
    assert_eq!(
        err.location,
        Some(Location {
            line: 1,
            column: 17
        })
    );
    assert!(err.message.contains("case 2 of 3"), "{err}");
}

#[test]
fn a_list_of_roads_sweeps_the_road_by_name() {
    let study = Study::from_yaml(
        "road:\n  - {name: humps, height_m: 0.12}\n  - {name: waves, kind: sine, amplitude_m: 0.02}\nspeed_kmh: [30, 40]\n",
        "c.yaml",
    )
    .unwrap();
    assert_eq!(study.case_count(), 4);
    assert_eq!(study.labels(2), ["waves", "30"]);
    assert_eq!(study.case(2).road.name(), Some("waves"));
}

#[test]
fn a_partly_given_group_keeps_the_defaults_of_the_rest() {
    let study = Study::from_yaml(
        "vehicle:\n  front:\n    suspension:\n      spring: {linear: 50000}\n",
        "c.yaml",
    )
    .unwrap();
    let front = &study.first_case().vehicle.front.suspension;
    assert_eq!(front.spring.linear, 50000.0);
    assert_eq!(front.spring.cubic, 12000.0);
    assert_eq!(
        front.damper,
        Case::default().vehicle.front.suspension.damper
    );
    assert_eq!(study.case(0).vehicle.rear, Case::default().vehicle.rear);
}

#[test]
fn a_softening_spring_is_rejected_unless_allowed() {
    let text = "vehicle:\n  seat:\n    spring: {linear: 19000, cubic: -90000}\n";
    let err = Study::from_yaml(text, "c.yaml").unwrap_err();
    assert_eq!(err.path, "vehicle.seat.spring.cubic");
    assert!(err.message.contains("allow_softening"), "{err}");
    let allowed = format!("{text}model: {{allow_softening: true}}\n");
    assert!(Study::from_yaml(&allowed, "c.yaml").is_ok());
    // A mild softening term that stays stiff over the reachable deflections is fine.
    assert!(Study::from_yaml(
        "vehicle:\n  seat:\n    spring: {linear: 19000, cubic: -3800}\n",
        "c.yaml"
    )
    .is_ok());
}

#[test]
fn an_rk4_step_too_coarse_for_the_road_loads_and_is_refused_with_the_limit_where_it_rides() {
    // Describing the road or linearising the model takes no step: the configuration loads.
    let study = Study::from_yaml(
        "road: {kind: sine, wavelength_m: 0.01}\nspeed_kmh: 120\n",
        "c.yaml",
    )
    .unwrap();
    let err = study.case(0).check_rk4_step().unwrap_err();
    assert_eq!(err.path(), Some("solver.step_s"));
    assert!(err.to_string().contains("step_s <= 3.0000e-5"), "{err}");
    let err = halfcar_core::simulate(&study.case(0)).unwrap_err();
    assert!(err.to_string().contains("too coarse"), "{err}");
    let adaptive = Study::from_yaml(
        "road: {kind: sine, wavelength_m: 0.01}\nspeed_kmh: 120\nsolver: {method: dopri5}\n",
        "c.yaml",
    )
    .unwrap();
    assert!(adaptive.case(0).check_rk4_step().is_ok());
}

#[test]
fn nan_and_duplicate_keys_are_rejected() {
    assert!(Study::from_yaml("speed_kmh: .nan\n", "c.yaml").is_err());
    let err = Study::from_yaml("speed_kmh: 30\nspeed_kmh: 40\n", "c.yaml").unwrap_err();
    assert_eq!(err.location.map(|l| l.line), Some(2));
}

#[test]
fn a_tolerance_without_a_method_asks_for_the_adaptive_default_and_a_method_is_kept() {
    use halfcar_core::Method;
    let study = Study::from_yaml("solver: {rtol: 1.0e-7}\n", "c.yaml").unwrap();
    let solver = study.case(0).solver;
    assert_eq!(solver.method, Method::ADAPTIVE_DEFAULT);
    assert!(solver.method.is_adaptive());
    assert_eq!(solver.rtol, 1e-7);
    let atol_only = Study::from_yaml("solver: {atol: 1.0e-10}\n", "c.yaml").unwrap();
    assert_eq!(atol_only.case(0).solver.method, Method::ADAPTIVE_DEFAULT);
    // Named, a method is what it says; with neither a method nor a tolerance, the thesis' RK4.
    for (name, method) in [
        ("dopri5", Method::Dopri5),
        ("tsit5", Method::Tsit5),
        ("vern6", Method::Vern6),
    ] {
        let text = format!("solver: {{method: {name}, rtol: 1.0e-7}}\n");
        let study = Study::from_yaml(&text, "c.yaml").unwrap();
        assert_eq!(study.case(0).solver.method, method);
    }
    let plain = Study::from_yaml("solver: {step_s: 2.0e-4}\n", "c.yaml").unwrap();
    assert_eq!(plain.case(0).solver.method, Method::Rk4);
}

#[test]
fn an_unknown_method_lists_every_method() {
    let err = Study::from_yaml("solver: {method: vern7}\n", "c.yaml").unwrap_err();
    assert_eq!(err.path, "solver.method");
    for name in ["rk4", "dopri5", "tsit5", "vern6", "spectral"] {
        assert!(err.message.contains(name), "{err}");
    }
}
