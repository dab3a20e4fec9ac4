//! `history.csv`: a single case's time history.

use halfcar_core::model::dof;
use halfcar_core::History;

use crate::table::{Cell, Table};

/// The road's columns of `history.csv`: the heights and rates under each tyre.
pub const HISTORY_ROAD_COLUMNS: [&str; 4] = [
    "u_front_m",
    "u_rear_m",
    "u_front_rate_m_s",
    "u_rear_rate_m_s",
];

/// `history.csv`: time, the 14 states, the 7 accelerations and both road inputs at every output point.
pub fn history(history: &History) -> Table {
    let mut columns = vec!["t_s".to_string()];
    columns.extend(dof::NAMES.iter().map(|c| c.to_string()));
    columns.extend(dof::VELOCITY_NAMES.iter().map(|c| c.to_string()));
    columns.extend(dof::ACCELERATION_NAMES.iter().map(|c| c.to_string()));
    columns.extend(HISTORY_ROAD_COLUMNS.iter().map(|c| c.to_string()));
    let rows = (0..history.t.len())
        .map(|k| {
            let mut row = vec![Cell::Number(history.t[k])];
            row.extend(history.states[k].iter().map(|&x| Cell::Number(x)));
            row.extend(history.accelerations[k].iter().map(|&x| Cell::Number(x)));
            let r = history.road[k];
            row.extend([r.front, r.rear, r.front_rate, r.rear_rate].map(Cell::Number));
            row
        })
        .collect();
    Table { columns, rows }
}
