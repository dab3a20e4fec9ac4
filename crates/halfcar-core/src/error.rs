//! The one error type of `halfcar-core`.

/// Everything that can go wrong in the core: an invalid parameter, or a case that fails numerically.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter lies outside its valid range. `path` is its dotted key (`vehicle.seat.mass_kg`).
    #[error("{path} = {value} is invalid: it must be {expected}")]
    InvalidParameter {
        /// Dotted key path of the parameter, as in the configuration file.
        path: String,
        /// The offending value.
        value: f64,
        /// What a valid value is, in words (`a finite number > 0`).
        expected: &'static str,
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
    /// The adaptive step size fell below what the time resolution can represent.
    #[error("the step size underflowed to {step:.3e} s at t = {t} s")]
    StepSizeUnderflow {
        /// Time reached, s.
        t: f64,
        /// The step size, s.
        step: f64,
    },
}

impl Error {
    /// Short machine-readable name of a failure, as written to the `status` column.
    pub fn status(&self) -> &'static str {
        match self {
            Error::InvalidParameter { .. } => "invalid",
            Error::EquilibriumNotConverged { .. } => "no_equilibrium",
            Error::Diverged { .. } => "diverged",
            Error::MaxSteps { .. } => "max_steps",
            Error::StepSizeUnderflow { .. } => "step_underflow",
        }
    }
}
