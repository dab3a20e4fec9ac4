//! Design studies from Python: the command line's search (`halfcar optimize`), and the objectives
//! of designs chosen by another optimiser (pymoo, optuna, SciPy), each batch one parallel sweep
//! with the GIL released.

use halfcar_core::sweep::Control;
use halfcar_design::table::design_table;
use halfcar_design::{evaluate, optimize, Bound as Limit, DesignSettings, Memo};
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
fn watched<T: Send>(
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

/// `halfcar optimize` without files: `(design.csv, pareto.csv, method)`, the tables as
/// `{column: values}`.
#[pyfunction]
#[pyo3(signature = (study, threads = None))]
pub fn design_optimize<'py>(
    py: Python<'py>,
    study: &Study,
    threads: Option<usize>,
) -> Result<(Bound<'py, PyDict>, Bound<'py, PyDict>, String), Error> {
    let settings = DesignSettings::of(&study.inner)?;
    let found = py.detach(|| {
        watched(threads, |control| {
            optimize(
                &study.inner,
                &settings,
                Memo::new(),
                control,
                &|| {},
                &|_| {},
            )
        })
    })?;
    let designs = design_table(&settings, found.memo.designs());
    let best = design_table(
        &settings,
        found.best.iter().map(|&i| &found.memo.designs()[i]),
    );
    Ok((
        columns(py, &designs)?,
        columns(py, &best)?,
        found.method.to_owned(),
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
