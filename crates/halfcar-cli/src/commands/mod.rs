//! One file per subcommand; each returns the exit status or a [`CommandError`].

pub mod check;
pub mod equilibrium;
pub mod frf;
pub mod keys;
pub mod modes;
pub mod optimize;
pub mod road;
pub mod run;

use halfcar_study::ConfigError;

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
