//! ISO 2631-1 on any sampled signal: the core's Wk weighting and metrics.

use halfcar_core::comfort::{metrics_of_weighted, weight_samples};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn check_rate(fs: f64) -> PyResult<()> {
    if fs.is_finite() && fs > 0.0 {
        Ok(())
    } else {
        Err(pyo3::exceptions::PyValueError::new_err(format!(
            "the sampling rate fs = {fs} must be a finite number > 0 (Hz)"
        )))
    }
}

/// The Wk-weighted signal (ISO 2631-1, vertical, seated) of `signal` sampled at `fs` Hz.
#[pyfunction]
pub fn weighting_wk<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'py, f64>,
    fs: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    check_rate(fs)?;
    let signal = signal.as_slice()?;
    let weighted = py.detach(|| weight_samples(signal, fs));
    Ok(PyArray1::from_vec(py, weighted))
}

/// The ISO 2631-1 metrics of `signal` sampled at `fs` Hz, weighted by Wk first.
#[pyfunction]
pub fn comfort_metrics<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'py, f64>,
    fs: f64,
) -> PyResult<Bound<'py, PyDict>> {
    check_rate(fs)?;
    let signal = signal.as_slice()?;
    let m = py.detach(|| metrics_of_weighted(&weight_samples(signal, fs), fs));
    let out = PyDict::new(py);
    out.set_item("wk_rms_m_s2", m.wk_rms_m_s2)?;
    out.set_item("vdv_m_s1_75", m.vdv_m_s1_75)?;
    out.set_item("mtvv_m_s2", m.mtvv_m_s2)?;
    out.set_item("crest_factor", m.crest_factor)?;
    out.set_item("comfort", m.comfort())?;
    Ok(out)
}
