//! `halfcar control` and Python's `halfcar.control`: the LQR design of each distinct vehicle of a
//! study — the linearised `A`, `B`, `C`, `D`, the cost's `Q`, `R`, `N` exactly as they enter the
//! Riccati equation, its solution `P`, the gain `K` and the closed-loop poles.

use std::collections::BTreeMap;

use halfcar_core::control::lqr::{LqrDesign, INPUTS, OUTPUTS};
use halfcar_core::control::Law;
use halfcar_core::model::dof;
use halfcar_core::Error as CoreError;
use serde::Serialize;

use crate::config::error::ConfigError;
use crate::config::Study;
use crate::sub_sweep::{is_vehicle_key, SubSweep};

/// A matrix as rows of numbers.
pub type Rows = Vec<Vec<f64>>;

/// One closed-loop pole, 1/s.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Pole {
    /// Real part (negative: the mode decays).
    pub re: f64,
    /// Imaginary part, rad/s.
    pub im: f64,
}

/// The LQR design of one vehicle. Serialised, it is one object of `halfcar control --json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LqrReport {
    /// The swept keys that set this vehicle and its cost, with their values (empty for a single
    /// case).
    pub case: BTreeMap<String, String>,
    /// The states, as `history.csv` orders them (measured from the static equilibrium).
    pub states: Vec<&'static str>,
    /// The inputs: each actuator's force, N.
    pub inputs: Vec<&'static str>,
    /// The weighted outputs.
    pub outputs: Vec<&'static str>,
    /// `A`, 14 × 14.
    pub a: Rows,
    /// `B`, 14 × 2.
    pub b: Rows,
    /// `C`, 7 × 14.
    pub c: Rows,
    /// `D`, 7 × 2.
    pub d: Rows,
    /// `Q = Cᵀ W C`.
    pub q: Rows,
    /// `R = ρ I + Dᵀ W D`.
    pub r: Rows,
    /// `N = Cᵀ W D`.
    pub n: Rows,
    /// The Riccati equation's stabilising solution.
    pub p: Rows,
    /// `K = R⁻¹ (Bᵀ P + Nᵀ)`, 2 × 14: `u = −K (x − x₀)`.
    pub k: Rows,
    /// The eigenvalues of `A − B K`.
    pub poles: Vec<Pole>,
    /// The Riccati equation's residual at `P`, relative to its terms.
    pub riccati_relative_residual: f64,
}

/// Whether the swept key `key` changes an LQR design: the vehicle, the model or the control.
fn is_design_key(key: &str) -> bool {
    is_vehicle_key(key) || key.starts_with("control.")
}

/// The LQR design of every distinct vehicle and cost of `study` whose law is `lqr`; refused,
/// naming `control.law`, when none is.
pub fn lqr_reports(study: &Study) -> Result<Vec<Result<LqrReport, CoreError>>, ConfigError> {
    let designs = SubSweep::of(study, is_design_key);
    let reports: Vec<Result<LqrReport, CoreError>> = (0..designs.len())
        .filter_map(|r| {
            let case = study.case(designs.case_of(study, r));
            (case.control.law == Law::Lqr).then(|| {
                let design = LqrDesign::of(&case.model(), &case.control.lqr)?;
                Ok(report(
                    designs.labels(study, r).into_iter().collect(),
                    &design,
                ))
            })
        })
        .collect();
    if reports.is_empty() {
        return Err(ConfigError::new(
            "control.law",
            None,
            format!(
                "`halfcar control` reports an LQR design, and no case of {} has `control.law: lqr` (it is `{}`)",
                study.source_name,
                study.first_case().control.law.as_str()
            ),
        ));
    }
    Ok(reports)
}

fn report(case: BTreeMap<String, String>, design: &LqrDesign) -> LqrReport {
    let rows = |m: &halfcar_core::control::lqr::Matrix| -> Rows {
        (0..m.nrows())
            .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
            .collect()
    };
    LqrReport {
        case,
        states: dof::NAMES
            .iter()
            .chain(dof::VELOCITY_NAMES.iter())
            .copied()
            .collect(),
        inputs: INPUTS.to_vec(),
        outputs: OUTPUTS.to_vec(),
        a: rows(&design.a),
        b: rows(&design.b),
        c: rows(&design.c),
        d: rows(&design.d),
        q: rows(&design.q),
        r: rows(&design.r),
        n: rows(&design.n),
        p: rows(&design.p),
        k: rows(&design.k),
        poles: design
            .poles
            .iter()
            .map(|p| Pole { re: p.re, im: p.im })
            .collect(),
        riccati_relative_residual: design.relative_residual,
    }
}
