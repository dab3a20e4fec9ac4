//! `output.objective` checked on loading: it must name a `results.csv` column of the ride that a
//! study can rank battery positions by (see `crate::objective` for its use).

use crate::config::error::ConfigError;
use crate::config::node::Location;
use crate::config::Study;
use crate::table::{COMFORT_COLUMNS, METRIC_COLUMNS};

/// The thesis' objective, and the default.
pub const DEFAULT_OBJECTIVE: &str = "seat_acc_rms_m_s2";

/// How many of `results.csv`'s metric columns are values of the ride, lower better (the case's
/// geometry and the solver's counts after them are not).
const RIDE_METRICS: usize = 11;

/// The columns `output.objective` may name in `study`: the ride metrics, and the ISO 2631-1 ones
/// when any case computes them (`metrics.iso2631`).
pub fn objective_columns(study: &Study) -> Vec<&'static str> {
    let mut columns: Vec<&'static str> = METRIC_COLUMNS[..RIDE_METRICS].to_vec();
    if study.has_comfort() {
        // All but the comfort label, which is words.
        columns.extend(&COMFORT_COLUMNS[..COMFORT_COLUMNS.len() - 1]);
    }
    columns
}

/// `output.objective` must name one of [`objective_columns`]; `at` locates the key.
pub(crate) fn check(study: &Study, at: Option<Location>) -> Result<(), ConfigError> {
    let objective = study.output.objective.as_str();
    let allowed = objective_columns(study);
    if allowed.contains(&objective) {
        return Ok(());
    }
    let message = if COMFORT_COLUMNS.contains(&objective) {
        format!(
            "`{objective}` is computed only with `metrics.iso2631: true`; set it, or rank by one of {}",
            allowed.join(", ")
        )
    } else {
        format!(
            "`{objective}` is not a column of the ride to rank battery positions by; use one of {}",
            allowed.join(", ")
        )
    };
    Err(ConfigError::new("output.objective", at, message))
}
