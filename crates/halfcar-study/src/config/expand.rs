//! Sweeps: which leaves of a configuration are lists or ranges, and the cases they expand to.
//!
//! Any scalar leaf may be a list `[a, b, c]` or, if numeric, an inclusive range
//! `{ from: a, to: b, step: s }`; `road` may be a list of road objects, each with a `name`. The run is
//! the Cartesian product of all of them, keys in file order, the last key varying fastest — except
//! that keys named together in `zip:` form one axis.

use crate::config::error::ConfigError;
use crate::config::node::{Key, Node, Value};

/// The most cases one configuration may expand to.
pub const MAX_CASES: usize = 1_000_000;

/// One swept key.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Its column name: the dotted key path (`vehicle.battery.position_m`, `road.name`).
    pub key: String,
    /// Where its values go in the document.
    pub path: Vec<String>,
    /// The values, as nodes to put there.
    pub values: Vec<Node>,
    /// The values as they read in a results table.
    pub labels: Vec<String>,
    /// The keys swept together with this one (`zip:`), each with as many values, in the zip's
    /// order; their columns follow this axis' own.
    pub linked: Vec<Axis>,
}

impl Axis {
    /// This axis' own key and those zipped with it: one column each.
    pub fn members(&self) -> impl Iterator<Item = &Axis> {
        std::iter::once(self).chain(&self.linked)
    }

    /// Whether this axis sets the key `key` (its own or one zipped with it).
    pub fn sets(&self, key: &str) -> bool {
        self.members().any(|m| m.key == key)
    }
}

/// Finds every swept key of `root` (a mapping), in file order, skipping the keys in `skip`.
pub fn find_axes(root: &Node, skip: &[&str]) -> Result<Vec<Axis>, ConfigError> {
    let mut axes = Vec::new();
    let mut path = Vec::new();
    if let Value::Map(entries) = &root.value {
        for (key, child) in entries {
            if !skip.contains(&key.name.as_str()) {
                walk(key, child, &mut path, &mut axes)?;
            }
        }
    }
    Ok(axes)
}

/// Refuses a sweep of more than [`MAX_CASES`] cases, naming each axis' length; `root` locates it.
pub fn limit_cases(root: &Node, axes: &[Axis]) -> Result<(), ConfigError> {
    // As a real number: the product of many long axes is far beyond any whole number type.
    let total: f64 = axes.iter().map(|a| a.values.len() as f64).product();
    if total > MAX_CASES as f64 {
        let total = if total < 1e15 {
            format!("{total:.0}")
        } else {
            format!("{total:.3e}")
        };
        let sizes: Vec<String> = axes
            .iter()
            .map(|a| format!("{} ({})", a.key, a.values.len()))
            .collect();
        return Err(ConfigError::new(
            "",
            root.location,
            format!(
                "the sweep would run {total} cases, more than the limit of {MAX_CASES}; it sweeps {}. \
                 Split it into several configurations",
                sizes.join(" × ")
            ),
        ));
    }
    Ok(())
}

fn walk(
    key: &Key,
    node: &Node,
    path: &mut Vec<String>,
    axes: &mut Vec<Axis>,
) -> Result<(), ConfigError> {
    path.push(key.name.clone());
    let dotted = path.join(".");
    match &node.value {
        Value::Seq(items) => {
            if items.is_empty() {
                return Err(ConfigError::new(
                    dotted,
                    node.location,
                    "an empty list sweeps nothing: give at least one value",
                ));
            }
            if path.len() == 1 && path[0] == "road" {
                axes.push(road_axis(items)?);
            } else {
                for item in items {
                    if matches!(item.value, Value::Seq(_) | Value::Map(_) | Value::Null) {
                        return Err(ConfigError::new(
                            dotted,
                            item.location.or(node.location),
                            format!(
                                "a swept list holds single values (numbers, names or true/false), not {}",
                                item.kind()
                            ),
                        ));
                    }
                }
                axes.push(Axis {
                    key: dotted,
                    path: path.clone(),
                    labels: items.iter().map(Node::label).collect(),
                    values: items.clone(),
                    linked: Vec::new(),
                });
            }
        }
        Value::Map(entries) if is_range(entries) => {
            let values = range_values(&dotted, node, entries)?;
            axes.push(Axis {
                key: dotted,
                path: path.clone(),
                labels: values.iter().map(Node::label).collect(),
                values,
                linked: Vec::new(),
            });
        }
        Value::Map(entries) => {
            for (k, child) in entries {
                walk(k, child, path, axes)?;
            }
        }
        _ => {}
    }
    path.pop();
    limit_values(node, axes)
}

/// The most values all swept keys may hold together before their product is taken: each key may
/// have up to [`MAX_CASES`], zipped keys run together, and this bounds what the loader holds
/// (about a hundred bytes a value) before [`limit_cases`] counts the cases.
pub const MAX_SWEPT_VALUES: usize = 2 * MAX_CASES;

/// Refuses, as soon as they are read, swept keys holding more than [`MAX_SWEPT_VALUES`] values in
/// all.
fn limit_values(node: &Node, axes: &[Axis]) -> Result<(), ConfigError> {
    let held: usize = axes.iter().map(|a| a.values.len()).sum();
    if held <= MAX_SWEPT_VALUES {
        return Ok(());
    }
    let last = axes.last().map_or("", |a| a.key.as_str());
    Err(ConfigError::new(
        last,
        node.location,
        format!(
            "the swept keys hold {held} values together, more than the {MAX_SWEPT_VALUES} a configuration may sweep; even zipped they would run more cases than the limit of {MAX_CASES}. Split it into several configurations"
        ),
    ))
}

fn road_axis(items: &[Node]) -> Result<Axis, ConfigError> {
    let mut labels: Vec<String> = Vec::new();
    for (i, item) in items.iter().enumerate() {
        let path = format!("road[{i}]");
        if !matches!(item.value, Value::Map(_)) {
            return Err(ConfigError::new(
                path,
                item.location,
                format!(
                    "a list of roads holds road mappings (with `name` and `kind`), not {}",
                    item.kind()
                ),
            ));
        }
        let name = match item.get("name") {
            Some(Node {
                value: Value::Str(s),
                ..
            }) => s.clone(),
            _ => {
                return Err(ConfigError::new(
                    path,
                    item.location,
                    "each road in a list needs a `name` (text) to label its rows",
                ))
            }
        };
        if labels.contains(&name) {
            return Err(ConfigError::new(
                format!("{path}.name"),
                item.get("name").and_then(|n| n.location),
                format!("the road name `{name}` is used twice; give each road its own name"),
            ));
        }
        if let Value::Map(entries) = &item.value {
            for (k, v) in entries {
                if matches!(v.value, Value::Seq(_))
                    || matches!(&v.value, Value::Map(e) if is_range(e))
                {
                    return Err(ConfigError::new(
                        format!("{path}.{}", k.name),
                        v.location,
                        "values inside a list of roads cannot be swept; list each variant as a road of its own",
                    ));
                }
            }
        }
        labels.push(name);
    }
    Ok(Axis {
        key: "road.name".into(),
        path: vec!["road".into()],
        values: items.to_vec(),
        labels,
        linked: Vec::new(),
    })
}

const RANGE_KEYS: [&str; 3] = ["from", "to", "step"];

fn is_range(entries: &[(Key, Node)]) -> bool {
    entries
        .iter()
        .any(|(k, _)| RANGE_KEYS.contains(&k.name.as_str()))
}

/// Digits after the decimal point in the shortest representation of `x`.
fn decimals(x: f64) -> i32 {
    let text = format!("{:e}", x);
    let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
    let fraction = mantissa.split_once('.').map_or(0, |(_, f)| f.len() as i32);
    (fraction - exponent.parse::<i32>().unwrap_or(0)).max(0)
}

fn range_values(
    dotted: &str,
    node: &Node,
    entries: &[(Key, Node)],
) -> Result<Vec<Node>, ConfigError> {
    for (k, _) in entries {
        if !RANGE_KEYS.contains(&k.name.as_str()) {
            return Err(ConfigError::new(
                format!("{dotted}.{}", k.name),
                k.location,
                "unexpected key in a range; a range has exactly `from`, `to` and `step`",
            ));
        }
    }
    let mut numbers = [0.0; 3];
    let mut all_int = true;
    for (slot, name) in RANGE_KEYS.iter().enumerate() {
        let Some(v) = node.get(name) else {
            return Err(ConfigError::new(
                dotted,
                node.location,
                format!("this range has no `{name}`; a range needs `from`, `to` and `step`"),
            ));
        };
        numbers[slot] = match v.value {
            Value::Int(i) => i as f64,
            Value::Float(f) => {
                all_int = false;
                f
            }
            _ => {
                return Err(ConfigError::new(
                    format!("{dotted}.{name}"),
                    v.location,
                    format!("a range's `{name}` must be a number, not {}", v.kind()),
                ))
            }
        };
    }
    let [from, to, step] = numbers;
    let step_location = node.get("step").and_then(|n| n.location);
    if step == 0.0 {
        return Err(ConfigError::new(
            format!("{dotted}.step"),
            step_location,
            "a range's step must not be 0",
        ));
    }
    if (to - from) * step < 0.0 {
        return Err(ConfigError::new(
            format!("{dotted}.step"),
            step_location,
            format!(
                "step {step} goes away from `to` = {to}: from {from} the step must be {}",
                if to > from { "positive" } else { "negative" }
            ),
        ));
    }
    // Count and place the values in integer units of the finest decimal given, so that
    // {from: -0.4, to: 3.1, step: 0.1} gives exactly 36 values ending at 3.1 — when those units
    // are exact in a double; otherwise (steps finer than 1e-15, values beyond 2^53 units) as
    // `from + i step`.
    let digits = decimals(from).max(decimals(to)).max(decimals(step));
    let scale = 10f64.powi(digits.min(15));
    let exact = digits <= 15
        && [from, to, step]
            .iter()
            .all(|x| (x * scale).abs() < 9_007_199_254_740_992.0);
    let (f, t, s, scale) = if exact {
        let units = |x: f64| (x * scale).round();
        (units(from), units(to), units(step), scale)
    } else {
        (from, to, step, 1.0)
    };
    // In floating point first: a step too fine for the span gives a count no integer can hold. Units
    // divide exactly; plain doubles get four ulps of slack, so that `to` itself is not lost to
    // rounding.
    let slack = if exact { 1.0 } else { 1.0 + 4.0 * f64::EPSILON };
    let steps = ((t - f) / s * slack).floor();
    if !steps.is_finite() || steps >= MAX_CASES as f64 {
        let count = if !steps.is_finite() {
            "countless".to_owned()
        } else if steps < 1e15 {
            format!("{:.0}", steps + 1.0)
        } else {
            format!("{:.3e}", steps + 1.0)
        };
        return Err(ConfigError::new(
            dotted,
            node.location,
            format!(
                "this range has {count} values, more than the limit of {MAX_CASES}; give a coarser `step`"
            ),
        ));
    }
    let count = steps as u64 + 1;
    let values: Vec<f64> = (0..count).map(|i| (f + i as f64 * s) / scale).collect();
    // Values a double cannot tell apart would run the same case twice.
    if values.windows(2).any(|w| w[0] == w[1]) {
        return Err(ConfigError::new(
            format!("{dotted}.step"),
            step_location,
            format!(
                "step {step:e} is too fine for values near {from}: consecutive values are the same number; give a coarser `step`"
            ),
        ));
    }
    Ok(values
        .into_iter()
        .map(|x| {
            let value = if all_int {
                Value::Int(x as i64)
            } else {
                Value::Float(x)
            };
            Node {
                value,
                location: node.location,
            }
        })
        .collect())
}

/// A copy of `root` with every axis replaced by its value at `index` (one index per axis).
pub fn substitute(root: &Node, axes: &[Axis], index: &[usize]) -> Node {
    let mut out = root.clone();
    for (axis, &i) in axes.iter().zip(index) {
        for member in axis.members() {
            if let Some(slot) = slot_mut(&mut out, &member.path) {
                *slot = member.values[i].clone();
            }
        }
    }
    out
}

/// Puts `value` at `path` in `root`, making the mappings on the way that the document leaves out
/// (a key at its default is not written).
pub fn set_leaf(root: &mut Node, path: &[String], value: Node) {
    let mut node = root;
    for segment in path {
        if !matches!(node.value, Value::Map(_)) {
            node.value = Value::Map(Vec::new());
        }
        let Value::Map(entries) = &mut node.value else {
            unreachable!("made a mapping just above")
        };
        let at = match entries.iter().position(|(k, _)| &k.name == segment) {
            Some(at) => at,
            None => {
                entries.push((
                    Key {
                        name: segment.clone(),
                        location: None,
                    },
                    Node {
                        value: Value::Null,
                        location: None,
                    },
                ));
                entries.len() - 1
            }
        };
        node = &mut entries[at].1;
    }
    *node = value;
}

fn slot_mut<'a>(node: &'a mut Node, path: &[String]) -> Option<&'a mut Node> {
    let mut node = node;
    for segment in path {
        let Value::Map(entries) = &mut node.value else {
            return None;
        };
        node = entries
            .iter_mut()
            .find(|(k, _)| &k.name == segment)
            .map(|(_, v)| v)?;
    }
    Some(node)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::yaml::parse;

    #[test]
    fn the_thesis_position_range_gives_exactly_36_values_ending_at_3_1() {
        let root =
            parse("vehicle: {battery: {position_m: {from: -0.4, to: 3.1, step: 0.1}}}").unwrap();
        let axes = find_axes(&root, &[]).unwrap();
        assert_eq!(axes.len(), 1);
        assert_eq!(axes[0].key, "vehicle.battery.position_m");
        assert_eq!(axes[0].values.len(), 36);
        assert_eq!(axes[0].labels[0], "-0.4");
        assert_eq!(axes[0].labels[4], "0");
        assert_eq!(axes[0].labels[35], "3.1");
        assert_eq!(axes[0].values[35].value, Value::Float(3.1));
        assert_eq!(axes[0].values[7].value, Value::Float(0.3));
    }

    #[test]
    fn a_descending_range_and_an_integer_range_are_exact() {
        let root =
            parse("a: {from: 3.1, to: 0.1, step: -0.2}\nb: {from: 30, to: 120, step: 10}").unwrap();
        let axes = find_axes(&root, &[]).unwrap();
        assert_eq!(axes[0].values.len(), 16);
        assert_eq!(axes[0].labels[15], "0.1");
        assert_eq!(axes[1].values.len(), 10);
        assert_eq!(axes[1].values[9].value, Value::Int(120));
    }

    #[test]
    fn a_range_with_step_zero_or_the_wrong_sign_is_rejected_at_its_step() {
        for text in [
            "x: {from: 0, to: 1, step: 0}",
            "x: {from: 0, to: 1, step: -0.1}",
        ] {
            let err = find_axes(&parse(text).unwrap(), &[]).unwrap_err();
            assert_eq!(err.path, "x.step");
            assert_eq!(err.location.unwrap().line, 1);
        }
    }

    #[test]
    fn axes_are_in_file_order() {
        let root = parse("speed_kmh: [30, 40]\nvehicle:\n  battery:\n    position_m: [0, 1, 2]\n")
            .unwrap();
        let keys: Vec<String> = find_axes(&root, &[])
            .unwrap()
            .into_iter()
            .map(|a| a.key)
            .collect();
        assert_eq!(keys, ["speed_kmh", "vehicle.battery.position_m"]);
    }
}
