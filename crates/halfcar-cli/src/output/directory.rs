//! One run at a time in an output directory, and only one run's files in it.

use std::fs::{self, File, OpenOptions, TryLockError};
use std::io;
use std::path::{Path, PathBuf};

use crate::output::{history, partial, write};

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
pub const OPTIMIZE_OUTPUTS: [&str; 5] = [
    "run.json",
    "design.csv",
    DESIGN_MEMO,
    "pareto.csv",
    "pareto.svg",
];

/// What vouches for an interrupted search's `design.csv`: the fingerprint of the configuration
/// it was searched for and a hash of the file as halfcar wrote it.
pub const DESIGN_MEMO: &str = "design.memo.json";

/// The files `halfcar sensitivity` writes, `run.json` first.
pub const SENSITIVITY_OUTPUTS: [&str; 8] = [
    "run.json",
    "samples.csv",
    SAMPLES_MEMO,
    "sensitivity.csv",
    "sensitivity_s2.csv",
    "uncertainty.csv",
    "sensitivity.svg",
    "uncertainty.svg",
];

/// What vouches for an interrupted sensitivity study's `samples.csv`, as [`DESIGN_MEMO`] for a
/// search's `design.csv`.
pub const SAMPLES_MEMO: &str = "samples.memo.json";

/// The files of `halfcar frf`, `modes` and `equilibrium`.
pub const FREQUENCY_OUTPUTS: [&str; 4] = ["frf.csv", "frf.svg", "modes.csv", "equilibrium.csv"];

/// Removes every file an earlier command of halfcar left in `dir` (`run.json` first), but those
/// named in `keep` (what a resume reads), so that what the directory holds afterwards is this
/// command's alone.
pub fn clear_earlier(dir: &Path, keep: &[&str]) -> io::Result<()> {
    let every = RUN_OUTPUTS
        .iter()
        .chain(&OPTIMIZE_OUTPUTS)
        .chain(&SENSITIVITY_OUTPUTS)
        .chain(&FREQUENCY_OUTPUTS);
    for name in every.filter(|name| !keep.contains(name)) {
        let path = dir.join(name);
        // Only files halfcar writes; a directory of that name is not an earlier run's output.
        if fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
            fs::remove_file(&path)?;
        }
    }
    history::clear_earlier_histories(dir)
}

/// An output directory taken for one command: made, proven writable, and held against every other
/// command of halfcar until dropped.
#[derive(Debug)]
pub struct OutputDir {
    /// Where the files go.
    pub path: PathBuf,
    /// Which setting chose it, as the user wrote it (`--out` or `output.dir`).
    pub key: &'static str,
    _held: Held,
}

/// Why an output directory cannot be taken.
#[derive(Debug, thiserror::Error)]
pub enum TakeError {
    /// It cannot be made or written.
    #[error("`{key}`: cannot write to the output directory {}: {error}; choose a writable directory", dir.display())]
    Unwritable {
        /// The setting that chose it.
        key: &'static str,
        /// The directory.
        dir: PathBuf,
        /// What went wrong.
        error: io::Error,
    },
    /// Another command holds it, or its lock cannot be made.
    #[error(transparent)]
    Lock(#[from] LockError),
}

/// The directory a command writes to: `out` (the command line's `--out`) or else `output_dir`
/// (the configuration's `output.dir`), created if needed and held.
pub fn take(out: Option<&Path>, output_dir: &Path) -> Result<OutputDir, TakeError> {
    let (path, key) = match out {
        Some(dir) => (dir.to_path_buf(), "--out"),
        None => (output_dir.to_path_buf(), "output.dir"),
    };
    write::prepare_dir(&path).map_err(|error| TakeError::Unwritable {
        key,
        dir: path.clone(),
        error,
    })?;
    let held = hold(&path)?;
    Ok(OutputDir {
        path,
        key,
        _held: held,
    })
}
