//! `modes.csv`: the modes of every distinct vehicle of a study.

use crate::config::Study;
use crate::sub_sweep::{is_vehicle_key, SubSweep};
use crate::table::{Cell, Table};

/// The columns of `modes.csv` after the swept keys.
pub const MODE_COLUMNS: [&str; 5] = [
    "status",
    "mode",
    "frequency_hz",
    "damping_ratio",
    "dominant",
];

/// `modes.csv`: for every distinct vehicle (the swept `vehicle.` and `model.` keys first: the road,
/// speed and solver change no mode), each mode's number, natural frequency, damping ratio and
/// dominant coordinate; a vehicle without an equilibrium has one row with `status`.
pub fn modes(study: &Study) -> Table {
    let vehicles = SubSweep::of(study, is_vehicle_key);
    let mut columns = crate::table::axis_columns(study, vehicles.axes.iter().copied());
    columns.extend(MODE_COLUMNS.iter().map(|c| c.to_string()));
    let mut rows = Vec::new();
    for r in 0..vehicles.len() {
        let case = study.case(vehicles.case_of(study, r));
        let keys = vehicle_cells(study, &vehicles, r);
        match halfcar_core::modes::modes(&case.model()) {
            Ok(modes) => {
                for (i, m) in modes.iter().enumerate() {
                    let mut row = keys.clone();
                    row.extend([
                        Cell::Text("ok".into()),
                        Cell::Integer(i as i64 + 1),
                        Cell::Number(m.frequency_hz),
                        Cell::Number(m.damping_ratio),
                        Cell::Text(m.dominant.into()),
                    ]);
                    rows.push(row);
                }
            }
            Err(e) => {
                let mut row = keys;
                row.push(Cell::Text(e.status().as_str().into()));
                row.extend([Cell::Empty, Cell::Empty, Cell::Empty, Cell::Empty]);
                rows.push(row);
            }
        }
    }
    Table { columns, rows }
}

/// The cells of vehicle `r`'s swept keys, as `results.csv` writes them.
pub(crate) fn vehicle_cells(study: &Study, vehicles: &SubSweep, r: usize) -> Vec<Cell> {
    let flat = vehicles.case_of(study, r);
    crate::table::case_axis_cells(study, vehicles.axes.iter().copied(), flat)
}
