//! The continuous algebraic Riccati equation with a cross term,
//! `Aᵀ P + P A − (P B + N) R⁻¹ (Bᵀ P + Nᵀ) + Q = 0`, by Newton–Kleinman iteration (Kleinman
//! 1968): from a stabilising gain, each step solves one Lyapunov equation, and the gains converge
//! quadratically to the stabilising solution.
//!
//! The passive half-car is damped, so its `A` is stable and the iteration starts from `K = 0`. Each
//! Lyapunov equation `A_kᵀ P + P A_k + Q_k = 0` is solved by Bartels and Stewart's method (1972)
//! on the complex Schur form `A_k = U T Uᴴ`: with `P = U X Uᴴ` the equation becomes
//! `Tᴴ X + X T = −Uᴴ Q_k U`, which a triangular `T` solves element by element, and one step of
//! iterative refinement on the same form takes the residual to rounding. `O(n³)` for the 14
//! states where the 196 × 196 Kronecker system costs `O(n⁶)`.

use nalgebra::{Complex, DMatrix, Schur};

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

/// Solves `Aᵀ P + P A + Q = 0` for `P` (`A` stable, `Q` symmetric), refined once; `None` when `A`
/// has eigenvalues `λ_i`, `λ_j` with `λ̄_i + λ_j = 0` (no unique solution) or its Schur form does
/// not converge.
pub fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let form = SchurLyapunov::new(a)?;
    let p = form.solve(q)?;
    let residual = a.transpose() * &p + &p * a + q;
    let p = p + form.solve(&residual)?;
    Some((&p + p.transpose()) * 0.5)
}

/// `A = U T Uᴴ`, the complex Schur form a Lyapunov equation in `A` is solved on.
struct SchurLyapunov {
    u: DMatrix<Complex<f64>>,
    t: DMatrix<Complex<f64>>,
}

impl SchurLyapunov {
    /// Iterations of the QR algorithm allowed per eigenvalue before the form is given up.
    const SWEEPS_PER_EIGENVALUE: usize = 100;

    /// The real Schur form `A = V S Vᵀ` (quasi-triangular: a 2 × 2 block on the diagonal for each
    /// complex pair), each block then triangularised by a unitary change of basis: the complex
    /// form at the real one's cost rather than a complex QR algorithm's, some four times more.
    fn new(a: &DMatrix<f64>) -> Option<Self> {
        let sweeps = Self::SWEEPS_PER_EIGENVALUE * a.nrows().max(1);
        let (v, s) = Schur::try_new(a.clone(), f64::EPSILON, sweeps)?.unpack();
        let complex = |m: &DMatrix<f64>| m.map(|x| Complex::new(x, 0.0));
        let (mut u, mut t) = (complex(&v), complex(&s));
        let n = t.nrows();
        for m in (1..n).rev() {
            let below = t[(m, m - 1)];
            if below == Complex::new(0.0, 0.0) {
                continue;
            }
            // The block [[a, b], [c, d]] at rows and columns m − 1, m has the eigenvector
            // (λ − d, c) for its eigenvalue λ; W = [v, w], w ⊥ v, makes Wᴴ B W upper triangular.
            let (a, b, d) = (t[(m - 1, m - 1)], t[(m - 1, m)], t[(m, m)]);
            let half = (a - d) * 0.5;
            let lambda = (a + d) * 0.5 + (half * half + b * below).sqrt();
            let mu = lambda - d;
            let r = (mu.norm_sqr() + below.norm_sqr()).sqrt();
            let (v0, v1) = (mu / r, below / r);
            let (w0, w1) = (-v1.conj(), v0.conj());
            for j in (m - 1)..n {
                let (x, y) = (t[(m - 1, j)], t[(m, j)]);
                t[(m - 1, j)] = v0.conj() * x + v1.conj() * y;
                t[(m, j)] = w0.conj() * x + w1.conj() * y;
            }
            let rotate_columns = |matrix: &mut DMatrix<Complex<f64>>, rows: usize| {
                for i in 0..rows {
                    let (x, y) = (matrix[(i, m - 1)], matrix[(i, m)]);
                    matrix[(i, m - 1)] = x * v0 + y * v1;
                    matrix[(i, m)] = x * w0 + y * w1;
                }
            };
            rotate_columns(&mut t, m + 1);
            rotate_columns(&mut u, n);
            t[(m, m - 1)] = Complex::new(0.0, 0.0);
        }
        Some(Self { u, t })
    }

    /// `P` with `Aᵀ P + P A + Q = 0`: `Tᴴ X + X T = −C`, `C = Uᴴ Q U`, solved for `X` column by
    /// column, each column from the top (`X_ij` needs the `X_kj` above it and the `X_ik` to its
    /// left), then `P = Re(U X Uᴴ)`.
    fn solve(&self, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let (u, t) = (&self.u, &self.t);
        let n = t.nrows();
        let c = u.adjoint() * q.map(|v| Complex::new(v, 0.0)) * u;
        let mut x = DMatrix::<Complex<f64>>::zeros(n, n);
        for j in 0..n {
            for i in 0..n {
                let mut sum = -c[(i, j)];
                for k in 0..i {
                    sum -= t[(k, i)].conj() * x[(k, j)];
                }
                for k in 0..j {
                    sum -= x[(i, k)] * t[(k, j)];
                }
                let diagonal = t[(i, i)].conj() + t[(j, j)];
                if diagonal.norm() == 0.0 {
                    return None;
                }
                x[(i, j)] = sum / diagonal;
            }
        }
        let p = (u * x * u.adjoint()).map(|v| v.re);
        p.iter().all(|v| v.is_finite()).then_some(p)
    }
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

    /// A stable `A` with two complex pairs and a real pole: Bartels–Stewart's `P` solves the
    /// equation to rounding and equals the Kronecker form's `(I ⊗ Aᵀ + Aᵀ ⊗ I) vec P = −vec Q`.
    #[test]
    fn lyapunov_agrees_with_the_kronecker_form() {
        let a = DMatrix::from_row_slice(
            5,
            5,
            &[
                -0.2, 3.0, 0.0, 0.1, 0.0, //
                -3.0, -0.2, 0.5, 0.0, 0.0, //
                0.0, 0.0, -1.0, 7.0, 0.3, //
                0.2, 0.0, -7.0, -1.0, 0.0, //
                0.0, 0.4, 0.0, 0.0, -5.0,
            ],
        );
        let b = DMatrix::from_fn(5, 5, |i, j| ((i * 7 + j * 3) % 5) as f64 - 2.0);
        let q = &b * b.transpose() + DMatrix::identity(5, 5);
        let p = lyapunov(&a, &q).unwrap();
        let res = a.transpose() * &p + &p * &a + &q;
        assert!(res.norm() < 1e-14 * q.norm(), "{}", res.norm());
        let identity = DMatrix::<f64>::identity(5, 5);
        let at = a.transpose();
        let kronecker = identity.kronecker(&at) + at.kronecker(&identity);
        let rhs = -DMatrix::from_column_slice(25, 1, q.as_slice());
        let vec_p = kronecker.lu().solve(&rhs).unwrap();
        let expected = DMatrix::from_column_slice(5, 5, vec_p.as_slice());
        assert!(
            (&p - &expected).norm() < 1e-13 * expected.norm(),
            "{}",
            (&p - &expected).norm()
        );
    }

    /// `A` with eigenvalues `λ` and `−λ̄` has no unique solution, and none is offered.
    #[test]
    fn lyapunov_refuses_an_equation_without_a_unique_solution() {
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
        assert!(lyapunov(&a, &DMatrix::identity(2, 2)).is_none());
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
