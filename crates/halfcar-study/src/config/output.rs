//! The `output:` group: where and what a run writes.

use std::path::PathBuf;

use serde::Deserialize;

use crate::config::objective;

/// Where and what to write (`output:`); not sweepable.
#[derive(Clone, Debug, PartialEq, Deserialize, serde::Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Output {
    /// Output directory; the command line's `--out` overrides it.
    pub dir: PathBuf,
    /// Also write the time history: `history.csv` (and `history.svg`) for a single case,
    /// `history/case-0001.csv`, … with `history/index.csv` for a sweep.
    pub time_history: bool,
    /// The least time between two rows of a history (s); 0 keeps every output point.
    pub history_every_s: f64,
    /// Draw the study's figures as SVG next to the CSV files.
    pub figures: bool,
    /// Refine each optimum between the grid's neighbours by Brent's method (a few more
    /// simulations per scenario) and report it in `optimum.csv`.
    pub refine_optimum: bool,
    /// The `results.csv` column the optima, the refinement, the position means and the figures
    /// minimise.
    pub objective: String,
}

impl Default for Output {
    fn default() -> Self {
        Self {
            dir: PathBuf::from("out"),
            time_history: false,
            history_every_s: 0.0,
            figures: true,
            refine_optimum: true,
            objective: objective::DEFAULT_OBJECTIVE.to_owned(),
        }
    }
}
