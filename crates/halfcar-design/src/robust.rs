//! Robust design: `design.uncertain` names keys that vary as production and use make them vary
//! (the factors of a sensitivity study), and `design.robust` how many of their values each design
//! rides over and which statistic of its objectives the search minimises. Every design rides the
//! same uncertain samples (common random numbers: the first `samples` points of a scrambled
//! Sobol' sequence seeded by `design.seed`), so that two designs differ by their own values only,
//! and a search compares them without the samples' noise.

use halfcar_core::sweep::Control;
use halfcar_study::config::node::{Node, Value};
use halfcar_study::{ConfigError, Study};

use crate::evaluate::{evaluate, Evaluated};
use crate::reading::{describe, whole};
use crate::sensitivity::factor::read_factors;
use crate::sensitivity::sample::monte_carlo;
use crate::sensitivity::uncertainty::percentile;
use crate::sensitivity::Factor;
use crate::settings::{Bound, DesignSettings, Variable};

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

    /// The statistic of `values` on the side `bound` guards: the upper tail under a `max` (and for
    /// an objective, minimised), the lower tail (p10, p5) under a `min`.
    pub fn of(self, values: &[f64], bound: Bound) -> f64 {
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let upper = match self {
            Statistic::Mean => return values.iter().sum::<f64>() / values.len() as f64,
            Statistic::P90 => 90.0,
            Statistic::P95 => 95.0,
        };
        match bound {
            Bound::Max(_) => percentile(&sorted, upper),
            Bound::Min(_) => percentile(&sorted, 100.0 - upper),
        }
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
/// `uncertain`. `variables` are the design's own keys, which cannot also be uncertain.
pub fn parse(
    study: &Study,
    node: &Node,
    variables: &[Variable],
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
        .find(|f| variables.iter().any(|v| v.path == f.path))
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
            let Value::Map(entries) = &r.value else {
                return Err(ConfigError::new(
                    "design.robust",
                    r.location,
                    format!(
                        "design.robust is a mapping (samples, statistic), not {}",
                        r.kind()
                    ),
                ));
            };
            if let Some((k, _)) = entries
                .iter()
                .find(|(k, _)| !ROBUST_KEYS.contains(&k.name.as_str()))
            {
                return Err(ConfigError::new(
                    format!("design.robust.{}", k.name),
                    k.location,
                    format!(
                        "unknown key `{}`; valid keys here: {}",
                        k.name,
                        ROBUST_KEYS.join(", ")
                    ),
                ));
            }
            let samples = whole(
                r,
                "design.robust",
                "samples",
                DEFAULT_ROBUST_SAMPLES,
                (2, MAX_ROBUST_SAMPLES),
            )?;
            let statistic = match r.get("statistic") {
                None => Statistic::Mean,
                Some(n) => match &n.value {
                    Value::Str(s) if s == "mean" => Statistic::Mean,
                    Value::Str(s) if s == "p90" => Statistic::P90,
                    Value::Str(s) if s == "p95" => Statistic::P95,
                    _ => {
                        return Err(ConfigError::new(
                            "design.robust.statistic",
                            n.location,
                            format!(
                                "the statistic is `mean`, `p90` or `p95`, not {}",
                                describe(n)
                            ),
                        ))
                    }
                },
            };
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

/// [`evaluate`] of a robust design: every design of `designs` ridden over every uncertain sample
/// (one sweep), its objectives and constrained columns the statistic over them.
pub fn evaluate_robust(
    study: &Study,
    settings: &DesignSettings,
    robust: &Robust,
    designs: &[Vec<f64>],
    generation: usize,
    control: &Control,
    on_case: &(dyn Fn() + Sync),
) -> Vec<Option<Evaluated>> {
    let uncertain = robust.sample_values();
    let mut inner = settings.clone();
    inner.robust = None;
    inner.variables.extend(robust.factors.iter().map(|f| {
        let (min, max) = f.law.extremes();
        Variable {
            key: f.key.clone(),
            path: f.path.clone(),
            min,
            max,
            whole: f.law.is_whole(),
        }
    }));
    let expanded: Vec<Vec<f64>> = designs
        .iter()
        .flat_map(|d| {
            uncertain
                .iter()
                .map(move |u| d.iter().chain(u).copied().collect())
        })
        .collect();
    let ridden = evaluate(study, &inner, &expanded, generation, control, on_case);
    let s = robust.samples;
    designs
        .iter()
        .enumerate()
        .map(|(d, design)| {
            let group: Option<Vec<&Evaluated>> = ridden[d * s..(d + 1) * s]
                .iter()
                .map(Option::as_ref)
                .collect();
            let group = group?;
            // An objective is minimised: its statistic is taken as under a `max`.
            let statistic = |values: Option<Vec<f64>>, bound: Bound| {
                values.map(|v| robust.statistic.of(&v, bound))
            };
            let objectives = (0..settings.objectives.len())
                .map(|j| {
                    statistic(
                        group.iter().map(|e| e.objectives[j]).collect(),
                        Bound::Max(f64::INFINITY),
                    )
                })
                .collect();
            let constraints: Vec<Option<f64>> = settings
                .constraints
                .iter()
                .enumerate()
                .map(|(k, c)| statistic(group.iter().map(|e| e.constraints[k]).collect(), c.bound))
                .collect();
            let failed_cases = group.iter().map(|e| e.failed_cases).sum::<usize>();
            let holds = settings
                .constraints
                .iter()
                .zip(&constraints)
                .all(|(c, v)| v.is_some_and(|v| c.violation(v) <= 0.0));
            Some(Evaluated {
                values: design.clone(),
                objectives,
                constraints,
                feasible: failed_cases == 0 && holds,
                failed_cases,
                generation,
                first_failure: group.iter().find_map(|e| e.first_failure.clone()),
            })
        })
        .collect()
}
