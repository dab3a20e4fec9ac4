//! A minimum found a batch of trial points at a time. Where each evaluation is a simulation and
//! several simulations over one road cost little more than one (a lane group, [`crate::lanes`]),
//! a round of `width` trials settles in two or three rounds what Brent's method
//! ([`crate::brent`]) settles in ten evaluations one after another.
//!
//! Each round brackets the minimum between the best point so far and its evaluated neighbours and
//! centres a row of trials, just under two tolerances apart, on the vertex of the parabola through
//! those three points (where a smooth minimum lies, so that one round usually ends the search);
//! trials that would fall outside the bracket or on a point already known are spent halving the
//! bracket's widest gaps instead (the safeguard, as the golden section is Brent's).
//! It ends as Brent's method ends: once the best point lies within twice the tolerance of both
//! ends of its bracket.

use crate::brent::Minimum;

/// The trials' spacing in tolerances: just under two, so that a best point with trials on both
/// sides is within twice the tolerance of its bracket's ends whatever the rounding.
const CLUSTER_SPACING: f64 = 1.9;

/// The state of one search: every point evaluated so far and the interval searched.
#[derive(Clone, Debug)]
pub struct BatchMinimum {
    /// Every evaluated point `(x, f(x))`, in increasing `x`.
    points: Vec<(f64, f64)>,
    lower: f64,
    upper: f64,
    tol: f64,
    width: usize,
    max_evaluations: usize,
    evaluations: usize,
    /// A trial failed: the search ends with the best point so far, as Brent's does.
    failed: bool,
}

impl BatchMinimum {
    /// A search of `[lower, upper]` for the minimum of a function taken to be unimodal there,
    /// from the points already evaluated in it (`(x, f(x))`, at least one), to an absolute
    /// tolerance `tol` in `x`, at most `width` trials a round and `max_evaluations` in all.
    pub fn new(
        lower: f64,
        upper: f64,
        known: &[(f64, f64)],
        tol: f64,
        width: usize,
        max_evaluations: usize,
    ) -> Self {
        let mut points: Vec<(f64, f64)> = known.to_vec();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        Self {
            points,
            lower: lower.min(upper),
            upper: upper.max(lower),
            tol,
            width: width.max(1),
            max_evaluations,
            evaluations: 0,
            failed: false,
        }
    }

    /// The index of the best point (the first of equals).
    fn best_index(&self) -> Option<usize> {
        (0..self.points.len()).reduce(|best, i| {
            if self.points[i].1 < self.points[best].1 {
                i
            } else {
                best
            }
        })
    }

    /// The next round's trial points, increasing, none evaluated before: empty once the search
    /// is over.
    pub fn trials(&self) -> Vec<f64> {
        let Some(i) = self.best_index() else {
            return Vec::new();
        };
        let budget = self
            .width
            .min(self.max_evaluations.saturating_sub(self.evaluations));
        if self.failed || budget == 0 {
            return Vec::new();
        }
        let best = self.points[i];
        let low = if i > 0 {
            self.points[i - 1].0
        } else {
            self.lower
        };
        let high = self.points.get(i + 1).map_or(self.upper, |p| p.0);
        if (best.0 - low).max(high - best.0) <= 2.0 * self.tol {
            return Vec::new();
        }
        let vertex = match (i.checked_sub(1), self.points.get(i + 1)) {
            (Some(before), Some(&after)) => parabola_vertex(self.points[before], best, after),
            _ => None,
        };
        // The trials stand `spacing` apart, centred where the minimum most likely is: the
        // parabola's vertex inside the bracket; beside an end of the bracket that is the best
        // point itself (the grid's end), the first trial one spacing inside; else the middle of
        // the wider side. A best trial between two others then settles the search.
        let spacing = CLUSTER_SPACING * self.tol;
        let at_an_end = best.0 == low || best.0 == high;
        // A best point at the end of the grid is most often the minimum: one trial a spacing
        // inside settles it, as in Brent's `minimize_from_edge`, before a whole batch is spent.
        let budget = if at_an_end && self.evaluations == 0 {
            1
        } else {
            budget
        };
        let half_span = 0.5 * (budget - 1) as f64 * spacing;
        let centre = match vertex {
            Some(v) if v > low && v < high => v,
            _ if at_an_end && best.0 == low => best.0 + spacing + half_span,
            _ if at_an_end => best.0 - spacing - half_span,
            _ if best.0 - low > high - best.0 => 0.5 * (low + best.0),
            _ => 0.5 * (best.0 + high),
        };
        // A trial is new if it lies inside the bracket and half a tolerance from every point.
        let mut taken = vec![low, best.0, high];
        let mut trials = Vec::with_capacity(budget);
        for k in 0..budget {
            let x = centre - half_span + k as f64 * spacing;
            let apart = taken.iter().all(|&p| (x - p).abs() >= 0.5 * self.tol);
            if x > low && x < high && apart {
                trials.push(x);
                taken.push(x);
            }
        }
        // The rest halve the widest gaps, the bracket's ends counting as points.
        while trials.len() < budget {
            taken.sort_by(f64::total_cmp);
            let Some((a, b)) = taken.windows(2).map(|w| (w[0], w[1])).reduce(|wide, gap| {
                if gap.1 - gap.0 > wide.1 - wide.0 {
                    gap
                } else {
                    wide
                }
            }) else {
                break;
            };
            if b - a < 2.0 * self.tol {
                break;
            }
            let middle = 0.5 * (a + b);
            trials.push(middle);
            taken.push(middle);
        }
        trials.sort_by(f64::total_cmp);
        trials
    }

    /// Records the values at the points of the last [`BatchMinimum::trials`], in its order. A
    /// `None` (a simulation that failed) ends the search with the best point so far.
    pub fn record(&mut self, trials: &[f64], values: &[Option<f64>]) {
        for (&x, value) in trials.iter().zip(values) {
            match value {
                Some(v) => {
                    let at = self.points.partition_point(|p| p.0 < x);
                    self.points.insert(at, (x, *v));
                    self.evaluations += 1;
                }
                None => self.failed = true,
            }
        }
    }

    /// The best point evaluated (a known one if no trial did better), and the trials spent.
    pub fn best(&self) -> Option<Minimum> {
        let (x, value) = self.points[self.best_index()?];
        Some(Minimum {
            x,
            value,
            evaluations: self.evaluations,
        })
    }
}

/// The abscissa of the vertex of the parabola through three points, `a.0 < b.0 < c.0` with
/// `b` the lowest; `None` where they are collinear.
fn parabola_vertex(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> Option<f64> {
    let (p, q) = ((b.0 - a.0) * (b.1 - c.1), (b.0 - c.0) * (b.1 - a.1));
    let denominator = p - q;
    let vertex = b.0 - 0.5 * ((b.0 - a.0) * p - (b.0 - c.0) * q) / denominator;
    (denominator != 0.0 && vertex.is_finite()).then_some(vertex)
}

/// Minimises `f` by rounds of [`BatchMinimum`], evaluating each round's trials with
/// `evaluate_round` (all at once: in lane groups, across threads).
pub fn minimize_in_batches(
    mut search: BatchMinimum,
    mut evaluate_round: impl FnMut(&[f64]) -> Vec<Option<f64>>,
) -> Option<Minimum> {
    loop {
        let trials = search.trials();
        if trials.is_empty() {
            return search.best();
        }
        let values = evaluate_round(&trials);
        search.record(&trials, &values);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count_rounds(f: impl Fn(f64) -> f64, search: BatchMinimum) -> (Minimum, usize) {
        let mut rounds = 0;
        let found = minimize_in_batches(search, |xs| {
            rounds += 1;
            xs.iter().map(|&x| Some(f(x))).collect()
        })
        .unwrap();
        (found, rounds)
    }

    #[test]
    fn a_smooth_minimum_between_grid_points_is_found_to_the_tolerance_in_few_rounds() {
        // A quartic-tilted bowl whose three grid points' parabola misses its minimum by millimetres.
        let f = |x: f64| (x - 1.234_567).powi(2) + 3.0 * (x - 1.234_567).powi(4) + 0.5;
        let known: Vec<(f64, f64)> = [1.1, 1.2, 1.3].iter().map(|&x| (x, f(x))).collect();
        let (found, rounds) = count_rounds(f, BatchMinimum::new(1.1, 1.3, &known, 1e-3, 4, 40));
        assert!((found.x - 1.234_567).abs() <= 2e-3, "{found:?}");
        assert!(found.value < f(1.2));
        assert!(rounds <= 3, "{rounds} rounds");
        assert!(found.evaluations <= 4 * rounds);
    }

    #[test]
    fn a_minimum_at_the_end_of_the_interval_is_the_end_itself() {
        let f = |x: f64| x;
        let known = [(0.0, 0.0), (0.1, 0.1)];
        let (found, rounds) = count_rounds(f, BatchMinimum::new(0.0, 0.1, &known, 1e-3, 4, 40));
        assert_eq!(found.x, 0.0);
        assert_eq!(rounds, 1);
    }

    #[test]
    fn a_search_beside_a_failed_point_stays_inside_its_interval() {
        // The grid point at 0.3 failed: the interval runs to it, unevaluated.
        let f = |x: f64| (x - 0.28).powi(2);
        let seen = std::cell::RefCell::new(Vec::new());
        let search = BatchMinimum::new(0.1, 0.3, &[(0.2, f(0.2))], 1e-3, 4, 40);
        let found = minimize_in_batches(search, |xs| {
            seen.borrow_mut().extend_from_slice(xs);
            xs.iter().map(|&x| Some(f(x))).collect()
        })
        .unwrap();
        assert!((found.x - 0.28).abs() <= 2e-3, "{found:?}");
        assert!(seen.borrow().iter().all(|&x| x > 0.1 && x < 0.3));
    }

    #[test]
    fn the_budget_bounds_the_evaluations_and_a_failure_ends_the_search() {
        let f = |x: f64| (x - 0.123).abs().sqrt();
        let known = [(0.0, f(0.0)), (0.1, f(0.1)), (0.2, f(0.2))];
        let (found, _) = count_rounds(f, BatchMinimum::new(0.0, 0.2, &known, 1e-9, 4, 10));
        assert_eq!(found.evaluations, 10);
        let search = BatchMinimum::new(0.0, 0.2, &known, 1e-3, 4, 40);
        let found = minimize_in_batches(search, |xs| vec![None; xs.len()]).unwrap();
        assert_eq!((found.x, found.evaluations), (0.1, 0));
    }

    #[test]
    fn no_trial_repeats_a_point_and_every_round_stays_in_the_bracket() {
        let f = |x: f64| (3.0 * x).sin() + 0.1 * x;
        let known: Vec<(f64, f64)> = [1.4, 1.5, 1.6].iter().map(|&x| (x, f(x))).collect();
        let mut search = BatchMinimum::new(1.4, 1.6, &known, 1e-4, 8, 40);
        let mut seen: Vec<f64> = known.iter().map(|p| p.0).collect();
        loop {
            let trials = search.trials();
            if trials.is_empty() {
                break;
            }
            for &x in &trials {
                assert!(x > 1.4 && x < 1.6);
                assert!(seen.iter().all(|&p| (p - x).abs() >= 0.5e-4), "{x} repeats");
                seen.push(x);
            }
            let values: Vec<Option<f64>> = trials.iter().map(|&x| Some(f(x))).collect();
            search.record(&trials, &values);
        }
        let found = search.best().unwrap();
        // f' = 3 cos 3x + 0.1 = 0 at the minimum, 3x in (3π/2 − ½, 3π/2 + ½).
        let exact = (2.0 * std::f64::consts::PI - (-1.0_f64 / 30.0).acos()) / 3.0;
        assert!(
            (found.x - exact).abs() <= 2e-4,
            "{} against {exact}",
            found.x
        );
    }
}
