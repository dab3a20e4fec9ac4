//! How a factor varies: a point of the unit interval (a scrambled Sobol' coordinate, a level of a
//! Morris grid) mapped to the factor's value by its quantile function, so that evenly spread
//! points give values spread as the factor's distribution.

use statrs::distribution::{ContinuousCDF, Normal};

/// A factor's distribution.
#[derive(Clone, Debug, PartialEq)]
pub enum Law {
    /// Uniform between `min` and `max`.
    Uniform {
        /// Least value.
        min: f64,
        /// Greatest value.
        max: f64,
    },
    /// Normal of mean `mean` and standard deviation `sd`.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (> 0).
        sd: f64,
    },
    /// Lognormal: `ln x` normal of mean `mu` and standard deviation `sigma` (numpy's and SALib's
    /// parameters).
    Lognormal {
        /// Mean of `ln x`.
        mu: f64,
        /// Standard deviation of `ln x` (> 0).
        sigma: f64,
    },
    /// One of `n` realisations 0 … n−1, equally likely (a random road's seed).
    Realisations(u32),
}

/// The least unit point drawn: the centre of the first of the 2²⁴ cells a scrambled Sobol'
/// coordinate falls in (so that no point is 0 or 1 and every quantile is finite).
pub const LOWEST_UNIT: f64 = 0.5 / (1u64 << 24) as f64;

impl Law {
    /// The factor's value at `unit` ∈ [0, 1] (its quantile function).
    pub fn at(&self, unit: f64) -> f64 {
        let u = unit.clamp(0.0, 1.0);
        match *self {
            Law::Uniform { min, max } => min + u * (max - min),
            Law::Normal { mean, sd } => mean + sd * standard_normal_quantile(u),
            Law::Lognormal { mu, sigma } => (mu + sigma * standard_normal_quantile(u)).exp(),
            Law::Realisations(n) => ((u * f64::from(n)).floor()).min(f64::from(n) - 1.0),
        }
    }

    /// The least and greatest values drawn: a uniform factor's bounds (a Morris grid reaches
    /// them), the first and last realisation, a distribution's quantiles at [`LOWEST_UNIT`] and
    /// its mirror image.
    pub fn extremes(&self) -> (f64, f64) {
        match *self {
            Law::Uniform { min, max } => (min, max),
            Law::Realisations(n) => (0.0, f64::from(n) - 1.0),
            _ => (self.at(LOWEST_UNIT), self.at(1.0 - LOWEST_UNIT)),
        }
    }

    /// Whether its values are whole numbers (a seed), set as such in a case.
    pub fn is_whole(&self) -> bool {
        matches!(self, Law::Realisations(_))
    }

    /// Its name in a configuration.
    pub fn name(&self) -> &'static str {
        match self {
            Law::Uniform { .. } => "uniform",
            Law::Normal { .. } => "normal",
            Law::Lognormal { .. } => "lognormal",
            Law::Realisations(_) => "realisations",
        }
    }
}

/// The standard normal distribution's quantile Φ⁻¹(p) (statrs).
pub fn standard_normal_quantile(p: f64) -> f64 {
    // Mean 0 and deviation 1 are valid parameters: the constructor cannot fail.
    Normal::standard().inverse_cdf(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_invert_the_distributions() {
        let normal = Law::Normal {
            mean: 10.0,
            sd: 2.0,
        };
        assert!((normal.at(0.5) - 10.0).abs() < 1e-12);
        // Φ(1.959963984540054) = 0.975.
        assert!((normal.at(0.975) - (10.0 + 2.0 * 1.959963984540054)).abs() < 1e-9);
        let lognormal = Law::Lognormal {
            mu: 1.0,
            sigma: 0.5,
        };
        assert!((lognormal.at(0.5) - 1f64.exp()).abs() < 1e-12);
        let uniform = Law::Uniform { min: 2.0, max: 6.0 };
        assert_eq!(uniform.at(0.25), 3.0);
        let seeds = Law::Realisations(4);
        assert_eq!(
            [0.0, 0.249, 0.25, 0.99, 1.0].map(|u| seeds.at(u)),
            [0.0, 0.0, 1.0, 3.0, 3.0]
        );
        let (low, high) = normal.extremes();
        assert!(low.is_finite() && high.is_finite() && low < 0.0 && high > 20.0);
    }
}
