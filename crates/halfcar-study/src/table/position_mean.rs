//! `position_mean.csv`: each battery position's RMS averaged over the swept speeds.

use halfcar_core::grid::{argmin, mean_along, Grid};

use crate::config::Study;
use crate::keys::{POSITION_KEY, SPEED_KEY};
use crate::table::{axis_cell, seat_offset_cell, seat_offset_column, Cell, Table};

/// `position_mean.csv` when both the battery position and the speed are swept: for every combination
/// of the remaining keys (a road, say) and every position, the RMS averaged over the swept speeds —
/// the thesis' "Average" column — with the best position of each combination marked. A position with
/// a failed case at any speed has no mean and is never best.
/// `rms` holds one value per case, `None` where the case failed.
pub fn position_mean(study: &Study, rms: &[Option<f64>]) -> Option<Table> {
    let position = study.axis(POSITION_KEY)?;
    let speed = study.axis(SPEED_KEY)?;
    let means = mean_along(study.grid(), speed, rms);
    let reduced: Grid = study.grid().without(speed);
    let reduced_axes: Vec<usize> = (0..study.axes().len()).filter(|&a| a != speed).collect();
    let reduced_position = reduced_axes.iter().position(|&a| a == position)?;
    let mut columns: Vec<String> = reduced_axes
        .iter()
        .filter(|&&a| a != position)
        .map(|&a| study.axes()[a].key.clone())
        .collect();
    columns.extend([POSITION_KEY, "seat_acc_rms_mean_m_s2", "best"].map(String::from));
    let with_seat = seat_offset_column(study);
    if with_seat {
        columns.push("seat_offset".into());
    }
    let mut rows = Vec::new();
    for line in reduced.lines_along(reduced_position) {
        let values: Vec<Option<f64>> = line.iter().map(|&i| means[i]).collect();
        let best = argmin(&values).map(|(b, _)| b);
        for (k, &flat) in line.iter().enumerate() {
            let index = reduced.unravel(flat);
            let mut row: Vec<Cell> = reduced_axes
                .iter()
                .zip(&index)
                .filter(|(&a, _)| a != position)
                .map(|(&a, &i)| axis_cell(study, a, i))
                .collect();
            row.push(axis_cell(study, position, index[reduced_position]));
            row.push(values[k].map_or(Cell::Empty, Cell::Number));
            row.push(Cell::Bool(best == Some(k)));
            if with_seat {
                row.push(seat_offset_cell(study));
            }
            rows.push(row);
        }
    }
    Some(Table { columns, rows })
}
