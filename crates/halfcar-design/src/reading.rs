//! Reading the values of a study's own groups (`design:`, `sensitivity:`): what a value is, in
//! the user's words, and whole numbers within their range.

use halfcar_study::config::node::{Node, Value};
use halfcar_study::ConfigError;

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
