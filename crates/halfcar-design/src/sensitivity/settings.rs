//! The `sensitivity:` group: the method, the factors with their bounds or distributions, the
//! outputs, and the sampling's size, seed and bootstrap — checked on loading against the study.

use halfcar_study::config::node::{Key, Node, Value};
use halfcar_study::objective::refusal;
use halfcar_study::{ConfigError, Study};

use crate::reading::{describe, label_or_kind, number, whole};
use crate::sensitivity::law::{Law, LOWEST_UNIT};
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
/// The most factors: a Sobol' study draws two coordinates per factor from 256 dimensions.
pub const MAX_FACTORS: usize = 128;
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

/// A factor: a numeric key of the configuration and how it varies.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    /// The key as written (`vehicle.body.mass_kg`, `road.seed`), a column name.
    pub key: String,
    /// The key's path in the document (`road.seed` is the ISO 8608 road's seed).
    pub path: Vec<String>,
    /// How it varies.
    pub law: Law,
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
            variables: self
                .factors
                .iter()
                .map(|f| {
                    let (min, max) = f.law.extremes();
                    Variable {
                        key: f.key.clone(),
                        path: f.path.clone(),
                        min,
                        max,
                        whole: f.law.is_whole(),
                    }
                })
                .collect(),
            objectives: self.outputs.clone(),
            aggregate: self.aggregate,
            constraints: self.constraints.clone(),
            seed: u64::from(self.seed),
            population: crate::settings::DEFAULT_POPULATION,
            generations: crate::settings::DEFAULT_GENERATIONS,
            scan_points: crate::settings::DEFAULT_SCAN_POINTS,
            iterations: crate::settings::DEFAULT_ITERATIONS,
            method: None,
        }
    }
}

fn parse(
    study: &Study,
    node: &Node,
    constraints: Vec<Constraint>,
) -> Result<SensitivitySettings, ConfigError> {
    let Value::Map(entries) = &node.value else {
        return Err(ConfigError::new(
            "sensitivity",
            node.location,
            format!(
                "sensitivity is a mapping (method, factors, outputs, …), not {}",
                node.kind()
            ),
        ));
    };
    if let Some((key, _)) = entries
        .iter()
        .find(|(k, _)| !SENSITIVITY_KEYS.contains(&k.name.as_str()))
    {
        return Err(ConfigError::new(
            format!("sensitivity.{}", key.name),
            key.location,
            format!(
                "unknown key `{}`; valid keys here: {}",
                key.name,
                SENSITIVITY_KEYS.join(", ")
            ),
        ));
    }
    let method = match node.get("method") {
        None => Method::Sobol,
        Some(n) => {
            let name = if let Value::Str(s) = &n.value {
                s.as_str()
            } else {
                ""
            };
            Method::ALL
                .into_iter()
                .find(|m| m.as_str() == name)
                .ok_or_else(|| {
                    ConfigError::new(
                        "sensitivity.method",
                        n.location,
                        format!(
                            "the method is `sobol`, `morris` or `monte_carlo`, not {}",
                            describe(n)
                        ),
                    )
                })?
        }
    };
    let factors = factors(study, node, method)?;
    let outputs = outputs(study, node)?;
    let aggregate = match node.get("aggregate") {
        None => Aggregate::Mean,
        Some(n) => match &n.value {
            Value::Str(s) if s == "mean" => Aggregate::Mean,
            Value::Str(s) if s == "max" => Aggregate::Max,
            _ => {
                return Err(ConfigError::new(
                    "sensitivity.aggregate",
                    n.location,
                    format!("the aggregate is `mean` or `max`, not {}", describe(n)),
                ))
            }
        },
    };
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

/// The document path of factor `key`: `road.seed` is the ISO 8608 road's seed.
fn factor_path(key: &str) -> Vec<String> {
    let key = if key == "road.seed" {
        "road.iso8608.seed"
    } else {
        key
    };
    key.split('.').map(str::to_owned).collect()
}

fn factors(study: &Study, group: &Node, method: Method) -> Result<Vec<Factor>, ConfigError> {
    let shape = "give each factor its bounds or its distribution, `factors: {vehicle.body.mass_kg: {distribution: normal, mean: 1500, sd: 30}, vehicle.battery.position_m: {min: 0.5, max: 2.5}}`";
    let Some(node) = group.get("factors") else {
        return Err(ConfigError::new(
            "sensitivity.factors",
            group.location,
            format!("a sensitivity study needs factors: {shape}"),
        ));
    };
    let Value::Map(entries) = &node.value else {
        return Err(ConfigError::new(
            "sensitivity.factors",
            node.location,
            format!("{shape}; not {}", node.kind()),
        ));
    };
    if entries.is_empty() || entries.len() > MAX_FACTORS {
        return Err(ConfigError::new(
            "sensitivity.factors",
            node.location,
            format!(
                "give 1 to {MAX_FACTORS} factors, not {}: {shape}",
                entries.len()
            ),
        ));
    }
    let mut out: Vec<Factor> = Vec::new();
    for (key, spec) in entries {
        let name = format!("sensitivity.factors.{}", key.name);
        let path = factor_path(&key.name);
        let dotted = path.join(".");
        if out.iter().any(|f| f.path == path) {
            return Err(ConfigError::new(
                name,
                key.location,
                format!("`{}` is named twice", key.name),
            ));
        }
        if study.axis(&dotted).is_some() || (path[0] == "road" && study.axis("road.name").is_some())
        {
            return Err(ConfigError::new(
                name,
                key.location,
                format!("`{}` is swept; a factor is chosen by the sampling, so give it one value (or none) outside `sensitivity`", key.name),
            ));
        }
        let law = law(key, spec, &name, shape)?;
        if method == Method::Morris && !matches!(law, Law::Uniform { .. } | Law::Realisations(_)) {
            return Err(ConfigError::new(
                name,
                spec.location,
                "Morris screens each factor over a grid between bounds: give it `min` and `max` (a distribution is for `sobol` and `monte_carlo`)",
            ));
        }
        // The extreme values drawn must make valid cases: an unknown key, a key that is not a
        // number, or a spread reaching beyond what the model accepts is said here.
        let (low, high) = law.extremes();
        for (which, value) in [("least", low), ("greatest", high)] {
            let set = if law.is_whole() {
                Value::Int(value as i64)
            } else {
                Value::Float(value)
            };
            study
                .case_with_values(0, &[(&path, set)])
                .map_err(|e| {
                    let at = match law {
                        // A uniform factor's bounds are its own words.
                        Law::Uniform { .. } => {
                            format!("at {} = {value}", if which == "least" { "min" } else { "max" })
                        }
                        Law::Realisations(_) => format!("at the seed {value}"),
                        _ => format!(
                            "its {which} value sampled (at the quantile {}{LOWEST_UNIT:.0e} of its distribution) is invalid",
                            if which == "least" { "" } else { "1 − " },
                        ),
                    };
                    let message = if e.message.contains("expected a whole number") {
                        format!(
                            "`{}` takes whole numbers; a factor varies continuously (only `road.seed` takes `realisations`)",
                            key.name
                        )
                    } else {
                        format!("{at}: {} (`{}`)", e.message, e.path)
                    };
                    ConfigError::new(name.clone(), key.location, message)
                })?;
        }
        out.push(Factor {
            key: key.name.clone(),
            path,
            law,
        });
    }
    Ok(out)
}

fn law(key: &Key, spec: &Node, name: &str, shape: &str) -> Result<Law, ConfigError> {
    let Value::Map(entries) = &spec.value else {
        return Err(ConfigError::new(
            name,
            spec.location,
            format!("{shape}; not {}", spec.kind()),
        ));
    };
    let is_seed = key.name == "road.seed" || key.name == "road.iso8608.seed";
    let distribution = match spec.get("distribution") {
        None if is_seed => "realisations",
        None => "uniform",
        Some(n) => match &n.value {
            Value::Str(s) if ["uniform", "normal", "lognormal"].contains(&s.as_str()) => {
                s.as_str()
            }
            _ => {
                return Err(ConfigError::new(
                    format!("{name}.distribution"),
                    n.location,
                    format!(
                        "the distribution is `uniform` (min, max), `normal` (mean, sd) or `lognormal` (mu, sigma), not {}",
                        describe(n)
                    ),
                ))
            }
        },
    };
    let wanted: &[&str] = match distribution {
        "realisations" => &["realisations"],
        "normal" => &["distribution", "mean", "sd"],
        "lognormal" => &["distribution", "mu", "sigma"],
        _ => &["distribution", "min", "max"],
    };
    if let Some((k, _)) = entries
        .iter()
        .find(|(k, _)| !wanted.contains(&k.name.as_str()))
    {
        let why = if is_seed {
            "a road's seed is a factor of `realisations: <n>` (the seeds 0 … n−1)".to_owned()
        } else {
            format!(
                "a {distribution} factor has {}",
                wanted[1..]
                    .iter()
                    .map(|w| format!("`{w}`"))
                    .collect::<Vec<_>>()
                    .join(" and ")
            )
        };
        return Err(ConfigError::new(
            format!("{name}.{}", k.name),
            k.location,
            format!("unknown key `{}`: {why}", k.name),
        ));
    }
    let value =
        |which: &str| -> Result<(f64, Option<halfcar_study::config::node::Location>), ConfigError> {
            let Some(n) = spec.get(which) else {
                return Err(ConfigError::new(
                    name,
                    spec.location,
                    format!("a {distribution} factor needs `{which}`"),
                ));
            };
            match number(n) {
                Some(x) if x.is_finite() => Ok((x, n.location)),
                _ => Err(ConfigError::new(
                    format!("{name}.{which}"),
                    n.location,
                    format!("`{which}` is a number, not {}", label_or_kind(n)),
                )),
            }
        };
    let positive = |which: &str| -> Result<f64, ConfigError> {
        let (x, at) = value(which)?;
        if x > 0.0 {
            Ok(x)
        } else {
            Err(ConfigError::new(
                format!("{name}.{which}"),
                at,
                format!("`{which}` is a spread: a number above 0, not {x}"),
            ))
        }
    };
    Ok(match distribution {
        "realisations" => {
            let n = whole(spec, name, "realisations", 0, (2, 100_000))?;
            if n == 0 {
                return Err(ConfigError::new(
                    name,
                    spec.location,
                    "a road's seed is a factor of `realisations: <n>` (the seeds 0 … n−1)",
                ));
            }
            Law::Realisations(n as u32)
        }
        "normal" => Law::Normal {
            mean: value("mean")?.0,
            sd: positive("sd")?,
        },
        "lognormal" => Law::Lognormal {
            mu: value("mu")?.0,
            sigma: positive("sigma")?,
        },
        _ => {
            let (min, _) = value("min")?;
            let (max, at) = value("max")?;
            if min >= max {
                return Err(ConfigError::new(
                    format!("{name}.max"),
                    at,
                    format!("`max` ({max}) must be greater than `min` ({min})"),
                ));
            }
            Law::Uniform { min, max }
        }
    })
}

fn outputs(study: &Study, group: &Node) -> Result<Vec<String>, ConfigError> {
    let Some(node) = group.get("outputs") else {
        return Err(ConfigError::new(
            "sensitivity.outputs",
            group.location,
            "a sensitivity study needs `outputs`: the results.csv columns to study, `outputs: [seat_acc_wk_rms_m_s2]`",
        ));
    };
    let items: Vec<&Node> = match &node.value {
        Value::Seq(items) => items.iter().collect(),
        Value::Str(_) => vec![node],
        _ => {
            return Err(ConfigError::new(
                "sensitivity.outputs",
                node.location,
                format!(
                    "outputs are a list of results.csv columns, not {}",
                    node.kind()
                ),
            ))
        }
    };
    if items.is_empty() {
        return Err(ConfigError::new(
            "sensitivity.outputs",
            node.location,
            "name at least one output",
        ));
    }
    let mut out: Vec<String> = Vec::new();
    for item in items {
        let Value::Str(column) = &item.value else {
            return Err(ConfigError::new(
                "sensitivity.outputs",
                item.location,
                format!("an output is a column name, not {}", item.kind()),
            ));
        };
        if let Some(message) = refusal(study, column, "study") {
            return Err(ConfigError::new(
                "sensitivity.outputs",
                item.location,
                message,
            ));
        }
        if out.contains(column) {
            return Err(ConfigError::new(
                "sensitivity.outputs",
                item.location,
                format!("`{column}` is named twice"),
            ));
        }
        out.push(column.clone());
    }
    Ok(out)
}
