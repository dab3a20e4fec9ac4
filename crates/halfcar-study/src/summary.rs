//! What a whole sweep adds up to, computed once per run from each case's objective
//! (`output.objective`; the seat-acceleration RMS by default):
//! the refined optimum of every scenario, `optimum.csv` and `position_mean.csv`.

use halfcar_core::ode::Stop;

use crate::config::Study;
use crate::objective::optimum_value_columns;
use crate::refine::{refine, Refined};
use crate::table::{optimum, position_mean, Table};

/// The reductions of a run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    /// The refined optimum of each optimum line (when `output.refine_optimum` and the position is
    /// swept).
    pub refined: Option<Vec<Option<Refined>>>,
    /// `optimum.csv`, when the battery position is swept.
    pub optimum: Option<Table>,
    /// `position_mean.csv`, when the battery position and the speed are swept.
    pub position_mean: Option<Table>,
    /// The column ranked (`output.objective`).
    pub objective: String,
}

/// One best battery position of [`Summary::best_positions`].
#[derive(Clone, Debug, PartialEq)]
pub struct BestPosition {
    /// The scenario: `key = value` for each other swept key.
    pub scenario: Vec<(String, String)>,
    /// The best position, m: refined when the refinement ran, else the grid's.
    pub position_m: f64,
    /// Its objective (the seat-acceleration RMS by default, m/s²).
    pub rms_m_s2: f64,
}

impl Summary {
    /// Reduces `rms` (one value per case of `study`, `None` where the case failed); the refinement
    /// runs on `threads` workers (all cores for `None`) and ends early once `stop` is requested
    /// (the summary is then incomplete: the caller that asked for the stop discards it).
    pub fn of(
        study: &Study,
        rms: &[Option<f64>],
        threads: Option<usize>,
        stop: Stop<'_>,
    ) -> Summary {
        let refined = study
            .output
            .refine_optimum
            .then(|| refine(study, rms, threads, stop));
        Summary {
            optimum: optimum(study, rms, refined.as_deref()),
            position_mean: position_mean(study, rms),
            refined,
            objective: study.output.objective.clone(),
        }
    }

    /// The best battery position of every scenario of `optimum.csv` that has one.
    pub fn best_positions(&self) -> Vec<BestPosition> {
        let Some(table) = &self.optimum else {
            return Vec::new();
        };
        let at = |name: &str| table.columns.iter().position(|c| c == name);
        let (at_min, at_refined) = optimum_value_columns(&self.objective);
        let (Some(grid), Some(grid_rms)) = (at("battery_opt_m"), at(&at_min)) else {
            return Vec::new();
        };
        let refined = at("battery_opt_refined_m").zip(at(&at_refined));
        table
            .rows
            .iter()
            .filter_map(|row| {
                let (position, rms) = refined
                    .and_then(|(p, r)| Some((row[p].as_f64()?, row[r].as_f64()?)))
                    .or_else(|| Some((row[grid].as_f64()?, row[grid_rms].as_f64()?)))?;
                let scenario = table.columns[..grid]
                    .iter()
                    .zip(row)
                    .map(|(c, v)| (c.clone(), v.to_text()))
                    .collect();
                Some(BestPosition {
                    scenario,
                    position_m: position,
                    rms_m_s2: rms,
                })
            })
            .collect()
    }
}
