//! Reading the values of a study's own groups (`design:`, `sensitivity:`): what a value is, in
//! the user's words, and whole numbers within their range.

use halfcar_study::config::node::{Node, Value};
use halfcar_study::config::suggest::nearest;
use halfcar_study::objective::refusal;
use halfcar_study::table::battery_fds::damage_column_refusal;
use halfcar_study::{ConfigError, Study};

/// A value as an error names it: text quoted, anything else by its kind.
pub fn describe(node: &Node) -> String {
    match &node.value {
        Value::Str(s) => format!("`{s}`"),
        _ => node.kind().to_string(),
    }
}

/// A number, whole or not.
pub fn number(node: &Node) -> Option<f64> {
    match node.value {
        Value::Int(i) => Some(i as f64),
        Value::Float(f) => Some(f),
        _ => None,
    }
}

/// The whole number `<group>.<key>` of `node`, `default` when absent, within `least ..= most`.
pub fn whole(
    node: &Node,
    group: &str,
    key: &str,
    default: usize,
    (least, most): (usize, usize),
) -> Result<usize, ConfigError> {
    let Some(value) = node.get(key) else {
        return Ok(default);
    };
    match value.value {
        Value::Int(i) if i >= least as i64 && i as u64 <= most as u64 => Ok(i as usize),
        _ => Err(ConfigError::new(
            format!("{group}.{key}"),
            value.location,
            format!(
                "`{key}` is a whole number from {least} to {most}, not {}",
                label_or_kind(value)
            ),
        )),
    }
}

/// A number as written, anything else by its kind.
pub fn label_or_kind(node: &Node) -> String {
    match node.value {
        Value::Int(_) | Value::Float(_) => node.label(),
        _ => node.kind().to_string(),
    }
}

/// Checks that the group `group` (`design`, `design.robust`, …) is a mapping of `keys` only;
/// `what` names them for an error (`variables, objectives, …`).
pub fn only_keys(node: &Node, group: &str, keys: &[&str], what: &str) -> Result<(), ConfigError> {
    let Value::Map(entries) = &node.value else {
        return Err(ConfigError::new(
            group,
            node.location,
            format!("{group} is a mapping ({what}), not {}", node.kind()),
        ));
    };
    match entries
        .iter()
        .find(|(k, _)| !keys.contains(&k.name.as_str()))
    {
        None => Ok(()),
        Some((key, _)) => {
            let hint = nearest(&key.name, keys.iter().copied())
                .map_or_else(String::new, |k| format!(" (did you mean `{k}`?)"));
            Err(ConfigError::new(
                format!("{group}.{}", key.name),
                key.location,
                format!(
                    "unknown key `{}`{hint}; valid keys here: {}",
                    key.name,
                    keys.join(", ")
                ),
            ))
        }
    }
}

/// `names` as a sentence lists them: "`a` or `b`", "`a`, `b` or `c`".
fn alternatives(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    match quoted.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// The value of `<group>.<key>` of `node` among `options` (its names in a configuration),
/// `default` when absent; `noun` names it in an error ("the aggregate is `mean` or `max`, …").
pub fn choice<T: Copy>(
    node: &Node,
    group: &str,
    key: &str,
    noun: &str,
    options: &[(&str, T)],
    default: T,
) -> Result<T, ConfigError> {
    let Some(value) = node.get(key) else {
        return Ok(default);
    };
    let name = match &value.value {
        Value::Str(s) => s.as_str(),
        _ => "",
    };
    options
        .iter()
        .find(|(n, _)| *n == name)
        .map(|&(_, t)| t)
        .ok_or_else(|| {
            let names: Vec<&str> = options.iter().map(|(n, _)| *n).collect();
            ConfigError::new(
                format!("{group}.{key}"),
                value.location,
                format!(
                    "the {noun} is {}, not {}",
                    alternatives(&names),
                    describe(value)
                ),
            )
        })
}

/// The list of `results.csv` columns at `key` (`design.objectives`, `sensitivity.outputs`): one
/// name or several, each a column the study gives, none twice; `noun` names one (`objective`),
/// `verb` what is done with it (`minimise`).
pub fn result_columns(
    study: &Study,
    node: &Node,
    key: &str,
    noun: &str,
    verb: &str,
) -> Result<Vec<String>, ConfigError> {
    let items: Vec<&Node> = match &node.value {
        Value::Seq(items) => items.iter().collect(),
        Value::Str(_) => vec![node],
        _ => {
            return Err(ConfigError::new(
                key,
                node.location,
                format!(
                    "{noun}s are a list of results.csv columns, not {}",
                    node.kind()
                ),
            ))
        }
    };
    if items.is_empty() {
        return Err(ConfigError::new(
            key,
            node.location,
            format!("name at least one {noun}"),
        ));
    }
    let mut out: Vec<String> = Vec::new();
    for item in items {
        let Value::Str(column) = &item.value else {
            return Err(ConfigError::new(
                key,
                item.location,
                format!("an {noun} is a column name, not {}", item.kind()),
            ));
        };
        let refused =
            damage_column_refusal(study, column).unwrap_or_else(|| refusal(study, column, verb));
        if let Some(message) = refused {
            return Err(ConfigError::new(key, item.location, message));
        }
        if out.contains(column) {
            return Err(ConfigError::new(
                key,
                item.location,
                format!("`{column}` is named twice"),
            ));
        }
        out.push(column.clone());
    }
    Ok(out)
}
