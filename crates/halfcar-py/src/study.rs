//! A validated configuration, and what Python can ask of it: run a range of its cases, reduce the
//! results to optima, simulate its single case with its history, or solve its equilibrium.

use halfcar_core::model::dof;
use halfcar_core::simulate::simulate_until;
use halfcar_core::sweep::Control;
use halfcar_study::config::{thinned_rows_bound, MAX_HISTORY_ROWS};
use halfcar_study::equilibrium::EquilibriumReport;
use halfcar_study::summary::Summary;
use halfcar_study::sweep::{sweep, watched, Finished, Watch};
use halfcar_study::table::columns::{ColumnValue, RESULT_COLUMNS};
use halfcar_study::table::{self, Table};
use halfcar_study::table::{history_control_columns, sample_row, HISTORY_WIDTH};
use halfcar_study::thinning::Thinning;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{columns, matrix, to_node};
use crate::equilibrium::Equilibrium;
use crate::errors::Error;

/// A failed case: its index in sweep order, its status and the reason.
type FailedCase = (usize, String, String);

/// The most points `road_profile` samples (two float64 arrays: 160 MB).
const MAX_PROFILE_SAMPLES: usize = 10_000_000;

/// Two float64 arrays of equal length.
type ArrayPair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);
/// `frf.csv` as columns, and the cases without a response.
type FrfColumns<'py> = (Bound<'py, PyDict>, Vec<FailedCase>);

/// A validated configuration: its sweep and every case, ready to run.
#[pyclass(frozen, module = "halfcar._halfcar")]
pub struct Study {
    pub(crate) inner: halfcar_study::Study,
}

/// Loads and validates the YAML file at `path`.
#[pyfunction]
pub fn load_path(py: Python<'_>, path: &str) -> Result<Study, Error> {
    let inner = py.detach(|| {
        halfcar_design::checked(halfcar_study::Study::from_file(std::path::Path::new(path))?)
    })?;
    Ok(Study { inner })
}

/// Parses and validates YAML text; `source_name` labels its errors.
#[pyfunction]
#[pyo3(signature = (text, source_name = "<string>"))]
pub fn load_yaml(py: Python<'_>, text: &str, source_name: &str) -> Result<Study, Error> {
    let inner =
        py.detach(|| halfcar_design::checked(halfcar_study::Study::from_yaml(text, source_name)?))?;
    Ok(Study { inner })
}

/// Validates a configuration given as a dict (the same keys and sweeps as a YAML file).
#[pyfunction]
pub fn load_dict(py: Python<'_>, config: &Bound<'_, PyDict>) -> Result<Study, Error> {
    let node = to_node(config.as_any(), "").map_err(|e| e.in_source("<dict>"))?;
    let inner =
        py.detach(|| halfcar_design::checked(halfcar_study::Study::from_node(node, "<dict>")?))?;
    Ok(Study { inner })
}

/// Raises KeyboardInterrupt (or whatever a signal handler raises) in a thread without the GIL.
pub(crate) fn check_signals() -> Result<(), Error> {
    Ok(Python::attach(|py| py.check_signals())?)
}

impl Study {
    fn single_case(&self, call: &str) -> Result<&halfcar_core::Case, Error> {
        match self.inner.case_count() {
            1 => Ok(self.inner.first_case()),
            count => Err(Error::Unsuitable(format!(
                "{}: `{call}` needs a single case, but this configuration sweeps {count} cases; give single values",
                self.inner.source_name,
            ))),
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
        self.inner
            .axis_keys()
            .into_iter()
            .map(String::from)
            .collect()
    }

    /// The column names of `results.csv`.
    /// The `results.csv` column the optima and position means minimise (`output.objective`).
    #[getter]
    fn objective(&self) -> String {
        self.inner.output.objective.clone()
    }

    #[getter]
    fn columns(&self) -> Vec<String> {
        table::results_columns(&self.inner)
    }

    /// The resolved configuration (every default filled in) as JSON text.
    fn resolved_json(&self) -> String {
        self.inner.resolved().to_string()
    }

    /// Runs cases `start..stop` (all by default) on `threads` workers (all cores by default), with the
    /// GIL released: the study's one watched sweep. `progress(done, total)` is called as cases finish;
    /// Ctrl-C stops the sweep within a case's time and raises KeyboardInterrupt. Returns the rows of
    /// `results.csv` for those cases as `{column: values}`, and `(case, status, reason)` for each
    /// failed one.
    #[pyo3(signature = (start = None, stop = None, threads = None, progress = None))]
    fn run<'py>(
        &self,
        py: Python<'py>,
        start: Option<usize>,
        stop: Option<usize>,
        threads: Option<usize>,
        progress: Option<Py<PyAny>>,
    ) -> Result<(Bound<'py, PyDict>, Vec<FailedCase>), Error> {
        let n = self.inner.case_count();
        let start = start.unwrap_or(0);
        let stop = stop.unwrap_or(n);
        if start > stop || stop > n {
            return Err(Error::Argument(format!(
                "cases {start}..{stop} are outside 0..{n}"
            )));
        }
        let mut rows = Vec::with_capacity(stop - start);
        let mut failures = Vec::new();
        let mut sink = |finished: Finished| -> Result<(), Error> {
            failures.extend(finished.failure);
            rows.push(finished.row);
            Ok(())
        };
        let mut reported = None;
        let mut poll = |done: usize, total: usize| -> Result<(), Error> {
            Python::attach(|py| {
                py.check_signals()?;
                if let Some(callback) = &progress {
                    if reported != Some(done) {
                        reported = Some(done);
                        callback.call1(py, (done, total))?;
                    }
                }
                Ok(())
            })
        };
        let control = Control::new();
        py.detach(|| {
            let watch = Watch {
                poll: &mut poll,
                sink: &mut sink,
            };
            sweep(&self.inner, start..stop, threads, &control, watch)
        })?;
        let failures = failures
            .into_iter()
            .map(|f| (f.case, f.status.as_str().to_owned(), f.reason))
            .collect();
        let table = Table {
            columns: table::results_columns(&self.inner),
            rows,
        };
        Ok((columns(py, &table)?, failures))
    }

    /// GIL released: every case ridden with the battery's fatigue spectra (`metrics.battery_fds`).
    /// Returns `battery_fds.csv` and `position_mean.csv` with the duty cycle's damage (None
    /// where the sweep has no such table) as `{column: values}`, and `(case, status, reason)`
    /// for each failed case. Ctrl-C raises KeyboardInterrupt.
    #[pyo3(signature = (threads = None))]
    fn battery_fds<'py>(
        &self,
        py: Python<'py>,
        threads: Option<usize>,
    ) -> Result<crate::fatigue::BatteryTables<'py>, Error> {
        crate::fatigue::battery_tables(py, &self.inner, &check_signals, threads)
    }

    /// `optimum.csv` and `position_mean.csv` as `{column: values}` (or None where the sweep does
    /// not make them), from each case's seat-acceleration RMS (NaN for a failed case).
    #[pyo3(signature = (rms, threads = None))]
    fn reductions<'py>(
        &self,
        py: Python<'py>,
        rms: PyReadonlyArray1<'py, f64>,
        threads: Option<usize>,
    ) -> Result<Bound<'py, PyDict>, Error> {
        let rms = rms.as_array();
        if rms.len() != self.inner.case_count() {
            return Err(Error::Argument(format!(
                "expected {} RMS values, one per case, got {}",
                self.inner.case_count(),
                rms.len()
            )));
        }
        let rms: Vec<Option<f64>> = rms.iter().map(|&v| (!v.is_nan()).then_some(v)).collect();
        let summary = py.detach(|| {
            watched(
                |stop| Summary::of(&self.inner, &rms, threads, stop),
                &mut check_signals,
            )
        })?;
        let out = PyDict::new(py);
        let as_columns = |t: &Option<Table>| t.as_ref().map(|t| columns(py, t)).transpose();
        out.set_item("optimum", as_columns(&summary.optimum)?)?;
        out.set_item("position_mean", as_columns(&summary.position_mean)?)?;
        Ok(out)
    }

    /// Simulates the single case with its time history (GIL released), a row at most every
    /// `output.history_every_s` (every output point by default). Returns a dict of
    /// `t` (n), `states` (n × 14), `accelerations` (n × 7), `road` (n × 4: u_F, u_R, u̇_F, u̇_R),
    /// for a controlled suspension `control` (n × 2: each damper's coefficient or each
    /// actuator's force, front then rear, named by `control_names`), the history column names,
    /// and the case's metrics.
    fn simulate<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyDict>, Error> {
        let case = self.single_case("simulate")?;
        if case.solver.method == halfcar_core::Method::Spectral {
            return Err(Error::Unsuitable(format!(
                "{}: `simulate` records a time history, which the spectral method does not make; use solver.method: rk4, dopri5, tsit5 or vern6, or halfcar.run for the spectral RMS",
                self.inner.source_name
            )));
        }
        // A step that cannot ride fails as the ride would, before its history is sized.
        case.check_rk4_step()?;
        // Straight into the flat buffers numpy will own: no per-row allocation, no second copy.
        // The bound holds for every run (RK4's grid, the adaptive step budget, the thinning of
        // `output.history_every_s`), so a history that passes it cannot outgrow it.
        let bound = thinned_rows_bound(case, self.inner.output.history_every_s);
        if bound > MAX_HISTORY_ROWS as f64 {
            return Err(Error::Unsuitable(format!(
                "{}: `simulate` would keep a history of more than {MAX_HISTORY_ROWS} rows; shorten the road (`road.length_m`), coarsen `solver.step_s` (RK4) or lower `solver.max_steps` (the adaptive methods)",
                self.inner.source_name
            )));
        }
        let expected = match case.solver.method {
            halfcar_core::Method::Rk4 => bound as usize,
            _ => 1024,
        };
        let reserved = expected.min(1 << 16);
        let mut t = Vec::with_capacity(reserved);
        let mut states = Vec::with_capacity(reserved * 14);
        let mut accelerations = Vec::with_capacity(reserved * 7);
        let mut road = Vec::with_capacity(reserved * 4);
        let mut battery = Vec::with_capacity(reserved);
        let control_names = history_control_columns(case.control.law);
        let mut control = Vec::with_capacity(reserved * control_names.len());
        let outcome = py.detach(|| {
            watched(
                |stop| {
                    let mut keep = |row: &[f64; HISTORY_WIDTH]| {
                        t.push(row[0]);
                        states.extend_from_slice(&row[1..15]);
                        accelerations.extend_from_slice(&row[15..22]);
                        road.extend_from_slice(&row[22..26]);
                        battery.push(row[26]);
                        control.extend_from_slice(&row[27..27 + control_names.len()]);
                    };
                    // `output.history_every_s` thins the rows as in the command line's files,
                    // the ride's last point kept.
                    let mut thinning = Thinning::every(self.inner.output.history_every_s);
                    let mut last_unkept = None;
                    let outcome = simulate_until(case, stop, |s| {
                        let row = sample_row(s);
                        if thinning.keeps(s.t) {
                            keep(&row);
                            last_unkept = None;
                        } else {
                            last_unkept = Some(row);
                        }
                    });
                    if let Some(row) = &last_unkept {
                        keep(row);
                    }
                    outcome
                },
                &mut check_signals,
            )
        })??;
        let out = PyDict::new(py);
        out.set_item("t", PyArray1::from_vec(py, t))?;
        out.set_item("states", matrix(py, states, 14)?)?;
        out.set_item("accelerations", matrix(py, accelerations, 7)?)?;
        out.set_item("road", matrix(py, road, 4)?)?;
        out.set_item("battery_acceleration", PyArray1::from_vec(py, battery))?;
        if !control_names.is_empty() {
            out.set_item("control", matrix(py, control, control_names.len())?)?;
            out.set_item("control_names", PyList::new(py, control_names)?)?;
        }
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
        for column in &RESULT_COLUMNS {
            match (column.value)(&outcome) {
                ColumnValue::Number(x) => metrics.set_item(column.name, x)?,
                ColumnValue::Count(n) => metrics.set_item(column.name, n)?,
                ColumnValue::Words(w) => metrics.set_item(column.name, w)?,
                ColumnValue::Absent => {}
            }
        }
        out.set_item("metrics", metrics)?;
        Ok(out)
    }

    /// The road under the front tyre of the single case: distance from the road's start `x` (m)
    /// and height `u` (m), sampled every centimetre (finer for finer roads) over the whole road.
    fn road_profile<'py>(&self, py: Python<'py>) -> Result<ArrayPair<'py>, Error> {
        let case = self.single_case("road_profile")?;
        let length = case.road.length_m();
        let dx = (case.road.shortest_feature_m() / 50.0).min(0.01);
        let samples = length / dx + 1.0;
        if samples > MAX_PROFILE_SAMPLES as f64 {
            return Err(Error::Unsuitable(format!(
                "{}: `road_profile` would sample this {length} m road at {samples:.3e} points, more than {MAX_PROFILE_SAMPLES}; give a shorter `road.length_m`",
                self.inner.source_name
            )));
        }
        let (x, u) = py.detach(|| {
            let signal = case.road_signal();
            let speed = case.speed_m_s();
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

    /// `frf.csv` of every case as `{column: values}`, and the `(case, status, reason)` of each
    /// case without a response.
    fn frf<'py>(&self, py: Python<'py>) -> Result<FrfColumns<'py>, Error> {
        table::frf_refusal(&self.inner)?;
        let Some((table, failures)) = py.detach(|| table::frf_table(&self.inner)) else {
            return Err(Error::Unsuitable(format!(
                "the frequency response of {} cases at {} frequencies would hold more than {} rows in memory; sweep fewer cases or frf.points, or write frf.csv with `halfcar frf`, which streams it",
                self.inner.case_count(),
                self.inner.frf.points,
                table::MAX_FRF_ROWS
            )));
        };
        let failures = failures
            .into_iter()
            .map(|f| (f.case, f.status.as_str().to_owned(), f.reason))
            .collect();
        Ok((columns(py, &table)?, failures))
    }

    /// `halfcar road --json` of the study as JSON text: one object, or a list where roads are
    /// swept (each road described once, with the GIL released).
    fn road_json(&self, py: Python<'_>) -> String {
        py.detach(|| halfcar_study::roads::roads_json(&self.inner).to_string())
    }

    /// `halfcar control --json`'s designs as JSON text: the LQR design of every distinct vehicle
    /// whose `control.law` is `lqr` (designed with the GIL released).
    fn control_json(&self, py: Python<'_>) -> Result<String, Error> {
        let reports = py
            .detach(|| halfcar_study::lqr_report::lqr_reports(&self.inner))
            .map_err(|e| e.in_source(&self.inner.source_name))?;
        let mut designs = Vec::with_capacity(reports.len());
        for report in reports {
            designs.push(report?);
        }
        Ok(serde_json::to_string(&designs).unwrap_or_default())
    }

    /// `equilibrium.csv` of the study as `{column: values}`: one row per distinct vehicle.
    fn equilibria<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let table = py.detach(|| table::equilibria(&self.inner));
        columns(py, &table)
    }

    /// The static equilibrium of the single case.
    fn equilibrium(&self) -> Result<Equilibrium, Error> {
        let case = self.single_case("equilibrium")?;
        Ok(Equilibrium::from(EquilibriumReport::of(case)?))
    }
}
