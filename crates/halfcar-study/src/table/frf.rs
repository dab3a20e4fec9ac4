//! `frf.csv`: the frequency response of every case, one block of rows per case.

use halfcar_core::frequency::{frequency_response, Gains, FRF_OUTPUTS};
use rayon::prelude::*;

use crate::config::error::ConfigError;
use crate::config::Study;
use crate::failure::CaseFailure;
use crate::sub_sweep::SubSweep;
use crate::table::{axis_columns, case_axis_cells, Cell, Table};

/// The columns of `frf.csv`: the swept keys, `frequency_hz`, then `<output>_gain` and
/// `<output>_phase_deg` of every output.
pub fn frf_columns(study: &Study) -> Vec<String> {
    let mut columns = axis_columns(study, 0..study.axes().len());
    columns.push("frequency_hz".into());
    for (name, _) in FRF_OUTPUTS {
        columns.push(format!("{name}_gain"));
        columns.push(format!("{name}_phase_deg"));
    }
    columns
}

/// One case's block of `frf.csv`, or why the case has none (no static equilibrium).
pub fn frf_block(study: &Study, flat: usize) -> Result<Vec<Vec<Cell>>, CaseFailure> {
    let case = study.case(flat);
    let frequencies = study.frf.frequencies();
    let response = frequency_response(&case, study.frf.input, &frequencies)
        .map_err(|e| CaseFailure::new(flat, &e))?;
    let keys = case_axis_cells(study, 0..study.axes().len(), flat);
    Ok(frequencies
        .iter()
        .zip(&response)
        .map(|(&f, gains)| row(&keys, f, gains))
        .collect())
}

fn row(keys: &[Cell], f: f64, gains: &Gains) -> Vec<Cell> {
    let mut row = keys.to_vec();
    row.push(Cell::Number(f));
    for g in gains {
        row.push(Cell::Number(g.norm()));
        row.push(Cell::Number(g.arg().to_degrees()));
    }
    row
}

/// Refuses, at `control.law`, a study none of whose control laws is linear (each switches or
/// saturates): no case would have a frequency response. Where some are linear, the others fail
/// case by case, as any failing case of a sweep does.
pub fn frf_refusal(study: &Study) -> Result<(), ConfigError> {
    let laws = SubSweep::of(study, |key| key.starts_with("control."));
    let mut refusal = None;
    for r in 0..laws.len() {
        match study.case(laws.case_of(study, r)).control.check_linear() {
            Ok(()) => return Ok(()),
            Err(why) => {
                refusal.get_or_insert(why);
            }
        }
    }
    refusal.map_or(Ok(()), |why| Err(study.located(why)))
}

/// The blocks of cases `range`, computed in parallel, in case order.
pub fn frf_blocks(
    study: &Study,
    range: std::ops::Range<usize>,
) -> Vec<Result<Vec<Vec<Cell>>, CaseFailure>> {
    range
        .into_par_iter()
        .map(|flat| frf_block(study, flat))
        .collect()
}

/// The most rows [`frf_table`] holds in memory (the command line streams any number).
pub const MAX_FRF_ROWS: usize = 4_000_000;

/// The whole `frf.csv` of `study` in memory, and the cases that have no response; `None` when it
/// would exceed [`MAX_FRF_ROWS`].
pub fn frf_table(study: &Study) -> Option<(Table, Vec<CaseFailure>)> {
    let rows_bound = study.case_count().checked_mul(study.frf.points)?;
    if rows_bound > MAX_FRF_ROWS {
        return None;
    }
    let mut table = Table {
        columns: frf_columns(study),
        rows: Vec::with_capacity(rows_bound),
    };
    let mut failures = Vec::new();
    for block in frf_blocks(study, 0..study.case_count()) {
        match block {
            Ok(rows) => table.rows.extend(rows),
            Err(failure) => failures.push(failure),
        }
    }
    Some((table, failures))
}
