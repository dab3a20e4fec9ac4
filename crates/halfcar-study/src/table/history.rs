//! `history.csv`: a single case's time history.

use halfcar_core::model::dof;
use halfcar_core::simulate::Sample;

/// The road's columns of `history.csv`: the heights and rates under each tyre.
pub const HISTORY_ROAD_COLUMNS: [&str; 4] = [
    "u_front_m",
    "u_rear_m",
    "u_front_rate_m_s",
    "u_rear_rate_m_s",
];

/// The columns of `history.csv`: time, the 14 states, the 7 accelerations and both road inputs.
pub fn history_columns() -> Vec<String> {
    let mut columns = vec!["t_s".to_string()];
    columns.extend(dof::NAMES.iter().map(|c| c.to_string()));
    columns.extend(dof::VELOCITY_NAMES.iter().map(|c| c.to_string()));
    columns.extend(dof::ACCELERATION_NAMES.iter().map(|c| c.to_string()));
    columns.extend(HISTORY_ROAD_COLUMNS.iter().map(|c| c.to_string()));
    columns
}

/// The row of `history.csv` at one output point, in the order of [`history_columns`].
pub fn sample_row(sample: &Sample) -> [f64; 26] {
    let mut row = [0.0; 26];
    row[0] = sample.t;
    row[1..15].copy_from_slice(sample.state.as_slice());
    row[15..22].copy_from_slice(&sample.derivative.as_slice()[dof::VELOCITY..]);
    let r = sample.road();
    row[22..].copy_from_slice(&[r.front, r.rear, r.front_rate, r.rear_rate]);
    row
}
