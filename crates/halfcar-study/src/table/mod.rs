//! The tables halfcar reports — one row per case, the optimum per scenario, the mean over speeds,
//! the modes, a time history — built once, then written as CSV by the command line or handed to
//! pandas by Python.

pub mod battery_fds;
pub mod columns;
mod equilibria;
mod frf;
mod history;
mod modes;
mod optimum;
pub(crate) mod position_mean;
mod results;

pub use equilibria::{equilibria, EQUILIBRIUM_COLUMNS};
pub use frf::{frf_block, frf_blocks, frf_columns, frf_refusal, frf_table, MAX_FRF_ROWS};
pub use history::{
    case_history_name, history_columns, history_columns_for, history_control_columns,
    history_index_columns, history_index_row, sample_row, write_compact, HISTORY_BATTERY_COLUMN,
    HISTORY_DIGITS, HISTORY_ROAD_COLUMNS, HISTORY_TIME_DIGITS, HISTORY_WIDTH,
};
pub use modes::{modes, MODE_COLUMNS};
pub use optimum::optimum;
pub use position_mean::{averaged_axes, position_mean, position_members};
pub use results::{result_row, results_columns, IRI_COLUMN};

use crate::config::node::Value;
use crate::config::Study;
use crate::keys::SEAT_OFFSET_KEY;

/// One value of a table.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// No value (a metric of a failed case).
    Empty,
    /// Text.
    Text(String),
    /// A real number.
    Number(f64),
    /// A whole number.
    Integer(i64),
    /// true / false.
    Bool(bool),
}

impl Cell {
    /// The cell as CSV text: numbers in their shortest exact form, so a file round-trips bit for bit.
    pub fn to_text(&self) -> String {
        match self {
            Cell::Empty => String::new(),
            Cell::Text(s) => s.clone(),
            Cell::Number(x) => x.to_string(),
            Cell::Integer(i) => i.to_string(),
            Cell::Bool(b) => b.to_string(),
        }
    }

    /// The cell as a number, if it is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Cell::Number(x) => Some(*x),
            Cell::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }
}

/// Named columns and rows of cells.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Column names.
    pub columns: Vec<String>,
    /// Rows, each as long as `columns`.
    pub rows: Vec<Vec<Cell>>,
}

pub(crate) fn with_comfort(study: &Study) -> bool {
    study.has_comfort()
}

/// The cells of axis `axis` at its value `index`: its own key's, then those of the keys zipped
/// with it, as [`axis_columns`] names them.
pub(crate) fn axis_cells(
    study: &Study,
    axis: usize,
    index: usize,
) -> impl Iterator<Item = Cell> + '_ {
    study.axes()[axis]
        .members()
        .map(move |member| match &member.values[index].value {
            Value::Int(i) => Cell::Integer(*i),
            Value::Float(f) => Cell::Number(*f),
            Value::Bool(b) => Cell::Bool(*b),
            _ => Cell::Text(member.labels[index].clone()),
        })
}

/// The column names of `axes` (indices into the study's axes): each axis' key, then the keys
/// zipped with it.
pub(crate) fn axis_columns(study: &Study, axes: impl IntoIterator<Item = usize>) -> Vec<String> {
    axes.into_iter()
        .flat_map(|a| study.axes()[a].members().map(|m| m.key.clone()))
        .collect()
}

/// The cells of every axis of case `flat` (indices into the study's axes), as
/// [`axis_columns`] names them.
pub(crate) fn case_axis_cells(
    study: &Study,
    axes: impl IntoIterator<Item = usize>,
    flat: usize,
) -> Vec<Cell> {
    let index = study.grid().unravel(flat);
    axes.into_iter()
        .flat_map(|a| axis_cells(study, a, index[a]))
        .collect()
}

/// The seat-offset column, present when the mode is not swept (every output says which was used).
pub(crate) fn seat_offset_column(study: &Study) -> bool {
    study.axis(SEAT_OFFSET_KEY).is_none()
}

pub(crate) fn seat_offset_cell(study: &Study) -> Cell {
    Cell::Text(study.first_case().model.seat_offset.as_str().to_owned())
}
