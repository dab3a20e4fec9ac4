//! `modes.csv`: the modes of every case.

use crate::config::Study;
use crate::table::{axis_cell, Cell, Table};

/// The columns of `modes.csv` after the swept keys.
pub const MODE_COLUMNS: [&str; 5] = [
    "status",
    "mode",
    "frequency_hz",
    "damping_ratio",
    "dominant",
];

/// `modes.csv`: for every case (swept keys first), each mode's number, natural frequency, damping
/// ratio and dominant coordinate; a case without an equilibrium has one row with `status`.
pub fn modes(study: &Study) -> Table {
    let mut columns: Vec<String> = study.axes().iter().map(|a| a.key.clone()).collect();
    columns.extend(MODE_COLUMNS.iter().map(|c| c.to_string()));
    let mut rows = Vec::new();
    for flat in 0..study.case_count() {
        let case = study.case(flat);
        let index = study.grid().unravel(flat);
        let keys: Vec<Cell> = (0..study.axes().len())
            .map(|a| axis_cell(study, a, index[a]))
            .collect();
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
                row.extend([
                    Cell::Text(e.status().as_str().into()),
                    Cell::Empty,
                    Cell::Empty,
                    Cell::Empty,
                    Cell::Empty,
                ]);
                rows.push(row);
            }
        }
    }
    Table { columns, rows }
}
