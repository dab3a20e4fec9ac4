//! `halfcar._halfcar`: the native half of the Python package. It converts arguments, calls the
//! study layer (`halfcar-study`) and `halfcar-core` with the GIL released, and converts the
//! results; every number comes from the core.

use pyo3::prelude::*;

mod columns;
mod comfort;
mod convert;
mod design;
mod equilibrium;
mod errors;
mod fatigue;
mod fmu;
mod sensitivity;
mod study;

/// This module is private: use the `halfcar` package.
#[pymodule]
mod _halfcar {
    #[pymodule_export]
    use super::study::{load_dict, load_path, load_yaml, Study};

    #[pymodule_export]
    use super::comfort::{comfort_metrics, weighting_wk};

    #[pymodule_export]
    use super::columns::column_names;

    #[pymodule_export]
    use super::design::{
        design_evaluate, design_optimize, design_rows, design_settings, design_variables,
    };

    #[pymodule_export]
    use super::sensitivity::{sensitivity_rows, sensitivity_samples, sensitivity_tables};

    #[pymodule_export]
    use super::fatigue::{fatigue_of_history, fatigue_of_psd};

    #[pymodule_export]
    use super::equilibrium::Equilibrium;

    #[pymodule_export]
    use super::fmu::write_fmu_file;

    use pyo3::prelude::*;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        // numpy's C API is looked up on first use; looked up here, at import, a Ctrl-C pending at
        // a later first use cannot make that lookup fail.
        numpy::PyArray1::<f64>::zeros(m.py(), 0, false);
        m.add("__version__", env!("CARGO_PKG_VERSION"))
    }
}
