//! Many cases at once: in parallel, results in input order whatever the thread count.

use rayon::prelude::*;

use crate::simulate::{simulate, Case, Outcome};
use crate::Error;

/// Simulates every case in parallel on the current rayon pool. Result `i` belongs to case `i`; each
/// case is computed by the same sequential code whichever thread takes it, so the numbers are
/// bit-identical for any thread count. A failing case fails alone.
pub fn run_all(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
    cases.par_iter().map(simulate).collect()
}

/// As [`run_all`], calling `progress(done)` from the worker threads after each case.
pub fn run_all_with_progress(
    cases: &[Case],
    progress: impl Fn(usize) + Sync,
) -> Vec<Result<Outcome, Error>> {
    let done = std::sync::atomic::AtomicUsize::new(0);
    cases
        .par_iter()
        .map(|case| {
            let outcome = simulate(case);
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(n);
            outcome
        })
        .collect()
}
