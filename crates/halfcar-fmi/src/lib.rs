//! # halfcar-fmi
//!
//! The half-car as a Functional Mock-up Unit (FMI 2.0, co-simulation and model exchange). The
//! crate is both the FMU's binary — a `cdylib` exporting the FMI 2.0 C functions over
//! `halfcar-core` — and, as a library, what writes an FMU: its `modelDescription.xml`, generated
//! from the configuration keys of `halfcar keys`, and its archive (`halfcar fmu`,
//! `halfcar.fmu()` in Python).
//!
//! - [`setup`] reads the one vehicle of a configuration, its road built in or external, and the
//!   keys it exposes as parameters;
//! - [`variables`] holds the variable table and its value references;
//! - [`description`] writes `modelDescription.xml`;
//! - [`package`] writes the `.fmu` archive;
//! - [`instance`] is one instance's state machine, in safe Rust;
//! - `ffi` holds the C functions, the crate's only `unsafe` code.

pub mod description;
#[allow(unsafe_code)]
mod ffi;
pub mod instance;
pub mod package;
pub mod setup;
pub mod variables;

pub use description::{model_description, FmuKind, MODEL_IDENTIFIER};
pub use package::{write_fmu, write_fmu_of, PackageError, Written};
pub use setup::Setup;
