//! The work-precision study of the adaptive pairs: for `dopri5`, `tsit5` and `vern6` at rtol 1e-4
//! … 1e-9 (atol a thousandth of it), the whole sinusoid study and the whole humps study on every
//! core, each case's seat RMS against RK4 at 0.01 ms. Writes `benches/work_precision.csv` and
//! `docs/figures/work_precision.svg`. Run from the repository root:
//!
//!     cargo run --release -p halfcar-benches --bin work_precision
//!
//! The RK4 references (a minute or two) are kept in `target/work_precision/` and reused.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;
use std::time::Instant;

use halfcar_benches::svg_chart::{Chart, Series};
use halfcar_core::simulate::{simulate_observed, SEAT_ACCELERATION};
use halfcar_core::{sweep, Case, Method};
use halfcar_study::config::Study;
use rayon::prelude::*;

const TOLERANCES: [f64; 6] = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9];
const REFERENCE_STEP_S: f64 = 1e-5;

fn study_cases(config: &str) -> Vec<Case> {
    let study = Study::from_file(Path::new(config)).unwrap_or_else(|e| panic!("{config}: {e}"));
    (0..study.case_count()).map(|i| study.case(i)).collect()
}

/// Each case's seat RMS by RK4 at 0.01 ms, computed once and kept: `sqrt((1/T) ∫ a² dt)` by the
/// trapezoidal rule over the RK4 grid (spec §7's integral form, the one the adaptive pairs carry).
/// The thesis' sampled mean over the same grid counts `t = 0` and `t = T` as whole samples and so
/// sits about `1/(2N)` — a millionth here — from the integral: as a reference it would floor
/// every error at that.
fn reference(name: &str, cases: &[Case]) -> Vec<f64> {
    let path = format!("target/work_precision/{name}-rk4-1e-5-trapezoid.txt");
    if let Ok(text) = fs::read_to_string(&path) {
        let values: Vec<f64> = text.lines().filter_map(|l| l.parse().ok()).collect();
        if values.len() == cases.len() {
            return values;
        }
    }
    let started = Instant::now();
    let values: Vec<f64> = cases
        .par_iter()
        .map(|c| {
            let mut c = c.clone();
            c.solver.method = Method::Rk4;
            c.solver.step_s = REFERENCE_STEP_S;
            c.solver.max_steps = u64::MAX;
            let (mut integral, mut last) = (0.0, None::<(f64, f64)>);
            simulate_observed(&c, |sample| {
                let a = sample.derivative[SEAT_ACCELERATION];
                if let Some((t, previous)) = last {
                    integral += 0.5 * (previous * previous + a * a) * (sample.t - t);
                }
                last = Some((sample.t, a));
            })
            .expect("RK4 at 0.01 ms rides every case");
            let duration = last.map_or(0.0, |(t, _)| t);
            (integral / duration).sqrt()
        })
        .collect();
    eprintln!(
        "{name}: RK4 reference in {:.1} s",
        started.elapsed().as_secs_f64()
    );
    fs::create_dir_all("target/work_precision").expect("target/ is writable");
    let text: String = values.iter().map(|v| format!("{v:e}\n")).collect();
    fs::write(&path, text).expect("target/ is writable");
    values
}

/// One study by one method at one tolerance.
struct Point {
    study: &'static str,
    method: Method,
    rtol: f64,
    wall_s: f64,
    rhs_evals: u64,
    max_error: f64,
    median_error: f64,
}

fn ride(
    study: &'static str,
    cases: &[Case],
    reference: &[f64],
    method: Method,
    rtol: f64,
) -> Point {
    let cases: Vec<Case> = cases
        .iter()
        .map(|c| {
            let mut c = c.clone();
            c.solver.method = method;
            c.solver.rtol = rtol;
            c.solver.atol = rtol * 1e-3;
            c
        })
        .collect();
    // The best of three runs: the machine is shared.
    let mut wall_s = f64::INFINITY;
    let mut outcomes = Vec::new();
    for _ in 0..3 {
        let started = Instant::now();
        outcomes = sweep::run_all(&cases);
        wall_s = wall_s.min(started.elapsed().as_secs_f64());
    }
    let mut errors: Vec<f64> = outcomes
        .iter()
        .zip(reference)
        .map(|(o, r)| match o {
            Ok(o) => (o.metrics.seat_acc_rms_m_s2 - r).abs() / r,
            Err(_) => f64::INFINITY,
        })
        .collect();
    let rhs_evals = outcomes.iter().flatten().map(|o| o.stats.rhs_evals).sum();
    errors.sort_by(f64::total_cmp);
    Point {
        study,
        method,
        rtol,
        wall_s,
        rhs_evals,
        max_error: errors[errors.len() - 1],
        median_error: errors[errors.len() / 2],
    }
}

fn main() {
    let studies: [(&'static str, &str); 2] = [
        ("sinusoid study", "configs/sine-sweep.yaml"),
        ("humps", "configs/humps.yaml"),
    ];
    let mut points = Vec::new();
    for (name, config) in studies {
        let cases = study_cases(config);
        let reference = reference(&name.replace(' ', "-"), &cases);
        for method in Method::ADAPTIVE {
            for rtol in TOLERANCES {
                let p = ride(name, &cases, &reference, method, rtol);
                eprintln!(
                    "{name}: {} rtol {rtol:e}: {:.3} s, {} RHS, max error {:.2e}, median {:.2e}",
                    method.as_str(),
                    p.wall_s,
                    p.rhs_evals,
                    p.max_error,
                    p.median_error
                );
                points.push(p);
            }
        }
    }
    let mut csv =
        String::from("study,method,rtol,atol,wall_s,rhs_evals,max_rel_error,median_rel_error\n");
    for p in &points {
        let _ = writeln!(
            csv,
            "{},{},{:e},{:e},{:.4},{},{:e},{:e}",
            p.study,
            p.method.as_str(),
            p.rtol,
            p.rtol * 1e-3,
            p.wall_s,
            p.rhs_evals,
            p.max_error,
            p.median_error
        );
    }
    fs::write("benches/work_precision.csv", csv).expect("benches/ is writable");
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut charts = Vec::new();
    for (y_label, value) in [
        (
            "right-hand-side evaluations",
            (|p: &Point| p.rhs_evals as f64) as fn(&Point) -> f64,
        ),
        ("wall time, s", |p: &Point| p.wall_s),
    ] {
        for (name, _) in studies {
            let series = Method::ADAPTIVE
                .iter()
                .map(|&m| Series {
                    label: m.as_str().to_string(),
                    points: points
                        .iter()
                        .filter(|p| p.study == name && p.method == m)
                        .map(|p| (p.max_error, value(p)))
                        .collect(),
                })
                .collect();
            charts.push(Chart {
                title: format!("{name}: {y_label}"),
                x_label: "largest relative error of a case's seat RMS against RK4 at 0.01 ms"
                    .into(),
                y_label: y_label.into(),
                series,
                marker_x: Some(5e-5),
            });
        }
    }
    let title =
        format!("Work against precision, rtol 1e-4 … 1e-9 (atol = rtol/1000), {threads} threads");
    fs::write(
        "docs/figures/work_precision.svg",
        halfcar_benches::svg_chart::render(&title, &charts, 2),
    )
    .expect("benches/ is writable");
}
