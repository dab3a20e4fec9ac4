//! The one error type of `halfcar-core`.

use crate::Status;

/// Everything that can go wrong in the core: an invalid parameter, or a case that fails numerically.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter lies outside its valid range. `path` is its dotted key (`vehicle.seat.mass_kg`).
    #[error("{path} = {} is invalid: it must be {expected}", readable(*.value))]
    InvalidParameter {
        /// Dotted key path of the parameter, as in the configuration file.
        path: String,
        /// The offending value.
        value: f64,
        /// What a valid value is, in words (`a finite number > 0`).
        expected: &'static str,
    },
    /// A parameter lies outside the range in which the model means anything.
    #[error("{path} = {} is outside {} … {}: {why}", readable(*.value), readable(*.low), readable(*.high))]
    OutOfRange {
        /// Dotted key path of the parameter.
        path: String,
        /// The offending value.
        value: f64,
        /// The lowest valid value.
        low: f64,
        /// The highest valid value.
        high: f64,
        /// What the range stands for, in words.
        why: &'static str,
    },
    /// A parameter that names one of a fixed set of choices names none of them.
    #[error("{path} = `{value}` is not one of {valid}")]
    InvalidChoice {
        /// Dotted key of the parameter.
        path: String,
        /// What was given.
        value: String,
        /// The valid choices, in words.
        valid: &'static str,
    },
    /// A measured road profile is unusable.
    #[error("{file}, data row {row}: {reason}")]
    InvalidProfile {
        /// The profile's file.
        file: String,
        /// The data row (1 = the first after the header).
        row: usize,
        /// What is wrong and what would be valid.
        reason: String,
    },
    /// A spring with a negative cubic term loses all stiffness within the deflections the study can
    /// reach (its force stops growing with deflection).
    #[error("{path} = {} softens the spring to zero stiffness at |δ| = {zero_stiffness_at_m:.3} m, within the {reach_m:.3} m this study can reach (static load plus three road heights); use a cubic term >= {minimum:.6e}, or set model.allow_softening: true", readable(*.cubic))]
    SofteningSpring {
        /// Dotted key of the cubic term.
        path: String,
        /// The cubic stiffness, N/m³.
        cubic: f64,
        /// Deflection at which the tangent stiffness reaches zero, m.
        zero_stiffness_at_m: f64,
        /// Deflection the study may reach, m.
        reach_m: f64,
        /// The most negative cubic term that stays stiff over that reach, N/m³.
        minimum: f64,
    },
    /// The RK4 step is too coarse to resolve the road's shortest feature.
    #[error("solver.step_s = {step_s} is too coarse for this road: its shortest feature passes in {feature_s:.4e} s; use solver.step_s <= {limit_s:.4e} (ten steps per feature) or solver.method: dopri5")]
    StepTooCoarse {
        /// The step, s.
        step_s: f64,
        /// Time the shortest road feature takes to pass, s.
        feature_s: f64,
        /// The largest step that resolves it, s.
        limit_s: f64,
    },
    /// RK4 at this step would take more steps over the road than the step budget allows.
    #[error("solver.step_s = {step_s:e} takes {steps:.3e} RK4 steps over this {duration_s:.4} s ride, more than the {max_steps} an RK4 ride may take (hours of work); use a coarser step, a shorter road, or an adaptive method (solver.method: vern6)")]
    StepBudget {
        /// The step, s.
        step_s: f64,
        /// The steps it would take.
        steps: f64,
        /// The ride's duration, s.
        duration_s: f64,
        /// The budget (`solver.max_steps`).
        max_steps: u64,
    },
    /// Newton's method for the static equilibrium (spec §5) did not converge.
    #[error("static equilibrium did not converge: residual {residual:.3e} N after {iterations} Newton iterations")]
    EquilibriumNotConverged {
        /// Iterations taken.
        iterations: usize,
        /// Largest force residual at the last iterate, N.
        residual: f64,
    },
    /// The state became NaN or infinite: the integrator is unstable for this case.
    #[error(
        "the state became non-finite at t = {t} s (step {step:.3e} s): the integration diverged"
    )]
    Diverged {
        /// Time of the last finite state, s.
        t: f64,
        /// Step size in use when it diverged, s.
        step: f64,
    },
    /// The adaptive integrator used up its step budget.
    #[error("the step budget of {steps} steps ran out at t = {t} s")]
    MaxSteps {
        /// Time reached, s.
        t: f64,
        /// The budget (`solver.max_steps`).
        steps: u64,
    },
    /// The eigenvalues of the model linearised at its static equilibrium (spec §5) did not
    /// converge: its matrix spans more orders of magnitude than double precision resolves.
    #[error("the modes of the linearised model did not converge after {iterations} QR iterations: its stiffnesses and masses span too many orders of magnitude")]
    ModesNotConverged {
        /// Iterations taken.
        iterations: usize,
    },
    /// A switching (semi-active) or saturating law asked of the frequency domain, which needs
    /// the closed loop to be linear.
    #[error("control.law = {law} is not linear ({why}): the frequency response and solver.method: spectral need a linear closed loop — passive, lqr, or active_skyhook without control.force_max_n; ride it in the time domain (rk4, dopri5, tsit5, vern6)")]
    NotLinear {
        /// The law's name.
        law: &'static str,
        /// Why it is not linear, in words.
        why: &'static str,
    },
    /// The Riccati equation of the LQR design did not converge.
    #[error("the LQR's Riccati equation did not converge: relative residual {residual:.3e} after {iterations} Newton–Kleinman iterations; check control.lqr.weights and control.lqr.force_weight")]
    RiccatiNotConverged {
        /// Iterations taken.
        iterations: usize,
        /// The relative residual at the last iterate.
        residual: f64,
    },
    /// The run was asked to stop (Ctrl-C, a cancelled sweep) before the end of its road.
    #[error("stopped on request at t = {t} s")]
    Stopped {
        /// Time reached, s.
        t: f64,
    },
    /// The adaptive step size fell below what the time resolution can represent.
    #[error("the step size underflowed to {step:.3e} s at t = {t} s")]
    StepSizeUnderflow {
        /// Time reached, s.
        t: f64,
        /// The step size, s.
        step: f64,
    },
}

/// A number as a message shows it: as typed for ordinary magnitudes, and in the shortest
/// scientific form that reads back exactly for the very large and very small (`1e-310`, never
/// three hundred digits).
pub fn readable(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e9).contains(&magnitude) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

impl Error {
    /// The dotted key of the parameter an input error is about; `None` for a numerical failure.
    pub fn path(&self) -> Option<&str> {
        match self {
            Error::NotLinear { .. } => Some("control.law"),
            Error::InvalidParameter { path, .. }
            | Error::OutOfRange { path, .. }
            | Error::InvalidChoice { path, .. }
            | Error::SofteningSpring { path, .. } => Some(path),
            Error::StepTooCoarse { .. } | Error::StepBudget { .. } => Some("solver.step_s"),
            Error::InvalidProfile { .. } => Some("road.file"),
            _ => None,
        }
    }

    /// The kind of failure, as written to the `status` column.
    pub fn status(&self) -> Status {
        match self {
            Error::InvalidParameter { .. }
            | Error::OutOfRange { .. }
            | Error::InvalidChoice { .. }
            | Error::InvalidProfile { .. }
            | Error::SofteningSpring { .. }
            | Error::StepTooCoarse { .. }
            | Error::StepBudget { .. }
            | Error::NotLinear { .. } => Status::Invalid,
            // Both say the linearisation at the static equilibrium is not to be had.
            Error::EquilibriumNotConverged { .. }
            | Error::ModesNotConverged { .. }
            | Error::RiccatiNotConverged { .. } => Status::NoEquilibrium,
            Error::Diverged { .. } => Status::Diverged,
            Error::MaxSteps { .. } => Status::MaxSteps,
            Error::StepSizeUnderflow { .. } => Status::StepUnderflow,
            Error::Stopped { .. } => Status::Stopped,
        }
    }
}
