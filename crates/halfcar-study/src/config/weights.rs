//! `weights: { <swept key>: [w1, w2, …] }`: how much each value of a swept key counts in
//! `position_mean.csv` — a duty cycle's mix of roads or speeds. A key without weights counts each
//! of its values alike; a weighted key is averaged over like the speed.

use crate::config::error::ConfigError;
use crate::config::expand::Axis;
use crate::config::node::{Node, Value};
use crate::keys::POSITION_KEY;

/// The weights of a study, by axis: `None` for an axis without.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Weights {
    by_axis: Vec<Option<Vec<f64>>>,
}

impl Weights {
    /// The weights of axis `a`'s values, if it has some: as given, scaled by one power of two so
    /// that the largest lies in [1, 2). The scaling is exact, so every weighted mean `Σ w·v / Σ w`
    /// is bit for bit that of the weights as given — without their overflow (`[1e308, 1e308]`
    /// sums to infinity) or underflow.
    pub fn of(&self, a: usize) -> Option<&[f64]> {
        self.by_axis.get(a)?.as_deref()
    }

    /// Whether any axis has weights.
    pub fn any(&self) -> bool {
        self.by_axis.iter().any(Option::is_some)
    }
}

/// Reads `weights:` (absent: none) against the study's `axes`: each key a swept key other than the
/// battery position (`road` names a road list), one finite weight ≥ 0 per value, not all zero.
pub(crate) fn parse(node: Option<&Node>, axes: &[Axis]) -> Result<Weights, ConfigError> {
    let mut weights = Weights {
        by_axis: vec![None; axes.len()],
    };
    let Some(node) = node else {
        return Ok(weights);
    };
    let Value::Map(entries) = &node.value else {
        return Err(ConfigError::new(
            "weights",
            node.location,
            format!(
                "weights are a mapping of swept keys to lists, `weights: {{speed_kmh: [1, 2]}}`, not {}",
                node.kind()
            ),
        ));
    };
    let swept: Vec<&str> = axes
        .iter()
        .flat_map(Axis::members)
        .map(|a| a.key.as_str())
        .filter(|k| *k != POSITION_KEY)
        .collect();
    for (key, value) in entries {
        let name = format!("weights.{}", key.name);
        // A road list is swept by its roads' names.
        let wanted = if key.name == "road" {
            "road.name"
        } else {
            key.name.as_str()
        };
        let Some(a) = axes.iter().position(|axis| axis.sets(wanted)) else {
            return Err(ConfigError::new(
                name,
                key.location,
                format!(
                    "`{}` is not a swept key; weights belong to one of {}",
                    key.name,
                    if swept.is_empty() {
                        "the swept keys (there are none)".to_string()
                    } else {
                        swept.join(", ")
                    }
                ),
            ));
        };
        if wanted == POSITION_KEY {
            return Err(ConfigError::new(
                name,
                key.location,
                "the battery position is what the study chooses, not part of the duty cycle: give weights to the roads, speeds or other keys averaged over",
            ));
        }
        if weights.by_axis[a].is_some() {
            return Err(ConfigError::new(
                name,
                key.location,
                format!(
                    "`{}` runs together with {} (`zip`), which already has weights: weight the zipped keys once",
                    key.name,
                    axes[a].members().map(|m| format!("`{}`", m.key)).filter(|k| *k != format!("`{wanted}`")).collect::<Vec<_>>().join(", ")
                ),
            ));
        }
        let count = axes[a].values.len();
        let Value::Seq(items) = &value.value else {
            return Err(ConfigError::new(
                name,
                value.location,
                format!(
                    "give a list of {count} weights, one per value of `{}`, not {}",
                    key.name,
                    value.kind()
                ),
            ));
        };
        if items.len() != count {
            return Err(ConfigError::new(
                name,
                value.location,
                format!(
                    "{} weights for the {count} values of `{}`: give one per value, in their order",
                    items.len(),
                    key.name
                ),
            ));
        }
        let mut list = Vec::with_capacity(count);
        for item in items {
            let w = match item.value {
                Value::Int(i) => i as f64,
                Value::Float(f) => f,
                _ => f64::NAN,
            };
            if !(w.is_finite() && w >= 0.0) {
                let given = match item.value {
                    Value::Int(_) | Value::Float(_) => w.to_string(),
                    _ => item.kind().to_string(),
                };
                return Err(ConfigError::new(
                    name,
                    item.location,
                    format!("a weight is a number of 0 or more, not {given}"),
                ));
            }
            list.push(w);
        }
        let largest = list.iter().copied().fold(0.0, f64::max);
        if largest <= 0.0 {
            return Err(ConfigError::new(
                name,
                value.location,
                "the weights are all zero: at least one value must count",
            ));
        }
        if list.iter().all(|&w| w == largest) {
            // Equal weights weigh nothing: the plain mean, to the last digit.
            list.fill(1.0);
        } else {
            // Scaled by the exponent of the largest weight (subnormal ones count from where
            // they stand): exact, so that every weighted mean is what the weights as given make.
            let exponent = largest.log2().floor() as i32;
            for w in &mut list {
                *w = times_power_of_two(*w, -exponent);
            }
        }
        weights.by_axis[a] = Some(list);
    }
    Ok(weights)
}

/// `x · 2^k`, exact wherever the result is a normal number (`2^k` itself may not be one: a
/// subnormal weight is scaled up by more than 2^1023).
fn times_power_of_two(mut x: f64, mut k: i32) -> f64 {
    while k != 0 {
        let step = k.clamp(-1000, 1000);
        x *= 2f64.powi(step);
        k -= step;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::times_power_of_two;

    #[test]
    fn scaling_by_a_power_of_two_is_exact_and_reaches_past_the_largest_double() {
        assert_eq!(times_power_of_two(0.4, 2), 1.6);
        assert_eq!(times_power_of_two(1e308, -1023), 1e308 / 2f64.powi(1023));
        let tiny = 5e-324;
        assert_eq!(times_power_of_two(tiny, 1074), 1.0);
        assert_eq!(times_power_of_two(3.0, 0), 3.0);
    }
}
