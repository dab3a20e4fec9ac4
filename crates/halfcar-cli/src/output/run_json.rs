//! `run.json`: what was run, how, by which version, and what failed.

use std::time::Duration;

use serde_json::{json, Value};

use halfcar_study::config::battery_duty::CycleLength;
use halfcar_study::keys::SEAT_OFFSET_KEY;
use halfcar_study::{CaseFailure, Study};

use crate::output::report::Report;

/// The run's description: the fully resolved configuration, the seat-offset mode, the solver, the
/// program version, the case count, the wall time, and one line per failed case.
pub fn describe(study: &Study, report: &Report) -> Value {
    let resolved = study.resolved();
    let seat_offset = match study.axis(SEAT_OFFSET_KEY) {
        Some(a) => json!(study.axes()[a].labels),
        None => json!(study.first_case().model.seat_offset.as_str()),
    };
    let failures = failures_json(study, &report.failures);
    json!({
        "program": "halfcar",
        "version": env!("CARGO_PKG_VERSION"),
        "config": study.source_name,
        "seat_offset": seat_offset,
        "solver": resolved.get("solver").cloned().unwrap_or_default(),
        "sweep": sweep_json(study),
        "case_count": study.case_count(),
        "failed_count": report.failed(),
        "threads": report.threads,
        "resumed_cases": report.resumed,
        "wall_time_s": report.wall_time.as_secs_f64(),
        "failures": failures,
        "battery_duty": battery_duty_json(study),
        "resolved": resolved,
    })
}

/// The battery's life and test (`metrics.battery_fds`), which the cases do not hold and
/// `resolved` therefore lacks; null without the spectra.
fn battery_duty_json(study: &Study) -> Value {
    let Some(duty) = &study.battery_duty else {
        return Value::Null;
    };
    let life = match duty.cycle {
        CycleLength::Hours(h) => json!({ "duration_h": h }),
        CycleLength::Kilometres(km) => json!({ "distance_km": km }),
    };
    let test = duty.test.as_ref().map(|t| {
        json!({
            "file": t.file,
            "duration_h": t.duration_h,
            "frequency_hz": t.points.iter().map(|p| p.0).collect::<Vec<_>>(),
            "psd_g2_hz": t.points.iter().map(|p| p.1).collect::<Vec<_>>(),
        })
    });
    json!({ "life": life, "test": test })
}

/// Every swept key with its values, in column order; a key zipped with another names it
/// (`zip_with`).
fn sweep_json(study: &Study) -> Vec<Value> {
    study
        .axes()
        .iter()
        .flat_map(|axis| {
            axis.members().map(move |m| {
                if m.key == axis.key {
                    json!({ "key": m.key, "values": m.labels })
                } else {
                    json!({ "key": m.key, "values": m.labels, "zip_with": axis.key })
                }
            })
        })
        .collect()
}

/// One line per failed case: its index, its swept values, status and reason.
fn failures_json(study: &Study, failures: &[CaseFailure]) -> Vec<Value> {
    failures
        .iter()
        .map(|f| {
            let labels: serde_json::Map<String, Value> = study
                .keyed_labels(f.case)
                .into_iter()
                .map(|(key, label)| (key.to_owned(), json!(label)))
                .collect();
            json!({ "case": f.case, "values": labels, "status": f.status.as_str(), "reason": f.reason })
        })
        .collect()
}

/// `run.json` of `halfcar frf`: what was linearised, at which frequencies, what failed.
pub fn describe_frf(study: &Study, failures: &[CaseFailure], wall_time: Duration) -> Value {
    json!({
        "program": "halfcar",
        "command": "frf",
        "version": env!("CARGO_PKG_VERSION"),
        "config": study.source_name,
        "frf": study.frf,
        "sweep": sweep_json(study),
        "case_count": study.case_count(),
        "failed_count": failures.len(),
        "wall_time_s": wall_time.as_secs_f64(),
        "failures": failures_json(study, failures),
        "resolved": study.resolved(),
    })
}

/// `run.json` of `halfcar optimize`: the design searched, how, what it found, what it cost.
pub fn describe_optimize(
    study: &Study,
    settings: &halfcar_design::DesignSettings,
    found: &halfcar_design::Optimized,
    baseline: Option<&halfcar_design::Evaluated>,
    threads: usize,
    resumed: usize,
    wall_time: Duration,
) -> Value {
    let design = |e: &halfcar_design::Evaluated| {
        let values: serde_json::Map<String, Value> = settings
            .variables
            .iter()
            .zip(&e.values)
            .map(|(v, x)| (v.key.clone(), json!(x)))
            .chain(
                settings
                    .value_columns()
                    .into_iter()
                    .zip(e.objectives.iter().chain(&e.constraints))
                    .map(|(c, x)| (c, json!(x))),
            )
            .collect();
        json!({ "values": values, "feasible": e.feasible, "failed_cases": e.failed_cases })
    };
    let variables: Vec<Value> = settings
        .variables
        .iter()
        .map(|v| json!({ "key": v.key, "min": v.min, "max": v.max }))
        .collect();
    let constraints: Vec<Value> = settings
        .constraints
        .iter()
        .map(|c| match c.bound {
            halfcar_design::Bound::Max(x) => json!({ "column": c.column, "max": x }),
            halfcar_design::Bound::Min(x) => json!({ "column": c.column, "min": x }),
        })
        .collect();
    json!({
        "program": "halfcar",
        "command": "optimize",
        "version": env!("CARGO_PKG_VERSION"),
        "config": study.source_name,
        "method": found.method.as_str(),
        "design": {
            "variables": variables,
            "objectives": settings.objectives,
            "aggregate": settings.aggregate.as_str(),
            "constraints": constraints,
            "seed": settings.seed,
            "population": settings.population,
            "generations": settings.generations,
            "scan_points": settings.scan_points,
            "iterations": settings.iterations,
            "robust": settings.robust.as_ref().map(|r| json!({
                "uncertain": r.factors.iter().map(|f| f.key.clone()).collect::<Vec<_>>(),
                "samples": r.samples,
                "statistic": r.statistic.as_str(),
            })),
        },
        "duty_cycle": sweep_json(study),
        "cases_per_design": study.case_count(),
        "designs_evaluated": found.memo.len(),
        "feasible_designs": found.memo.designs().iter().filter(|d| d.feasible).count(),
        "result_size": found.best.len(),
        "baseline": baseline.map(design),
        "threads": threads,
        "resumed_designs": resumed,
        "wall_time_s": wall_time.as_secs_f64(),
        "resolved": study.resolved(),
    })
}

/// `run.json` of `halfcar sensitivity`: the settings, the duty cycle and what was ridden.
pub fn describe_sensitivity(
    study: &Study,
    settings: &halfcar_design::SensitivitySettings,
    samples: usize,
    failed_samples: usize,
    threads: usize,
    resumed: usize,
    wall_time: Duration,
) -> Value {
    use halfcar_design::sensitivity::Law;
    let factors: Vec<Value> = settings
        .factors
        .iter()
        .map(|f| {
            let law = match f.law {
                Law::Uniform { min, max } => {
                    json!({ "distribution": "uniform", "min": min, "max": max })
                }
                Law::Normal { mean, sd } => {
                    json!({ "distribution": "normal", "mean": mean, "sd": sd })
                }
                Law::Lognormal { mu, sigma } => {
                    json!({ "distribution": "lognormal", "mu": mu, "sigma": sigma })
                }
                Law::Realisations(n) => json!({ "realisations": n }),
            };
            json!({ "key": f.key, "law": law })
        })
        .collect();
    json!({
        "program": "halfcar",
        "command": "sensitivity",
        "version": env!("CARGO_PKG_VERSION"),
        "config": study.source_name,
        "sensitivity": {
            "method": settings.method.as_str(),
            "factors": factors,
            "outputs": settings.outputs,
            "aggregate": settings.aggregate.as_str(),
            "samples": settings.samples,
            "second_order": settings.second_order,
            "levels": settings.levels,
            "trajectories": settings.trajectories,
            "seed": settings.seed,
            "bootstrap": settings.bootstrap,
            "confidence": settings.confidence,
        },
        "duty_cycle": sweep_json(study),
        "cases_per_sample": study.case_count(),
        "samples_ridden": samples,
        "failed_samples": failed_samples,
        "resumed_samples": resumed,
        "threads": threads,
        "wall_time_s": wall_time.as_secs_f64(),
        "resolved": study.resolved(),
    })
}
