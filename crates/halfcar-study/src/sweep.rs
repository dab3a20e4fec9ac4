//! The one watched sweep both front ends run: the cases of a study on a pool of worker threads,
//! each case's `results.csv` row handed on in case order, the caller's poll called on its own
//! thread in between (progress, checkpoints, signal checks), and cancellation honoured between
//! units of work.

use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use halfcar_core::fatigue::FatigueSpectrum;
use halfcar_core::ode::Stop;
use halfcar_core::simulate::{simulate_until, Sample};
use halfcar_core::sweep::{for_each_controlled, Control};
use halfcar_core::Status;

use crate::config::Study;
use crate::failure::CaseFailure;
use crate::table::{result_row, Cell};

/// How often the calling thread looks at the sweep: progress, rows to hand on, the caller's poll.
pub const POLL: Duration = Duration::from_millis(10);

/// A finished case: its index in sweep order, its `results.csv` row, and its failure if it failed.
#[derive(Clone, Debug, PartialEq)]
pub struct Finished {
    /// Its index in sweep order.
    pub case: usize,
    /// Its row of `results.csv`.
    pub row: Vec<Cell>,
    /// Why it failed, if it did.
    pub failure: Option<CaseFailure>,
    /// The battery's fatigue spectra, when the study asks for them (`metrics.battery_fds`).
    pub fatigue: Option<Arc<FatigueSpectrum>>,
}

/// The worker threads could not be started.
#[derive(Debug, thiserror::Error)]
#[error("cannot start {threads} worker threads: {reason}")]
pub struct NoWorkers {
    /// The threads asked for (0: one per core).
    pub threads: usize,
    /// What the system said.
    pub reason: String,
}

impl From<NoWorkers> for std::io::Error {
    fn from(e: NoWorkers) -> Self {
        std::io::Error::other(e)
    }
}

/// What watches a sweep, on the thread that called [`sweep`].
pub struct Watch<'a, E> {
    /// Called about every [`POLL`] with (cases done, cases of the range), and once more at the
    /// end; an error cancels the sweep and is returned once the running units have finished.
    pub poll: &'a mut dyn FnMut(usize, usize) -> Result<(), E>,
    /// Called with every finished case, in case order; an error stops the sweep likewise.
    pub sink: &'a mut dyn FnMut(Finished) -> Result<(), E>,
}

/// How a sweep ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Swept {
    /// How many cases of the range were handed to the sink: always the first ones.
    pub done: usize,
    /// Worker threads used.
    pub threads: usize,
}

/// The most worker threads a pool may have: far beyond any machine's cores, and few enough to
/// start in milliseconds (a million would take minutes before the first case).
pub const MAX_THREADS: usize = 1024;

/// A pool of `threads` workers (one per core for `None`), at most [`MAX_THREADS`].
pub fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, NoWorkers> {
    let threads = threads.unwrap_or(0);
    if threads > MAX_THREADS {
        return Err(NoWorkers {
            threads,
            reason: format!(
                "give a number of threads from 1 to {MAX_THREADS} (more than the machine's cores only takes time to start)"
            ),
        });
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| NoWorkers {
            threads,
            reason: e.to_string(),
        })
}

/// Runs cases `range` of `study` on `threads` workers. Each case's row reaches `watch.sink` in case
/// order as soon as every earlier case has finished; cancelling `control` (or an error from the
/// watch) starts no further unit and stops the running ones within milliseconds, and the cases
/// handed on are then the first ones of the range, each ridden to the end of its road.
/// Rows finished ahead of an earlier case still running wait in memory: units start in order, so
/// they are at most what the other workers finish meanwhile, whatever the number of cases.
pub fn sweep<E>(
    study: &Study,
    range: Range<usize>,
    threads: Option<usize>,
    control: &Control,
    watch: Watch<'_, E>,
) -> Result<Swept, E>
where
    E: From<NoWorkers>,
{
    let pool = pool(threads)?;
    let threads = pool.current_num_threads();
    let from = range.start;
    let total = range.len();
    let cases = study.cases(range);
    let finished: Mutex<Vec<Finished>> = Mutex::new(Vec::new());
    let mut waiting: BTreeMap<usize, Finished> = BTreeMap::new();
    let mut handed = 0;
    let mut outcome = Ok(());
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| {
            pool.install(|| {
                for_each_controlled(&cases, control, |k, result| {
                    // A case stopped mid-road has no row: the sweep ends before it.
                    if matches!(&result, Err(e) if e.status() == Status::Stopped) {
                        return;
                    }
                    let case = from + k;
                    let done = Finished {
                        case,
                        row: result_row(study, case, &result),
                        failure: result.as_ref().err().map(|e| CaseFailure::new(case, e)),
                        fatigue: result.ok().and_then(|o| o.fatigue),
                    };
                    if let Ok(mut list) = finished.lock() {
                        list.push(done);
                    }
                })
            })
        });
        loop {
            let ended = worker.is_finished();
            let drained = finished
                .lock()
                .map(|mut list| std::mem::take(&mut *list))
                .unwrap_or_default();
            waiting.extend(drained.into_iter().map(|f| (f.case, f)));
            while outcome.is_ok() {
                let Some(next) = waiting.remove(&(from + handed)) else {
                    break;
                };
                outcome = (watch.sink)(next);
                handed += 1;
            }
            if outcome.is_ok() {
                outcome = (watch.poll)(handed, total);
            }
            if outcome.is_err() {
                control.cancel();
            }
            if ended {
                break;
            }
            std::thread::sleep(POLL);
        }
        // The worker has finished: joining only collects it.
        let _ = worker.join();
    });
    outcome.map(|()| Swept {
        done: handed,
        threads,
    })
}

/// Case `flat` of a study, with `observe` called at every output point (to stream its time
/// history, say): its row, or `None` when `stop` ended it. Lanes and single runs are
/// bit-identical, so the row is the one the sweep gave.
pub fn observed(
    study: &Study,
    flat: usize,
    stop: Stop<'_>,
    observe: impl FnMut(&Sample),
) -> Option<Finished> {
    let built;
    let case = if flat == 0 {
        study.first_case()
    } else {
        built = study.case(flat);
        &built
    };
    let result = simulate_until(case, stop, observe);
    if matches!(&result, Err(e) if e.status() == Status::Stopped) {
        return None;
    }
    Some(Finished {
        case: flat,
        row: result_row(study, flat, &result),
        failure: result.as_ref().err().map(|e| CaseFailure::new(flat, e)),
        fatigue: result.ok().and_then(|o| o.fatigue),
    })
}

/// Runs `work` on a thread of its own while the calling thread calls `poll` every [`POLL`] (to
/// look for Ctrl-C, say); a poll error asks `work` to stop through the [`Stop`] it is handed and
/// is returned once `work` has ended. For a single long case or a refinement, what [`sweep`] is
/// for many cases.
pub fn watched<T: Send, E>(
    work: impl FnOnce(Stop<'_>) -> T + Send,
    poll: &mut dyn FnMut() -> Result<(), E>,
) -> Result<T, E> {
    let stop = std::sync::atomic::AtomicBool::new(false);
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| work(Stop::on(&stop)));
        let mut outcome = Ok(());
        while !worker.is_finished() {
            if outcome.is_ok() {
                outcome = poll();
                if outcome.is_err() {
                    stop.store(true, std::sync::atomic::Ordering::Relaxed);
                }
            }
            std::thread::sleep(POLL);
        }
        let result = worker
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        outcome.map(|()| result)
    })
}
