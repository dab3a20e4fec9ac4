//! One run at a time in an output directory, and only one run's files in it.

use std::fs::{self, File, OpenOptions, TryLockError};
use std::io;
use std::path::{Path, PathBuf};

use crate::output::{history, partial};

/// The lock file a run holds in its output directory.
pub const LOCK: &str = ".halfcar.lock";

/// Every file a `halfcar run` may write into its directory, `run.json` first: a directory whose
/// `run.json` is missing holds no complete run.
pub const RUN_OUTPUTS: [&str; 12] = [
    "run.json",
    "results.csv",
    "optimum.csv",
    "position_mean.csv",
    "history.csv",
    "rms_vs_position.svg",
    "position_mean.svg",
    "optimum.svg",
    "optimum_histogram.svg",
    "history.svg",
    partial::RESULTS,
    partial::META,
];

/// An output directory held by this process until dropped (or until the process ends, however
/// it ends: the operating system releases the lock).
#[derive(Debug)]
pub struct Held {
    _file: File,
}

/// Why a directory cannot be held.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    /// Another run holds it.
    #[error("another halfcar run is writing to {0} (it holds {LOCK}); wait for it to finish, or choose another --out")]
    Busy(PathBuf),
    /// The lock file cannot be made.
    #[error("cannot lock the output directory {dir}: {error}")]
    Io {
        /// The directory.
        dir: PathBuf,
        /// What went wrong.
        error: io::Error,
    },
}

/// Takes `dir` for this run, or says at once that another run has it.
pub fn hold(dir: &Path) -> Result<Held, LockError> {
    let io_error = |error| LockError::Io {
        dir: dir.to_path_buf(),
        error,
    };
    let file = OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(dir.join(LOCK))
        .map_err(io_error)?;
    match file.try_lock() {
        Ok(()) => Ok(Held { _file: file }),
        Err(TryLockError::WouldBlock) => Err(LockError::Busy(dir.to_path_buf())),
        Err(TryLockError::Error(e)) => Err(io_error(e)),
    }
}

/// The files `halfcar optimize` writes, `run.json` first.
pub const OPTIMIZE_OUTPUTS: [&str; 4] = ["run.json", "design.csv", "pareto.csv", "pareto.svg"];

/// Removes the files an earlier search left in `dir`.
pub fn clear_earlier_optimize(dir: &Path) -> io::Result<()> {
    for name in OPTIMIZE_OUTPUTS {
        let path = dir.join(name);
        if fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
            fs::remove_file(&path)?;
        }
    }
    Ok(())
}

/// Removes the files an earlier run left in `dir` (`run.json` first), so that what the directory
/// holds afterwards is this run's alone.
pub fn clear_earlier_run(dir: &Path) -> io::Result<()> {
    for name in RUN_OUTPUTS {
        let path = dir.join(name);
        // Only files halfcar writes; a directory of that name is not an earlier run's output.
        if fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
            fs::remove_file(&path)?;
        }
    }
    history::clear_earlier_histories(dir)
}
