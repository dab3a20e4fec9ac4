//! Morris' elementary effects (Morris 1991; μ* after Campolongo, Cariboni & Saltelli 2007), as
//! SALib's `morris.analyze` computes them from the trajectories of
//! [`morris`](super::sample::morris): along each trajectory, the factor that changes between two
//! rows has the effect `EE = ±(f(x_after) − f(x_before)) / Δ`, the sign that of its move, `Δ` the
//! grid's step in the unit hypercube. Per factor: `μ` the mean effect, `μ*` the mean of their
//! magnitudes, `σ` their standard deviation (divided by r − 1), and μ*'s interval `z·sd` over
//! bootstrap resamples of the trajectories.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::sensitivity::law::standard_normal_quantile;
use crate::sensitivity::sample::morris_step;

/// The Morris measures of one output.
#[derive(Clone, Debug, PartialEq)]
pub struct MorrisMeasures {
    /// The mean elementary effect of each factor.
    pub mu: Vec<f64>,
    /// The mean of its magnitude.
    pub mu_star: Vec<f64>,
    /// Its confidence half-width.
    pub mu_star_conf: Vec<f64>,
    /// The standard deviation of the effects (interactions and nonlinearity).
    pub sigma: Vec<f64>,
}

/// The Morris measures of output `y` for the unit points `x` (the trajectories' rows, `d + 1`
/// per trajectory) on a grid of `levels` levels. `None` when the rows are no whole number of
/// trajectories, or a step of one changes no factor or several.
pub fn measures(
    x: &[Vec<f64>],
    y: &[f64],
    d: usize,
    levels: usize,
    bootstrap: usize,
    confidence: f64,
    seed: u32,
) -> Option<MorrisMeasures> {
    if x.len() != y.len() || x.is_empty() || !x.len().is_multiple_of(d + 1) {
        return None;
    }
    let delta = morris_step(levels);
    let r = x.len() / (d + 1);
    // effects[j][t]: factor j's effect on trajectory t.
    let mut effects = vec![vec![f64::NAN; r]; d];
    for (t, (rows, outputs)) in x.chunks(d + 1).zip(y.chunks(d + 1)).enumerate() {
        for step in 0..d {
            let (before, after) = (&rows[step], &rows[step + 1]);
            let changed: Vec<usize> = (0..d).filter(|&k| after[k] != before[k]).collect();
            let [j] = changed[..] else {
                return None;
            };
            let sign = if after[j] > before[j] { 1.0 } else { -1.0 };
            effects[j][t] = sign * (outputs[step + 1] - outputs[step]) / delta;
        }
    }
    let z = standard_normal_quantile(0.5 + confidence / 2.0);
    let mut rng = ChaCha8Rng::seed_from_u64(u64::from(seed) ^ 0x5eed_b007);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let sd = |v: &[f64]| {
        let m = mean(v);
        (v.iter().map(|e| (e - m) * (e - m)).sum::<f64>() / (v.len() as f64 - 1.0)).sqrt()
    };
    let mut out = MorrisMeasures {
        mu: Vec::with_capacity(d),
        mu_star: Vec::with_capacity(d),
        mu_star_conf: Vec::with_capacity(d),
        sigma: Vec::with_capacity(d),
    };
    for e in &effects {
        let magnitudes: Vec<f64> = e.iter().map(|v| v.abs()).collect();
        out.mu.push(mean(e));
        out.mu_star.push(mean(&magnitudes));
        out.sigma.push(sd(e));
        let resampled: Vec<f64> = (0..bootstrap)
            .map(|_| {
                let total: f64 = (0..r).map(|_| magnitudes[rng.random_range(0..r)]).sum();
                total / r as f64
            })
            .collect();
        out.mu_star_conf.push(if bootstrap < 2 {
            f64::NAN
        } else {
            z * sd(&resampled)
        });
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensitivity::sample::morris;

    #[test]
    fn a_linear_functions_effects_are_its_slopes() {
        // f = 3 x₀ − 2 x₁ + 0·x₂ in the unit hypercube: every effect is exactly its slope.
        let x = morris(3, 4, 12, 5);
        let y: Vec<f64> = x.iter().map(|p| 3.0 * p[0] - 2.0 * p[1]).collect();
        let m = measures(&x, &y, 3, 4, 100, 0.95, 1).unwrap();
        for (j, slope) in [3.0, -2.0, 0.0].into_iter().enumerate() {
            assert!((m.mu[j] - slope).abs() < 1e-12);
            assert!((m.mu_star[j] - f64::abs(slope)).abs() < 1e-12);
            assert!(m.sigma[j].abs() < 1e-12);
            assert!(m.mu_star_conf[j].abs() < 1e-12);
        }
    }

    #[test]
    fn an_interaction_shows_as_sigma() {
        let x = morris(2, 4, 40, 9);
        let y: Vec<f64> = x.iter().map(|p| p[0] * p[1]).collect();
        let m = measures(&x, &y, 2, 4, 0, 0.95, 1).unwrap();
        assert!(m.sigma[0] > 0.1 && m.sigma[1] > 0.1);
    }
}
