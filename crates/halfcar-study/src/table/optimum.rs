//! `optimum.csv`: the best battery position of every scenario.

use halfcar_core::grid::argmin;

use crate::config::Study;
use crate::keys::POSITION_KEY;
use crate::objective::optimum_value_columns;
use crate::refine::Refined;
use crate::table::{
    axis_columns, case_axis_cells, seat_offset_cell, seat_offset_column, Cell, Table,
};

/// `optimum.csv` when the battery position is swept: for every combination of the other swept keys
/// (in sweep order), the position with the lowest objective (`output.objective`, named in the last
/// column `objective`; the seat-acceleration RMS by default). Failed cases never win;
/// `failed_cases` counts them.
/// `rms` holds each case's objective, `None` where the case failed; `refined`, when given, the
/// continuous optimum of each line (`battery_opt_refined_m`, `seat_acc_rms_refined_m_s2`).
pub fn optimum(
    study: &Study,
    rms: &[Option<f64>],
    refined: Option<&[Option<Refined>]>,
) -> Option<Table> {
    let position = study.axis(POSITION_KEY)?;
    let others: Vec<usize> = (0..study.axes().len()).filter(|&a| a != position).collect();
    let mut columns = axis_columns(study, others.iter().copied());
    let (at_min, at_refined) = optimum_value_columns(&study.output.objective);
    columns.extend(["battery_opt_m".into(), at_min, "failed_cases".into()]);
    if refined.is_some() {
        columns.extend(["battery_opt_refined_m".into(), at_refined]);
    }
    let with_seat = seat_offset_column(study);
    if with_seat {
        columns.push("seat_offset".into());
    }
    columns.push("objective".into());
    let rows = study
        .grid()
        .lines_along(position)
        .iter()
        .enumerate()
        .map(|(k, line)| {
            let mut row = case_axis_cells(study, others.iter().copied(), line[0]);
            let values: Vec<Option<f64>> = line.iter().map(|&i| rms[i]).collect();
            match argmin(&values) {
                Some((best, min)) => {
                    row.push(Cell::Number(study.battery_position_m(line[best])));
                    row.push(Cell::Number(min));
                }
                None => row.extend([Cell::Empty, Cell::Empty]),
            }
            row.push(Cell::Integer(
                values.iter().filter(|v| v.is_none()).count() as i64
            ));
            if let Some(refined) = refined {
                match refined.get(k).copied().flatten() {
                    Some(r) => row.extend([Cell::Number(r.position_m), Cell::Number(r.rms_m_s2)]),
                    None => row.extend([Cell::Empty, Cell::Empty]),
                }
            }
            if with_seat {
                row.push(seat_offset_cell(study));
            }
            row.push(Cell::Text(study.output.objective.clone()));
            row
        })
        .collect();
    Some(Table { columns, rows })
}
