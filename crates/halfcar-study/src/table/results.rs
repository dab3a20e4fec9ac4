//! `results.csv`: one row per case.

use halfcar_core::{Error as CoreError, Outcome};

use crate::config::Study;
use crate::keys::METHOD_KEY;
use crate::roads::{descriptions, road_index, sweeps_roads};
use crate::table::{
    axis_columns, case_axis_cells, seat_offset_cell, seat_offset_column, with_comfort, Cell,
};

/// The metric columns of `results.csv`, after `status`.
pub const METRIC_COLUMNS: [&str; 16] = [
    "seat_acc_rms_m_s2",
    "seat_acc_peak_m_s2",
    "body_pitch_acc_rms_rad_s2",
    "front_suspension_travel_max_m",
    "rear_suspension_travel_max_m",
    "front_suspension_travel_rms_m",
    "rear_suspension_travel_rms_m",
    "front_tire_load_rms_ratio",
    "rear_tire_load_rms_ratio",
    "front_tire_lift_off_s",
    "rear_tire_lift_off_s",
    "l_cg_m",
    "pitch_inertia_kg_m2",
    "seat_arm_m",
    "solver_steps",
    "rhs_evals",
];

/// The ISO 2631-1 columns, present when any case asks for them (`metrics.iso2631`).
pub const COMFORT_COLUMNS: [&str; 5] = [
    "seat_acc_wk_rms_m_s2",
    "seat_vdv_m_s1_75",
    "seat_mtvv_m_s2",
    "seat_crest_factor",
    "comfort",
];

/// The column of the road's International Roughness Index, after the swept keys when roads are
/// swept (a property of the road, computed once per road).
pub const IRI_COLUMN: &str = "iri_m_km";

/// The column names of `results.csv`: the swept keys, the road's IRI where roads are swept,
/// `status`, the metrics, and the seat-offset mode and method when those are not swept.
pub fn results_columns(study: &Study) -> Vec<String> {
    let mut columns = axis_columns(study, 0..study.axes().len());
    if sweeps_roads(study) {
        columns.push(IRI_COLUMN.into());
    }
    columns.push("status".into());
    columns.extend(METRIC_COLUMNS.iter().map(|c| c.to_string()));
    if with_comfort(study) {
        columns.extend(COMFORT_COLUMNS.iter().map(|c| c.to_string()));
    }
    if seat_offset_column(study) {
        columns.push("seat_offset".into());
    }
    if study.axis(METHOD_KEY).is_none() {
        columns.push("method".into());
    }
    columns
}

/// The `results.csv` row of case `flat`.
pub fn result_row(study: &Study, flat: usize, outcome: &Result<Outcome, CoreError>) -> Vec<Cell> {
    let mut row = case_axis_cells(study, 0..study.axes().len(), flat);
    if sweeps_roads(study) {
        let road = &descriptions(study)[road_index(study, flat)];
        row.push(Cell::Number(road.iri_m_km));
    }
    match outcome {
        Ok(o) => {
            row.push(Cell::Text("ok".into()));
            let c = &o.metrics.chassis;
            row.extend([
                finite_or_empty(o.metrics.seat_acc_rms_m_s2),
                finite_or_empty(o.metrics.seat_acc_peak_m_s2),
                finite_or_empty(c.body_pitch_acc_rms_rad_s2),
                finite_or_empty(c.front_suspension_travel_max_m),
                finite_or_empty(c.rear_suspension_travel_max_m),
                finite_or_empty(c.front_suspension_travel_rms_m),
                finite_or_empty(c.rear_suspension_travel_rms_m),
                finite_or_empty(c.front_tire_load_rms_ratio),
                finite_or_empty(c.rear_tire_load_rms_ratio),
                finite_or_empty(c.front_tire_lift_off_s),
                finite_or_empty(c.rear_tire_lift_off_s),
                Cell::Number(o.body.cg_m),
                Cell::Number(o.body.pitch_inertia_kg_m2),
                Cell::Number(o.seat_arm_m),
                Cell::Integer(o.stats.steps as i64),
                Cell::Integer(o.stats.rhs_evals as i64),
            ]);
        }
        Err(e) => {
            row.push(Cell::Text(e.status().as_str().into()));
            row.extend(METRIC_COLUMNS.iter().map(|_| Cell::Empty));
        }
    }
    if with_comfort(study) {
        match outcome.as_ref().ok().and_then(|o| o.metrics.comfort) {
            Some(c) => row.extend([
                Cell::Number(c.wk_rms_m_s2),
                finite_or_empty(c.vdv_m_s1_75),
                finite_or_empty(c.mtvv_m_s2),
                finite_or_empty(c.crest_factor),
                Cell::Text(c.comfort().into()),
            ]),
            None => row.extend(COMFORT_COLUMNS.iter().map(|_| Cell::Empty)),
        }
    }
    if seat_offset_column(study) {
        row.push(seat_offset_cell(study));
    }
    // Present only when not swept, so every case has the first one's method.
    if study.axis(METHOD_KEY).is_none() {
        row.push(Cell::Text(study.first_case().solver.method.as_str().into()));
    }
    row
}

/// A metric the case's method cannot give (a peak or a dose from a spectrum) is NaN: an empty cell.
fn finite_or_empty(x: f64) -> Cell {
    if x.is_finite() {
        Cell::Number(x)
    } else {
        Cell::Empty
    }
}
