//! Robust design: `design.uncertain` names keys that vary as production and use make them vary
//! (the factors of a sensitivity study), and `design.robust` how many of their values each design
//! rides over and which statistic of its objectives the search minimises. Every design rides the
//! same uncertain samples (common random numbers: the first `samples` points of a scrambled
//! Sobol' sequence seeded by `design.seed`), so that two designs differ by their own values only,
//! and a search compares them without the samples' noise.

use halfcar_study::config::node::Node;
use halfcar_study::{ConfigError, Study};

use crate::reading::{choice, only_keys, whole};
use crate::sensitivity::factor::read_factors;
use crate::sensitivity::sample::monte_carlo;
use crate::sensitivity::uncertainty::percentile;
use crate::sensitivity::Factor;

/// Uncertain samples per design when `design.robust.samples` is not given.
pub const DEFAULT_ROBUST_SAMPLES: usize = 32;
/// The most uncertain samples per design.
pub const MAX_ROBUST_SAMPLES: usize = 1024;
/// The keys of `design.robust`.
pub const ROBUST_KEYS: [&str; 2] = ["samples", "statistic"];

/// What a robust search minimises of a design's objectives over its uncertain samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Statistic {
    /// Their mean.
    Mean,
    /// Their 90th percentile: what 90 % of the vehicles do at least as well as.
    P90,
    /// Their 95th percentile.
    P95,
}

impl Statistic {
    /// Its name in a configuration.
    pub fn as_str(self) -> &'static str {
        match self {
            Statistic::Mean => "mean",
            Statistic::P90 => "p90",
            Statistic::P95 => "p95",
        }
    }

    /// The statistic of `values` on the side it guards: the upper tail where `upper` (an
    /// objective, minimised, and a constraint's `max`), the lower tail (p10, p5) under a `min`.
    pub fn of(self, values: &[f64], upper: bool) -> f64 {
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let tail = match self {
            Statistic::Mean => return values.iter().sum::<f64>() / values.len() as f64,
            Statistic::P90 => 90.0,
            Statistic::P95 => 95.0,
        };
        percentile(&sorted, if upper { tail } else { 100.0 - tail })
    }
}

/// The uncertainty a robust design rides over.
#[derive(Clone, Debug, PartialEq)]
pub struct Robust {
    /// The uncertain keys and how they vary.
    pub factors: Vec<Factor>,
    /// Uncertain samples per design.
    pub samples: usize,
    /// What is minimised of each objective over them (and held to each constraint's limit).
    pub statistic: Statistic,
    /// The seed of their points (`design.seed`).
    pub seed: u32,
}

impl Robust {
    /// The uncertain keys' values of each sample.
    pub fn sample_values(&self) -> Vec<Vec<f64>> {
        monte_carlo(self.factors.len(), self.samples, self.seed)
            .iter()
            .map(|u| {
                self.factors
                    .iter()
                    .zip(u)
                    .map(|(f, &x)| f.law.at(x))
                    .collect()
            })
            .collect()
    }
}

/// Reads `design.uncertain` and `design.robust` of the `design:` group `node`; `None` without
/// `uncertain`. `variables` are the paths of the design's own keys, which cannot also be
/// uncertain.
pub fn parse(
    study: &Study,
    node: &Node,
    variables: &[&[String]],
    seed: u64,
) -> Result<Option<Robust>, ConfigError> {
    let robust = node.get("robust");
    let Some(uncertain) = node.get("uncertain") else {
        return match robust {
            None => Ok(None),
            Some(r) => Err(ConfigError::new(
                "design.robust",
                r.location,
                "a robust design needs `design.uncertain`: the keys that vary, `uncertain: {vehicle.chassis.mass_kg: {distribution: normal, mean: 725, sd: 25}}`",
            )),
        };
    };
    let factors = read_factors(study, uncertain, "design.uncertain", false)?;
    if let Some(f) = factors
        .iter()
        .find(|f| variables.contains(&f.path.as_slice()))
    {
        return Err(ConfigError::new(
            format!("design.uncertain.{}", f.key),
            uncertain.key(&f.key).and_then(|k| k.location),
            format!(
                "`{}` is a design variable: the search chooses it, so it cannot also be uncertain",
                f.key
            ),
        ));
    }
    let (samples, statistic) = match robust {
        None => (DEFAULT_ROBUST_SAMPLES, Statistic::Mean),
        Some(r) => {
            only_keys(r, "design.robust", &ROBUST_KEYS, "samples, statistic")?;
            let samples = whole(
                r,
                "design.robust",
                "samples",
                DEFAULT_ROBUST_SAMPLES,
                (2, MAX_ROBUST_SAMPLES),
            )?;
            let statistic = choice(
                r,
                "design.robust",
                "statistic",
                "statistic",
                &[
                    ("mean", Statistic::Mean),
                    ("p90", Statistic::P90),
                    ("p95", Statistic::P95),
                ],
                Statistic::Mean,
            )?;
            (samples, statistic)
        }
    };
    Ok(Some(Robust {
        factors,
        samples,
        statistic,
        seed: seed as u32,
    }))
}
