//! The Butcher tableau of an explicit embedded Runge–Kutta pair: everything that tells
//! Dormand–Prince, Tsitouras and Verner apart, so that one integrator ([`crate::ode::embedded`]) and
//! its lane version (`embedded_lanes.rs`) run them all.

/// An explicit embedded pair of `S` stages whose last stage is evaluated at the solution (first
/// same as last, FSAL): its row of `A` is the weights `b`, its node is 1, and it is the next step's
/// first stage.
///
/// A step from `(t, y)` of size `h` evaluates `k_i = f(t + c_i h, y + h Σ_{j<i} a_ij k_j)` for
/// `i = 2 … S`, moves to `y₁ = y + h Σ b_j k_j` (the argument of the last stage) and estimates the
/// local error by `h Σ e_j k_j`, `e = b − b̂` (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4).
pub trait EmbeddedPair<const S: usize> {
    /// The name used in configuration files and outputs.
    const NAME: &'static str;
    /// Nodes `c_i`.
    const C: [f64; S];
    /// Coupling coefficients `a_ij` (row i, lower triangle); the last row is `b`.
    const A: [[f64; S]; S];
    /// Error weights `e_i = b_i − b̂_i`.
    const E: [f64; S];
    /// Order `p` of the propagated solution `b`.
    const ORDER: u32;
    /// Order `q` of the embedded solution `b̂`, which sets the controller's exponents.
    const ERROR_ORDER: u32;

    /// The weights `b` of the propagated solution.
    fn weights() -> [f64; S] {
        Self::A[S - 1]
    }
}
