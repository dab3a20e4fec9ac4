//! A validated configuration, and what Python can ask of it: run a range of its cases, reduce the
//! results to optima, simulate its single case with its history, or solve its equilibrium.

use std::time::Duration;

use halfcar_cli::equilibrium_report::equilibrium_report;
use halfcar_cli::table;
use halfcar_core::model::dof;
use halfcar_core::simulate::simulate_observed;
use halfcar_core::sweep::{run_controlled, Control};
use halfcar_core::{Error as CoreError, Outcome};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{columns, matrix, to_node};
use crate::errors::{config_error, config_message, simulation_error};

/// A failed case: its index in sweep order, its status and the reason.
type Failure = (usize, String, String);

/// Two float64 arrays of equal length.
type ArrayPair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// How often a running sweep looks for Ctrl-C and reports progress.
const POLL: Duration = Duration::from_millis(10);

/// A validated configuration: its sweep and every case, ready to run.
#[pyclass(frozen, module = "halfcar._halfcar")]
pub struct Study {
    inner: halfcar_cli::Study,
}

/// Loads and validates the YAML file at `path`.
#[pyfunction]
pub fn load_path(py: Python<'_>, path: &str) -> PyResult<Study> {
    let inner = py.detach(|| halfcar_cli::Study::from_file(std::path::Path::new(path)));
    inner
        .map(|inner| Study { inner })
        .map_err(|e| config_error(py, &e))
}

/// Parses and validates YAML text; `source_name` labels its errors.
#[pyfunction]
#[pyo3(signature = (text, source_name = "<string>"))]
pub fn load_yaml(py: Python<'_>, text: &str, source_name: &str) -> PyResult<Study> {
    let inner = py.detach(|| halfcar_cli::Study::from_yaml(text, source_name));
    inner
        .map(|inner| Study { inner })
        .map_err(|e| config_error(py, &e))
}

/// Validates a configuration given as a dict (the same keys and sweeps as a YAML file).
#[pyfunction]
pub fn load_dict(py: Python<'_>, config: &Bound<'_, PyDict>) -> PyResult<Study> {
    let node =
        to_node(config.as_any(), "").map_err(|e| config_error(py, &e.in_source("<dict>")))?;
    let inner = py.detach(|| halfcar_cli::Study::from_node(node, "<dict>"));
    inner
        .map(|inner| Study { inner })
        .map_err(|e| config_error(py, &e))
}

impl Study {
    fn single_case(&self, py: Python<'_>, call: &str) -> PyResult<&halfcar_core::Case> {
        match self.inner.case_count() {
            1 => Ok(self.inner.first_case()),
            count => Err(config_message(
                py,
                format!(
                    "{}: `{call}` needs a single case, but this configuration sweeps {count} cases; give single values",
                    self.inner.source_name,
                ),
            )),
        }
    }
}

#[pymethods]
impl Study {
    /// Number of cases the configuration expands to.
    #[getter]
    fn case_count(&self) -> usize {
        self.inner.case_count()
    }

    /// The swept keys, in sweep order.
    #[getter]
    fn axis_keys(&self) -> Vec<String> {
        self.inner.axes.iter().map(|a| a.key.clone()).collect()
    }

    /// The column names of `results.csv`.
    #[getter]
    fn columns(&self) -> Vec<String> {
        table::results_columns(&self.inner)
    }

    /// The resolved configuration (every default filled in) as JSON text.
    fn resolved_json(&self) -> String {
        self.inner.resolved().to_string()
    }

    /// Runs cases `start..stop` (all by default) on `threads` workers (all cores by default), with the
    /// GIL released. `progress(done, total)` is called as cases finish; Ctrl-C stops the sweep within
    /// a case's time and raises KeyboardInterrupt. Returns the rows of `results.csv` for those cases as
    /// `{column: values}`, and `(case, status, reason)` for each failed one.
    #[pyo3(signature = (start = None, stop = None, threads = None, progress = None))]
    fn run<'py>(
        &self,
        py: Python<'py>,
        start: Option<usize>,
        stop: Option<usize>,
        threads: Option<usize>,
        progress: Option<Bound<'py, PyAny>>,
    ) -> PyResult<(Bound<'py, PyDict>, Vec<Failure>)> {
        let n = self.inner.case_count();
        let start = start.unwrap_or(0);
        let stop = stop.unwrap_or(n);
        if start > stop || stop > n {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "cases {start}..{stop} are outside 0..{n}"
            )));
        }
        let cases = self.inner.cases(start..stop);
        let total = stop - start;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.unwrap_or(0))
            .build()
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        let control = Control::new();
        let outcomes = std::thread::scope(
            |scope| -> PyResult<Vec<Option<Result<Outcome, CoreError>>>> {
                let worker =
                    scope.spawn(|| pool.install(|| run_controlled(&cases, &control, |_, _| {})));
                let mut reported = None;
                loop {
                    let finished = worker.is_finished()
                        || py.detach(|| {
                            std::thread::sleep(POLL);
                            false
                        });
                    let watched = py.check_signals().and_then(|()| {
                        let done = control.done();
                        match &progress {
                            Some(callback) if reported != Some(done) => {
                                reported = Some(done);
                                callback.call1((done, total)).map(|_| ())
                            }
                            _ => Ok(()),
                        }
                    });
                    if let Err(e) = watched {
                        control.cancel();
                        let _ = py.detach(|| worker.join());
                        return Err(e);
                    }
                    if finished || worker.is_finished() {
                        let outcomes = py.detach(|| worker.join());
                        return outcomes.map_err(|_| {
                            pyo3::exceptions::PyRuntimeError::new_err(
                                "a halfcar worker thread panicked",
                            )
                        });
                    }
                }
            },
        )?;
        if let Some(callback) = &progress {
            if control.done() != 0 || total == 0 {
                callback.call1((total, total))?;
            }
        }
        let outcomes: Vec<Result<Outcome, CoreError>> = outcomes.into_iter().flatten().collect();
        let failures = outcomes
            .iter()
            .enumerate()
            .filter_map(|(k, o)| {
                o.as_ref()
                    .err()
                    .map(|e| (start + k, e.status().to_owned(), e.to_string()))
            })
            .collect();
        let rows = table::results(&self.inner, start, &outcomes);
        Ok((columns(py, &rows)?, failures))
    }

    /// `optimum.csv` and `position_mean.csv` as `{column: values}` (or None where the sweep does
    /// not make them), from each case's seat-acceleration RMS (NaN for a failed case).
    #[pyo3(signature = (rms, threads = None))]
    fn reductions<'py>(
        &self,
        py: Python<'py>,
        rms: Vec<f64>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        if rms.len() != self.inner.case_count() {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "expected {} RMS values, one per case, got {}",
                self.inner.case_count(),
                rms.len()
            )));
        }
        let rms: Vec<Option<f64>> = rms
            .into_iter()
            .map(|v| (!v.is_nan()).then_some(v))
            .collect();
        let out = PyDict::new(py);
        let refined = self
            .inner
            .output
            .refine_optimum
            .then(|| py.detach(|| halfcar_cli::refine::refine(&self.inner, &rms, threads)));
        let optimum = table::optimum(&self.inner, &rms, refined.as_deref())
            .map(|t| columns(py, &t))
            .transpose()?;
        let mean = table::position_mean(&self.inner, &rms)
            .map(|t| columns(py, &t))
            .transpose()?;
        out.set_item("optimum", optimum)?;
        out.set_item("position_mean", mean)?;
        Ok(out)
    }

    /// Simulates the single case with its whole time history (GIL released). Returns a dict of
    /// `t` (n), `states` (n × 14), `accelerations` (n × 7), `road` (n × 4: u_F, u_R, u̇_F, u̇_R),
    /// the history column names, and the case's metrics.
    fn simulate<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let case = self.single_case(py, "simulate")?;
        // Straight into the flat buffers numpy will own: no per-row allocation, no second copy.
        let expected = match case.solver.method {
            halfcar_core::Method::Rk4 => {
                (case.road_signal().duration_s() / case.solver.step_s) as usize + 2
            }
            halfcar_core::Method::Dopri5 => 1024,
        };
        let mut t = Vec::with_capacity(expected);
        let mut states = Vec::with_capacity(expected * 14);
        let mut accelerations = Vec::with_capacity(expected * 7);
        let mut road = Vec::with_capacity(expected * 4);
        let outcome = py
            .detach(|| {
                simulate_observed(case, |s| {
                    t.push(s.t);
                    states.extend(s.state.iter());
                    accelerations.extend(s.derivative.iter().skip(dof::VELOCITY));
                    let r = s.road();
                    road.extend([r.front, r.rear, r.front_rate, r.rear_rate]);
                })
            })
            .map_err(|e| simulation_error(py, &e))?;
        let out = PyDict::new(py);
        out.set_item("t", PyArray1::from_vec(py, t))?;
        out.set_item("states", matrix(py, states, 14)?)?;
        out.set_item("accelerations", matrix(py, accelerations, 7)?)?;
        out.set_item("road", matrix(py, road, 4)?)?;
        let names: Vec<&str> = dof::NAMES
            .iter()
            .chain(dof::VELOCITY_NAMES.iter())
            .copied()
            .collect();
        out.set_item("state_names", PyList::new(py, names)?)?;
        out.set_item(
            "acceleration_names",
            PyList::new(py, dof::ACCELERATION_NAMES)?,
        )?;
        let metrics = PyDict::new(py);
        metrics.set_item("seat_acc_rms_m_s2", outcome.metrics.seat_acc_rms_m_s2)?;
        metrics.set_item("seat_acc_peak_m_s2", outcome.metrics.seat_acc_peak_m_s2)?;
        metrics.set_item("l_cg_m", outcome.body.cg_m)?;
        metrics.set_item("pitch_inertia_kg_m2", outcome.body.pitch_inertia_kg_m2)?;
        metrics.set_item("seat_arm_m", outcome.seat_arm_m)?;
        metrics.set_item("solver_steps", outcome.stats.steps)?;
        metrics.set_item("rhs_evals", outcome.stats.rhs_evals)?;
        if let Some(c) = outcome.metrics.comfort {
            metrics.set_item("seat_acc_wk_rms_m_s2", c.wk_rms_m_s2)?;
            metrics.set_item("seat_vdv_m_s1_75", c.vdv_m_s1_75)?;
            metrics.set_item("seat_mtvv_m_s2", c.mtvv_m_s2)?;
            metrics.set_item("seat_crest_factor", c.crest_factor)?;
            metrics.set_item("comfort", c.comfort())?;
        }
        out.set_item("metrics", metrics)?;
        Ok(out)
    }

    /// The road under the front tyre of the single case: distance from the road's start `x` (m)
    /// and height `u` (m), sampled every centimetre (finer for finer roads) over the whole road.
    fn road_profile<'py>(&self, py: Python<'py>) -> PyResult<ArrayPair<'py>> {
        let case = self.single_case(py, "road_profile")?;
        let (x, u) = py.detach(|| {
            let signal = case.road_signal();
            let speed = case.speed_m_s();
            let length = case.road.length_m();
            let dx = (case.road.shortest_feature_m() / 50.0).min(0.01);
            let n = (length / dx).round() as usize + 1;
            let x: Vec<f64> = (0..n).map(|k| (k as f64 * dx).min(length)).collect();
            let u: Vec<f64> = x.iter().map(|&x| signal.at(x / speed).front).collect();
            (x, u)
        });
        Ok((PyArray1::from_vec(py, x), PyArray1::from_vec(py, u)))
    }

    /// `modes.csv` of every case as `{column: values}`.
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let table = py.detach(|| table::modes(&self.inner));
        columns(py, &table)
    }

    /// The static equilibrium of the single case, as JSON text with the keys of
    /// `halfcar equilibrium --json`.
    fn equilibrium_json(&self, py: Python<'_>) -> PyResult<String> {
        let case = self.single_case(py, "equilibrium")?;
        let report = equilibrium_report(case).map_err(|e| simulation_error(py, &e))?;
        Ok(report.to_string())
    }
}
