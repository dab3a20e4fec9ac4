//! What the integrators need of a system, and what they report about a run.

pub mod dopri5;
pub mod embedded;
pub(crate) mod embedded_lanes;
#[cfg(test)]
mod order_conditions;
pub mod problem;
pub mod rk4;
mod stop;
pub mod tableau;
pub mod tsit5;
pub mod vern6;

pub use embedded::AdaptiveOptions;
pub use problem::Problem;
pub use stop::Stop;
pub use tableau::EmbeddedPair;

use nalgebra::SVector;
use serde::Serialize;

/// A first-order system `ẏ = f(t, y)` of dimension `N`, evaluated on the stack.
pub trait OdeSystem<const N: usize> {
    /// The derivative `f(t, y)`.
    fn rhs(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;
}

/// What a fixed-step integrator calls at every output point: `observe(t, y, f(t, y))`.
///
/// Any closure is one. A hot observer of its own type, whose method is `#[inline(always)]`, is
/// compiled into the integrator's loop wherever that loop goes — into a group kernel's AVX2
/// included — where a closure the optimiser leaves out of line would lose it.
pub trait Observer<const N: usize> {
    /// Observes the point `(t, y)` and its derivative `dy`.
    fn observe(&mut self, t: f64, y: &SVector<f64, N>, dy: &SVector<f64, N>);
}

impl<const N: usize, F: FnMut(f64, &SVector<f64, N>, &SVector<f64, N>)> Observer<N> for F {
    #[inline(always)]
    fn observe(&mut self, t: f64, y: &SVector<f64, N>, dy: &SVector<f64, N>) {
        self(t, y, dy)
    }
}

/// Work done by an integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Stats {
    /// Steps attempted (for a fixed-step method: steps taken, breakpoint sub-steps included).
    pub steps: u64,
    /// Steps accepted.
    pub accepted: u64,
    /// Steps rejected by the error control.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evals: u64,
}

/// `true` when every component of `y` is finite.
#[inline(always)]
pub(crate) fn all_finite<const N: usize>(y: &SVector<f64, N>) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// The breakpoints strictly inside `(t0, t1)`, with those within `eps` of either end dropped.
pub(crate) fn interior(
    breakpoints: &[f64],
    t0: f64,
    t1: f64,
    eps: f64,
) -> impl Iterator<Item = f64> + '_ {
    breakpoints
        .iter()
        .copied()
        .filter(move |&b| b > t0 + eps && b < t1 - eps)
}
