//! `output.objective`: the `results.csv` column a study ranks battery positions by — what
//! `optimum.csv`, the refinement, `position_mean.csv` and the figures minimise. The thesis ranks by
//! the unweighted seat RMS, the default; a designer may rank by the ISO 2631-1 weighted RMS, the
//! body's pitch, suspension travel or road holding instead.

use halfcar_core::Outcome;

pub use crate::config::objective::{objective_columns, refusal, DEFAULT_OBJECTIVE};
use crate::config::Study;
use crate::table::{result_row, results_columns};

/// Where the objective sits in a row of `results.csv`.
pub fn objective_index(study: &Study) -> Option<usize> {
    results_columns(study)
        .iter()
        .position(|c| *c == study.output.objective)
}

/// The objective of `outcome`, a ride of case `flat` of `study` (or of a variant of it, the
/// refinement's: only its metrics are read), as `results.csv` would hold it; `None` where the
/// column is empty (a time-domain metric of a spectral run).
pub fn objective_value(study: &Study, flat: usize, outcome: Outcome) -> Option<f64> {
    let row = result_row(study, flat, &Ok(outcome));
    row.get(objective_index(study)?)?.as_f64()
}

/// The columns of `optimum.csv` holding `objective` at the grid's best, and at the refined
/// optimum; `seat_acc_rms_min_m_s2` and `seat_acc_rms_refined_m_s2` for the default, as ever.
pub fn optimum_value_columns(objective: &str) -> (String, String) {
    if objective == DEFAULT_OBJECTIVE {
        (
            "seat_acc_rms_min_m_s2".into(),
            "seat_acc_rms_refined_m_s2".into(),
        )
    } else {
        (format!("{objective}_min"), format!("{objective}_refined"))
    }
}

/// The column of `position_mean.csv` holding the mean of `objective`; `seat_acc_rms_mean_m_s2` for
/// the default.
pub fn mean_column(objective: &str) -> String {
    if objective == DEFAULT_OBJECTIVE {
        "seat_acc_rms_mean_m_s2".into()
    } else {
        format!("{objective}_mean")
    }
}

/// Where each of `columns` sits in a row of `results.csv` (`None` for a column the study does not
/// write), so that many rows can be read by name without looking the names up each time.
pub fn column_indices(study: &Study, columns: &[String]) -> Vec<Option<usize>> {
    let all = results_columns(study);
    columns
        .iter()
        .map(|c| all.iter().position(|a| a == c))
        .collect()
}

/// The values at `indices` ([`column_indices`]) of the `results.csv` row of `outcome`, a ride of
/// case `flat` of `study` or of a variant of it; `None` for an empty cell or a failed ride.
pub fn row_values(
    study: &Study,
    flat: usize,
    outcome: &Result<Outcome, halfcar_core::Error>,
    indices: &[Option<usize>],
) -> Vec<Option<f64>> {
    if outcome.is_err() {
        return vec![None; indices.len()];
    }
    let row = result_row(study, flat, outcome);
    indices.iter().map(|i| row.get((*i)?)?.as_f64()).collect()
}
