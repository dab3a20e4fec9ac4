//! Steady responses at many frequencies from one Hessenberg reduction (Laub 1981): with
//! `A = Q H Qᵀ`, `H` upper Hessenberg, `(jωI − A) X = B u` becomes `(jωI − H) Y = Qᵀ B u`,
//! `X = Q Y` — one O(n²) elimination per frequency instead of an O(n³) factorisation.

use nalgebra::{Complex, SMatrix, SVector};

type C = Complex<f64>;

/// A linearised model reduced once, for responses at any number of frequencies.
#[derive(Clone, Debug)]
pub struct Reduced {
    q: SMatrix<f64, 14, 14>,
    h: SMatrix<f64, 14, 14>,
    /// `Qᵀ B`.
    qt_b: SMatrix<f64, 14, 4>,
}

impl Reduced {
    /// Reduces the state matrix `a` (input matrix `b`) to Hessenberg form.
    pub fn new(a: &SMatrix<f64, 14, 14>, b: &SMatrix<f64, 14, 4>) -> Self {
        let (q, h) = a.hessenberg().unpack();
        Self {
            qt_b: q.transpose() * b,
            q,
            h,
        }
    }

    /// The state amplitude `X` of the steady response to road input `u` at `omega` (rad/s), as
    /// the factorised solve of the linearised model gives it; `None` where `jω` is an eigenvalue.
    pub fn state_response(&self, omega: f64, u: &SVector<C, 4>) -> Option<SVector<C, 14>> {
        let mut rhs = SVector::<C, 14>::zeros();
        for i in 0..14 {
            rhs[i] = (0..4).fold(C::new(0.0, 0.0), |s, j| s + u[j] * self.qt_b[(i, j)]);
        }
        let y = self.solve(omega, rhs)?;
        let mut x = SVector::<C, 14>::zeros();
        for i in 0..14 {
            x[i] = (0..14).fold(C::new(0.0, 0.0), |s, j| s + y[j] * self.q[(i, j)]);
        }
        Some(x)
    }

    /// Solves `(jωI − H) y = rhs` by Gaussian elimination with partial pivoting: each column has
    /// one entry below the diagonal, so each step swaps and eliminates one pair of rows.
    fn solve(&self, omega: f64, mut rhs: SVector<C, 14>) -> Option<SVector<C, 14>> {
        const N: usize = 14;
        let mut m = [[C::new(0.0, 0.0); N]; N];
        for (i, row) in m.iter_mut().enumerate() {
            // Below the subdiagonal H is zero: those entries stay zero.
            for (j, entry) in row.iter_mut().enumerate().skip(i.saturating_sub(1)) {
                *entry = C::new(-self.h[(i, j)], if i == j { omega } else { 0.0 });
            }
        }
        for k in 0..N - 1 {
            if m[k + 1][k].norm_sqr() > m[k][k].norm_sqr() {
                m.swap(k, k + 1);
                rhs.swap_rows(k, k + 1);
            }
            let pivot = m[k][k];
            if pivot.norm_sqr() == 0.0 {
                return None;
            }
            let factor = m[k + 1][k] / pivot;
            if factor != C::new(0.0, 0.0) {
                let (upper, lower) = m.split_at_mut(k + 1);
                for (below, above) in lower[0][k..].iter_mut().zip(&upper[k][k..]) {
                    *below -= factor * above;
                }
                let above = rhs[k];
                rhs[k + 1] -= factor * above;
            }
        }
        for k in (0..N).rev() {
            let pivot = m[k][k];
            if pivot.norm_sqr() == 0.0 {
                return None;
            }
            let tail = ((k + 1)..N).fold(C::new(0.0, 0.0), |s, j| s + m[k][j] * rhs[j]);
            rhs[k] = (rhs[k] - tail) / pivot;
        }
        rhs.iter()
            .all(|v| v.re.is_finite() && v.im.is_finite())
            .then_some(rhs)
    }
}
