//! The continuous algebraic Riccati equation with a cross term,
//! `Aᵀ P + P A − (P B + N) R⁻¹ (Bᵀ P + Nᵀ) + Q = 0`, by Newton–Kleinman iteration (Kleinman
//! 1968): from a stabilising gain, each step solves one Lyapunov equation, and the gains converge
//! quadratically to the stabilising solution.
//!
//! The passive half-car is damped, so its `A` is stable and the iteration starts from `K = 0`. Each
//! Lyapunov equation `A_kᵀ P + P A_k + Q_k = 0` of the 14 states is solved as the 196 × 196
//! linear system of its Kronecker form, by LU with one step of iterative refinement: exact to
//! rounding at this size, where a Schur-based solver would buy nothing.

use nalgebra::DMatrix;

use crate::Error;

/// Newton–Kleinman steps before giving up (quadratic convergence needs a dozen at most from a
/// stable start; more means the equation has no stabilising solution).
const MAX_ITERATIONS: usize = 60;

/// The solution of a Riccati equation.
#[derive(Clone, Debug, PartialEq)]
pub struct RiccatiSolution {
    /// `P`, symmetric.
    pub p: DMatrix<f64>,
    /// `K = R⁻¹ (Bᵀ P + Nᵀ)`.
    pub k: DMatrix<f64>,
    /// Newton–Kleinman steps taken.
    pub iterations: usize,
    /// `‖residual‖_F / (‖Aᵀ P + P A‖_F + ‖Q‖_F)`.
    pub relative_residual: f64,
}

/// Solves `Aᵀ P + P A + Q = 0` for `P` (`A` stable): the Kronecker form
/// `(I ⊗ Aᵀ + Aᵀ ⊗ I) vec P = −vec Q`, refined once.
pub fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let identity = DMatrix::<f64>::identity(n, n);
    let at = a.transpose();
    let m = identity.kronecker(&at) + at.kronecker(&identity);
    let rhs = -DMatrix::from_column_slice(n * n, 1, q.as_slice());
    let lu = m.clone().lu();
    let mut p = lu.solve(&rhs)?;
    let correction = lu.solve(&(&rhs - &m * &p))?;
    p += correction;
    let p = DMatrix::from_column_slice(n, n, p.as_slice());
    Some((&p + p.transpose()) * 0.5)
}

/// The stabilising solution of `Aᵀ P + P A − (P B + N) R⁻¹ (Bᵀ P + Nᵀ) + Q = 0` for a stable `A`,
/// `R` symmetric positive definite.
pub fn solve_care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    n: &DMatrix<f64>,
) -> Result<RiccatiSolution, Error> {
    let not_converged = |iterations, residual| Error::RiccatiNotConverged {
        iterations,
        residual,
    };
    let r_chol = r
        .clone()
        .cholesky()
        .ok_or_else(|| not_converged(0, f64::INFINITY))?;
    let gain = |p: &DMatrix<f64>| r_chol.solve(&(b.transpose() * p + n.transpose()));
    let mut k = DMatrix::<f64>::zeros(b.ncols(), a.nrows());
    let mut change = f64::INFINITY;
    for iteration in 1..=MAX_ITERATIONS {
        let closed = a - b * &k;
        let cost = q - n * &k - k.transpose() * n.transpose() + k.transpose() * r * &k;
        let p = lyapunov(&closed, &cost).ok_or_else(|| not_converged(iteration, f64::INFINITY))?;
        let next = gain(&p);
        change = (&next - &k).norm() / next.norm().max(f64::MIN_POSITIVE);
        k = next;
        if !change.is_finite() {
            break;
        }
        if change <= 1e-14 {
            let relative_residual = residual(a, b, q, r, n, &p);
            return Ok(RiccatiSolution {
                p,
                k,
                iterations: iteration,
                relative_residual,
            });
        }
    }
    Err(not_converged(MAX_ITERATIONS, change))
}

/// `‖Aᵀ P + P A − (P B + N) R⁻¹ (Bᵀ P + Nᵀ) + Q‖_F` relative to its terms' size.
pub fn residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    n: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> f64 {
    let linear = a.transpose() * p + p * a;
    let coupling = p * b + n;
    let Some(r_inv) = r.clone().try_inverse() else {
        return f64::INFINITY;
    };
    let res = &linear - &coupling * r_inv * coupling.transpose() + q;
    let scale = linear.norm() + q.norm();
    if scale == 0.0 {
        res.norm()
    } else {
        res.norm() / scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scalar equation `2 a p − (p b + n)² / r + q = 0` has the stabilising root
    /// `p = r (a − b n / r + sqrt((a − b n / r)² + b² (q − n² / r) / r)) / b²`.
    #[test]
    fn the_scalar_equation_has_its_closed_form_root() {
        let (a, b, q, r, n) = (-0.7, 1.3, 2.0, 0.4, 0.3);
        let m = |x: f64| DMatrix::from_element(1, 1, x);
        let s = solve_care(&m(a), &m(b), &m(q), &m(r), &m(n)).unwrap();
        let shifted = a - b * n / r;
        let expected =
            r * (shifted + (shifted * shifted + b * b * (q - n * n / r) / r).sqrt()) / (b * b);
        assert!(
            (s.p[(0, 0)] - expected).abs() <= 1e-13 * expected,
            "{} vs {expected}",
            s.p[(0, 0)]
        );
        assert!((s.k[(0, 0)] - (b * expected + n) / r).abs() <= 1e-12);
        assert!(a - b * s.k[(0, 0)] < 0.0, "the closed loop is stable");
    }

    /// A double integrator with damping: the residual vanishes, `P` is symmetric positive
    /// definite, and the closed loop is stable.
    #[test]
    fn a_two_state_design_satisfies_its_equation() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -0.4]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        let q = DMatrix::from_row_slice(2, 2, &[3.0, 0.5, 0.5, 1.0]);
        let r = DMatrix::from_element(1, 1, 0.2);
        let n = DMatrix::from_row_slice(2, 1, &[0.1, 0.05]);
        let s = solve_care(&a, &b, &q, &r, &n).unwrap();
        assert!(s.relative_residual < 1e-14, "{}", s.relative_residual);
        assert!(s.p.clone().cholesky().is_some());
        let closed = &a - &b * &s.k;
        assert!(closed.complex_eigenvalues().iter().all(|l| l.re < 0.0));
    }

    #[test]
    fn lyapunov_solves_its_equation() {
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, -0.5, -3.0, 1.0, 0.0, 0.2, -0.1]);
        let q = DMatrix::from_row_slice(3, 3, &[2.0, 0.1, 0.0, 0.1, 1.0, 0.3, 0.0, 0.3, 4.0]);
        let p = lyapunov(&a, &q).unwrap();
        let res = a.transpose() * &p + &p * &a + &q;
        assert!(res.norm() < 1e-13 * q.norm(), "{}", res.norm());
    }
}
