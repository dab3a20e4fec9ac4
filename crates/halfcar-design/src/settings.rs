//! The `design:` group: variables with their bounds, objectives, the aggregate over the duty cycle,
//! constraints, and the search's seed and budget — checked on loading against the study.

use halfcar_study::config::node::{Node, Value};
use halfcar_study::objective::refusal;
use halfcar_study::{ConfigError, Study};

use halfcar_study::table::battery_fds::DESIGN_DAMAGE_COLUMNS;

use crate::reading::{choice, describe, number, only_keys, result_columns, whole};

/// Population of NSGA-II when `design.population` is not given (even, as the algorithm pairs).
pub const DEFAULT_POPULATION: usize = 40;
/// Generations of NSGA-II when `design.generations` is not given.
pub const DEFAULT_GENERATIONS: usize = 25;
/// Evenly spaced designs a one-variable search scans before Brent's method refines the best.
pub const DEFAULT_SCAN_POINTS: usize = 17;
/// Iterations of Nelder–Mead (one objective, several variables) when not given.
pub const DEFAULT_ITERATIONS: usize = 150;
/// The most designs a search may evaluate (and so the most scan points or iterations).
pub const MAX_DESIGNS: usize = 100_000;
/// The largest NSGA-II population: its non-dominated sorting compares every pair of designs, so
/// its memory grows with the population's square (2000: a few tens of megabytes).
pub const MAX_POPULATION: usize = 2_000;

/// The keys of `design:`.
pub const DESIGN_KEYS: [&str; 12] = [
    "variables",
    "method",
    "objectives",
    "aggregate",
    "constraints",
    "seed",
    "population",
    "generations",
    "scan_points",
    "iterations",
    "uncertain",
    "robust",
];

/// A design variable: a numeric key of the configuration between two bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// The dotted key, as a column name (`vehicle.battery.position_m`).
    pub key: String,
    /// The key's path in the document.
    pub path: Vec<String>,
    /// Its least value.
    pub min: f64,
    /// Its greatest value.
    pub max: f64,
    /// Whether it takes whole numbers (a road's seed, as a sensitivity factor), set in a case as
    /// such; a design search's variables vary continuously.
    pub whole: bool,
}

impl Variable {
    /// The value at `unit` ∈ [0, 1] of the way from `min` to `max` (clamped).
    pub fn at(&self, unit: f64) -> f64 {
        let u = unit.clamp(0.0, 1.0);
        self.min + u * (self.max - self.min)
    }
}

/// How a design's objectives are drawn from the cases of its duty cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Aggregate {
    /// The mean, weighted by `weights` (`Σ w·v / Σ w`; alike where a key has none).
    Mean,
    /// The worst case.
    Max,
}

impl Aggregate {
    /// Its name in a configuration.
    pub fn as_str(self) -> &'static str {
        match self {
            Aggregate::Mean => "mean",
            Aggregate::Max => "max",
        }
    }
}

/// Which side of its limit a constraint keeps a column.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// At most this, in every case of the duty cycle.
    Max(f64),
    /// At least this, in every case of the duty cycle.
    Min(f64),
}

/// A constraint on a `results.csv` column.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    /// The column.
    pub column: String,
    /// Its limit.
    pub bound: Bound,
}

impl Constraint {
    /// By how much `worst` (the column's worst case over the duty cycle: its greatest value under
    /// a `max`, its least under a `min`) breaks the limit; ≤ 0 where it holds.
    pub fn violation(&self, worst: f64) -> f64 {
        match self.bound {
            Bound::Max(limit) => worst - limit,
            Bound::Min(limit) => limit - worst,
        }
    }
}

/// The settings of a design study.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignSettings {
    /// The variables, in the order written.
    pub variables: Vec<Variable>,
    /// The `results.csv` columns minimised.
    pub objectives: Vec<String>,
    /// How the objectives are drawn from the duty cycle.
    pub aggregate: Aggregate,
    /// The constraints, in the order written.
    pub constraints: Vec<Constraint>,
    /// The seed of NSGA-II's random numbers.
    pub seed: u64,
    /// NSGA-II's population.
    pub population: usize,
    /// NSGA-II's generations.
    pub generations: usize,
    /// Designs a one-variable search scans before refining.
    pub scan_points: usize,
    /// Nelder–Mead's iterations.
    pub iterations: usize,
    /// The search asked for (`design.method`); `None` chooses by the numbers of objectives and
    /// variables.
    pub method: Option<SearchMethod>,
    /// A robust design's uncertainty (`design.uncertain`, `design.robust`): each design's
    /// objectives are then a statistic over the uncertain samples it rides.
    pub robust: Option<crate::robust::Robust>,
}

impl DesignSettings {
    /// Reads and checks `design:` of `study`.
    pub fn of(study: &Study) -> Result<DesignSettings, ConfigError> {
        let at = |e: ConfigError| e.in_source(&study.source_name);
        let Some(node) = study.design() else {
            return Err(at(ConfigError::new(
                "design",
                None,
                "`halfcar optimize` needs a `design:` group: `variables` with their `min` and `max`, and the `objectives` to minimise",
            )));
        };
        parse(study, node).map_err(at)
    }

    /// The columns each design reports: its objectives, then its constrained columns.
    pub fn value_columns(&self) -> Vec<String> {
        let mut columns = self.objectives.clone();
        columns.extend(self.constraints.iter().map(|c| c.column.clone()));
        columns
    }
}

fn parse(study: &Study, node: &Node) -> Result<DesignSettings, ConfigError> {
    only_keys(node, "design", &DESIGN_KEYS, "variables, objectives, …")?;
    let variables = variables(study, node.get("variables"), node)?;
    let objectives = objectives(node.get("objectives"), node, study)?;
    let aggregate = choice(
        node,
        "design",
        "aggregate",
        "aggregate",
        &[("mean", Aggregate::Mean), ("max", Aggregate::Max)],
        Aggregate::Mean,
    )?;
    let constraints = constraints(node.get("constraints"), study)?;
    let seed = whole(node, "design", "seed", 1, (0, u32::MAX as usize))? as u64;
    let population = whole(
        node,
        "design",
        "population",
        DEFAULT_POPULATION,
        (4, MAX_POPULATION),
    )?;
    if population % 2 == 1 {
        return Err(ConfigError::new(
            "design.population",
            node.get("population").and_then(|n| n.location),
            format!(
                "NSGA-II pairs its parents: give an even population ({} or {})",
                population - 1,
                population + 1
            ),
        ));
    }
    let generations = whole(
        node,
        "design",
        "generations",
        DEFAULT_GENERATIONS,
        (1, MAX_DESIGNS),
    )?;
    let scan_points = whole(
        node,
        "design",
        "scan_points",
        DEFAULT_SCAN_POINTS,
        (3, MAX_DESIGNS),
    )?;
    let iterations = whole(
        node,
        "design",
        "iterations",
        DEFAULT_ITERATIONS,
        (1, MAX_DESIGNS),
    )?;
    let method = match node.get("method") {
        None => None,
        Some(n) => {
            let name = match &n.value {
                Value::Str(s) => s.as_str(),
                _ => "",
            };
            // `auto` chooses by the numbers of objectives and variables, as no `method` does.
            let chosen = SearchMethod::ALL.into_iter().find(|m| m.as_str() == name);
            let fits =
                name == "auto" || chosen.is_some_and(|m| m.fits(objectives.len(), variables.len()));
            if !fits {
                return Err(ConfigError::new(
                    "design.method",
                    n.location,
                    format!(
                        "the method is `auto`, `nsga2` (any design), `nelder-mead` (one objective) or `brent` (one objective, one variable), not {}",
                        describe(n)
                    ),
                ));
            }
            chosen
        }
    };
    if population.saturating_mul(generations + 1) > MAX_DESIGNS {
        return Err(ConfigError::new(
            "design.generations",
            node.get("generations").and_then(|n| n.location),
            format!(
                "{population} designs × {} generations would evaluate more than {MAX_DESIGNS} designs; give fewer",
                generations + 1
            ),
        ));
    }
    let paths: Vec<&[String]> = variables.iter().map(|v| v.path.as_slice()).collect();
    let robust = crate::robust::parse(study, node, &paths, seed)?;
    if let Some(r) = &robust {
        if population.saturating_mul(r.samples) > MAX_DESIGNS {
            return Err(ConfigError::new(
                "design.robust.samples",
                node.get("robust").and_then(|n| n.location),
                format!(
                    "{population} designs × {} uncertain samples ride more than {MAX_DESIGNS} designs per step; give fewer",
                    r.samples
                ),
            ));
        }
        let damage = objectives
            .iter()
            .chain(constraints.iter().map(|c| &c.column))
            .find(|c| DESIGN_DAMAGE_COLUMNS.contains(&c.as_str()));
        if let Some(column) = damage {
            return Err(ConfigError::new(
                "design.robust",
                node.get("robust").and_then(|n| n.location),
                format!("`{column}` is the whole duty cycle's damage, which a robust design's statistic over uncertain samples does not take; drop `design.uncertain` or minimise a ride column"),
            ));
        }
    }
    Ok(DesignSettings {
        robust,
        variables,
        objectives,
        aggregate,
        constraints,
        seed,
        population,
        generations,
        scan_points,
        iterations,
        method,
    })
}

/// A design search (`design.method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SearchMethod {
    /// Brent's method: one objective of one variable.
    Brent,
    /// Nelder–Mead (argmin): one objective of any variables.
    NelderMead,
    /// NSGA-II (moors): any objectives, a Pareto front.
    Nsga2,
}

impl SearchMethod {
    /// Every search, as `design.method` names them.
    pub const ALL: [SearchMethod; 3] = [
        SearchMethod::Brent,
        SearchMethod::NelderMead,
        SearchMethod::Nsga2,
    ];

    /// Its name in a configuration and in the outputs.
    pub fn as_str(self) -> &'static str {
        match self {
            SearchMethod::Brent => "brent",
            SearchMethod::NelderMead => "nelder-mead",
            SearchMethod::Nsga2 => "nsga2",
        }
    }

    /// Whether it can search `objectives` objectives of `variables` variables.
    pub fn fits(self, objectives: usize, variables: usize) -> bool {
        match self {
            SearchMethod::Brent => objectives == 1 && variables == 1,
            SearchMethod::NelderMead => objectives == 1,
            SearchMethod::Nsga2 => true,
        }
    }
}

fn variables(
    study: &Study,
    node: Option<&Node>,
    design: &Node,
) -> Result<Vec<Variable>, ConfigError> {
    let shape = "give each variable its bounds, `variables: {vehicle.battery.position_m: {min: -0.4, max: 3.1}}`";
    let Some(node) = node else {
        return Err(ConfigError::new(
            "design.variables",
            design.location,
            format!("a design needs variables: {shape}"),
        ));
    };
    let Value::Map(entries) = &node.value else {
        return Err(ConfigError::new(
            "design.variables",
            node.location,
            format!("{shape}; not {}", node.kind()),
        ));
    };
    if entries.is_empty() {
        return Err(ConfigError::new(
            "design.variables",
            node.location,
            format!("no variables: {shape}"),
        ));
    }
    let mut out = Vec::new();
    for (key, bounds) in entries {
        let name = format!("design.variables.{}", key.name);
        if study.axis(&key.name).is_some()
            || (key.name == "road" && study.axis("road.name").is_some())
        {
            return Err(ConfigError::new(
                name,
                key.location,
                format!("`{}` is swept; a variable is chosen by the search, so give it one value (or none) outside `design`", key.name),
            ));
        }
        let bound = |which: &str| -> Result<f64, ConfigError> {
            let Some(n) = bounds.get(which) else {
                return Err(ConfigError::new(
                    name.clone(),
                    bounds.location,
                    format!("`{}` needs a `{which}`: {shape}", key.name),
                ));
            };
            number(n).ok_or_else(|| {
                ConfigError::new(
                    format!("{name}.{which}"),
                    n.location,
                    format!("a bound is a number, not {}", n.kind()),
                )
            })
        };
        if let Value::Map(inner) = &bounds.value {
            if let Some((k, _)) = inner
                .iter()
                .find(|(k, _)| k.name != "min" && k.name != "max")
            {
                return Err(ConfigError::new(
                    format!("{name}.{}", k.name),
                    k.location,
                    "a variable has exactly `min` and `max`",
                ));
            }
        }
        let (min, max) = (bound("min")?, bound("max")?);
        if min >= max {
            return Err(ConfigError::new(
                format!("{name}.max"),
                bounds.get("max").and_then(|n| n.location),
                format!("`max` ({max}) must be greater than `min` ({min})"),
            ));
        }
        let path: Vec<String> = key.name.split('.').map(str::to_owned).collect();
        // Both ends must make valid cases: an unknown key, a key that is not a number or a bound
        // beyond what the model accepts is said here, keyed by the variable.
        for (which, value) in [("min", min), ("max", max)] {
            study.case_with(0, &[(&path, value)]).map_err(|e| {
                let at = bounds.get(which).and_then(|n| n.location).or(key.location);
                if e.message.contains("expected a whole number") {
                    // A search moves its variables continuously; a count is swept instead.
                    return ConfigError::new(
                        name.clone(),
                        key.location,
                        format!(
                            "`{}` takes whole numbers, but a design variable varies continuously \
                             between its bounds; sweep it outside `design` instead",
                            key.name
                        ),
                    );
                }
                ConfigError::new(
                    format!("{name}.{which}"),
                    at,
                    format!("at {which} = {value}: {} (`{}`)", e.message, e.path),
                )
            })?;
        }
        out.push(Variable {
            key: key.name.clone(),
            path,
            min,
            max,
            whole: false,
        });
    }
    Ok(out)
}

fn objectives(
    node: Option<&Node>,
    design: &Node,
    study: &Study,
) -> Result<Vec<String>, ConfigError> {
    let Some(node) = node else {
        return Err(ConfigError::new(
            "design.objectives",
            design.location,
            "a design needs `objectives`: the results.csv columns to minimise, `objectives: [seat_acc_rms_m_s2]`",
        ));
    };
    result_columns(study, node, "design.objectives", "objective", "minimise")
}

fn constraints(node: Option<&Node>, study: &Study) -> Result<Vec<Constraint>, ConfigError> {
    let Some(node) = node else {
        return Ok(Vec::new());
    };
    let shape = "constraints are a mapping of results.csv columns to a limit, `constraints: {front_suspension_travel_max_m: {max: 0.08}}`";
    let Value::Map(entries) = &node.value else {
        return Err(ConfigError::new(
            "design.constraints",
            node.location,
            format!("{shape}; not {}", node.kind()),
        ));
    };
    let mut out = Vec::new();
    for (key, limit) in entries {
        let name = format!("design.constraints.{}", key.name);
        if let Some(message) = refusal(study, &key.name, "constrain") {
            return Err(ConfigError::new(name, key.location, message));
        }
        let Value::Map(sides) = &limit.value else {
            return Err(ConfigError::new(
                name,
                limit.location,
                format!("{shape}; not {}", limit.kind()),
            ));
        };
        if sides.len() != 1 {
            return Err(ConfigError::new(
                name,
                limit.location,
                "give exactly one of `max` or `min`",
            ));
        }
        let (side, value) = &sides[0];
        let Some(x) = number(value) else {
            return Err(ConfigError::new(
                format!("{name}.{}", side.name),
                value.location,
                format!("a limit is a number, not {}", value.kind()),
            ));
        };
        let bound = match side.name.as_str() {
            "max" => Bound::Max(x),
            "min" => Bound::Min(x),
            other => {
                return Err(ConfigError::new(
                    format!("{name}.{other}"),
                    side.location,
                    "a constraint is `max: <limit>` or `min: <limit>`",
                ))
            }
        };
        out.push(Constraint {
            column: key.name.clone(),
            bound,
        });
    }
    Ok(out)
}
