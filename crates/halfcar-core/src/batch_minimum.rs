//! A minimum found a batch of trial points at a time. Where each evaluation is a simulation and
//! several simulations over one road cost little more than one (a lane group, [`crate::lanes`]),
//! a round of `width` trials settles in one or two rounds what Brent's method
//! ([`crate::brent`]) settles in ten evaluations one after another.
//!
//! Each round brackets the minimum between the best point so far and its evaluated neighbours and
//! centres a row of trials on the vertex of a parabola through the best point and two neighbours
//! (where a smooth minimum lies, so that one round usually ends the search): the most closely
//! spaced such triple, so that a row of earlier trials, not a distant grid point, shapes the next.
//! The trials stand on a lattice through the best point just under two tolerances apart, so that
//! the best point's two lattice neighbours close its bracket whatever their values; trials that
//! would fall outside the bracket are spent halving its widest gaps instead (the safeguard, as the
//! golden section is Brent's).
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
        let vertex = self.local_vertex(i, (low, high));
        // The trials stand `spacing` apart, centred where the minimum most likely is: the local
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
        let mut trials = lattice_trials(best.0, (low, high), centre, spacing, self.tol, budget);
        let mut taken: Vec<f64> = [low, best.0, high]
            .into_iter()
            .chain(trials.iter().copied())
            .collect();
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

    /// Where the minimum most likely lies: the vertex, inside the bracket, of an upward parabola
    /// through the best point (index `i`) and two of its neighbours, from the most closely spaced
    /// such triple. A parabola models a function only locally: once a row of trials stands on one
    /// side of the best point a few tolerances apart, it measures the slope and curvature there
    /// far better than a grid point a decimetre away does — its vertex is a Newton step — which
    /// matters where the minimum is cusped and the grid's own parabola misses it by millimetres.
    fn local_vertex(&self, i: usize, bracket: (f64, f64)) -> Option<f64> {
        let mut triples: Vec<&[(f64, f64)]> = (i.saturating_sub(2)..=i)
            .filter_map(|first| self.points.get(first..first + 3))
            .collect();
        triples.sort_by(|a, b| (a[2].0 - a[0].0).total_cmp(&(b[2].0 - b[0].0)));
        triples.into_iter().find_map(|t| {
            parabola_vertex(t[0], t[1], t[2]).filter(|&v| v > bracket.0 && v < bracket.1)
        })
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

/// The `count` trial points nearest `centre` on the lattice `best + k·spacing` (`k ≠ 0`), each
/// strictly inside the bracket `(low, high)` and half a tolerance from its ends. A lattice through
/// the best point is what lets one round close the search: `best ± spacing`, once evaluated, lies
/// within two tolerances of the best whichever way its value goes, whereas a row of trials off
/// that lattice can leave its best a hair more than two tolerances from the next point and cost
/// a whole round more for one trial. Where an end of the bracket sits within half a tolerance of
/// `best ± spacing` yet more than two tolerances from the best, the midpoint between them takes
/// that lattice point's place. Fewer than `count` points come back where the bracket is short.
fn lattice_trials(
    best: f64,
    (low, high): (f64, f64),
    centre: f64,
    spacing: f64,
    tol: f64,
    count: usize,
) -> Vec<f64> {
    let k_min = ((low - best) / spacing).ceil();
    let k_max = ((high - best) / spacing).floor();
    // Walk outwards from `centre`, one lattice index to its left and one to its right, always
    // taking the nearer.
    let mut left = ((centre - best) / spacing)
        .floor()
        .clamp(k_min - 1.0, k_max);
    let mut right = left + 1.0;
    let mut trials = Vec::with_capacity(count);
    while trials.len() < count && (left >= k_min || right <= k_max) {
        let distance = |k: f64| (best + k * spacing - centre).abs();
        let k = if left >= k_min && (right > k_max || distance(left) <= distance(right)) {
            left -= 1.0;
            left + 1.0
        } else {
            right += 1.0;
            right - 1.0
        };
        if k == 0.0 {
            continue;
        }
        let x = best + k * spacing;
        let end = if k < 0.0 { low } else { high };
        if (x - end).abs() >= 0.5 * tol && (x - low) * (high - x) > 0.0 {
            trials.push(x);
        } else if k.abs() == 1.0 && (end - best).abs() > 2.0 * tol {
            trials.push(0.5 * (best + end));
        }
    }
    trials
}

/// The abscissa of the vertex of the parabola through three points, `a.0 < b.0 < c.0`; `None`
/// where the parabola does not open upwards (no minimum: collinear or concave).
fn parabola_vertex(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> Option<f64> {
    let curvature = (c.1 - b.1) / (c.0 - b.0) - (b.1 - a.1) / (b.0 - a.0);
    if curvature.is_nan() || curvature <= 0.0 {
        return None;
    }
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
    fn a_minimum_whose_curvature_changes_there_is_settled_in_two_rounds() {
        // The ride over short waves has minima like this: a kink in slope and in curvature, which
        // the grid's parabola misses by 12 mm. The first row measures the curvature beside it;
        // the parabola through that row (not through a grid point 0.1 m away) finds it.
        let x0 = 1.2605;
        let f = |x: f64| {
            let d = x - x0;
            0.007 + 0.002 * d.abs() + if d < 0.0 { 2.5 } else { 1.5 } * d * d
        };
        let known: Vec<(f64, f64)> = [1.2, 1.3, 1.4].iter().map(|&x| (x, f(x))).collect();
        let (found, rounds) = count_rounds(f, BatchMinimum::new(1.2, 1.4, &known, 1e-3, 4, 40));
        assert!((found.x - x0).abs() <= 2e-3, "{found:?}");
        assert_eq!(rounds, 2);
    }

    #[test]
    fn a_row_whose_best_is_its_last_trial_is_closed_by_the_next_rounds_first() {
        // Seat RMS along the A = 0.01 m, λ = 0.2 m, 96 km/h line of the sinusoid study: the grid's
        // best (1.2 m) and its neighbours, then a first row still falling at its right end. The
        // next row must hold a point within two tolerances right of 1.23855, so that a worse
        // value there ends the search; a row centred off the lattice put it 2.18 mm away.
        let known = [
            (1.1, 8.022054819149803e-4),
            (1.2, 5.497908654705814e-4),
            (1.3, 5.919058339937971e-4),
            (1.232850937809746, 5.240750654369783e-4),
            (1.234750937809746, 5.237857225636335e-4),
            (1.236650937809746, 5.236317064351823e-4),
            (1.2385509378097461, 5.236131880670539e-4),
        ];
        let search = BatchMinimum::new(1.1, 1.3, &known, 1e-3, 4, 40);
        let best = known[6].0;
        let trials = search.trials();
        assert_eq!(trials.len(), 4);
        assert!(
            trials.iter().any(|&x| x > best && x - best <= 2e-3),
            "{trials:?}"
        );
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
