//! ISO 2631-1 on any sampled signal: the core's Wk weighting and metrics.

use halfcar_core::comfort::{metrics_of_weighted, weight_samples};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The lowest sampling rate taken, Hz: below it a signal says nothing of the Wk band (0.5–80 Hz),
/// and the filter's sub-steps between two samples would grow without bound.
const MIN_RATE_HZ: f64 = 1.0;

/// A signal the weighting can take: some samples, each finite, at a rate of at least
/// [`MIN_RATE_HZ`] (and finite).
fn check_signal(signal: &[f64], fs: f64) -> PyResult<()> {
    let refuse = |message: String| Err(pyo3::exceptions::PyValueError::new_err(message));
    if !(fs.is_finite() && fs >= MIN_RATE_HZ) {
        return refuse(format!(
            "the sampling rate fs = {fs} Hz must be a finite number >= {MIN_RATE_HZ} Hz"
        ));
    }
    if signal.is_empty() {
        return refuse("the signal is empty; give at least one sample".to_owned());
    }
    if let Some(i) = signal.iter().position(|x| !x.is_finite()) {
        return refuse(format!(
            "sample {i} of the signal is {}; every sample must be a finite number (m/s²)",
            signal[i]
        ));
    }
    Ok(())
}

/// The Wk-weighted signal (ISO 2631-1, vertical, seated) of `signal` sampled at `fs` Hz.
#[pyfunction]
pub fn weighting_wk<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'py, f64>,
    fs: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let signal = signal.as_slice()?;
    check_signal(signal, fs)?;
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
    let signal = signal.as_slice()?;
    check_signal(signal, fs)?;
    let m = py.detach(|| metrics_of_weighted(&weight_samples(signal, fs), fs));
    let out = PyDict::new(py);
    out.set_item("wk_rms_m_s2", m.wk_rms_m_s2)?;
    out.set_item("vdv_m_s1_75", m.vdv_m_s1_75)?;
    out.set_item("mtvv_m_s2", m.mtvv_m_s2)?;
    out.set_item("crest_factor", m.crest_factor)?;
    out.set_item("comfort", m.comfort())?;
    Ok(out)
}
