//! The continuous optimum: the grid's best battery position refined by Brent's method (minimising
//! `output.objective`) on the
//! interval between its neighbours (their three simulated values seeding its first parabola),
//! each scenario in parallel.

use halfcar_core::brent::{minimize, minimize_bracketed, minimize_from_edge};
use halfcar_core::grid::argmin;
use halfcar_core::ode::Stop;
use halfcar_core::simulate::simulate_until;
use rayon::prelude::*;

use crate::config::Study;
use crate::keys::POSITION_KEY;
use crate::objective::objective_value;

/// Tolerance on the refined position, m: a millimetre is finer than a battery can be placed.
pub const POSITION_TOLERANCE_M: f64 = 1e-3;
/// The most simulations one refinement may spend.
pub const MAX_EVALUATIONS: usize = 40;

/// A refined optimum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refined {
    /// The refined best battery position, m.
    pub position_m: f64,
    /// Its objective (`output.objective`; the seat-acceleration RMS by default, m/s²).
    pub rms_m_s2: f64,
}

/// For every optimum line of `study` (the order of `optimum.csv`), the refined optimum, or `None`
/// where the position is not swept over at least two values, every case failed, or the search
/// found nothing better than the grid (the grid's best is then reported). The lines are refined
/// in parallel on `threads` worker threads (all cores for `None`), as the sweep itself was. Once
/// `stop` is requested every simulation ends at once and the lines not yet refined get `None`:
/// the caller, who asked for the stop, does not report them.
pub fn refine(
    study: &Study,
    rms: &[Option<f64>],
    threads: Option<usize>,
    stop: Stop<'_>,
) -> Vec<Option<Refined>> {
    match rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
    {
        Ok(pool) => pool.install(|| refine_lines(study, rms, stop)),
        // Without a pool of its own the refinement still runs, on the global one.
        Err(_) => refine_lines(study, rms, stop),
    }
}

fn refine_lines(study: &Study, rms: &[Option<f64>], stop: Stop<'_>) -> Vec<Option<Refined>> {
    let Some(position) = study.axis(POSITION_KEY) else {
        return Vec::new();
    };
    let lines = study.grid().lines_along(position);
    lines
        .par_iter()
        .map(|line| {
            let mut points: Vec<(f64, usize)> = line
                .iter()
                .map(|&flat| (study.battery_position_m(flat), flat))
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            if points.len() < 2 {
                return None;
            }
            let values: Vec<Option<f64>> = points.iter().map(|&(_, flat)| rms[flat]).collect();
            let (best, best_rms) = argmin(&values)?;
            let template = study.case(points[best].1);
            let rms_at = |x: f64| {
                let mut case = template.clone();
                case.vehicle.battery.position_m = x;
                let outcome = simulate_until(&case, stop, |_| {}).ok()?;
                objective_value(study, points[best].1, outcome)
            };
            let neighbour = |i: usize| Some((points[i].0, values[i]?));
            let at_best = (points[best].0, best_rms);
            let (before, after) = (
                best.checked_sub(1).and_then(neighbour),
                points.get(best + 1).and_then(|_| neighbour(best + 1)),
            );
            let (tol, budget) = (POSITION_TOLERANCE_M, MAX_EVALUATIONS);
            let found = match (before, after, best == 0 || best + 1 == points.len()) {
                // The grid's three points around its best seed Brent's first parabola.
                (Some(low), Some(high), _) => {
                    Some(minimize_bracketed(rms_at, low, at_best, high, tol, budget))
                }
                // At the end of the grid one evaluation tells whether the minimum is at the end.
                (Some(other), None, true) | (None, Some(other), true) => {
                    Some(minimize_from_edge(rms_at, at_best, other, tol, budget))
                }
                // Beside a failed case the search starts afresh.
                _ => minimize(
                    rms_at,
                    points[best.saturating_sub(1)].0,
                    points[(best + 1).min(points.len() - 1)].0,
                    tol,
                    budget,
                ),
            };
            Some(match found {
                Some(m) if m.value < best_rms => Refined {
                    position_m: m.x,
                    rms_m_s2: m.value,
                },
                _ => Refined {
                    position_m: points[best].0,
                    rms_m_s2: best_rms,
                },
            })
        })
        .collect()
}
