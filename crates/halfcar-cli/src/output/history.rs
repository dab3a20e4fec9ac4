//! Time histories streamed to disk as a case rides (memory does not grow with the road): a single
//! case's `history.csv`, with a copy thinned in time kept for `history.svg`, or one file per case
//! of a sweep under `history/` with `history/index.csv` saying which case is which.

use std::fs;
use std::io;
use std::path::Path;
use std::sync::Mutex;

use halfcar_core::model::dof;
use halfcar_core::ode::Stop;
use halfcar_core::simulate::Sample;
use halfcar_core::sweep::Control;
use halfcar_core::History;
use halfcar_study::sweep::{self, observed, Finished};
use halfcar_study::table::{
    case_history_name, history_columns_for, history_index_columns, history_index_row, sample_row,
    write_compact, HISTORY_DIGITS, HISTORY_TIME_DIGITS, HISTORY_WIDTH,
};
use halfcar_study::thinning::Thinning;
use halfcar_study::Study;
use rayon::prelude::*;

use crate::output::progress;
use crate::output::write::{atomically, Staged};

/// About how many points of the ride the figure keeps.
pub const FIGURE_POINTS: usize = 4000;

/// The folder of a sweep's histories, in the output directory.
pub const HISTORY_DIR: &str = "history";

/// The index of a sweep's histories, in [`HISTORY_DIR`].
pub const HISTORY_INDEX: &str = "index.csv";

/// Rides the single case of `study`, writing its history to `dir/history.csv` as it comes
/// (atomically: the file appears complete, up to the road's end or the failure, or not at all).
/// Returns the case's row and, when it did not fail, the thinned history for the figure; `None`
/// (and no file) when `stop` ended it.
pub fn ride_and_write(
    dir: &Path,
    study: &Study,
    stop: Stop<'_>,
) -> io::Result<Option<(Finished, Option<History>)>> {
    let case = study.first_case();
    let every_s = case.road.length_m() / case.speed_m_s() / FIGURE_POINTS as f64;
    let mut thinned = History::default();
    let mut next_kept = 0.0;
    let finished = ride_to_file(&dir.join("history.csv"), study, 0, stop, |sample| {
        if sample.t >= next_kept {
            next_kept = sample.t + every_s;
            thinned.t.push(sample.t);
            thinned.states.push(*sample.state);
            thinned.accelerations.push(
                sample
                    .derivative
                    .fixed_rows::<7>(dof::VELOCITY)
                    .into_owned(),
            );
            thinned.road.push(sample.road());
        }
    })?;
    Ok(finished.map(|f| {
        let figure = f.failure.is_none().then_some(thinned);
        (f, figure)
    }))
}

/// Writes the history of every case of a sweep to `dir/history/case-0001.csv`, … (numbered as
/// the rows of `results.csv`), and `dir/history/index.csv` with each file's swept values; the
/// cases ride in parallel on `threads` workers. A history already there (from the interrupted run
/// being resumed) is kept. Returns whether every history was written: `false` when `control` was
/// cancelled, the files finished so far kept.
pub fn write_case_histories(
    dir: &Path,
    study: &Study,
    threads: Option<usize>,
    control: &Control,
    quiet: bool,
) -> io::Result<bool> {
    let folder = dir.join(HISTORY_DIR);
    fs::create_dir_all(&folder)?;
    write_index(&folder.join(HISTORY_INDEX), study)?;
    let cases = study.case_count();
    let path = |flat: usize| folder.join(case_history_name(flat, cases));
    let missing: Vec<usize> = (0..cases).filter(|&flat| !path(flat).is_file()).collect();
    let bar = progress::bar(missing.len(), quiet);
    let first_error: Mutex<Option<io::Error>> = Mutex::new(None);
    let pool = sweep::pool(threads)?;
    pool.install(|| {
        missing.par_iter().for_each(|&flat| {
            if control.is_cancelled() || first_error.lock().is_ok_and(|e| e.is_some()) {
                return;
            }
            match ride_to_file(&path(flat), study, flat, control.stop(), |_| {}) {
                Ok(_) => {
                    if let Some(bar) = &bar {
                        bar.inc(1);
                    }
                }
                Err(e) => {
                    if let Ok(mut first) = first_error.lock() {
                        first.get_or_insert(e);
                    }
                    control.cancel();
                }
            }
        });
    });
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    if let Some(e) = first_error.into_inner().ok().flatten() {
        return Err(e);
    }
    Ok(!control.is_cancelled())
}

/// Removes the histories an earlier run left in `dir/history` (only the files halfcar writes),
/// and the folder if that empties it.
pub fn clear_earlier_histories(dir: &Path) -> io::Result<()> {
    let folder = dir.join(HISTORY_DIR);
    let Ok(entries) = fs::read_dir(&folder) else {
        return Ok(());
    };
    for entry in entries {
        let entry = entry?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let ours = name == HISTORY_INDEX
            || (name.starts_with("case-")
                && name.ends_with(".csv")
                && name[5..name.len() - 4].bytes().all(|b| b.is_ascii_digit()));
        if ours && entry.file_type()?.is_file() {
            fs::remove_file(entry.path())?;
        }
    }
    // Left in place when it holds anything else.
    let _ = fs::remove_dir(&folder);
    Ok(())
}

/// `history/index.csv`: a row per case, streamed (a sweep's million cases are never held).
fn write_index(path: &Path, study: &Study) -> io::Result<()> {
    atomically(path, |out| {
        let mut writer = csv::Writer::from_writer(out);
        writer.write_record(history_index_columns(study))?;
        for flat in 0..study.case_count() {
            writer.write_record(history_index_row(study, flat).iter().map(|c| c.to_text()))?;
        }
        writer.flush()
    })
}

/// Rides case `flat` of `study`, writing its history to `path` (atomically) a row at most every
/// `output.history_every_s` plus the last point, and calling `also` at every output point.
/// The file is kept when the case ends, at its road's end or at its failure; `None` and no file
/// when `stop` ended it.
fn ride_to_file(
    path: &Path,
    study: &Study,
    flat: usize,
    stop: Stop<'_>,
    mut also: impl FnMut(&Sample),
) -> io::Result<Option<Finished>> {
    let mut staged = Staged::new(path)?;
    let mut writer = csv::Writer::from_writer(staged.writer());
    let columns = history_columns_for(study.case(flat).control.law);
    let width = columns.len();
    writer.write_record(columns)?;
    let mut thinning = Thinning::every(study.output.history_every_s);
    // The ride's last point is written even when thinning would skip it.
    let mut last_unwritten: Option<[f64; HISTORY_WIDTH]> = None;
    let mut written = Ok(());
    let mut text = String::new();
    let finished = observed(study, flat, stop, |sample: &Sample| {
        also(sample);
        let row = sample_row(sample);
        if !thinning.keeps(sample.t) {
            last_unwritten = Some(row);
            return;
        }
        last_unwritten = None;
        if written.is_ok() {
            written = write_row(&mut writer, &row[..width], &mut text);
        }
    });
    if let (Ok(()), Some(row)) = (&written, &last_unwritten) {
        written = write_row(&mut writer, &row[..width], &mut text);
    }
    written?;
    writer.flush()?;
    drop(writer);
    match finished {
        // Stopped mid-road: the staged file is dropped with its rows.
        None => Ok(None),
        Some(f) => {
            staged.commit()?;
            Ok(Some(f))
        }
    }
}

/// One row: time to [`HISTORY_TIME_DIGITS`] significant digits, the rest to [`HISTORY_DIGITS`].
fn write_row<W: io::Write>(
    writer: &mut csv::Writer<W>,
    row: &[f64],
    text: &mut String,
) -> io::Result<()> {
    for (i, &x) in row.iter().enumerate() {
        text.clear();
        let digits = if i == 0 {
            HISTORY_TIME_DIGITS
        } else {
            HISTORY_DIGITS
        };
        write_compact(text, x, digits);
        writer.write_field(&*text)?;
    }
    writer.write_record(None::<&[u8]>)?;
    Ok(())
}
