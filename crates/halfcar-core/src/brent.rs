//! Brent's method for a minimum on a bracketing interval: golden-section steps made safe, parabolic
//! steps made fast (R. P. Brent, *Algorithms for Minimization without Derivatives*, 1973, ch. 5).

/// `(1 − 1/φ)`: the golden-section fraction.
const GOLDEN: f64 = 0.381_966_011_250_105_1;

/// A minimum found by [`minimize`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Minimum {
    /// Where, to within the tolerance.
    pub x: f64,
    /// The function's value there.
    pub value: f64,
    /// Function evaluations spent.
    pub evaluations: usize,
}

/// Minimises `f` on `[a, b]` to an absolute tolerance `tol` in `x`, at most `max_evaluations`
/// evaluations. `f` may fail (`None`, e.g. a case that diverged): the search then stops with the
/// best point so far, or `None` if the first evaluation failed.
pub fn minimize(
    mut f: impl FnMut(f64) -> Option<f64>,
    a: f64,
    b: f64,
    tol: f64,
    max_evaluations: usize,
) -> Option<Minimum> {
    let (mut a, mut b) = if a <= b { (a, b) } else { (b, a) };
    let mut x = a + GOLDEN * (b - a);
    let mut fx = f(x)?;
    let (mut w, mut v, mut fw, mut fv) = (x, x, fx, fx);
    let (mut d, mut e) = (0.0_f64, 0.0_f64);
    let mut evaluations = 1;
    while evaluations < max_evaluations {
        let m = 0.5 * (a + b);
        let tol2 = 2.0 * tol;
        if (x - m).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let golden_step = |x: f64| if x >= m { a - x } else { b - x };
        if e.abs() > tol {
            // Parabola through (v, fv), (w, fw), (x, fx).
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let previous = e;
            e = d;
            if p.abs() >= (0.5 * q * previous).abs() || p <= q * (a - x) || p >= q * (b - x) {
                e = golden_step(x);
                d = GOLDEN * e;
            } else {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol.copysign(m - x);
                }
            }
        } else {
            e = golden_step(x);
            d = GOLDEN * e;
        }
        let u = if d.abs() >= tol {
            x + d
        } else {
            x + tol.copysign(d)
        };
        let Some(fu) = f(u) else {
            break;
        };
        evaluations += 1;
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Some(Minimum {
        x,
        value: fx,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parabola_is_found_in_a_few_evaluations() {
        let m = minimize(|x| Some((x - 1.234).powi(2) + 2.0), 0.0, 3.0, 1e-8, 100).unwrap();
        assert!((m.x - 1.234).abs() < 1e-7, "{m:?}");
        assert!((m.value - 2.0).abs() < 1e-12);
        assert!(m.evaluations < 12, "{m:?}");
    }

    #[test]
    fn a_kinked_function_and_a_minimum_at_the_edge_are_found_too() {
        let m = minimize(|x| Some((x - 0.3).abs()), -1.0, 1.0, 1e-6, 200).unwrap();
        assert!((m.x - 0.3).abs() < 1e-5, "{m:?}");
        let edge = minimize(Some, 0.0, 1.0, 1e-6, 200).unwrap();
        assert!(edge.x < 1e-5, "{edge:?}");
    }

    #[test]
    fn a_failing_evaluation_stops_the_search_with_the_best_so_far() {
        let mut calls = 0;
        let m = minimize(
            |x| {
                calls += 1;
                (calls < 4).then_some((x - 0.5).powi(2))
            },
            0.0,
            1.0,
            1e-9,
            100,
        )
        .unwrap();
        assert_eq!(m.evaluations, 3);
        assert!(minimize(|_| None, 0.0, 1.0, 1e-6, 10).is_none());
    }
}
