//! The column names of halfcar's tables, handed to the Python side so that it never types them
//! twice.

use halfcar_core::model::dof;
use halfcar_study::keys::{POSITION_KEY, SPEED_KEY};
use halfcar_study::table::columns::{
    always_present_names, end_stop_names, iso2631_names, names_with, Presence,
};
use halfcar_study::table::{HISTORY_BATTERY_COLUMN, HISTORY_ROAD_COLUMNS, MODE_COLUMNS};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `{group: [column, ...]}`: the metric, ISO 2631-1, suspension-stop, controlled damper and
/// actuator columns of `results.csv`, the states,
/// accelerations and road of `history.csv`, the columns of `modes.csv` after the swept keys; and
/// under `keys` the swept keys the reductions look for (`position`, `speed`).
#[pyfunction]
pub fn column_names(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("metrics", always_present_names())?;
    out.set_item("comfort", iso2631_names())?;
    out.set_item("end_stops", end_stop_names())?;
    out.set_item("control", names_with(Presence::Control))?;
    out.set_item("actuators", names_with(Presence::Actuators))?;
    let states: Vec<&str> = dof::NAMES
        .iter()
        .chain(dof::VELOCITY_NAMES.iter())
        .copied()
        .collect();
    out.set_item("states", states)?;
    out.set_item("accelerations", dof::ACCELERATION_NAMES.to_vec())?;
    out.set_item("history_road", HISTORY_ROAD_COLUMNS.to_vec())?;
    out.set_item("history_battery", HISTORY_BATTERY_COLUMN)?;
    out.set_item("modes", MODE_COLUMNS.to_vec())?;
    let keys = PyDict::new(py);
    keys.set_item("position", POSITION_KEY)?;
    keys.set_item("speed", SPEED_KEY)?;
    out.set_item("keys", keys)?;
    Ok(out)
}
