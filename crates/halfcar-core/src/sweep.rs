//! Many cases at once: in parallel, results in input order whatever the thread count.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::simulate::{simulate, Case, Outcome};
use crate::Error;

/// Simulates every case in parallel on the current rayon pool. Result `i` belongs to case `i`; each
/// case is computed by the same sequential code whichever thread takes it, so the numbers are
/// bit-identical for any thread count. A failing case fails alone.
pub fn run_all(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
    cases.par_iter().map(simulate).collect()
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
    cases
        .par_iter()
        .enumerate()
        .map(|(i, case)| {
            if control.is_cancelled() {
                return None;
            }
            let outcome = simulate(case);
            on_done(i, &outcome);
            control.done.fetch_add(1, Ordering::Relaxed);
            Some(outcome)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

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
