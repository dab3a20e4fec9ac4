//! The static equilibrium of one case as a Python object: each quantity an attribute, named as
//! `halfcar equilibrium --json` names it.

use halfcar_study::equilibrium::EquilibriumReport;
use pyo3::prelude::*;

/// The static equilibrium of a case.
#[pyclass(frozen, module = "halfcar._halfcar")]
pub struct Equilibrium {
    report: EquilibriumReport,
}

impl From<EquilibriumReport> for Equilibrium {
    fn from(report: EquilibriumReport) -> Self {
        Self { report }
    }
}

#[pymethods]
impl Equilibrium {
    /// `(name, value)` of every quantity, in the order of `halfcar equilibrium --json`.
    fn items<'py>(&self, py: Python<'py>) -> PyResult<Vec<(&'static str, Bound<'py, PyAny>)>> {
        let r = &self.report;
        let mut items: Vec<(&'static str, Bound<'py, PyAny>)> = Vec::new();
        for (name, value, _unit) in r.rows() {
            items.push((name, value.into_pyobject(py)?.into_any()));
        }
        items.push((
            "seat_offset",
            r.seat_offset.as_str().into_pyobject(py)?.into_any(),
        ));
        items.push((
            "newton_iterations",
            r.newton_iterations.into_pyobject(py)?.into_any(),
        ));
        items.push(("residual_n", r.residual_n.into_pyobject(py)?.into_any()));
        Ok(items)
    }

    /// Each quantity as an attribute (`eq.theta_rad`).
    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        self.items(py)?
            .into_iter()
            .find(|(key, _)| *key == name)
            .map(|(_, value)| value)
            .ok_or_else(|| {
                pyo3::exceptions::PyAttributeError::new_err(format!(
                    "the equilibrium has no quantity `{name}`"
                ))
            })
    }

    fn __repr__(&self) -> String {
        format!(
            "Equilibrium(theta_rad={:.6}, y_body_m={:.6}, l_cg_m={:.4}, seat_offset={})",
            self.report.theta_rad,
            self.report.y_body_m,
            self.report.l_cg_m,
            self.report.seat_offset.as_str()
        )
    }
}
