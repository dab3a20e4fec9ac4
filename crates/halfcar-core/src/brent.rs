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
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    let x = a + GOLDEN * (b - a);
    let fx = f(x)?;
    let search = Search {
        a,
        b,
        x: (x, fx),
        w: (x, fx),
        v: (x, fx),
        e: 0.0,
    };
    Some(search.run(f, tol, max_evaluations, 1))
}

/// As [`minimize`], for a minimum already bracketed by three evaluated points `low < best < high`
/// with `f(best)` no greater than either neighbour's — a grid's best point and its neighbours.
/// The first trial is then the parabola through the three, where a golden section would have
/// thrown their values away; on a smooth minimum that saves most of the search. Points are
/// `(x, f(x))`; `evaluations` counts only the new ones, and the answer is `best` itself when no
/// new point is better (or the first new evaluation fails).
pub fn minimize_bracketed(
    f: impl FnMut(f64) -> Option<f64>,
    low: (f64, f64),
    best: (f64, f64),
    high: (f64, f64),
    tol: f64,
    max_evaluations: usize,
) -> Minimum {
    let (w, v) = if low.1 <= high.1 {
        (low, high)
    } else {
        (high, low)
    };
    let search = Search {
        a: low.0,
        b: high.0,
        x: best,
        w,
        v,
        // As if the step before last had spanned the bracket: a parabolic first step is welcome.
        e: high.0 - low.0,
    };
    search.run(f, tol, max_evaluations, 0)
}

/// As [`minimize`], for a unimodal `f` on the interval between two evaluated points whose lower
/// value is at `edge` — a grid's best point at the end of the grid, and its one neighbour
/// `other`. One evaluation a tolerance inside `edge` then decides: no lower there, and the
/// minimum lies within `tol` of `edge`, which is the answer; lower, and the search goes on from
/// that point as in [`minimize_bracketed`]. Points are `(x, f(x))`; `evaluations` counts the new
/// ones.
pub fn minimize_from_edge(
    mut f: impl FnMut(f64) -> Option<f64>,
    edge: (f64, f64),
    other: (f64, f64),
    tol: f64,
    max_evaluations: usize,
) -> Minimum {
    let at_edge = |evaluations| Minimum {
        x: edge.0,
        value: edge.1,
        evaluations,
    };
    if max_evaluations == 0 {
        return at_edge(0);
    }
    let inside = edge.0 + tol.copysign(other.0 - edge.0);
    match f(inside) {
        Some(value) if value < edge.1 => {
            let (low, high) = if edge.0 < other.0 {
                (edge, other)
            } else {
                (other, edge)
            };
            let mut found =
                minimize_bracketed(f, low, (inside, value), high, tol, max_evaluations - 1);
            found.evaluations += 1;
            found
        }
        Some(_) => at_edge(1),
        None => at_edge(0),
    }
}

/// Brent's state: the bracket `[a, b]`, the best point `x`, the second best `w`, the previous `w`
/// `v` (each as `(x, f(x))`), and `e`, the step before last.
struct Search {
    a: f64,
    b: f64,
    x: (f64, f64),
    w: (f64, f64),
    v: (f64, f64),
    e: f64,
}

impl Search {
    fn run(
        self,
        mut f: impl FnMut(f64) -> Option<f64>,
        tol: f64,
        max_evaluations: usize,
        mut evaluations: usize,
    ) -> Minimum {
        let Self {
            mut a, mut b, e, ..
        } = self;
        let ((mut x, mut fx), (mut w, mut fw), (mut v, mut fv)) = (self.x, self.w, self.v);
        let (mut d, mut e) = (0.0_f64, e);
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
        Minimum {
            x,
            value: fx,
            evaluations,
        }
    }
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
    fn three_bracketing_points_seed_a_shorter_search_for_the_same_minimum() {
        // A smooth, skewed minimum on a grid of step 0.1, as a battery sweep sees it.
        let f = |x: f64| (x - 1.234).powi(2) * (1.0 + 0.4 * (x - 1.234)) + 2.0;
        let point = |x: f64| (x, f(x));
        let mut calls = 0;
        let seeded = minimize_bracketed(
            |x| {
                calls += 1;
                Some(f(x))
            },
            point(1.1),
            point(1.2),
            point(1.3),
            1e-3,
            40,
        );
        let plain = minimize(|x| Some(f(x)), 1.1, 1.3, 1e-3, 40).unwrap();
        assert_eq!(seeded.evaluations, calls);
        assert!((seeded.x - 1.234).abs() < 1e-3, "{seeded:?}");
        assert!((plain.x - 1.234).abs() < 1e-3, "{plain:?}");
        assert!(
            seeded.evaluations < plain.evaluations,
            "{seeded:?} vs {plain:?}"
        );
        // Nothing better than the grid's best: the best itself, having tried the bracket.
        let flat = minimize_bracketed(|_| Some(5.0), (0.0, 5.0), (0.5, 4.0), (1.0, 5.0), 1e-3, 40);
        assert_eq!((flat.x, flat.value), (0.5, 4.0));
        // A failing first evaluation leaves the grid's best.
        let failed = minimize_bracketed(|_| None, (0.0, 5.0), (0.5, 4.0), (1.0, 5.0), 1e-3, 40);
        assert_eq!((failed.x, failed.value, failed.evaluations), (0.5, 4.0, 0));
    }

    #[test]
    fn a_minimum_at_the_edge_of_the_grid_takes_one_evaluation_and_one_inside_is_found() {
        let rising = |x: f64| (x + 0.5).powi(2);
        let edge = minimize_from_edge(|x| Some(rising(x)), (-0.4, 0.01), (-0.3, 0.04), 1e-3, 40);
        assert_eq!((edge.x, edge.value, edge.evaluations), (-0.4, 0.01, 1));
        // The same from the other end of a grid.
        let falling = |x: f64| (x - 3.5).powi(2);
        let edge = minimize_from_edge(|x| Some(falling(x)), (3.1, 0.16), (3.0, 0.25), 1e-3, 40);
        assert_eq!((edge.x, edge.evaluations), (3.1, 1));
        // A minimum just inside the edge.
        let dip = |x: f64| (x + 0.37).powi(2);
        let found = minimize_from_edge(
            |x| Some(dip(x)),
            (-0.4, dip(-0.4)),
            (-0.3, dip(-0.3)),
            1e-3,
            40,
        );
        assert!((found.x + 0.37).abs() < 1e-3, "{found:?}");
        assert!(found.value < dip(-0.4));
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
