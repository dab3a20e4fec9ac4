//! The continuous algebraic Riccati equation with a cross term,
//! `Aᵀ P + P A − (P B + N) R⁻¹ (Bᵀ P + Nᵀ) + Q = 0`, by Newton–Kleinman iteration (Kleinman
//! 1968): from a stabilising gain, each step solves one Lyapunov equation, and the gains converge
//! quadratically to the stabilising solution.
//!
//! The passive half-car is damped, so its `A` is stable and the iteration starts from `K = 0`. Each
//! Lyapunov equation `A_kᵀ P + P A_k + Q_k = 0` is solved by Bartels and Stewart's method (1972)
//! on the real Schur form `A_k = V S Vᵀ`: with `P = V X Vᵀ` the equation becomes
//! `Sᵀ X + X S = −Vᵀ Q_k V`, which the quasi-triangular `S` solves block by block (a 1 × 1 or
//! 2 × 2 block of `X` at a time, each a Sylvester equation of at most four unknowns; `X` is
//! symmetric, so only the blocks on and below the diagonal are solved), and near the solution one
//! step of iterative refinement on the same form takes the residual to rounding. `O(n³)` for the
//! 14 states where the 196 × 196 Kronecker system costs `O(n⁶)`, in real arithmetic throughout.

use nalgebra::{DMatrix, Schur};

use crate::Error;

/// Newton–Kleinman steps before giving up (quadratic convergence needs a dozen at most from a
/// stable start; more means the equation has no stabilising solution).
const MAX_ITERATIONS: usize = 60;

/// The gain's relative change per step below which each step's Lyapunov solution is refined
/// (two or three steps before convergence, which is quadratic).
const REFINE_BELOW: f64 = 1e-4;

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
    solve_lyapunov(a, q, true)
}

/// [`lyapunov`], refined or not.
fn solve_lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>, refined: bool) -> Option<DMatrix<f64>> {
    let form = SchurLyapunov::new(a)?;
    let mut p = form.solve(q)?;
    if refined {
        let residual = a.transpose() * &p + &p * a + q;
        p += form.solve(&residual)?;
    }
    Some((&p + p.transpose()) * 0.5)
}

/// `A = V S Vᵀ`, the real Schur form a Lyapunov equation in `A` is solved on: `S`
/// quasi-triangular, with a 2 × 2 block on its diagonal for each complex pair of eigenvalues.
struct SchurLyapunov {
    v: DMatrix<f64>,
    s: DMatrix<f64>,
    /// The diagonal blocks of `S`: first row and size (1 or 2).
    blocks: Vec<(usize, usize)>,
}

impl SchurLyapunov {
    /// Iterations of the QR algorithm allowed per eigenvalue before the form is given up.
    const SWEEPS_PER_EIGENVALUE: usize = 100;

    fn new(a: &DMatrix<f64>) -> Option<Self> {
        let sweeps = Self::SWEEPS_PER_EIGENVALUE * a.nrows().max(1);
        let (v, s) = Schur::try_new(a.clone(), f64::EPSILON, sweeps)?.unpack();
        let n = s.nrows();
        let mut blocks = Vec::with_capacity(n);
        let mut row = 0;
        while row < n {
            let size = if row + 1 < n && s[(row + 1, row)] != 0.0 {
                2
            } else {
                1
            };
            blocks.push((row, size));
            row += size;
        }
        Some(Self { v, s, blocks })
    }

    /// `P` with `Aᵀ P + P A + Q = 0`: `Sᵀ X + X S = −C`, `C = Vᵀ Q V`, solved for `X` block by
    /// block, each block column from the diagonal down (`X_ij` needs the `X_kj` above it and the
    /// `X_ik` to its left), then `P = V X Vᵀ`. `Q` is symmetric, so `X` is: each block below the
    /// diagonal is solved and mirrored above it, where the next columns read it.
    fn solve(&self, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let (v, s) = (&self.v, &self.s);
        let n = s.nrows();
        let c = v.transpose() * q * v;
        let mut x = DMatrix::<f64>::zeros(n, n);
        // Column `j`'s first `len` entries (the matrices are stored by columns).
        fn head(m: &DMatrix<f64>, j: usize, len: usize) -> &[f64] {
            let n = m.nrows();
            &m.as_slice()[j * n..j * n + len]
        }
        let dot = |a: &[f64], b: &[f64]| -> f64 { a.iter().zip(b).map(|(a, b)| a * b).sum() };
        for (jb, &(j0, nj)) in self.blocks.iter().enumerate() {
            for &(i0, ni) in &self.blocks[jb..] {
                // S_iiᵀ X_ij + X_ij S_jj = −C_ij − Σ_{k<i} S_kiᵀ X_kj − Σ_{k<j} X_ik S_kj, the
                // last sum read down `X`'s column `i` (`X_ik = X_kiᵀ`).
                let mut rhs = [[0.0; 2]; 2];
                for (p, row) in rhs.iter_mut().enumerate().take(ni) {
                    let i = i0 + p;
                    let (s_i, x_i) = (head(s, i, i0), head(&x, i, j0));
                    for (q, r) in row.iter_mut().enumerate().take(nj) {
                        let j = j0 + q;
                        *r = -c[(i, j)] - dot(s_i, head(&x, j, i0)) - dot(x_i, head(s, j, j0));
                    }
                }
                let block = |start: usize, size: usize| {
                    let mut b = [[0.0; 2]; 2];
                    for (p, row) in b.iter_mut().enumerate().take(size) {
                        for (q, e) in row.iter_mut().enumerate().take(size) {
                            *e = s[(start + p, start + q)];
                        }
                    }
                    b
                };
                let y = small_sylvester((&block(i0, ni), ni), (&block(j0, nj), nj), &rhs)?;
                for (p, row) in y.iter().enumerate().take(ni) {
                    for (q, e) in row.iter().enumerate().take(nj) {
                        x[(i0 + p, j0 + q)] = *e;
                        x[(j0 + q, i0 + p)] = *e;
                    }
                }
            }
        }
        let p = v * x * v.transpose();
        p.iter().all(|v| v.is_finite()).then_some(p)
    }
}

/// `Y` (`m × n`, each 1 or 2) with `Sᵢᵀ Y + Y Sⱼ = R` for the diagonal blocks `Sᵢ` (`m × m`) and
/// `Sⱼ` (`n × n`): its Kronecker form `(Iₙ ⊗ Sᵢᵀ + Sⱼᵀ ⊗ Iₘ) vec Y = vec R`, at most 4 × 4, by
/// Gaussian elimination with partial pivoting. `None` when that system is singular to rounding:
/// `Sᵢ` and `Sⱼ` have eigenvalues with `λ̄ᵢ + λⱼ = 0`.
fn small_sylvester(
    (si, m): (&[[f64; 2]; 2], usize),
    (sj, n): (&[[f64; 2]; 2], usize),
    r: &[[f64; 2]; 2],
) -> Option<[[f64; 2]; 2]> {
    let size = m * n;
    // Unknown `Y[p][q]` at `p n + q`; row `(p, q)` is `Σ_r Sᵢ[r][p] Y[r][q] + Σ_t Y[p][t] Sⱼ[t][q]`.
    let mut system = [[0.0; 5]; 4];
    for p in 0..m {
        for q in 0..n {
            let row = &mut system[p * n + q];
            for k in 0..m {
                row[k * n + q] += si[k][p];
            }
            for t in 0..n {
                row[p * n + t] += sj[t][q];
            }
            row[4] = r[p][q];
        }
    }
    let scale = system[..size]
        .iter()
        .flat_map(|row| row[..size].iter())
        .fold(0.0_f64, |m, e| m.max(e.abs()));
    for col in 0..size {
        let pivot = (col..size)
            .max_by(|&a, &b| system[a][col].abs().total_cmp(&system[b][col].abs()))
            .unwrap_or(col);
        let size_of_pivot = system[pivot][col].abs();
        if size_of_pivot.is_nan() || size_of_pivot <= f64::EPSILON * scale {
            return None;
        }
        system.swap(col, pivot);
        // The right-hand side (column 4) with the rest; columns beyond `size` are zero.
        let pivot_row = system[col];
        for row in system[col + 1..size].iter_mut() {
            let factor = row[col] / pivot_row[col];
            for (e, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                *e -= factor * p;
            }
        }
    }
    let mut solution = [0.0; 4];
    for row in (0..size).rev() {
        let known: f64 = (row + 1..size).map(|k| system[row][k] * solution[k]).sum();
        solution[row] = (system[row][4] - known) / system[row][row];
    }
    let mut y = [[0.0; 2]; 2];
    for p in 0..m {
        for q in 0..n {
            y[p][q] = solution[p * n + q];
        }
    }
    Some(y)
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
        // Newton's steps correct an early step's rounding; only those near the solution, whose
        // rounding would stay in it, are refined.
        let refined = change <= REFINE_BELOW;
        let p = solve_lyapunov(&closed, &cost, refined)
            .ok_or_else(|| not_converged(iteration, f64::INFINITY))?;
        let next = gain(&p);
        change = (&next - &k).norm() / next.norm().max(f64::MIN_POSITIVE);
        k = next;
        if !change.is_finite() {
            break;
        }
        if change <= 1e-14 && refined {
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
