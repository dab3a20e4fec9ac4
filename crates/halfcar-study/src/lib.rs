//! # halfcar-study
//!
//! The study layer both of halfcar's front ends share: a configuration (YAML text, or a document
//! built from a Python dict) becomes a validated [`Study`] of typed cases; [`sweep`] runs them,
//! watched for progress and cancellation, handing each case's `results.csv` row on in case order;
//! [`table`] and [`summary`] turn the per-case results into the reported tables (each computed once
//! per run), and [`refine`] the optimum of each scenario into a continuous one. Numbers come from
//! `halfcar-core`; files, terminals and Python belong to the front ends.

pub mod config;
pub mod crg;
pub mod equilibrium;
pub mod failure;
pub mod fingerprint;
pub mod key_reference;
pub mod keys;
pub mod lqr_report;
pub mod objective;
pub mod refine;
pub mod regular_file;
pub mod roads;
pub mod sub_sweep;
pub mod summary;
pub mod sweep;
pub mod table;
pub mod thinning;

pub use config::error::ConfigError;
pub use config::{CaseRange, Output, Study};
pub use failure::CaseFailure;
