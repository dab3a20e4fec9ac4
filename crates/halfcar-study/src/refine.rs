//! The continuous optimum: the grid's best battery position refined (minimising
//! `output.objective`) on the interval between its neighbours, their three simulated values
//! seeding the search. Every scenario's search advances in rounds of up to [`SEARCH_WIDTH`] trial
//! positions ([`BatchMinimum`]), all scenarios' rounds at once: their trials are packed into lane
//! groups of eight (else four), several scenarios to a group where their cases
//! [`can_share_a_group`] (the sinusoids of one speed), and the groups run across the threads.
//! Refining then costs about a tenth of the sweep, where one scenario to a group cost a quarter
//! and Brent's method, ten single simulations one after another per scenario, more.

use halfcar_core::batch_minimum::BatchMinimum;
use halfcar_core::grid::argmin;
use halfcar_core::lockstep::{can_share_a_group, simulate_lockstep_until, LANES, WIDE_LANES};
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
/// `stop` is requested every simulation ends at once and every line gets `None`: the caller, who
/// asked for the stop, does not report them.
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
    let mut searches: Vec<Option<LineSearch>> = lines
        .iter()
        .map(|line| start_search(study, rms, line))
        .collect();
    loop {
        // Every unfinished search's next round: (line, its trial positions).
        let rounds: Vec<(usize, Vec<f64>)> = searches
            .iter()
            .enumerate()
            .filter_map(|(i, s)| Some((i, s.as_ref()?.search.trials())))
            .filter(|(_, trials)| !trials.is_empty())
            .collect();
        if rounds.is_empty() || stop.requested() {
            break;
        }
        let trials: Vec<Trial> = rounds
            .iter()
            .flat_map(|(line, xs)| xs.iter().map(|&x| (*line, x)))
            .map(|(line, x)| {
                let search = searches[line].as_ref().expect("a search with trials");
                let mut case = search.template.clone();
                case.vehicle.battery.position_m = x;
                Trial { line, case }
            })
            .collect();
        let outcomes: Vec<Vec<(usize, Option<f64>)>> = packed_groups(&trials)
            .par_iter()
            .map(|group| {
                let cases: Vec<Case> = group
                    .lanes
                    .iter()
                    .map(|&k| trials[k].case.clone())
                    .collect();
                let outcomes = simulate_lockstep_until(&cases, stop);
                group
                    .lanes
                    .iter()
                    .zip(outcomes)
                    .take(group.trials)
                    .map(|(&k, outcome)| {
                        let best_flat = searches[trials[k].line].as_ref().map(|s| s.best_flat);
                        let value = best_flat
                            .zip(outcome.ok())
                            .and_then(|(flat, outcome)| objective_value(study, flat, outcome));
                        (k, value)
                    })
                    .collect()
            })
            .collect();
        // A trial that failed keeps `None`, which ends its search with the best point so far.
        let mut values: Vec<Option<f64>> = vec![None; trials.len()];
        for (k, value) in outcomes.into_iter().flatten() {
            values[k] = value;
        }
        let mut k = 0;
        for (line, xs) in &rounds {
            let search = searches[*line].as_mut().expect("a search with trials");
            search.search.record(xs, &values[k..k + xs.len()]);
            k += xs.len();
        }
    }
    if stop.requested() {
        return vec![None; lines.len()];
    }
    searches
        .into_iter()
        .map(|search| {
            let search = search?;
            let (grid_x, grid_value) = search.grid_best;
            Some(match search.search.best() {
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

/// One trial position of one line's search, as the case to simulate.
struct Trial {
    line: usize,
    case: Case,
}

/// A lane group of trials: the trials' indices, padded to a whole group with copies of the last
/// (which cost nothing more and whose outcomes are dropped), and how many are real.
struct PackedGroup {
    lanes: Vec<usize>,
    trials: usize,
}

/// The trials in lane groups: runs of trials that [`can_share_a_group`] (the order of the lines
/// keeps a scenario's trials, and scenarios of one speed and similar roads, together) cut into
/// groups of [`WIDE_LANES`], a shorter rest into one group of [`WIDE_LANES`] or [`LANES`], and a
/// lone trial alone.
fn packed_groups(trials: &[Trial]) -> Vec<PackedGroup> {
    let mut order: Vec<usize> = (0..trials.len()).collect();
    // Lanes of similar roads take similar steps, and a group steps until its slowest lane ends:
    // the shortest waves together, the longest together.
    order.sort_by(|&a, &b| {
        let key = |k: usize| {
            let case = &trials[k].case;
            (case.speed_kmh, wavelength_m(case), trials[k].line)
        };
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0)
            .then(ka.1.total_cmp(&kb.1))
            .then(ka.2.cmp(&kb.2))
    });
    let mut groups = Vec::new();
    let mut run: Vec<usize> = Vec::new();
    fn flush(run: &mut Vec<usize>, groups: &mut Vec<PackedGroup>) {
        for chunk in run.chunks(WIDE_LANES) {
            let lanes = match chunk.len() {
                1 => 1,
                n if n <= LANES => LANES,
                _ => WIDE_LANES,
            };
            groups.push(PackedGroup {
                lanes: (0..lanes).map(|i| chunk[i.min(chunk.len() - 1)]).collect(),
                trials: chunk.len(),
            });
        }
        run.clear();
    }
    for k in order {
        if let Some(&first) = run.first() {
            if !can_share_a_group(&trials[first].case, &trials[k].case) {
                flush(&mut run, &mut groups);
            }
        }
        run.push(k);
    }
    flush(&mut run, &mut groups);
    groups
}

/// A sinusoid's wavelength (the packing's proxy for a case's steps), zero for other roads.
fn wavelength_m(case: &Case) -> f64 {
    match &case.road {
        halfcar_core::road::Road::Sine(road) => road.wavelength_m,
        _ => 0.0,
    }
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
