//! Running a study: every case not yet done, in parallel on a pool of the requested size, watched
//! for progress and interruption, checkpointed as it goes; then the output files.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use halfcar_core::sweep::{for_each_controlled, Control};
use halfcar_core::{simulate_with_history, Error as CoreError, History, Outcome};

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

/// What a run produced.
#[derive(Debug)]
pub struct Report {
    /// The `results.csv` row of each case that finished, by case index.
    pub rows: BTreeMap<usize, Vec<Cell>>,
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

    /// Whether every case of `study` has a row.
    pub fn is_complete(&self, study: &Study) -> bool {
        self.rows.len() == study.cases.len()
    }

    /// Each case's seat-acceleration RMS, `None` for a failed or missing one.
    pub fn rms(&self, study: &Study) -> Vec<Option<f64>> {
        let columns = table::results_columns(study);
        let at = columns
            .iter()
            .position(|c| c == "seat_acc_rms_m_s2")
            .unwrap_or(0);
        let status = columns.iter().position(|c| c == "status").unwrap_or(0);
        (0..study.cases.len())
            .map(|i| {
                let row = self.rows.get(&i)?;
                if row[status].to_text() != "ok" {
                    return None;
                }
                match &row[at] {
                    Cell::Number(x) => Some(*x),
                    other => other.to_text().parse().ok(),
                }
            })
            .collect()
    }

    /// `results.csv` of a complete run.
    pub fn results(&self, study: &Study) -> Table {
        Table {
            columns: table::results_columns(study),
            rows: self.rows.values().cloned().collect(),
        }
    }
}

/// How a run is watched: how often, by whom, and where it keeps its checkpoints.
pub struct Watch<'a> {
    /// Called with (done, total) while cases run.
    pub progress: &'a mut dyn FnMut(usize, usize),
    /// Where to checkpoint the finished rows every `checkpoint_every` (none: never).
    pub checkpoint_dir: Option<PathBuf>,
    /// The checkpoint interval.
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

/// Runs every case of `study` that `previous` does not already hold, on `threads` workers (all
/// cores when `None`). Cancelling `control` starts no further case; the report then holds the rows
/// finished so far.
pub fn run(
    study: &Study,
    threads: Option<usize>,
    control: &Control,
    previous: Partial,
    watch: Watch<'_>,
) -> Result<Report, rayon::ThreadPoolBuildError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()?;
    let start = Instant::now();
    let total = study.cases.len();
    let resumed = previous.rows.len();
    let mut rows = previous.rows;
    let mut failures = previous.failures;
    if total == 1 && study.output.time_history && rows.is_empty() {
        let outcome = simulate_with_history(&study.cases[0]);
        let (outcome, history) = match outcome {
            Ok((o, h)) => (Ok(o), Some(h)),
            Err(e) => (Err(e), None),
        };
        if let Err(e) = &outcome {
            failures.push(failure(0, e));
        }
        rows.insert(0, table::result_row(study, 0, &outcome));
        return Ok(Report {
            rows,
            failures,
            history,
            wall_time: start.elapsed(),
            threads: pool.current_num_threads(),
            resumed,
        });
    }
    let todo: Vec<usize> = (0..total).filter(|i| !rows.contains_key(i)).collect();
    // A resumed run simulates only what is missing; a fresh one the study's own cases, uncopied.
    let missing: Option<Vec<_>> =
        (todo.len() < total).then(|| todo.iter().map(|&i| study.cases[i].clone()).collect());
    let cases = missing.as_deref().unwrap_or(&study.cases);
    let finished: Mutex<Vec<(usize, Result<Outcome, CoreError>)>> = Mutex::new(Vec::new());
    let progress = watch.progress;
    let mut last_checkpoint = Instant::now();
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| {
            pool.install(|| {
                for_each_controlled(cases, control, |k, outcome| {
                    if let Ok(mut list) = finished.lock() {
                        list.push((todo[k], outcome));
                    }
                })
            })
        });
        loop {
            let done = worker.is_finished();
            progress(resumed + control.done(), total);
            let drained: Vec<_> = finished
                .lock()
                .map(|mut l| std::mem::take(&mut *l))
                .unwrap_or_default();
            for (case, outcome) in drained {
                if let Err(e) = &outcome {
                    failures.push(failure(case, e));
                }
                rows.insert(case, table::result_row(study, case, &outcome));
            }
            if let Some(dir) = &watch.checkpoint_dir {
                if last_checkpoint.elapsed() >= watch.checkpoint_every && !done {
                    failures.sort_by_key(|f| f.case);
                    // A failed checkpoint loses nothing that is not still in memory.
                    let _ = partial::save(dir, study, &rows, &failures);
                    last_checkpoint = Instant::now();
                }
            }
            if done {
                break;
            }
            std::thread::sleep(POLL);
        }
        let _ = worker.join();
    });
    failures.sort_by_key(|f| f.case);
    Ok(Report {
        rows,
        failures,
        history: None,
        wall_time: start.elapsed(),
        threads: pool.current_num_threads(),
        resumed,
    })
}

/// Writes every output of a complete `report` into `dir`, each file atomically; returns the files.
pub fn write_outputs(dir: &Path, study: &Study, report: &Report) -> std::io::Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let mut csv = |name: &str, table: &Table| -> std::io::Result<()> {
        let path = dir.join(name);
        write::csv(&path, table)?;
        written.push(path);
        Ok(())
    };
    csv("results.csv", &report.results(study))?;
    let rms = report.rms(study);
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
        written.extend(crate::figures::draw(dir, study, report)?);
    }
    let path = dir.join("run.json");
    write::json(&path, &crate::run_json::describe(study, report))?;
    written.push(path);
    Ok(written)
}
