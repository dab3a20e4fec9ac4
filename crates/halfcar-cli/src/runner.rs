//! Running a study: every case not yet done, in parallel on a pool of the requested size, watched
//! for progress and interruption, its rows streamed to disk and checkpointed as it goes; then the
//! output files.

use std::collections::BTreeMap;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use halfcar_core::sweep::{for_each_controlled, Control};
use halfcar_core::{simulate_with_history, Error as CoreError, History};

use crate::config::Study;
use crate::partial::{self, Partial};
use crate::table::{self, Cell, Table};
use crate::write;

/// A case that failed numerically.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// Its index in sweep order.
    pub case: usize,
    /// Its status (`diverged`, `max_steps`, ...).
    pub status: String,
    /// The reason, in words.
    pub reason: String,
}

/// What a run produced. Its rows are on disk, in the partial files of the output directory.
#[derive(Debug)]
pub struct Report {
    /// The last checkpoint: how many cases (the first ones) have rows, and where.
    pub checkpoint: Partial,
    /// Failed cases, by case index.
    pub failures: Vec<Failure>,
    /// The time history, for a single case that asked for it.
    pub history: Option<History>,
    /// Wall time of this run's simulations.
    pub wall_time: Duration,
    /// Worker threads used.
    pub threads: usize,
    /// Cases taken over from a partial run.
    pub resumed: usize,
}

impl Report {
    /// How many cases failed numerically.
    pub fn failed(&self) -> usize {
        self.failures.len()
    }

    /// How many cases have rows.
    pub fn done(&self) -> usize {
        self.checkpoint.done
    }

    /// Whether every case of `study` has a row.
    pub fn is_complete(&self, study: &Study) -> bool {
        self.done() == study.case_count()
    }
}

/// How a run is watched and where it keeps its rows.
pub struct Watch<'a> {
    /// Called with (done, total) while cases run.
    pub progress: &'a mut dyn FnMut(usize, usize),
    /// Where the rows stream to ([`partial::RESULTS`]) and the checkpoints go.
    pub dir: PathBuf,
    /// How often a checkpoint vouches for the rows written so far.
    pub checkpoint_every: Duration,
}

const POLL: Duration = Duration::from_millis(20);

fn failure(case: usize, error: &CoreError) -> Failure {
    Failure {
        case,
        status: error.status().to_owned(),
        reason: error.to_string(),
    }
}

/// A finished case: its row, and its failure if it failed.
type Finished = (usize, Vec<Cell>, Option<Failure>);

/// Runs every case of `study` after the `previous.done` already run, on `threads` workers (all
/// cores when `None`), streaming each row to `watch.dir` in case order and keeping none in memory.
/// Cancelling `control` starts no further case; the report then vouches for the cases finished so
/// far, always the first ones.
pub fn run(
    study: &Study,
    threads: Option<usize>,
    control: &Control,
    previous: Partial,
    watch: Watch<'_>,
) -> io::Result<Report> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(io::Error::other)?;
    let start = Instant::now();
    let total = study.case_count();
    let resumed = previous.done;
    let mut failures = previous.failures.clone();
    let mut stream = partial::Stream::open(&watch.dir, study, &previous)?;
    let mut history = None;
    if total == 1 && study.output.time_history && resumed == 0 {
        let outcome = match simulate_with_history(study.first_case()) {
            Ok((o, h)) => {
                history = Some(h);
                Ok(o)
            }
            Err(e) => Err(e),
        };
        if let Err(e) = &outcome {
            failures.push(failure(0, e));
        }
        stream.push(0, &table::result_row(study, 0, &outcome))?;
    } else {
        stream_cases(study, &pool, control, &mut stream, &mut failures, watch)?;
    }
    failures.sort_by_key(|f| f.case);
    let checkpoint = stream.checkpoint(&failures)?;
    Ok(Report {
        checkpoint,
        failures,
        history,
        wall_time: start.elapsed(),
        threads: pool.current_num_threads(),
        resumed,
    })
}

/// The sweep proper: workers turn outcomes into rows; this thread writes them in case order,
/// reports progress and checkpoints. A write error stops the sweep and is returned.
fn stream_cases(
    study: &Study,
    pool: &rayon::ThreadPool,
    control: &Control,
    stream: &mut partial::Stream,
    failures: &mut Vec<Failure>,
    watch: Watch<'_>,
) -> io::Result<()> {
    let total = study.case_count();
    let from = stream.done();
    let remaining = study.cases(from..total);
    let finished: Mutex<Vec<Finished>> = Mutex::new(Vec::new());
    // Rows finished ahead of an earlier case still running: units start in order, so this holds
    // at most what the other workers finish meanwhile, whatever the number of cases.
    let mut waiting: BTreeMap<usize, Vec<Cell>> = BTreeMap::new();
    let mut written = Ok(());
    let mut last_checkpoint = Instant::now();
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| {
            pool.install(|| {
                for_each_controlled(&remaining, control, |k, outcome| {
                    let case = from + k;
                    let row = table::result_row(study, case, &outcome);
                    let failed = outcome.as_ref().err().map(|e| failure(case, e));
                    if let Ok(mut list) = finished.lock() {
                        list.push((case, row, failed));
                    }
                })
            })
        });
        loop {
            let done = worker.is_finished();
            (watch.progress)(from + control.done(), total);
            let drained: Vec<Finished> = finished
                .lock()
                .map(|mut l| std::mem::take(&mut *l))
                .unwrap_or_default();
            for (case, row, failed) in drained {
                failures.extend(failed);
                waiting.insert(case, row);
            }
            while let Some(row) = waiting.remove(&stream.done()) {
                if written.is_ok() {
                    written = stream.push(stream.done(), &row);
                }
                if written.is_err() {
                    // Nothing more can be kept: stop starting cases.
                    control.cancel();
                    break;
                }
            }
            if written.is_ok() && !done && last_checkpoint.elapsed() >= watch.checkpoint_every {
                failures.sort_by_key(|f| f.case);
                // A failed checkpoint keeps the previous one valid; the final one reports.
                let _ = stream.checkpoint(failures);
                last_checkpoint = Instant::now();
            }
            if done {
                break;
            }
            std::thread::sleep(POLL);
        }
        let _ = worker.join();
    });
    written
}

/// The files a complete run wrote, and each case's seat-acceleration RMS (`None`: failed).
pub struct Outputs {
    /// The files, in the order written.
    pub files: Vec<PathBuf>,
    /// One per case, in sweep order.
    pub rms: Vec<Option<f64>>,
}

/// Writes every output of a complete `report` into `dir`, each file atomically: `results.csv` from
/// the streamed rows, then the summaries, figures and `run.json`.
pub fn write_outputs(dir: &Path, study: &Study, report: &Report) -> io::Result<Outputs> {
    let rms = partial::write_results(dir, study, &report.checkpoint)?;
    let mut files = vec![dir.join("results.csv")];
    let mut csv = |name: &str, table: &Table| -> io::Result<()> {
        let path = dir.join(name);
        write::csv(&path, table)?;
        files.push(path);
        Ok(())
    };
    let refined = study
        .output
        .refine_optimum
        .then(|| crate::refine::refine(study, &rms, Some(report.threads)));
    if let Some(t) = table::optimum(study, &rms, refined.as_deref()) {
        csv("optimum.csv", &t)?;
    }
    if let Some(t) = table::position_mean(study, &rms) {
        csv("position_mean.csv", &t)?;
    }
    if let Some(h) = &report.history {
        csv("history.csv", &table::history(h))?;
    }
    if study.output.figures {
        files.extend(crate::figures::draw(
            dir,
            study,
            &rms,
            report.history.as_ref(),
        )?);
    }
    let path = dir.join("run.json");
    write::json(&path, &crate::run_json::describe(study, report))?;
    files.push(path);
    Ok(Outputs { files, rms })
}
