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

/// The cases each row of [`position_mean`] averages, with their weights, row by row in its
/// order; `None` when the study has no such table (the position not swept, or nothing to
/// average over).
pub fn position_members(study: &Study) -> Option<Vec<Vec<(usize, f64)>>> {
    Some(
        position_rows(study)?
            .into_iter()
            .map(|r| r.members)
            .collect(),
    )
}

/// One row of `position_mean.csv` before its mean: the kept axes' value indices and the cases
/// averaged with their weights.
struct PositionRow {
    kept_index: Vec<usize>,
    members: Vec<(usize, f64)>,
}

/// The layout of `position_mean.csv`: the kept axes (the position among them) and, line by line
/// along the position, each row's members.
struct PositionLayout {
    kept: Vec<usize>,
    kept_position: usize,
    lines: Vec<Vec<PositionRow>>,
}

fn layout(study: &Study) -> Option<PositionLayout> {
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
    let members_at = |kept_index: &[usize]| -> Vec<(usize, f64)> {
        let mut index = vec![0; study.axes().len()];
        for (&a, &i) in kept.iter().zip(kept_index) {
            index[a] = i;
        }
        (0..averaged_grid.len())
            .map(|flat| {
                let mut w = 1.0;
                for (&a, &i) in averaged.iter().zip(&averaged_grid.unravel(flat)) {
                    index[a] = i;
                    w *= study.weights().of(a).map_or(1.0, |ws| ws[i]);
                }
                (study.grid().ravel(&index), w)
            })
            .collect()
    };
    let lines = kept_grid
        .lines_along(kept_position)
        .into_iter()
        .map(|line| {
            line.iter()
                .map(|&k| {
                    let kept_index = kept_grid.unravel(k);
                    let members = members_at(&kept_index);
                    PositionRow {
                        kept_index,
                        members,
                    }
                })
                .collect()
        })
        .collect();
    Some(PositionLayout {
        kept,
        kept_position,
        lines,
    })
}

fn position_rows(study: &Study) -> Option<Vec<PositionRow>> {
    Some(layout(study)?.lines.into_iter().flatten().collect())
}

/// `position_mean.csv` when the battery position is swept with the speed or a weighted key: for
/// every combination of the remaining keys (a road, say) and every position, the objective
/// averaged over the [`averaged_axes`] — weighted by `weights`, each value of an axis without
/// weights counting alike (the speeds: the thesis' "Average" column) — with the best position of
/// each combination marked. A position with a failed case anywhere in its mean has no mean and is
/// never best. `rms` holds one value per case, `None` where the case failed.
pub fn position_mean(study: &Study, rms: &[Option<f64>]) -> Option<Table> {
    let position = study.axis(POSITION_KEY)?;
    let PositionLayout {
        kept,
        kept_position,
        lines,
    } = layout(study)?;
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
    // Σ w·v / Σ w in sweep order: without weights exactly the plain mean over the speeds.
    let mean_of = |members: &[(usize, f64)]| -> Option<f64> {
        let (mut sum, mut total) = (0.0, 0.0);
        for &(flat, w) in members {
            sum += w * rms[flat]?;
            total += w;
        }
        Some(sum / total)
    };
    let mut rows = Vec::new();
    for line in lines {
        let values: Vec<Option<f64>> = line.iter().map(|r| mean_of(&r.members)).collect();
        let best = argmin(&values).map(|(b, _)| b);
        for (k, row_of) in line.iter().enumerate() {
            let index = &row_of.kept_index;
            let mut row: Vec<Cell> = kept
                .iter()
                .zip(index)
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
