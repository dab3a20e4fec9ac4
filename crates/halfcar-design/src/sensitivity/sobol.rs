//! Sobol' indices from Saltelli's samples, by the estimators SALib's `sobol.analyze` uses, so that
//! its numbers and halfcar's agree to rounding:
//!
//! - the outputs are first standardised, `y ← (y − ȳ)/s` over every sample (the first-order
//!   estimator is not invariant to a shift, and this is the centring SALib chooses);
//! - first order (Saltelli et al. 2010, Table 2 (b)): `S_j = mean(f(B)·(f(AB_j) − f(A))) / V`;
//! - total order (Jansen 1999; Saltelli et al. 2010, Table 2 (f)):
//!   `ST_j = ½·mean((f(A) − f(AB_j))²) / V`;
//! - second order (Saltelli 2002, eq. 12): `S_jk = mean(f(BA_j)·f(AB_k) − f(A)·f(B)) / V − S_j − S_k`;
//!
//! with `V` the variance of `f(A)` and `f(B)` together. Each interval is `z·sd` of the index over
//! bootstrap resamples of the base points (`z` the normal quantile of the confidence level).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::sensitivity::law::standard_normal_quantile;

/// The Sobol' indices of one output.
#[derive(Clone, Debug, PartialEq)]
pub struct SobolIndices {
    /// First-order index of each factor.
    pub s1: Vec<f64>,
    /// Its confidence half-width.
    pub s1_conf: Vec<f64>,
    /// Total-order index of each factor.
    pub st: Vec<f64>,
    /// Its confidence half-width.
    pub st_conf: Vec<f64>,
    /// Second-order indices `(j, k, S_jk, conf)` for `j < k`, when asked for.
    pub s2: Vec<(usize, usize, f64, f64)>,
}

/// The parts of the standardised outputs: `f(A)`, `f(B)`, `f(AB_j)` and `f(BA_j)` per base point.
struct Parts {
    a: Vec<f64>,
    b: Vec<f64>,
    ab: Vec<Vec<f64>>,
    ba: Vec<Vec<f64>>,
}

/// The mean of `f(i)` over the base points `at` (every one, or a bootstrap resample).
fn mean_over(at: &[usize], f: impl Fn(usize) -> f64) -> f64 {
    let sum: f64 = at.iter().map(|&i| f(i)).sum();
    sum / at.len() as f64
}

/// The variance (divided by the count) of `a` and `b` together, over the base points `at`.
fn variance(a: &[f64], b: &[f64], at: &[usize]) -> f64 {
    let m = (mean_over(at, |i| a[i]) + mean_over(at, |i| b[i])) / 2.0;
    (mean_over(at, |i| (a[i] - m) * (a[i] - m)) + mean_over(at, |i| (b[i] - m) * (b[i] - m))) / 2.0
}

/// The standard deviation (divided by count − 1) of `values`.
fn sample_sd(values: &[f64]) -> f64 {
    let m = values.iter().sum::<f64>() / values.len() as f64;
    let ss: f64 = values.iter().map(|v| (v - m) * (v - m)).sum();
    (ss / (values.len() as f64 - 1.0)).sqrt()
}

/// Whether `a` and `b` hold one value only over `at` (SALib then reports 0).
fn constant(a: &[f64], b: &[f64], at: &[usize]) -> bool {
    let first = a[at[0]];
    at.iter().all(|&i| a[i] == first && b[i] == first)
}

impl Parts {
    fn of(y: &[f64], d: usize, second_order: bool) -> Parts {
        let step = if second_order { 2 * d + 2 } else { d + 2 };
        let m = y.iter().sum::<f64>() / y.len() as f64;
        let sd = (y.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / y.len() as f64).sqrt();
        let z: Vec<f64> = y.iter().map(|v| (v - m) / sd).collect();
        let column = |offset: usize| -> Vec<f64> { z.chunks(step).map(|c| c[offset]).collect() };
        Parts {
            a: column(0),
            b: column(step - 1),
            ab: (0..d).map(|j| column(1 + j)).collect(),
            ba: if second_order {
                (0..d).map(|j| column(1 + d + j)).collect()
            } else {
                Vec::new()
            },
        }
    }

    fn first_order(&self, j: usize, at: &[usize]) -> f64 {
        let (a, b, ab) = (&self.a, &self.b, &self.ab[j]);
        if constant(a, b, at) {
            return 0.0;
        }
        mean_over(at, |i| b[i] * (ab[i] - a[i])) / variance(a, b, at)
    }

    fn total_order(&self, j: usize, at: &[usize]) -> f64 {
        let (a, b, ab) = (&self.a, &self.b, &self.ab[j]);
        if constant(a, b, at) {
            return 0.0;
        }
        0.5 * mean_over(at, |i| (a[i] - ab[i]) * (a[i] - ab[i])) / variance(a, b, at)
    }

    fn second_order(&self, j: usize, k: usize, at: &[usize]) -> f64 {
        let (a, b, ab_k, ba_j) = (&self.a, &self.b, &self.ab[k], &self.ba[j]);
        if constant(a, b, at) {
            return 0.0;
        }
        let v_jk = mean_over(at, |i| ba_j[i] * ab_k[i] - a[i] * b[i]) / variance(a, b, at);
        v_jk - self.first_order(j, at) - self.first_order(k, at)
    }
}

/// The Sobol' indices of the output `y` (one value per row of [`saltelli`](super::sample::saltelli)
/// `(d, n, second_order)`, in its order), with `bootstrap` resamples for the intervals at level
/// `confidence`, drawn from `seed`. `None` when `y`'s length is not a whole number of base points.
pub fn indices(
    y: &[f64],
    d: usize,
    second_order: bool,
    bootstrap: usize,
    confidence: f64,
    seed: u32,
) -> Option<SobolIndices> {
    let step = if second_order { 2 * d + 2 } else { d + 2 };
    if y.is_empty() || !y.len().is_multiple_of(step) {
        return None;
    }
    let n = y.len() / step;
    let parts = Parts::of(y, d, second_order);
    let every: Vec<usize> = (0..n).collect();
    let z = standard_normal_quantile(0.5 + confidence / 2.0);
    let mut rng = ChaCha8Rng::seed_from_u64(u64::from(seed) ^ 0x5eed_b007);
    let resamples: Vec<Vec<usize>> = (0..bootstrap)
        .map(|_| (0..n).map(|_| rng.random_range(0..n)).collect())
        .collect();
    let interval = |estimate: &dyn Fn(&[usize]) -> f64| -> f64 {
        if resamples.len() < 2 {
            return f64::NAN;
        }
        let values: Vec<f64> = resamples.iter().map(|at| estimate(at)).collect();
        z * sample_sd(&values)
    };
    let mut out = SobolIndices {
        s1: Vec::with_capacity(d),
        s1_conf: Vec::with_capacity(d),
        st: Vec::with_capacity(d),
        st_conf: Vec::with_capacity(d),
        s2: Vec::new(),
    };
    for j in 0..d {
        out.s1.push(parts.first_order(j, &every));
        out.s1_conf.push(interval(&|at| parts.first_order(j, at)));
        out.st.push(parts.total_order(j, &every));
        out.st_conf.push(interval(&|at| parts.total_order(j, at)));
    }
    if second_order {
        for j in 0..d {
            for k in j + 1..d {
                let s2 = parts.second_order(j, k, &every);
                out.s2
                    .push((j, k, s2, interval(&|at| parts.second_order(j, k, at))));
            }
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensitivity::sample::saltelli;
    use std::f64::consts::PI;

    /// The Ishigami function, `sin x₁ + a sin² x₂ + b x₃⁴ sin x₁` on [−π, π]³ (a = 7, b = 0.1).
    fn ishigami(x: &[f64]) -> f64 {
        let x: Vec<f64> = x.iter().map(|u| -PI + 2.0 * PI * u).collect();
        x[0].sin() + 7.0 * x[1].sin().powi(2) + 0.1 * x[2].powi(4) * x[0].sin()
    }

    #[test]
    fn the_ishigami_functions_indices_are_its_analytic_ones() {
        // Analytic: V = a²/8 + bπ⁴/5 + b²π⁸/18 + 1/2, V₁ = (1 + bπ⁴/5)²/2, V₂ = a²/8,
        // V₁₃ = b²π⁸ (1/18 − 1/50), V₃ = 0.
        let (a, b) = (7.0f64, 0.1f64);
        let pi4 = PI.powi(4);
        let v = a * a / 8.0 + b * pi4 / 5.0 + b * b * pi4 * pi4 / 18.0 + 0.5;
        let v1 = (1.0 + b * pi4 / 5.0).powi(2) / 2.0;
        let v2 = a * a / 8.0;
        let v13 = b * b * pi4 * pi4 * (1.0 / 18.0 - 1.0 / 50.0);
        let s1 = [v1 / v, v2 / v, 0.0];
        let st = [(v1 + v13) / v, v2 / v, v13 / v];
        let rows = saltelli(3, 8192, true, 11);
        let y: Vec<f64> = rows.iter().map(|x| ishigami(x)).collect();
        let found = indices(&y, 3, true, 50, 0.95, 1).unwrap();
        for j in 0..3 {
            assert!(
                (found.s1[j] - s1[j]).abs() < 0.01,
                "S1[{j}] {}",
                found.s1[j]
            );
            assert!(
                (found.st[j] - st[j]).abs() < 0.01,
                "ST[{j}] {}",
                found.st[j]
            );
            assert!(found.s1_conf[j] > 0.0 && found.s1_conf[j] < 0.05);
        }
        let s13 = found.s2.iter().find(|s| s.0 == 0 && s.1 == 2).unwrap().2;
        assert!((s13 - v13 / v).abs() < 0.02, "S13 {s13}");
    }

    #[test]
    fn a_length_that_is_no_whole_number_of_base_points_is_refused() {
        assert!(indices(&[1.0; 9], 2, false, 0, 0.95, 1).is_none());
        assert!(indices(&[], 2, false, 0, 0.95, 1).is_none());
    }
}
