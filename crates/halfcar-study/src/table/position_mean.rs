//! `position_mean.csv`: each battery position's objective (`output.objective`; the seat RMS by
//! default) averaged over the swept speeds and every key given `weights` — a duty cycle.

use halfcar_core::grid::{argmin, Grid};

use crate::config::Study;
use crate::keys::{POSITION_KEY, SPEED_KEY};
use crate::objective::mean_column;
use crate::table::{axis_cells, axis_columns, seat_offset_cell, seat_offset_column, Cell, Table};

/// The axes `position_mean.csv` averages over: the speed when it is swept, and every axis with
/// weights; in axis order.
pub fn averaged_axes(study: &Study) -> Vec<usize> {
    let speed = study.axis(SPEED_KEY);
    let position = study.axis(POSITION_KEY);
    (0..study.axes().len())
        .filter(|&a| Some(a) != position)
        .filter(|&a| Some(a) == speed || study.weights().of(a).is_some())
        .collect()
}

/// `position_mean.csv` when the battery position is swept with the speed or a weighted key: for
/// every combination of the remaining keys (a road, say) and every position, the objective
/// averaged over the [`averaged_axes`] — weighted by `weights`, each value of an axis without
/// weights counting alike (the speeds: the thesis' "Average" column) — with the best position of
/// each combination marked. A position with a failed case anywhere in its mean has no mean and is
/// never best. `rms` holds one value per case, `None` where the case failed.
pub fn position_mean(study: &Study, rms: &[Option<f64>]) -> Option<Table> {
    let position = study.axis(POSITION_KEY)?;
    let averaged = averaged_axes(study);
    if averaged.is_empty() {
        return None;
    }
    let kept: Vec<usize> = (0..study.axes().len())
        .filter(|a| !averaged.contains(a))
        .collect();
    let kept_position = kept.iter().position(|&a| a == position)?;
    let kept_grid = Grid::new(kept.iter().map(|&a| study.axes()[a].values.len()).collect());
    let averaged_grid = Grid::new(
        averaged
            .iter()
            .map(|&a| study.axes()[a].values.len())
            .collect(),
    );
    let mut columns = axis_columns(study, kept.iter().copied().filter(|&a| a != position));
    columns.extend([
        POSITION_KEY.into(),
        mean_column(&study.output.objective),
        "best".into(),
    ]);
    let with_seat = seat_offset_column(study);
    if with_seat {
        columns.push("seat_offset".into());
    }
    let mean_at = |kept_index: &[usize]| -> Option<f64> {
        let mut index = vec![0; study.axes().len()];
        for (&a, &i) in kept.iter().zip(kept_index) {
            index[a] = i;
        }
        // Σ w·v / Σ w in sweep order: without weights exactly the plain mean over the speeds.
        let (mut sum, mut total) = (0.0, 0.0);
        for flat in 0..averaged_grid.len() {
            let mut w = 1.0;
            for (&a, &i) in averaged.iter().zip(&averaged_grid.unravel(flat)) {
                index[a] = i;
                w *= study.weights().of(a).map_or(1.0, |ws| ws[i]);
            }
            let v = rms[study.grid().ravel(&index)]?;
            sum += w * v;
            total += w;
        }
        Some(sum / total)
    };
    let mut rows = Vec::new();
    for line in kept_grid.lines_along(kept_position) {
        let values: Vec<Option<f64>> = line
            .iter()
            .map(|&k| mean_at(&kept_grid.unravel(k)))
            .collect();
        let best = argmin(&values).map(|(b, _)| b);
        for (k, &flat) in line.iter().enumerate() {
            let index = kept_grid.unravel(flat);
            let mut row: Vec<Cell> = kept
                .iter()
                .zip(&index)
                .filter(|(&a, _)| a != position)
                .flat_map(|(&a, &i)| axis_cells(study, a, i))
                .collect();
            row.extend(axis_cells(study, position, index[kept_position]));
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
