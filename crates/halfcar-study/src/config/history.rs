//! How large a study's time histories may grow (`output.time_history`,
//! `output.history_every_s`), checked before anything runs.

use halfcar_core::{Case, Method};
use rayon::prelude::*;

use crate::config::error::ConfigError;
use crate::config::node::Location;
use crate::config::Study;

/// The most rows a single case's time history may hold (26 numbers each: about 830 MB at full
/// precision), in the command line's `history.csv` and in Python's `simulate` alike; twice the
/// default step budget.
pub const MAX_HISTORY_ROWS: usize = 4_000_000;

/// The most rows all the histories of a sweep may hold together (about 4 GB as written).
pub const MAX_SWEEP_HISTORY_ROWS: usize = 16_000_000;

/// The rows a history of `case` can reach: RK4's grid (plus a point per breakpoint), or
/// an adaptive method's step budget; the spectral method has none.
pub fn history_rows_bound(case: &Case) -> f64 {
    match case.solver.method {
        Method::Spectral => 0.0,
        Method::Rk4 => {
            let duration = case.road.length_m() / case.speed_m_s();
            duration / case.solver.step_s + 2.0 + case.road_signal().breakpoints().len() as f64
        }
        Method::Dopri5 | Method::Tsit5 | Method::Vern6 => case.solver.max_steps as f64 + 1.0,
    }
}

/// The rows of `case`'s history kept a row at most every `every_s` (0: every output point): the
/// thinned grid plus the last point, never more than the unthinned bound.
pub fn thinned_rows_bound(case: &Case, every_s: f64) -> f64 {
    let bound = history_rows_bound(case);
    if every_s > 0.0 {
        let duration = case.road.length_m() / case.speed_m_s();
        bound.min((duration / every_s).floor() + 2.0)
    } else {
        bound
    }
}

/// `output.history_every_s` must be a time, and `output.time_history` is refused up front where
/// a history could outgrow [`MAX_HISTORY_ROWS`], or a sweep's [`MAX_SWEEP_HISTORY_ROWS`]:
/// the error says which `history_every_s` would fit. `at` locates the two keys.
pub(crate) fn check(study: &Study, at: [Option<Location>; 2]) -> Result<(), ConfigError> {
    let [time_history_at, every_at] = at;
    let every_s = study.output.history_every_s;
    if every_s.is_nan() || every_s < 0.0 {
        return Err(ConfigError::new(
            "output.history_every_s",
            every_at,
            format!("must be a time of 0 s or more (0 keeps every output point), not {every_s}"),
        ));
    }
    if !study.output.time_history {
        return Ok(());
    }
    let cases = study.case_count();
    let bounds: Vec<(f64, f64, bool)> = (0..cases)
        .into_par_iter()
        .map(|flat| {
            let case = study.case(flat);
            let duration = case.road.length_m() / case.speed_m_s();
            let spectral = case.solver.method == Method::Spectral;
            (thinned_rows_bound(&case, every_s), duration, spectral)
        })
        .collect();
    if bounds.iter().any(|&(_, _, spectral)| spectral) {
        return Err(ConfigError::new(
            "output.time_history",
            time_history_at,
            "the spectral method computes the RMS metrics from the road's spectrum and has no time history; use solver.method: rk4, dopri5, tsit5 or vern6 for one, or set output.time_history: false",
        ));
    }
    let (worst_case, worst) = bounds
        .iter()
        .enumerate()
        .map(|(i, &(rows, _, _))| (i, rows))
        .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    let key = if every_s > 0.0 {
        every_at
    } else {
        time_history_at
    };
    let key_name = if every_s > 0.0 {
        "output.history_every_s"
    } else {
        "output.time_history"
    };
    if worst > MAX_HISTORY_ROWS as f64 {
        let duration = bounds[worst_case].1;
        let which = if cases == 1 {
            "this case's".to_string()
        } else {
            format!("case {}'s", worst_case + 1)
        };
        return Err(ConfigError::new(
            key_name,
            key,
            format!(
                "{which} history could reach {worst:.3e} rows, more than the {MAX_HISTORY_ROWS} a history may hold; set output.history_every_s to {} s or more, shorten the road (`road.length_m`), coarsen `solver.step_s` (RK4) or lower `solver.max_steps` (Dormand–Prince)",
                fitting_interval(duration, MAX_HISTORY_ROWS)
            ),
        ));
    }
    let total: f64 = bounds.iter().map(|&(rows, _, _)| rows).sum();
    if cases > 1 && total > MAX_SWEEP_HISTORY_ROWS as f64 {
        let duration: f64 = bounds.iter().map(|&(_, d, _)| d).sum();
        return Err(ConfigError::new(
            key_name,
            key,
            format!(
                "the {cases} histories of this sweep could reach {total:.3e} rows together, more than the {MAX_SWEEP_HISTORY_ROWS} a sweep's histories may hold; set output.history_every_s to {} s or more, or sweep fewer cases",
                fitting_interval(duration, MAX_SWEEP_HISTORY_ROWS - 2 * cases)
            ),
        ));
    }
    Ok(())
}

/// A round interval (1, 2 or 5 times a power of ten, in seconds) that spreads rides lasting
/// `duration_s` in all over at most `rows` rows.
fn fitting_interval(duration_s: f64, rows: usize) -> f64 {
    let least = duration_s / rows.max(1) as f64;
    let decade = least.log10().floor() as i32;
    // Built from its decimal digits, so that it prints as written (0.01, not 0.010000000000000002).
    let round = |mantissa: u32, exponent: i32| -> f64 {
        format!("{mantissa}e{exponent}")
            .parse()
            .unwrap_or(f64::INFINITY)
    };
    [1, 2, 5]
        .iter()
        .map(|&m| round(m, decade))
        .find(|&step| step >= least)
        .unwrap_or_else(|| round(1, decade + 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fitting_interval_is_round_and_fits() {
        assert_eq!(fitting_interval(10.0, 1000), 0.01);
        assert_eq!(fitting_interval(10.0, 999), 0.02);
        assert_eq!(fitting_interval(36.0, 10_000), 0.005);
        for (d, rows) in [(1234.5, 777), (0.3, 4_000_000), (5.0e4, 16_000_000)] {
            let step = fitting_interval(d, rows);
            assert!(d / step <= rows as f64, "{d} s over {rows} rows: {step}");
            assert!(
                d / step > rows as f64 / 5.0,
                "{d} s over {rows} rows: {step} is coarser than needed"
            );
        }
    }
}
