//! `halfcar control`: the LQR design of each distinct vehicle of a configuration whose
//! `control.law` is `lqr` — the matrices exactly as they enter the Riccati equation, its
//! solution, the gain and the closed-loop poles.

use std::path::Path;

use halfcar_study::lqr_report::{lqr_reports, LqrReport};
use halfcar_study::Study;

use crate::commands::{exit, CommandError};

/// Prints the LQR design of every distinct vehicle of `config`, as JSON (every matrix) or as a
/// table of the gain and the poles.
pub fn control(config: &Path, as_json: bool) -> Result<u8, CommandError> {
    let study = halfcar_design::checked(Study::from_file(config)?)?;
    let mut reports = Vec::new();
    for report in lqr_reports(&study).map_err(|e| e.in_source(&study.source_name))? {
        reports.push(report?);
    }
    if as_json {
        let json = serde_json::json!({ "designs": reports });
        println!("{}", serde_json::to_string_pretty(&json)?);
        return Ok(exit::OK);
    }
    for (i, report) in reports.iter().enumerate() {
        if i > 0 {
            println!();
        }
        print_design(report);
    }
    Ok(exit::OK)
}

/// The gain `K` by state and the closed-loop poles as frequencies and damping ratios.
fn print_design(report: &LqrReport) {
    let case: Vec<String> = report
        .case
        .iter()
        .map(|(key, value)| format!("{key} = {value}"))
        .collect();
    if case.is_empty() {
        println!("LQR design");
    } else {
        println!("LQR design for {}", case.join(", "));
    }
    println!(
        "  gain K (u = -K (x - x0)), N per unit of each state:\n  {:<24} {:>22} {:>22}",
        "state", report.inputs[0], report.inputs[1]
    );
    for (s, state) in report.states.iter().enumerate() {
        println!(
            "  {state:<24} {:>22.6e} {:>22.6e}",
            report.k[0][s], report.k[1][s]
        );
    }
    println!(
        "  closed-loop poles:\n  {:>14} {:>14} {:>14} {:>10}",
        "re (1/s)", "im (rad/s)", "frequency (Hz)", "damping"
    );
    for pole in &report.poles {
        let magnitude = pole.re.hypot(pole.im);
        println!(
            "  {:>14.6} {:>14.6} {:>14.4} {:>10.4}",
            pole.re,
            pole.im,
            magnitude / (2.0 * std::f64::consts::PI),
            -pole.re / magnitude
        );
    }
    println!(
        "  Riccati residual {:.2e} (relative)",
        report.riccati_relative_residual
    );
}
