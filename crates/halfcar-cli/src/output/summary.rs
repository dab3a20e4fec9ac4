//! The closing lines of a run: cases, failures with what to do about them, wall time, where the
//! files are, and the best battery position of each scenario.

use std::path::Path;

use halfcar_core::{Method, Status};
use halfcar_study::summary::Summary;
use halfcar_study::Study;

use crate::output::report::Report;

/// Scenarios beyond this many are not listed one by one (optimum.csv has them all).
const MAX_LISTED: usize = 40;

/// Prints the closing lines to standard error.
pub fn print(study: &Study, report: &Report, summary: &Summary, dir: &Path) {
    let failed = report.failed();
    let plural = |n: usize| if n == 1 { "" } else { "s" };
    let resumed = if report.resumed > 0 {
        format!(", {} resumed", report.resumed)
    } else {
        String::new()
    };
    eprintln!(
        "halfcar: {} case{} ({failed} failed{resumed}) in {:.2} s on {} thread{}; results in {}",
        study.case_count(),
        plural(study.case_count()),
        report.wall_time.as_secs_f64(),
        report.threads,
        plural(report.threads),
        dir.display()
    );
    if failed > 0 {
        eprintln!("halfcar: {}", failure_advice(study, report));
    }
    let best = summary.best_positions();
    if best.len() <= MAX_LISTED {
        for b in best {
            let scenario: Vec<String> = b
                .scenario
                .iter()
                .map(|(key, value)| format!("{key} = {value}"))
                .collect();
            // To the millimetre: the refinement's last digits say nothing a designer uses.
            eprintln!(
                "  best battery position {:.3} m ({} = {:.4}){}{}",
                b.position_m,
                summary.objective,
                b.rms_m_s2,
                if scenario.is_empty() { "" } else { " for " },
                scenario.join(", ")
            );
        }
    }
}

/// What to do about the failed cases, in a vehicle engineer's words.
pub fn failure_advice(study: &Study, report: &Report) -> String {
    let count = |status: Status| {
        report
            .failures
            .iter()
            .filter(|f| f.status == status)
            .count()
    };
    let mut advice = Vec::new();
    let diverged_rk4: Vec<f64> = report
        .failures
        .iter()
        .filter(|f| f.status == Status::Diverged)
        .map(|f| study.case(f.case).solver)
        .filter(|solver| solver.method == Method::Rk4)
        .map(|solver| solver.step_s)
        .collect();
    if let Some(h) = diverged_rk4.iter().copied().reduce(f64::max) {
        advice.push(format!(
            "{} case(s) diverged: RK4 step {h:e} s is unstable here; use `solver.method: dopri5` or `solver.step_s` <= {:e}",
            diverged_rk4.len(),
            h / 10.0
        ));
    }
    let other_diverged = count(Status::Diverged) - diverged_rk4.len();
    if other_diverged > 0 {
        advice.push(format!(
            "{other_diverged} case(s) diverged with Dormand-Prince: the motion grows without bound; check the parameters"
        ));
    }
    let words = [
        (
            Status::MaxSteps,
            "ran out of steps: raise `solver.max_steps` or loosen `solver.rtol`",
        ),
        (
            Status::StepUnderflow,
            "needed a vanishing step: loosen `solver.rtol` and `solver.atol`",
        ),
        (
            Status::NoEquilibrium,
            "have no static equilibrium: is a spring too soft for its load?",
        ),
    ];
    for (status, what) in words {
        let n = count(status);
        if n > 0 {
            advice.push(format!("{n} case(s) {what}"));
        }
    }
    format!(
        "{}; every failure and its reason is in run.json",
        advice.join("; ")
    )
}
