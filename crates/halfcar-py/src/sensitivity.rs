//! Sensitivity studies from Python: `halfcar sensitivity` without files — its samples, each
//! ridden over the duty cycle with the GIL released (here, or on a cluster's workers), and the
//! tables of its analysis.

use halfcar_design::sensitivity::analysis::failed_samples;
use halfcar_design::sensitivity::table::{
    samples_table, second_order_table, sensitivity_table, uncertainty_table,
};
use halfcar_design::sensitivity::{analyse, ride, samples};
use halfcar_design::{evaluate, Evaluated, SensitivitySettings};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::columns;
use crate::design::{watched, DesignRow};
use crate::errors::Error;
use crate::study::Study;

/// The factors' values of every sample the study's `sensitivity:` draws, in its layout.
#[pyfunction]
pub fn sensitivity_samples(study: &Study) -> Result<Vec<Vec<f64>>, Error> {
    let settings = SensitivitySettings::of(&study.inner)?;
    Ok(samples(&settings).values)
}

/// What each of `samples` (factor values, in the order of `sensitivity.factors`) gives, as
/// `DesignRow`s: the rows a cluster's worker returns to `sensitivity_tables`.
#[pyfunction]
#[pyo3(signature = (study, samples, threads = None))]
pub fn sensitivity_rows(
    py: Python<'_>,
    study: &Study,
    samples: Vec<Vec<f64>>,
    threads: Option<usize>,
) -> Result<Vec<DesignRow>, Error> {
    let settings = SensitivitySettings::of(&study.inner)?;
    let n = settings.factors.len();
    if let Some(bad) = samples.iter().find(|s| s.len() != n) {
        return Err(Error::Argument(format!(
            "a sample has {} values; give one per factor ({n})",
            bad.len()
        )));
    }
    let design = settings.as_design();
    let evaluated = py.detach(|| {
        watched(threads, |control| {
            evaluate(&study.inner, &design, &samples, 0, control, &|| {})
        })
    })?;
    evaluated
        .into_iter()
        .map(|e| {
            let e = e.ok_or_else(|| {
                Error::Argument("the study was interrupted before every sample rode".into())
            })?;
            Ok((e.objectives, e.constraints, e.feasible, e.failed_cases))
        })
        .collect()
}

/// `halfcar sensitivity`'s tables as `{name: {column: values}}` (`samples`, and `sensitivity`,
/// `second_order` or `uncertainty` as the method gives them), with `method` and
/// `failed_samples`. `rows` are the samples' rows ridden elsewhere (a cluster), in order; without
/// them every sample rides here.
#[pyfunction]
#[pyo3(signature = (study, rows = None, threads = None))]
pub fn sensitivity_tables<'py>(
    py: Python<'py>,
    study: &Study,
    rows: Option<Vec<DesignRow>>,
    threads: Option<usize>,
) -> Result<Bound<'py, PyDict>, Error> {
    let settings = SensitivitySettings::of(&study.inner)?;
    let drawn = samples(&settings);
    let evaluated: Vec<Evaluated> = match rows {
        Some(rows) => {
            if rows.len() != drawn.values.len() {
                return Err(Error::Argument(format!(
                    "{} rows for {} samples",
                    rows.len(),
                    drawn.values.len()
                )));
            }
            drawn
                .values
                .iter()
                .zip(rows)
                .map(
                    |(values, (objectives, constraints, feasible, failed_cases))| Evaluated {
                        values: values.clone(),
                        objectives,
                        constraints,
                        feasible,
                        failed_cases,
                        generation: 0,
                        first_failure: None,
                    },
                )
                .collect()
        }
        None => {
            let done = py.detach(|| {
                watched(threads, |control| {
                    ride(
                        &study.inner,
                        &settings,
                        &drawn,
                        Vec::new(),
                        control,
                        &|| {},
                        &|_| {},
                    )
                })
            })?;
            if done.stopped {
                return Err(Error::Argument(
                    "the study was interrupted before every sample rode".into(),
                ));
            }
            done.evaluated
        }
    };
    let analysis = analyse(&settings, &drawn, &evaluated);
    let out = PyDict::new(py);
    out.set_item(
        "samples",
        columns(py, &samples_table(&settings, &evaluated))?,
    )?;
    for (name, table) in [
        ("sensitivity", sensitivity_table(&settings, &analysis)),
        ("second_order", second_order_table(&settings, &analysis)),
        ("uncertainty", uncertainty_table(&settings, &analysis)),
    ] {
        if let Some(table) = table {
            out.set_item(name, columns(py, &table)?)?;
        }
    }
    out.set_item("method", settings.method.as_str())?;
    out.set_item("failed_samples", failed_samples(&evaluated))?;
    Ok(out)
}
