//! The `sensitivity:` group: the method, the factors with their bounds or distributions, the
//! outputs, and the sampling's size, seed and bootstrap — checked on loading against the study.

use halfcar_study::config::node::{Node, Value};
use halfcar_study::{ConfigError, Study};

use crate::reading::{choice, label_or_kind, number, only_keys, result_columns, whole};
pub use crate::sensitivity::factor::MAX_FACTORS;
use crate::sensitivity::factor::{read_factors, Factor, SHAPE};
use crate::settings::{Aggregate, Constraint, DesignSettings, Variable};

/// The keys of `sensitivity:`.
pub const SENSITIVITY_KEYS: [&str; 11] = [
    "method",
    "factors",
    "samples",
    "second_order",
    "levels",
    "trajectories",
    "seed",
    "bootstrap",
    "confidence",
    "outputs",
    "aggregate",
];

/// Base samples when `sensitivity.samples` is not given.
pub const DEFAULT_SAMPLES: usize = 1024;
/// Morris trajectories when `sensitivity.trajectories` is not given.
pub const DEFAULT_TRAJECTORIES: usize = 20;
/// Levels of the Morris grid when `sensitivity.levels` is not given.
pub const DEFAULT_LEVELS: usize = 4;
/// Bootstrap resamples when `sensitivity.bootstrap` is not given.
pub const DEFAULT_BOOTSTRAP: usize = 100;
/// The most base samples: the scrambled Sobol' sequence gives 2¹⁶ points.
pub const MAX_SAMPLES: usize = 1 << 16;
/// The most samples a study rides (each one design over the whole duty cycle).
pub const MAX_RIDES: usize = 2_000_000;

/// What a sensitivity study estimates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Sobol' indices by Saltelli's sampling (first and total order, second on request).
    Sobol,
    /// Morris' elementary effects (μ, μ*, σ): a screening.
    Morris,
    /// The outputs' spread under the factors' distributions (quasi-Monte Carlo).
    MonteCarlo,
}

impl Method {
    /// Every method, as `sensitivity.method` names them.
    pub const ALL: [Method; 3] = [Method::Sobol, Method::Morris, Method::MonteCarlo];

    /// Its name in a configuration and in the outputs.
    pub fn as_str(self) -> &'static str {
        match self {
            Method::Sobol => "sobol",
            Method::Morris => "morris",
            Method::MonteCarlo => "monte_carlo",
        }
    }
}

/// The settings of a sensitivity study.
#[derive(Clone, Debug, PartialEq)]
pub struct SensitivitySettings {
    /// What is estimated.
    pub method: Method,
    /// The factors, in the order written.
    pub factors: Vec<Factor>,
    /// The `results.csv` columns studied.
    pub outputs: Vec<String>,
    /// How a sample's cases are combined.
    pub aggregate: Aggregate,
    /// Base samples N (Sobol, Monte Carlo).
    pub samples: usize,
    /// Whether the second-order Sobol' indices are estimated.
    pub second_order: bool,
    /// Levels of the Morris grid (even).
    pub levels: usize,
    /// Morris trajectories.
    pub trajectories: usize,
    /// Seed of the points, the trajectories and the bootstrap.
    pub seed: u32,
    /// Bootstrap resamples of the confidence intervals.
    pub bootstrap: usize,
    /// Level of the confidence intervals.
    pub confidence: f64,
    /// The study's `design.constraints`, whose breaking a Monte Carlo study counts.
    pub constraints: Vec<Constraint>,
}

impl Factor {
    /// The factor as a design variable, so that a sample (or a robust design's uncertain
    /// vehicle) rides as a design does: its key and path, its extreme values as bounds.
    pub fn as_variable(&self) -> Variable {
        let (min, max) = self.law.extremes();
        Variable {
            key: self.key.clone(),
            path: self.path.clone(),
            min,
            max,
            whole: self.law.is_whole(),
        }
    }
}

impl SensitivitySettings {
    /// Reads and checks `sensitivity:` of `study`.
    pub fn of(study: &Study) -> Result<SensitivitySettings, ConfigError> {
        let at = |e: ConfigError| e.in_source(&study.source_name);
        let Some(node) = study.sensitivity() else {
            return Err(at(ConfigError::new(
                "sensitivity",
                None,
                "`halfcar sensitivity` needs a `sensitivity:` group: the `factors` with their `min` and `max` (or a distribution), and the `outputs` to study",
            )));
        };
        let constraints = match study.design() {
            Some(_) if study.design().and_then(|d| d.get("constraints")).is_some() => {
                DesignSettings::of(study)?.constraints
            }
            _ => Vec::new(),
        };
        parse(study, node, constraints).map_err(at)
    }

    /// How many samples the study rides: N·(D+2) for Sobol (N·(2D+2) with the second order),
    /// (D+1) per Morris trajectory, N for Monte Carlo.
    pub fn sample_count(&self) -> usize {
        let d = self.factors.len();
        match self.method {
            Method::Sobol if self.second_order => self.samples * (2 * d + 2),
            Method::Sobol => self.samples * (d + 2),
            Method::Morris => self.trajectories * (d + 1),
            Method::MonteCarlo => self.samples,
        }
    }

    /// The factors as the variables of a design, so that each sample rides as a design does
    /// (every case of the duty cycle, aggregated): the machinery of `halfcar optimize`.
    pub fn as_design(&self) -> DesignSettings {
        DesignSettings {
            variables: self.factors.iter().map(Factor::as_variable).collect(),
            objectives: self.outputs.clone(),
            aggregate: self.aggregate,
            constraints: self.constraints.clone(),
            seed: u64::from(self.seed),
            population: crate::settings::DEFAULT_POPULATION,
            generations: crate::settings::DEFAULT_GENERATIONS,
            scan_points: crate::settings::DEFAULT_SCAN_POINTS,
            iterations: crate::settings::DEFAULT_ITERATIONS,
            method: None,
            robust: None,
        }
    }
}

fn parse(
    study: &Study,
    node: &Node,
    constraints: Vec<Constraint>,
) -> Result<SensitivitySettings, ConfigError> {
    only_keys(
        node,
        "sensitivity",
        &SENSITIVITY_KEYS,
        "method, factors, outputs, …",
    )?;
    let methods: Vec<(&str, Method)> = Method::ALL.iter().map(|&m| (m.as_str(), m)).collect();
    let method = choice(
        node,
        "sensitivity",
        "method",
        "method",
        &methods,
        Method::Sobol,
    )?;
    let factors = factors(study, node, method)?;
    let outputs = outputs(study, node)?;
    let aggregate = choice(
        node,
        "sensitivity",
        "aggregate",
        "aggregate",
        &[("mean", Aggregate::Mean), ("max", Aggregate::Max)],
        Aggregate::Mean,
    )?;
    let group = "sensitivity";
    let samples = whole(node, group, "samples", DEFAULT_SAMPLES, (1, MAX_SAMPLES))?;
    if method == Method::Sobol && !samples.is_power_of_two() {
        let below = 1usize << (usize::BITS - 1 - samples.leading_zeros());
        return Err(ConfigError::new(
            "sensitivity.samples",
            node.get("samples").and_then(|n| n.location),
            format!(
                "Saltelli's sampling keeps the Sobol' points' balance only for a power of 2: give {below} or {}",
                below * 2
            ),
        ));
    }
    let second_order = match node.get("second_order") {
        None => false,
        Some(n) => match n.value {
            Value::Bool(b) => b,
            _ => {
                return Err(ConfigError::new(
                    "sensitivity.second_order",
                    n.location,
                    format!("`second_order` is true or false, not {}", label_or_kind(n)),
                ))
            }
        },
    };
    let levels = whole(node, group, "levels", DEFAULT_LEVELS, (2, 100))?;
    if levels % 2 == 1 {
        return Err(ConfigError::new(
            "sensitivity.levels",
            node.get("levels").and_then(|n| n.location),
            format!(
                "Morris' steps of p/(2(p−1)) sample the grid evenly only for an even number of levels: give {} or {}",
                levels - 1,
                levels + 1
            ),
        ));
    }
    let trajectories = whole(
        node,
        group,
        "trajectories",
        DEFAULT_TRAJECTORIES,
        (2, 100_000),
    )?;
    let seed = whole(node, group, "seed", 1, (0, u32::MAX as usize))? as u32;
    let bootstrap = whole(node, group, "bootstrap", DEFAULT_BOOTSTRAP, (0, 100_000))?;
    let confidence = match node.get("confidence") {
        None => 0.95,
        Some(n) => match number(n) {
            Some(c) if c > 0.0 && c < 1.0 => c,
            _ => {
                return Err(ConfigError::new(
                    "sensitivity.confidence",
                    n.location,
                    format!(
                        "the confidence level lies between 0 and 1 (0.95, say), not {}",
                        label_or_kind(n)
                    ),
                ))
            }
        },
    };
    let settings = SensitivitySettings {
        method,
        factors,
        outputs,
        aggregate,
        samples,
        second_order,
        levels,
        trajectories,
        seed,
        bootstrap,
        confidence,
        constraints,
    };
    let rides = settings.sample_count();
    let per_ride = study.case_count().max(1);
    if rides > MAX_RIDES || rides.saturating_mul(per_ride) > 100 * MAX_RIDES {
        let key = if method == Method::Morris {
            "trajectories"
        } else {
            "samples"
        };
        return Err(ConfigError::new(
            format!("sensitivity.{key}"),
            node.get(key).and_then(|n| n.location),
            format!(
                "{rides} samples of {per_ride} cases each are more than halfcar rides in one study ({MAX_RIDES} samples, {} cases); give fewer",
                100 * MAX_RIDES
            ),
        ));
    }
    Ok(settings)
}

fn factors(study: &Study, group: &Node, method: Method) -> Result<Vec<Factor>, ConfigError> {
    let Some(node) = group.get("factors") else {
        return Err(ConfigError::new(
            "sensitivity.factors",
            group.location,
            format!("a sensitivity study needs factors: {SHAPE}"),
        ));
    };
    read_factors(study, node, "sensitivity.factors", method == Method::Morris)
}

fn outputs(study: &Study, group: &Node) -> Result<Vec<String>, ConfigError> {
    let Some(node) = group.get("outputs") else {
        return Err(ConfigError::new(
            "sensitivity.outputs",
            group.location,
            "a sensitivity study needs `outputs`: the results.csv columns to study, `outputs: [seat_acc_wk_rms_m_s2]`",
        ));
    };
    result_columns(study, node, "sensitivity.outputs", "output", "study")
}
