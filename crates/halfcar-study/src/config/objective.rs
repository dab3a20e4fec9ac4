//! `output.objective` checked on loading: it must name a `results.csv` column of the ride that a
//! study can rank battery positions by (see `crate::objective` for its use).

use crate::config::error::ConfigError;
use crate::config::node::Location;
use crate::config::Study;
use crate::table::columns::{present_columns, result_column, Presence};

/// The thesis' objective, and the default.
pub const DEFAULT_OBJECTIVE: &str = "seat_acc_rms_m_s2";

/// The columns `output.objective` may name in `study`: the ride metrics (lower better), the
/// ISO 2631-1 ones when any case computes them (`metrics.iso2631`), and of those only what a
/// spectral ride computes when any case is spectral.
pub fn objective_columns(study: &Study) -> Vec<&'static str> {
    present_columns(study.column_groups())
        .filter(|c| c.is_rankable() && (c.spectral || !study.has_spectral()))
        .map(|c| c.name)
        .collect()
}

/// Why `column` cannot be ranked by in `study`, if it cannot: `what` names the use
/// ("rank battery positions by", "minimise"), and the message lists what can be.
pub fn refusal(study: &Study, column: &str, what: &str) -> Option<String> {
    let allowed = objective_columns(study);
    if allowed.contains(&column) {
        return None;
    }
    let choices = allowed.join(", ");
    Some(match result_column(column) {
        Some(c) if c.is_rankable() && c.presence == Presence::Iso2631 && !study.has_comfort() => {
            format!("`{column}` is computed only with `metrics.iso2631: true`; add that to the configuration, or {what} one of {choices}")
        }
        Some(c) if c.presence == Presence::EndStops && !study.has_end_stops() => {
            format!("`{column}` is computed only for a suspension with a stop (`vehicle.front.suspension.bump_stop`, say); add one, or {what} one of {choices}")
        }
        Some(c) if c.presence == Presence::Control && !study.column_groups().control => {
            format!("`{column}` is computed only for a controlled suspension (`control.law: skyhook`, say); control one, or {what} one of {choices}")
        }
        Some(c) if c.presence == Presence::Actuators && !study.column_groups().actuators => {
            format!("`{column}` is computed only for an active suspension (`control.law: active_skyhook` or `lqr`); make one active, or {what} one of {choices}")
        }
        Some(c) if c.is_rankable() && !c.spectral => format!(
            "`{column}` needs a time history, which `solver.method: spectral` does not give; {what} one of {choices}, or ride the road with rk4, dopri5, tsit5 or vern6"
        ),
        _ => format!("`{column}` is not a column of the ride to {what}; use one of {choices}"),
    })
}

/// `output.objective` must name one of [`objective_columns`]; `at` locates the key.
pub(crate) fn check(study: &Study, at: Option<Location>) -> Result<(), ConfigError> {
    match refusal(study, &study.output.objective, "rank battery positions by") {
        None => Ok(()),
        Some(message) => Err(ConfigError::new("output.objective", at, message)),
    }
}
