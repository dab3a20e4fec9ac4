//! `history.csv` and a sweep's `history/case-0001.csv`, …: one case's time history.

use halfcar_core::control::Law;
use halfcar_core::model::dof;
use halfcar_core::simulate::Sample;

use crate::config::Study;
use crate::table::{axis_columns, case_axis_cells, Cell};

/// The road's columns of `history.csv`: the heights and rates under each tyre.
pub const HISTORY_ROAD_COLUMNS: [&str; 4] = [
    "u_front_m",
    "u_rear_m",
    "u_front_rate_m_s",
    "u_rear_rate_m_s",
];

/// The column of the vertical acceleration at the battery's centre of gravity, after the road's.
pub const HISTORY_BATTERY_COLUMN: &str = "a_battery_m_s2";

/// The columns of `history.csv`: time, the 14 states, the 7 accelerations, both road inputs and
/// the battery's acceleration.
pub fn history_columns() -> Vec<String> {
    let mut columns = vec!["t_s".to_string()];
    columns.extend(dof::NAMES.iter().map(|c| c.to_string()));
    columns.extend(dof::VELOCITY_NAMES.iter().map(|c| c.to_string()));
    columns.extend(dof::ACCELERATION_NAMES.iter().map(|c| c.to_string()));
    columns.extend(HISTORY_ROAD_COLUMNS.iter().map(|c| c.to_string()));
    columns.push(HISTORY_BATTERY_COLUMN.to_string());
    columns
}

/// The columns a controlled suspension adds to `history.csv` under `law`, front then rear: each
/// damper's coefficient (semi-active) or each actuator's force (active); none for the passive car.
pub fn history_control_columns(law: Law) -> &'static [&'static str] {
    if law.is_semi_active() {
        &[
            "front_damper_coefficient_n_s_m",
            "rear_damper_coefficient_n_s_m",
        ]
    } else if law.is_active() {
        &["front_actuator_force_n", "rear_actuator_force_n"]
    } else {
        &[]
    }
}

/// The columns of `history.csv` for a case under `law`: [`history_columns`], then
/// [`history_control_columns`].
pub fn history_columns_for(law: Law) -> Vec<String> {
    let mut columns = history_columns();
    columns.extend(history_control_columns(law).iter().map(|c| c.to_string()));
    columns
}

/// The values a row can hold: [`history_columns`] and two of [`history_control_columns`].
pub const HISTORY_WIDTH: usize = 29;

/// The row of `history.csv` at one output point, in the order of [`history_columns_for`] (a
/// passive case's row is its first 27 values).
pub fn sample_row(sample: &Sample) -> [f64; HISTORY_WIDTH] {
    let mut row = [0.0; HISTORY_WIDTH];
    row[0] = sample.t;
    row[1..15].copy_from_slice(sample.state.as_slice());
    row[15..22].copy_from_slice(&sample.derivative.as_slice()[dof::VELOCITY..]);
    let r = sample.road();
    row[22..26].copy_from_slice(&[r.front, r.rear, r.front_rate, r.rear_rate]);
    row[26] = sample.battery_acceleration;
    let forces = sample.suspension;
    // A semi-active damper's coefficient; otherwise (NaN) the actuator's force.
    let control = if forces.coefficient[0].is_nan() {
        forces.actuator
    } else {
        forces.coefficient
    };
    row[27] = control[1];
    row[28] = control[0];
    row
}

/// Significant digits of a history's states, accelerations and road: a millionth of the value,
/// far below what a figure or an RMS taken from the file can show, at about half the size of
/// every digit a double holds.
pub const HISTORY_DIGITS: usize = 7;

/// Significant digits of a history's time: a tenth of a millisecond over 10⁵ s of ride.
pub const HISTORY_TIME_DIGITS: usize = 10;

/// Appends `x` to `out` rounded to `digits` significant digits, in its shortest form: plain
/// between 1e-4 and 1e7 (`0.001234568`, `12.5`), with an exponent outside (`1.234568e-9`), `0`
/// for either zero. Allocates nothing once `out` has grown to hold a number.
pub fn write_compact(out: &mut String, x: f64, digits: usize) {
    use std::fmt::Write as _;
    if x == 0.0 || !x.is_finite() {
        let _ = write!(out, "{}", if x == 0.0 { 0.0 } else { x });
        return;
    }
    let start = out.len();
    let _ = write!(out, "{:.*e}", digits.clamp(1, 17) - 1, x);
    // The double nearest the rounded decimal prints as that decimal's digits, trailing zeros
    // dropped.
    let rounded: f64 = out[start..].parse().unwrap_or(x);
    out.truncate(start);
    if (1e-4..1e7).contains(&rounded.abs()) {
        let _ = write!(out, "{rounded}");
    } else {
        let _ = write!(out, "{rounded:e}");
    }
}

/// The name of case `flat`'s history in a sweep of `cases`: `case-0001.csv` for the first row of
/// `results.csv`, with as many digits as the last case needs (four at least).
pub fn case_history_name(flat: usize, cases: usize) -> String {
    let width = cases.to_string().len().max(4);
    format!("case-{:0width$}.csv", flat + 1)
}

/// The columns of a sweep's `history/index.csv`: the history's `file`, then the swept keys.
pub fn history_index_columns(study: &Study) -> Vec<String> {
    let mut columns = vec!["file".to_string()];
    columns.extend(axis_columns(study, 0..study.axes().len()));
    columns
}

/// The row of `history/index.csv` of case `flat`, in the order of [`history_index_columns`].
pub fn history_index_row(study: &Study, flat: usize) -> Vec<Cell> {
    let mut row = vec![Cell::Text(case_history_name(flat, study.case_count()))];
    row.extend(case_axis_cells(study, 0..study.axes().len(), flat));
    row
}

#[cfg(test)]
mod tests {
    use super::*;

    fn compact(x: f64, digits: usize) -> String {
        let mut s = String::new();
        write_compact(&mut s, x, digits);
        s
    }

    #[test]
    fn compact_numbers_keep_their_significant_digits_in_the_shortest_form() {
        assert_eq!(compact(0.0012345678901, 7), "0.001234568");
        assert_eq!(compact(-12.5, 7), "-12.5");
        assert_eq!(compact(0.1 + 0.2, 7), "0.3");
        assert_eq!(compact(1.0 / 3.0, 10), "0.3333333333");
        assert_eq!(compact(123.456789e-12, 7), "1.234568e-10");
        assert_eq!(compact(-4.0e9, 7), "-4e9");
        assert_eq!(compact(9_999_999.7, 7), "1e7");
        assert_eq!(compact(0.0, 7), "0");
        assert_eq!(compact(-0.0, 7), "0");
        assert_eq!(compact(f64::NAN, 7), "NaN");
        // Every rounded value reads back within half a unit of its last digit.
        for i in 0..2000 {
            let x = (i as f64 * 0.6180).sin() * 10f64.powi(i % 23 - 11);
            let back: f64 = compact(x, 7).parse().unwrap();
            assert!((back - x).abs() <= 5e-7 * x.abs(), "{x} -> {back}");
        }
    }

    #[test]
    fn case_histories_are_numbered_from_one_with_room_for_the_last() {
        assert_eq!(case_history_name(0, 3), "case-0001.csv");
        assert_eq!(case_history_name(5183, 5184), "case-5184.csv");
        assert_eq!(case_history_name(41, 123_456), "case-000042.csv");
    }
}
