//! Raising the package's own exceptions (defined in `halfcar/_errors.py`, so that `ConfigError` can
//! be both a `HalfcarError` and a `ValueError`).

use halfcar_cli::ConfigError;
use pyo3::prelude::*;

fn class<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("halfcar._errors")?.getattr(name)
}

fn into_error(made: PyResult<Bound<'_, PyAny>>) -> PyErr {
    match made {
        Ok(instance) => PyErr::from_value(instance),
        Err(e) => e,
    }
}

/// `halfcar.ConfigError(message, path, line, column)`.
pub fn config_error(py: Python<'_>, error: &ConfigError) -> PyErr {
    let (line, column) = match error.location {
        Some(l) => (Some(l.line), Some(l.column)),
        None => (None, None),
    };
    let path = (!error.path.is_empty()).then(|| error.path.clone());
    into_error(
        class(py, "ConfigError").and_then(|c| c.call1((error.to_string(), path, line, column))),
    )
}

/// `halfcar.ConfigError(message)`, for a configuration that is valid but not what the call needs.
pub fn config_message(py: Python<'_>, message: String) -> PyErr {
    into_error(class(py, "ConfigError").and_then(|c| c.call1((message,))))
}

/// `halfcar.SimulationError(message, status)`, for a single case that failed numerically.
pub fn simulation_error(py: Python<'_>, error: &halfcar_core::Error) -> PyErr {
    into_error(
        class(py, "SimulationError").and_then(|c| c.call1((error.to_string(), error.status()))),
    )
}
