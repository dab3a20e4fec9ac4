//! A factor of a sensitivity study or of a robust design's uncertainty: a numeric key of the
//! configuration and how it varies (`{min, max}`, `{distribution: normal, mean, sd}`,
//! `{distribution: lognormal, mu, sigma}`, a road's seed as `{realisations: n}`), read and checked
//! against the study: its extreme values must make valid cases.

use halfcar_study::config::node::{Key, Node, Value};
use halfcar_study::{ConfigError, Study};

use crate::reading::{describe, label_or_kind, number, whole};
use crate::sensitivity::law::{Law, LOWEST_UNIT};

/// The most factors: a Sobol' study draws two coordinates per factor from 256 dimensions.
pub const MAX_FACTORS: usize = 128;

/// How a group of factors is written, for the errors that say so.
pub const SHAPE: &str = "give each factor its bounds or its distribution, `{vehicle.chassis.mass_kg: {distribution: normal, mean: 725, sd: 25}, vehicle.battery.position_m: {min: 0.5, max: 2.5}}`";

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

/// The document path of factor `key`: an ISO 8608 road's seed is `road.seed` in a configuration
/// (the key reference lists it as `road.iso8608.seed`, by its road kind); both name it.
fn factor_path(key: &str) -> Vec<String> {
    let key = if key == "road.iso8608.seed" {
        "road.seed"
    } else {
        key
    };
    key.split('.').map(str::to_owned).collect()
}

/// The factors of the mapping `node` (written at the dotted `prefix`: `sensitivity.factors`,
/// `design.uncertain`); `bounds_only` refuses distributions (a Morris grid needs bounds).
pub fn read_factors(
    study: &Study,
    node: &Node,
    prefix: &str,
    bounds_only: bool,
) -> Result<Vec<Factor>, ConfigError> {
    let shape = SHAPE;
    let Value::Map(entries) = &node.value else {
        return Err(ConfigError::new(
            prefix,
            node.location,
            format!("{shape}; not {}", node.kind()),
        ));
    };
    if entries.is_empty() || entries.len() > MAX_FACTORS {
        return Err(ConfigError::new(
            prefix,
            node.location,
            format!(
                "give 1 to {MAX_FACTORS} factors, not {}: {shape}",
                entries.len()
            ),
        ));
    }
    let mut out: Vec<Factor> = Vec::new();
    for (key, spec) in entries {
        let name = format!("{prefix}.{}", key.name);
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
                format!("`{}` is swept; a factor is chosen by the sampling, so give it one value (or none) outside `{}`", key.name, prefix.split('.').next().unwrap_or(prefix)),
            ));
        }
        let law = law(key, spec, &name, shape)?;
        if bounds_only && !matches!(law, Law::Uniform { .. } | Law::Realisations(_)) {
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
