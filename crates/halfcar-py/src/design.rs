//! Design studies from Python: the command line's search (`halfcar optimize`), and the objectives
//! of designs chosen by another optimiser (pymoo, optuna, SciPy), each batch one parallel sweep
//! with the GIL released.

use halfcar_core::sweep::Control;
use halfcar_design::table::design_table;
use halfcar_design::{evaluate, optimize_with, Bound as Limit, DesignSettings, Evaluated, Memo};
use halfcar_study::sweep::pool;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::columns;
use crate::errors::Error;
use crate::study::{check_signals, Study};

/// How often a running search looks for Ctrl-C.
const POLL: std::time::Duration = std::time::Duration::from_millis(20);

/// Runs `work` on `threads` workers in a thread of its own while this one watches for signals: a
/// Ctrl-C cancels the control (the search stops within a case's time) and is raised.
pub fn watched<T: Send>(
    threads: Option<usize>,
    work: impl FnOnce(&Control) -> T + Send,
) -> Result<T, Error> {
    let workers = pool(threads)?;
    let control = Control::new();
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| workers.install(|| work(&control)));
        let mut outcome = Ok(());
        while !worker.is_finished() {
            if outcome.is_ok() {
                outcome = check_signals();
                if outcome.is_err() {
                    control.cancel();
                }
            }
            std::thread::sleep(POLL);
        }
        let result = worker
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        outcome.map(|()| result)
    })
}

/// The keys of the study's design variables, in order.
#[pyfunction]
pub fn design_variables(study: &Study) -> Result<Vec<String>, Error> {
    let settings = DesignSettings::of(&study.inner)?;
    Ok(settings.variables.into_iter().map(|v| v.key).collect())
}

/// The study's design as `{variables: [(key, min, max)], objectives: [column],
/// constraints: [(column, "max" or "min", limit)]}`.
#[pyfunction]
pub fn design_settings<'py>(py: Python<'py>, study: &Study) -> Result<Bound<'py, PyDict>, Error> {
    let settings = DesignSettings::of(&study.inner)?;
    let out = PyDict::new(py);
    let variables: Vec<(String, f64, f64)> = settings
        .variables
        .iter()
        .map(|v| (v.key.clone(), v.min, v.max))
        .collect();
    let constraints: Vec<(String, &str, f64)> = settings
        .constraints
        .iter()
        .map(|c| match c.bound {
            Limit::Max(x) => (c.column.clone(), "max", x),
            Limit::Min(x) => (c.column.clone(), "min", x),
        })
        .collect();
    out.set_item("variables", variables)?;
    out.set_item("objectives", settings.objectives.clone())?;
    out.set_item("constraints", constraints)?;
    Ok(out)
}

/// What a design gave, as it crosses to Python and back (to a cluster's workers, say): its
/// objectives, its constrained columns' worst cases, whether it is feasible, its failed cases.
pub type DesignRow = (Vec<Option<f64>>, Vec<Option<f64>>, bool, usize);

/// `halfcar optimize` without files: `(design.csv, pareto.csv, method)`, the tables as
/// `{column: values}`. With `evaluate_batch`, each batch of new designs (a list of value lists) is
/// handed to it, and it returns one `DesignRow` per design, as `design_rows` gives them.
#[pyfunction]
#[pyo3(signature = (study, threads = None, evaluate_batch = None))]
pub fn design_optimize<'py>(
    py: Python<'py>,
    study: &Study,
    threads: Option<usize>,
    evaluate_batch: Option<Py<PyAny>>,
) -> Result<(Bound<'py, PyDict>, Bound<'py, PyDict>, String), Error> {
    let settings = DesignSettings::of(&study.inner)?;
    let failed: std::sync::Mutex<Option<PyErr>> = std::sync::Mutex::new(None);
    let external = |designs: &[Vec<f64>], step: usize| -> Vec<Option<Evaluated>> {
        let Some(callback) = &evaluate_batch else {
            return vec![None; designs.len()];
        };
        let rows = Python::attach(|py| -> PyResult<Vec<DesignRow>> {
            callback.call1(py, (designs.to_vec(),))?.extract(py)
        });
        let refuse = |e: PyErr| {
            *failed.lock().unwrap_or_else(|p| p.into_inner()) = Some(e);
            vec![None; designs.len()]
        };
        match rows {
            Ok(rows) if rows.len() == designs.len() => designs
                .iter()
                .zip(rows)
                .map(
                    |(values, (objectives, constraints, feasible, failed_cases))| {
                        Some(Evaluated {
                            values: values.clone(),
                            objectives,
                            constraints,
                            feasible,
                            failed_cases,
                            generation: step,
                            first_failure: None,
                        })
                    },
                )
                .collect(),
            Ok(rows) => refuse(pyo3::exceptions::PyValueError::new_err(format!(
                "evaluate_batch returned {} rows for {} designs",
                rows.len(),
                designs.len()
            ))),
            Err(e) => refuse(e),
        }
    };
    let external: Option<halfcar_design::ExternalEvaluator<'_>> =
        evaluate_batch.as_ref().map(|_| &external as _);
    let found = py.detach(|| {
        watched(threads, |control| {
            optimize_with(
                &study.inner,
                &settings,
                Memo::new(),
                control,
                &|| {},
                &|_| {},
                external,
            )
        })
    })?;
    if let Some(e) = failed.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(Error::Python(e));
    }

    let designs = design_table(&settings, found.memo.designs());
    let best = design_table(
        &settings,
        found.best.iter().map(|&i| &found.memo.designs()[i]),
    );
    Ok((
        columns(py, &designs)?,
        columns(py, &best)?,
        found.method.as_str().to_owned(),
    ))
}

/// The rows of `design.csv` for `designs` (one list of variable values each, in the order of
/// `design.variables`), ridden in one sweep.
#[pyfunction]
#[pyo3(signature = (study, designs, threads = None))]
pub fn design_evaluate<'py>(
    py: Python<'py>,
    study: &Study,
    designs: Vec<Vec<f64>>,
    threads: Option<usize>,
) -> Result<Bound<'py, PyDict>, Error> {
    let settings = DesignSettings::of(&study.inner)?;
    let n = settings.variables.len();
    if let Some(bad) = designs.iter().find(|d| d.len() != n) {
        return Err(Error::Argument(format!(
            "a design has {} values; give one per variable ({n})",
            bad.len()
        )));
    }
    let evaluated = py.detach(|| {
        watched(threads, |control| {
            evaluate(&study.inner, &settings, &designs, 0, control, &|| {})
        })
    })?;
    let evaluated: Option<Vec<_>> = evaluated.into_iter().collect();
    let evaluated = evaluated.ok_or_else(|| {
        Error::Argument("the evaluation was interrupted before every design rode".into())
    })?;
    Ok(columns(py, &design_table(&settings, &evaluated))?)
}

/// What each of `designs` gives, as `DesignRow`s: the rows a cluster's worker returns to
/// `design_optimize`'s `evaluate_batch`.
#[pyfunction]
#[pyo3(signature = (study, designs, threads = None))]
pub fn design_rows(
    py: Python<'_>,
    study: &Study,
    designs: Vec<Vec<f64>>,
    threads: Option<usize>,
) -> Result<Vec<DesignRow>, Error> {
    let settings = DesignSettings::of(&study.inner)?;
    let evaluated = py.detach(|| {
        watched(threads, |control| {
            evaluate(&study.inner, &settings, &designs, 0, control, &|| {})
        })
    })?;
    evaluated
        .into_iter()
        .map(|e| {
            let e = e.ok_or_else(|| {
                Error::Argument("the evaluation was interrupted before every design rode".into())
            })?;
            Ok((e.objectives, e.constraints, e.feasible, e.failed_cases))
        })
        .collect()
}
