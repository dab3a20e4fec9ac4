//! The halfcar command line's library: configuration loading and sweep expansion, the runner, and
//! the writers of its output files. The Python package uses the same loader, so both read a
//! configuration identically.

pub mod config;
pub mod error;
pub mod expand;
pub mod node;
mod suggest;
pub mod yaml;

pub use config::{CaseRange, Output, Study};
pub use error::ConfigError;
pub mod equilibrium_report;
pub mod figures;
pub mod partial;
pub mod profile;
pub mod refine;
pub mod run_json;
pub mod runner;
pub mod table;
pub mod write;
