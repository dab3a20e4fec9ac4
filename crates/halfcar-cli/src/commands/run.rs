//! `halfcar run`: every case not yet done, watched for progress and interruption, its rows
//! streamed to disk and checkpointed as it goes; then the output files.

use std::io;
use std::path::Path;
use std::time::{Duration, Instant};

use anyhow::Context;
use halfcar_core::sweep::Control;
use halfcar_study::summary::Summary;
use halfcar_study::sweep::{self, Watch};
use halfcar_study::table::{battery_fds, Table};
use halfcar_study::Study;

use crate::commands::{exit, output_dir, stop_on_signal, CommandError, SweepOptions};
use crate::output::partial::{self, Partial, Stream};
use crate::output::report::Report;
use crate::output::{figures, history, progress, run_json, summary, write};

/// How often a checkpoint vouches for the rows written so far.
const CHECKPOINT_EVERY: Duration = Duration::from_secs(10);

/// Runs the study of `options.config`; returns the exit status.
pub fn run(options: SweepOptions) -> Result<u8, CommandError> {
    // `run` sweeps the configuration as written; a `design:` in it is still checked.
    let study = halfcar_design::checked(Study::from_file(&options.config)?)?;
    // Held until the run ends: a second run into the same directory is refused at once.
    let keep: &[&str] = if options.resume {
        &[partial::RESULTS, partial::META]
    } else {
        &[]
    };
    let taken = output_dir(&study, options.out.as_deref(), keep)?;
    let (dir, key) = (taken.path.clone(), taken.key);
    let previous = if options.resume {
        partial::load(&dir, &study).map_err(|e| CommandError::BadInput(e.to_string()))?
    } else {
        Partial::default()
    };

    // Ctrl-C (or SIGTERM) starts no further case; a second one stops at once.
    let control = stop_on_signal();
    let report = sweep_to_disk(
        &study,
        &dir,
        options.threads,
        &control,
        previous,
        options.quiet,
    )
    .with_context(|| {
        format!(
            "cannot run the study and keep its rows in {}",
            dir.join(partial::RESULTS).display()
        )
    })?;
    if !report.is_complete(&study) {
        eprintln!(
            "halfcar: interrupted after {} of {} cases; they are kept in {}. Continue with: {}",
            report.done(),
            study.case_count(),
            dir.join(partial::RESULTS).display(),
            resume_command(&options, &dir, key)
        );
        return Ok(exit::INTERRUPTED);
    }
    if study.case_count() > 1 && study.output.time_history {
        let folder = dir.join(history::HISTORY_DIR);
        let complete = history::write_case_histories(
            &dir,
            &study,
            options.threads,
            &control,
            options.quiet,
        )
        .with_context(|| format!("cannot write the time histories to {}", folder.display()))?;
        if !complete {
            eprintln!(
                "halfcar: interrupted while writing the time histories; every case is kept in {}, the histories written so far in {}. Finish with: {}",
                dir.join(partial::RESULTS).display(),
                folder.display(),
                resume_command(&options, &dir, key)
            );
            return Ok(exit::INTERRUPTED);
        }
    }
    let Some(summary) = write_outputs(&dir, &study, &report, &control)
        .with_context(|| format!("cannot write the results to {}", dir.display()))?
    else {
        eprintln!(
            "halfcar: interrupted while refining the optima; every case is kept in {}. Finish with: {}",
            dir.join(partial::RESULTS).display(),
            resume_command(&options, &dir, key)
        );
        return Ok(exit::INTERRUPTED);
    };
    partial::discard(&dir);
    if !options.quiet {
        summary::print(&study, &report, &summary, &dir);
    }
    Ok(if report.failed() > 0 {
        exit::FAILED_CASES
    } else {
        exit::OK
    })
}

/// The command that continues this run where it stopped: the same configuration and, when it was
/// given on the command line (`key` is `--out`), the same directory.
fn resume_command(options: &SweepOptions, dir: &Path, key: &str) -> String {
    let out = if key == "--out" {
        format!(" --out {}", dir.display())
    } else {
        String::new()
    };
    format!(
        "halfcar run --config {}{out} --resume",
        options.config.display()
    )
}

/// Runs every case of `study` after the `previous.done` already run, streaming each row to
/// [`partial::RESULTS`] in `dir` in case order and keeping none in memory, with a checkpoint every
/// [`CHECKPOINT_EVERY`]. Cancelling `control` starts no further case; the report then vouches for
/// the cases finished so far, always the first ones.
fn sweep_to_disk(
    study: &Study,
    dir: &Path,
    threads: Option<usize>,
    control: &Control,
    previous: Partial,
    quiet: bool,
) -> io::Result<Report> {
    let start = Instant::now();
    let total = study.case_count();
    let resumed = previous.done;
    let mut failures = previous.failures.clone();
    let mut stream = Stream::open(dir, study, &previous)?;
    // The fingerprint is on disk before the first case starts, so that a run killed at any moment
    // can be resumed.
    stream.checkpoint(&failures)?;
    let mut fatigue = if study.battery_duty.is_some() {
        vec![None; total]
    } else {
        Vec::new()
    };
    if !fatigue.is_empty() && resumed > 0 {
        // The spectra are kept in memory, not in the partial rows: the cases taken over ride
        // again for theirs (their rows are already on disk and stay as they are).
        spectra_of(study, 0..resumed, threads, control, quiet, &mut fatigue)?;
    }
    let mut history = None;
    let used_threads;
    if total == 1 && study.output.time_history && resumed == 0 {
        // Stopped, it leaves no row: the report then counts no case done.
        if let Some((finished, h)) = history::ride_and_write(dir, study, control.stop())? {
            history = h;
            if let Some(slot) = fatigue.get_mut(0) {
                *slot = finished.fatigue.clone();
            }
            failures.extend(finished.failure);
            stream.push(0, &finished.row)?;
        }
        used_threads = 1;
    } else {
        let bar = progress::bar(total, quiet);
        let mut last_checkpoint = Instant::now();
        let mut sink = |finished: sweep::Finished| -> io::Result<()> {
            if let Some(slot) = fatigue.get_mut(finished.case) {
                *slot = finished.fatigue.clone();
            }
            failures.extend(finished.failure);
            stream.push(finished.case, &finished.row)?;
            if last_checkpoint.elapsed() >= CHECKPOINT_EVERY {
                failures.sort_by_key(|f| f.case);
                // A failed checkpoint keeps the previous one valid; the final one reports.
                let _ = stream.checkpoint(&failures);
                last_checkpoint = Instant::now();
            }
            Ok(())
        };
        let mut poll = |done: usize, _total: usize| -> io::Result<()> {
            if let Some(bar) = &bar {
                bar.set_position((resumed + done) as u64);
            }
            Ok(())
        };
        let watch = Watch {
            poll: &mut poll,
            sink: &mut sink,
        };
        let swept = sweep::sweep(study, resumed..total, threads, control, watch)?;
        used_threads = swept.threads;
        if let Some(bar) = &bar {
            bar.finish_and_clear();
        }
    }
    failures.sort_by_key(|f| f.case);
    let checkpoint = stream.checkpoint(&failures)?;
    Ok(Report {
        checkpoint,
        failures,
        history,
        wall_time: start.elapsed(),
        threads: used_threads,
        resumed,
        fatigue,
    })
}

/// Rides cases `range` of `study` again for their battery fatigue spectra alone, into `fatigue`
/// (indexed by case); a stop leaves the rest empty, and the run then reports itself interrupted.
fn spectra_of(
    study: &Study,
    range: std::ops::Range<usize>,
    threads: Option<usize>,
    control: &Control,
    quiet: bool,
    fatigue: &mut [Option<std::sync::Arc<halfcar_core::fatigue::FatigueSpectrum>>],
) -> io::Result<()> {
    let bar = progress::bar(range.len(), quiet);
    let mut sink = |finished: sweep::Finished| -> io::Result<()> {
        fatigue[finished.case] = finished.fatigue;
        Ok(())
    };
    let mut poll = |done: usize, _total: usize| -> io::Result<()> {
        if let Some(bar) = &bar {
            bar.set_position(done as u64);
        }
        Ok(())
    };
    sweep::sweep(
        study,
        range,
        threads,
        control,
        Watch {
            poll: &mut poll,
            sink: &mut sink,
        },
    )?;
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    Ok(())
}

/// Writes every output of a complete `report` into `dir`, each file atomically: the summaries
/// (computed here, once), then `results.csv` from the streamed rows, the figures and `run.json`.
/// Returns the summary; `None`, having written nothing, when `control` was cancelled before the
/// summaries were complete.
fn write_outputs(
    dir: &Path,
    study: &Study,
    report: &Report,
    control: &Control,
) -> io::Result<Option<Summary>> {
    let csv = |name: &str, table: &Table| write::csv(&dir.join(name), table);
    let rms = partial::rms_values(dir, study, &report.checkpoint)?;
    let mut summary = Summary::of(study, &rms, Some(report.threads), control.stop());
    if control.is_cancelled() {
        return Ok(None);
    }
    if study.battery_duty.is_some() {
        if let Some(mean) = summary.position_mean.as_mut() {
            battery_fds::add_damage(mean, study, &report.fatigue);
        }
        csv(
            "battery_fds.csv",
            &battery_fds::battery_fds_table(study, &report.fatigue),
        )?;
    }
    partial::write_results(dir, study, &report.checkpoint)?;
    if let Some(t) = &summary.optimum {
        csv("optimum.csv", t)?;
    }
    if let Some(t) = &summary.position_mean {
        csv("position_mean.csv", t)?;
    }
    if study.output.figures {
        figures::draw(dir, study, &rms, &summary, report.history.as_ref())?;
        if study.battery_duty.is_some() {
            figures::battery_fds::draw(&dir.join("battery_fds.svg"), study, &report.fatigue)?;
        }
    }
    write::json(&dir.join("run.json"), &run_json::describe(study, report))?;
    Ok(Some(summary))
}
