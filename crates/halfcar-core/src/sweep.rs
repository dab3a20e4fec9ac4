//! Many cases at once: in parallel, results in input order whatever the thread count.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::OnceLock;

use rayon::prelude::*;

use std::ops::Range;

use crate::lockstep::{can_run_together, simulate_lockstep, LANES, WIDE_LANES};
use crate::simulate::{simulate, Case, Outcome};
use crate::Error;

/// Simulates every case in parallel on the current rayon pool. Result `i` belongs to case `i`; each
/// case is computed by the same sequential code whichever thread takes it, so the numbers are
/// bit-identical for any thread count. A failing case fails alone.
pub fn run_all(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
    run_controlled(cases, &Control::new(), |_, _| {})
        .into_iter()
        .map(|r| r.expect("an uncancelled sweep runs every case"))
        .collect()
}

/// The sweep cut into units of work, in order: runs of [`WIDE_LANES`] or [`LANES`] neighbouring
/// cases that differ only in the battery's position go together ([`simulate_lockstep`]), every
/// other case alone. The cut depends on the cases only, and a group's outcomes are its cases' own,
/// so neither the grouping nor the thread count changes a number.
fn work_units(cases: &[Case]) -> Vec<Range<usize>> {
    let mut units = Vec::with_capacity(cases.len());
    let mut start = 0;
    while start < cases.len() {
        let mut end = start + 1;
        while end < cases.len()
            && end - start < WIDE_LANES
            && can_run_together(&cases[start], &cases[end])
        {
            end += 1;
        }
        let run = end - start;
        let group = if run == WIDE_LANES {
            WIDE_LANES
        } else if run >= LANES {
            LANES
        } else {
            units.extend((start..end).map(|i| i..i + 1));
            start = end;
            continue;
        };
        units.push(start..start + group);
        start += group;
    }
    units
}

/// Progress and cancellation shared between a running sweep and whoever watches it.
#[derive(Debug, Default)]
pub struct Control {
    done: AtomicUsize,
    cancelled: AtomicBool,
}

impl Control {
    /// A fresh control: nothing done, not cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// Cases finished so far.
    pub fn done(&self) -> usize {
        self.done.load(Ordering::Relaxed)
    }

    /// Asks the sweep to start no further case; cases already running finish.
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }

    /// Whether [`Control::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }
}

/// As [`run_all`], counting finished cases in `control` and starting no case once it is cancelled:
/// entry `i` is `None` for a case that never ran. `on_done(i, &result)` is called from the worker
/// as soon as case `i` finishes (to checkpoint it, say).
pub fn run_controlled(
    cases: &[Case],
    control: &Control,
    on_done: impl Fn(usize, &Result<Outcome, Error>) + Sync,
) -> Vec<Option<Result<Outcome, Error>>> {
    let slots: Vec<OnceLock<Result<Outcome, Error>>> =
        cases.iter().map(|_| OnceLock::new()).collect();
    for_each_controlled(cases, control, |i, outcome| {
        on_done(i, &outcome);
        // Each case finishes once, so its slot is always free.
        let _ = slots[i].set(outcome);
    });
    slots.into_iter().map(OnceLock::into_inner).collect()
}

/// As [`run_controlled`], handing each outcome to `on_done(i, result)` and keeping none: a caller
/// that streams the outcomes away holds no memory per case.
pub fn for_each_controlled(
    cases: &[Case],
    control: &Control,
    on_done: impl Fn(usize, Result<Outcome, Error>) + Sync,
) {
    work_units(cases).par_iter().for_each(|unit| {
        if control.is_cancelled() {
            return;
        }
        let outcomes = if unit.len() > 1 {
            simulate_lockstep(&cases[unit.clone()])
        } else {
            vec![simulate(&cases[unit.start])]
        };
        for (i, outcome) in unit.clone().zip(outcomes) {
            on_done(i, outcome);
        }
        control.done.fetch_add(unit.len(), Ordering::Relaxed);
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbours_that_differ_only_in_the_battery_are_grouped_by_eight_or_four() {
        let mut cases = vec![Case::default(); 25];
        for (i, c) in cases.iter_mut().enumerate() {
            c.vehicle.battery.position_m = 0.1 * i as f64;
            c.speed_kmh = if i < 11 { 60.0 } else { 90.0 };
        }
        cases[5].speed_kmh = 30.0;
        let units = work_units(&cases);
        assert_eq!(
            units,
            vec![
                0..4,
                4..5,
                5..6,
                6..10,
                10..11,
                11..19,
                19..23,
                23..24,
                24..25
            ]
        );
        let outcomes = run_all(&cases);
        for (case, outcome) in cases.iter().zip(&outcomes) {
            assert_eq!(outcome, &simulate(case));
        }
    }

    #[test]
    fn a_cancelled_sweep_runs_no_case_and_counts_none() {
        let cases = vec![Case::default(); 3];
        let control = Control::new();
        control.cancel();
        let out = run_controlled(&cases, &control, |_, _| {});
        assert!(out.iter().all(Option::is_none));
        assert_eq!(control.done(), 0);
    }
}
