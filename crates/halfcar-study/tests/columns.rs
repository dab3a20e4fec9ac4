//! The one list of result columns is the whole list: every metric a ride computes has its entry,
//! `results.csv` writes exactly the list's columns after `status`, and what a column may be used
//! for (ranking, a spectral ride) follows from its entry.

use halfcar_core::simulate::simulate;
use halfcar_study::objective::objective_columns;
use halfcar_study::table::columns::{result_column, ColumnKind, Presence, RESULT_COLUMNS};
use halfcar_study::table::{result_row, results_columns, Cell};
use halfcar_study::Study;

/// The field names of a value's `Debug` form, `name: ` before each value.
fn debug_fields(text: &str) -> Vec<String> {
    text.split(['{', ','])
        .filter_map(|part| {
            let (name, _) = part.split_once(':')?;
            let name = name.trim();
            name.chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
                .then(|| name.to_owned())
        })
        .filter(|n| !n.is_empty())
        .collect()
}

/// A study with every column: the ISO 2631-1 metrics, both stops on both suspensions and an
/// active suspension.
fn comfort_study() -> Study {
    let stops = "suspension: {bump_stop: {clearance_m: 0.05, stiffness_n_m: 1.0e7, exponent: 2}, \
                 rebound_stop: {clearance_m: 0.05, stiffness_n_m: 1.0e5}}";
    Study::from_yaml(
        &format!(
            "speed_kmh: 40\nmetrics: {{iso2631: true}}\nroad: {{length_m: 30, obstacle_length_m: 10, count: 2}}\n\
             vehicle: {{front: {{{stops}}}, rear: {{{stops}}}}}\ncontrol: {{law: active_skyhook}}\n"
        ),
        "columns.yaml",
    )
    .unwrap()
}

#[test]
fn every_metric_a_ride_computes_has_its_entry() {
    let study = comfort_study();
    let outcome = simulate(&study.case(0)).unwrap();
    let metrics = format!("{:?}", outcome.metrics.chassis);
    // A stop's figures are a group of their own: `front_bump_stop: StopContact { contact_s, .. }`.
    let fields: Vec<String> = debug_fields(&metrics)
        .into_iter()
        .filter(|f| f != "contact_s" && f != "force_max_n")
        .collect();
    assert_eq!(fields.len(), 15, "{metrics}");
    for field in fields {
        let names = if field.ends_with("_stop") {
            vec![format!("{field}_contact_s"), format!("{field}_force_max_n")]
        } else {
            vec![field]
        };
        for name in names {
            assert!(result_column(&name).is_some(), "{name} has no entry");
        }
    }
    // The controlled suspension's figures, axle by axle: `front_damper: DamperMetrics { .. }`.
    let control = &outcome.metrics.control;
    let devices = [
        ("front_damper", format!("{:?}", control.front_damper)),
        ("rear_damper", format!("{:?}", control.rear_damper)),
        (
            "front_actuator",
            format!("{:?}", control.front_actuator.unwrap()),
        ),
        (
            "rear_actuator",
            format!("{:?}", control.rear_actuator.unwrap()),
        ),
    ];
    for (device, figures) in devices {
        let fields = debug_fields(&figures);
        assert!(fields.len() >= 2, "{figures}");
        for field in fields {
            let name = format!("{device}_{field}");
            assert!(result_column(&name).is_some(), "{name} has no entry");
        }
    }
    let comfort = format!("{:?}", outcome.metrics.comfort.unwrap());
    for field in debug_fields(&comfort) {
        let named = [format!("seat_{field}"), format!("seat_acc_{field}")];
        assert!(
            named.iter().any(|n| result_column(n).is_some()),
            "the ISO 2631-1 metric {field} has no entry"
        );
    }
    for field in ["seat_acc_rms_m_s2", "seat_acc_peak_m_s2", "comfort"] {
        assert!(result_column(field).is_some(), "{field} has no entry");
    }
}

#[test]
fn results_csv_writes_exactly_the_list_after_status() {
    let study = comfort_study();
    let columns = results_columns(&study);
    let status = columns.iter().position(|c| c == "status").unwrap();
    let listed: Vec<&str> = RESULT_COLUMNS.iter().map(|c| c.name).collect();
    assert_eq!(&columns[status + 1..status + 1 + listed.len()], &listed[..]);
    let outcome = simulate(&study.case(0)).unwrap();
    let row = result_row(&study, 0, &Ok(outcome));
    assert_eq!(row.len(), columns.len());
    for (c, column) in RESULT_COLUMNS.iter().enumerate() {
        let cell = &row[status + 1 + c];
        match column.kind {
            ColumnKind::ComfortLabel => assert!(matches!(cell, Cell::Text(_)), "{}", column.name),
            ColumnKind::SolverCount => {
                assert!(
                    matches!(cell, Cell::Integer(n) if *n > 0),
                    "{}",
                    column.name
                )
            }
            _ => assert!(cell.as_f64().is_some_and(f64::is_finite), "{}", column.name),
        }
    }
    let plain = Study::from_yaml("speed_kmh: 40\n", "plain.yaml").unwrap();
    let plain_columns = results_columns(&plain);
    for column in &RESULT_COLUMNS {
        assert_eq!(
            plain_columns.iter().any(|c| c == column.name),
            column.presence == Presence::Always,
            "{}",
            column.name
        );
    }
}

#[test]
fn a_spectral_study_ranks_only_what_its_spectrum_gives() {
    let spectral = Study::from_yaml(
        "road: {kind: iso8608, class: C, length_m: 100}\nsolver: {method: spectral}\n",
        "spectral.yaml",
    )
    .unwrap();
    let allowed = objective_columns(&spectral);
    assert!(allowed.contains(&"seat_acc_rms_m_s2"));
    assert!(!allowed.contains(&"seat_acc_peak_m_s2"));
    assert!(!allowed.contains(&"front_tire_lift_off_s"));
    for bad in ["seat_acc_peak_m_s2", "rear_tire_lift_off_s"] {
        let yaml = format!(
            "road: {{kind: iso8608, class: C, length_m: 100}}\nsolver: {{method: spectral}}\noutput: {{objective: {bad}}}\n"
        );
        let error = Study::from_yaml(&yaml, "spectral.yaml").unwrap_err();
        assert_eq!(error.path, "output.objective");
        assert!(error.message.contains("time history"), "{}", error.message);
    }
    let geometry = Study::from_yaml("output: {objective: l_cg_m}\n", "g.yaml").unwrap_err();
    assert!(
        geometry.message.contains("not a column of the ride"),
        "{}",
        geometry.message
    );
}
