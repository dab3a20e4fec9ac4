//! The continuous optimum: the grid's best battery position refined (minimising
//! `output.objective`) on the interval between its neighbours, their three simulated values
//! seeding the search. Each scenario's search advances in rounds of [`SEARCH_WIDTH`] trial
//! positions ([`BatchMinimum`]), a round's trials riding together in one lane group, and the
//! scenarios' searches run across the threads, each starting its next round as soon as its last
//! one ends: refining costs one or two lane groups per scenario where Brent's method took about
//! ten single simulations one after another.

use halfcar_core::batch_minimum::{minimize_in_batches, BatchMinimum};
use halfcar_core::grid::argmin;
use halfcar_core::lanes::lockstep::{simulate_lockstep_until, LANES};
use halfcar_core::ode::Stop;
use halfcar_core::Case;
use rayon::prelude::*;

use crate::config::Study;
use crate::keys::POSITION_KEY;
use crate::objective::objective_value;

/// Tolerance on the refined position, m: a millimetre is finer than a battery can be placed.
pub const POSITION_TOLERANCE_M: f64 = 1e-3;
/// The most simulations one refinement may spend.
pub const MAX_EVALUATIONS: usize = 40;
/// Trial positions per scenario and round: one lane group's worth.
pub const SEARCH_WIDTH: usize = LANES;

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

/// One scenario's search: the case it varies, the flat index of its grid best, and the search.
struct LineSearch {
    template: Case,
    best_flat: usize,
    grid_best: (f64, f64),
    search: BatchMinimum,
}

fn refine_lines(study: &Study, rms: &[Option<f64>], stop: Stop<'_>) -> Vec<Option<Refined>> {
    let Some(position) = study.axis(POSITION_KEY) else {
        return Vec::new();
    };
    let lines = study.grid().lines_along(position);
    lines
        .par_iter()
        // Each line a task of its own, so that a thread that runs out takes single lines from the
        // other: one line can cost a hundred times another (the λ = 0.2 m sinusoids' two rounds
        // against one trial at the end of a long wave's grid).
        .with_max_len(1)
        .map(|line| {
            let LineSearch {
                template,
                best_flat,
                grid_best,
                search,
            } = start_search(study, rms, line)?;
            let found = minimize_in_batches(search, |trials| {
                // A short round is padded to a whole lane group with copies of its last trial,
                // which cost nothing more and whose outcomes are dropped.
                let lanes = if trials.len() > 1 {
                    trials.len().max(LANES)
                } else {
                    1
                };
                let cases: Vec<Case> = (0..lanes)
                    .map(|k| {
                        let mut case = template.clone();
                        case.vehicle.battery.position_m = trials[k.min(trials.len() - 1)];
                        case
                    })
                    .collect();
                simulate_lockstep_until(&cases, stop)
                    .into_iter()
                    .take(trials.len())
                    .map(|outcome| objective_value(study, best_flat, outcome.ok()?))
                    .collect()
            });
            if stop.requested() {
                return None;
            }
            let (grid_x, grid_value) = grid_best;
            Some(match found {
                Some(m) if m.value < grid_value => Refined {
                    position_m: m.x,
                    rms_m_s2: m.value,
                },
                _ => Refined {
                    position_m: grid_x,
                    rms_m_s2: grid_value,
                },
            })
        })
        .collect()
}

/// The search along one line of the grid: on the interval between the grid's best and its
/// neighbours, from the three simulated values (those that did not fail), or `None` where the line
/// has fewer than two positions or no case that rode.
fn start_search(study: &Study, rms: &[Option<f64>], line: &[usize]) -> Option<LineSearch> {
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
    let (low, high) = (best.saturating_sub(1), (best + 1).min(points.len() - 1));
    let known: Vec<(f64, f64)> = (low..=high)
        .filter_map(|i| Some((points[i].0, values[i]?)))
        .collect();
    Some(LineSearch {
        template: study.case(points[best].1),
        best_flat: points[best].1,
        grid_best: (points[best].0, best_rms),
        search: BatchMinimum::new(
            points[low].0,
            points[high].0,
            &known,
            POSITION_TOLERANCE_M,
            SEARCH_WIDTH,
            MAX_EVALUATIONS,
        ),
    })
}
