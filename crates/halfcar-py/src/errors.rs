//! Every error of the native module turns into the package's own exceptions (defined in
//! `halfcar/_errors.py`, so that `ConfigError` can be both a `HalfcarError` and a `ValueError`) by
//! `From`, so that call sites use `?`.

use halfcar_study::sweep::NoWorkers;
use halfcar_study::ConfigError;
use pyo3::prelude::*;

/// What can go wrong in a call of the native module.
#[derive(Debug)]
pub enum Error {
    /// A configuration that cannot run, with its key and position.
    Config(ConfigError),
    /// A configuration that is valid but not what the call needs.
    Unsuitable(String),
    /// A single case that failed numerically.
    Simulation(halfcar_core::Error),
    /// Arguments out of range (an index, a length).
    Argument(String),
    /// The worker threads could not be started.
    Workers(NoWorkers),
    /// A Python exception (KeyboardInterrupt, an error in a callback), passed on as it is.
    Python(PyErr),
}

impl From<ConfigError> for Error {
    fn from(e: ConfigError) -> Self {
        Error::Config(e)
    }
}

impl From<halfcar_core::Error> for Error {
    fn from(e: halfcar_core::Error) -> Self {
        Error::Simulation(e)
    }
}

impl From<NoWorkers> for Error {
    fn from(e: NoWorkers) -> Self {
        Error::Workers(e)
    }
}

impl From<PyErr> for Error {
    fn from(e: PyErr) -> Self {
        Error::Python(e)
    }
}

impl From<Error> for PyErr {
    fn from(error: Error) -> PyErr {
        Python::attach(|py| match error {
            Error::Config(e) => {
                let (line, column) = match e.location {
                    Some(l) => (Some(l.line), Some(l.column)),
                    None => (None, None),
                };
                let path = (!e.path.is_empty()).then(|| e.path.clone());
                raise(py, Raised::Config, (e.to_string(), path, line, column))
            }
            Error::Unsuitable(message) => raise(py, Raised::Config, (message,)),
            Error::Simulation(e) => {
                raise(py, Raised::Simulation, (e.to_string(), e.status().as_str()))
            }
            Error::Argument(message) => pyo3::exceptions::PyValueError::new_err(message),
            // The system refused threads: out of resources, as far as Python can tell.
            Error::Workers(e) if e.threads > halfcar_study::sweep::MAX_THREADS => {
                pyo3::exceptions::PyValueError::new_err(e.to_string())
            }
            Error::Workers(e) => pyo3::exceptions::PyMemoryError::new_err(e.to_string()),
            Error::Python(e) => e,
        })
    }
}

/// The package's own exceptions that the native module raises (`halfcar/_errors.py`).
#[derive(Clone, Copy, Debug)]
enum Raised {
    /// `ConfigError`: a configuration that cannot run.
    Config,
    /// `SimulationError`: a single case that failed numerically.
    Simulation,
}

impl Raised {
    /// The exception's class name in `halfcar._errors`.
    fn class_name(self) -> &'static str {
        match self {
            Raised::Config => "ConfigError",
            Raised::Simulation => "SimulationError",
        }
    }
}

/// An instance of the package's exception `which`, made with `args`.
fn raise<'py, A>(py: Python<'py>, which: Raised, args: A) -> PyErr
where
    A: pyo3::call::PyCallArgs<'py>,
{
    let made = py
        .import("halfcar._errors")
        .and_then(|m| m.getattr(which.class_name()))
        .and_then(|class| class.call1(args));
    match made {
        Ok(instance) => PyErr::from_value(instance),
        Err(e) => e,
    }
}
