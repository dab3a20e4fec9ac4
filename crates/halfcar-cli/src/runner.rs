//! Running a study: every case in parallel on a pool of the requested size, then the output files.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use halfcar_core::{simulate_with_history, sweep, Error as CoreError, History, Outcome};

use crate::config::Study;
use crate::{table, write};

/// What a run produced.
#[derive(Debug)]
pub struct Report {
    /// One result per case, in sweep order.
    pub outcomes: Vec<Result<Outcome, CoreError>>,
    /// The time history, for a single case that asked for it.
    pub history: Option<History>,
    /// Wall time of the simulations.
    pub wall_time: Duration,
    /// Worker threads used.
    pub threads: usize,
}

impl Report {
    /// How many cases failed numerically.
    pub fn failed(&self) -> usize {
        self.outcomes.iter().filter(|o| o.is_err()).count()
    }
}

/// Runs every case of `study` on `threads` workers (all cores when `None`).
pub fn run(study: &Study, threads: Option<usize>) -> Result<Report, rayon::ThreadPoolBuildError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()?;
    let start = Instant::now();
    let (outcomes, history) = if study.cases.len() == 1 && study.output.time_history {
        match simulate_with_history(&study.cases[0]) {
            Ok((outcome, history)) => (vec![Ok(outcome)], Some(history)),
            Err(e) => (vec![Err(e)], None),
        }
    } else {
        (pool.install(|| sweep::run_all(&study.cases)), None)
    };
    Ok(Report {
        outcomes,
        history,
        wall_time: start.elapsed(),
        threads: pool.current_num_threads(),
    })
}

/// Writes every output of `report` into `dir`, each file atomically; returns the files written.
pub fn write_outputs(dir: &Path, study: &Study, report: &Report) -> std::io::Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let mut csv = |name: &str, table: &table::Table| -> std::io::Result<()> {
        let path = dir.join(name);
        write::csv(&path, table)?;
        written.push(path);
        Ok(())
    };
    csv("results.csv", &table::results(study, 0, &report.outcomes))?;
    let rms = table::rms_values(&report.outcomes);
    if let Some(t) = table::optimum(study, &rms) {
        csv("optimum.csv", &t)?;
    }
    if let Some(t) = table::position_mean(study, &rms) {
        csv("position_mean.csv", &t)?;
    }
    if let Some(h) = &report.history {
        csv("history.csv", &table::history(h))?;
    }
    let path = dir.join("run.json");
    write::json(&path, &crate::run_json::describe(study, report))?;
    written.push(path);
    Ok(written)
}
