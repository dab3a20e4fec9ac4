//! One file per subcommand; each returns the exit status or a [`CommandError`].

pub mod check;
pub mod control;
pub mod equilibrium;
pub mod fmu;
pub mod frf;
pub mod keys;
pub mod modes;
pub mod optimize;
pub mod road;
pub mod run;
pub mod sensitivity;

use std::path::{Path, PathBuf};

use halfcar_study::{ConfigError, Study};

use crate::output::directory::{self, OutputDir};

/// Exit statuses of the interface contract.
pub mod exit {
    /// Success.
    pub const OK: u8 = 0;
    /// Interrupted: the cases done so far are kept for `--resume`.
    pub const INTERRUPTED: u8 = 130;
    /// The run finished, but some cases failed numerically.
    pub const FAILED_CASES: u8 = 3;
    /// Bad usage or configuration; nothing was written.
    pub const BAD_INPUT: u8 = 2;
    /// Anything else (I/O).
    pub const OTHER: u8 = 1;
}

/// The options of the commands that sweep a configuration's cases (`run`, `optimize`).
#[derive(Debug)]
pub struct SweepOptions {
    /// The configuration file.
    pub config: PathBuf,
    /// The output directory given on the command line.
    pub out: Option<PathBuf>,
    /// Worker threads.
    pub threads: Option<usize>,
    /// Print nothing but errors.
    pub quiet: bool,
    /// Continue an interrupted run or search.
    pub resume: bool,
}

/// The control of a command that stops on Ctrl-C (or SIGTERM): the first starts no further case
/// (what rode is kept for `--resume`), a second exits at once with [`exit::INTERRUPTED`].
pub fn stop_on_signal() -> std::sync::Arc<halfcar_core::sweep::Control> {
    let control = std::sync::Arc::new(halfcar_core::sweep::Control::new());
    let handler = std::sync::Arc::clone(&control);
    let _ = ctrlc::set_handler(move || {
        if handler.is_cancelled() {
            std::process::exit(i32::from(exit::INTERRUPTED));
        }
        handler.cancel();
    });
    control
}

/// The designs an interrupted search or study left in `dir` as `file` (`design.csv`,
/// `samples.csv`), read back under `settings` once its memo vouches for them for `fingerprint`,
/// with the hash of their file; refused, in words, when written for another configuration, for
/// other columns (`written_for` says which settings they would belong to) or edited since.
pub fn resumed_designs(
    dir: &Path,
    file: &str,
    study: &Study,
    settings: &halfcar_design::DesignSettings,
    fingerprint: &str,
    written_for: &str,
) -> Result<(Vec<halfcar_design::Evaluated>, String), CommandError> {
    let path = dir.join(file);
    let refuse = |why: String| cannot_resume(study, &path, &why);
    let (columns, rows, hash) =
        crate::output::design_memo::read_vouched(&path, fingerprint).map_err(refuse)?;
    let designs = halfcar_design::table::read_designs(settings, &columns, &rows)
        .ok_or_else(|| refuse(format!("it was written for {written_for}")))?;
    Ok((designs, hash))
}

/// Why `--resume` cannot continue from `path`.
pub fn cannot_resume(study: &Study, path: &Path, why: &str) -> CommandError {
    CommandError::BadInput(format!(
        "{}: cannot resume from {}: {why}; run without --resume to start afresh",
        study.source_name,
        path.display()
    ))
}

/// Why a command did not finish.
#[derive(Debug)]
pub enum CommandError {
    /// The user's input is wrong: the message says where and what would be valid.
    BadInput(String),
    /// Anything else, with its context.
    Other(anyhow::Error),
}

impl From<ConfigError> for CommandError {
    fn from(e: ConfigError) -> Self {
        CommandError::BadInput(e.to_string())
    }
}

impl From<anyhow::Error> for CommandError {
    fn from(e: anyhow::Error) -> Self {
        CommandError::Other(e)
    }
}

impl From<halfcar_core::Error> for CommandError {
    fn from(e: halfcar_core::Error) -> Self {
        CommandError::Other(anyhow::Error::new(e))
    }
}

impl From<serde_json::Error> for CommandError {
    fn from(e: serde_json::Error) -> Self {
        CommandError::Other(anyhow::Error::new(e))
    }
}

/// The output directory of a command on `study`: `--out` (`out`) or else `output.dir`, made,
/// proven writable and held; the earlier files of any command of halfcar in it removed, but
/// those in `keep` (what a resume reads). The same for every command that writes files.
pub fn output_dir(
    study: &Study,
    out: Option<&Path>,
    keep: &[&str],
) -> Result<OutputDir, CommandError> {
    let dir = directory::take(out, &study.output.dir)
        .map_err(|e| CommandError::BadInput(format!("{}: {e}", study.source_name)))?;
    directory::clear_earlier(&dir.path, keep).map_err(|e| {
        CommandError::Other(anyhow::Error::new(e).context(format!(
            "cannot clear the earlier run's files from {}",
            dir.path.display()
        )))
    })?;
    Ok(dir)
}
