//! `results.csv`: one row per case.

use halfcar_core::{Error as CoreError, Outcome, Status};

use crate::config::Study;
use crate::keys::METHOD_KEY;
use crate::roads::{descriptions, road_index, sweeps_roads};
use crate::table::columns::{present_columns, ColumnGroups, ColumnValue};
use crate::table::{
    axis_columns, case_axis_cells, seat_offset_cell, seat_offset_column, with_comfort, Cell,
};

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
    columns.extend(present_columns(column_groups(study)).map(|c| c.name.to_owned()));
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
    let present = present_columns(column_groups(study));
    match outcome {
        Ok(o) => {
            row.push(Cell::Text(Status::Ok.as_str().into()));
            row.extend(present.map(|c| cell((c.value)(o))));
        }
        Err(e) => {
            row.push(Cell::Text(e.status().as_str().into()));
            row.extend(present.map(|_| Cell::Empty));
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

/// The optional column groups of `study`'s `results.csv`.
fn column_groups(study: &Study) -> ColumnGroups {
    ColumnGroups {
        iso2631: with_comfort(study),
        ..study.column_groups()
    }
}

/// A result column's value as a cell: a metric the case's method cannot give (a peak or a dose
/// from a spectrum) is NaN, an empty cell, as is one it did not compute.
fn cell(value: ColumnValue) -> Cell {
    match value {
        ColumnValue::Number(x) if x.is_finite() => Cell::Number(x),
        ColumnValue::Number(_) | ColumnValue::Absent => Cell::Empty,
        ColumnValue::Count(n) => Cell::Integer(i64::try_from(n).unwrap_or(i64::MAX)),
        ColumnValue::Words(w) => Cell::Text(w.into()),
    }
}
