//! The one place that reads YAML text.

use crate::config::error::ConfigError;
use crate::config::node::{Location, Node, Value};

/// Parses `text` into a positioned tree. Syntax errors, duplicate keys and non-finite numbers
/// (`.nan`, `.inf`) are errors with their line and column. An empty document is an empty mapping.
pub fn parse(text: &str) -> Result<Node, ConfigError> {
    // Non-finite numbers pass through to be rejected with their key path (config.rs).
    let options = serde_saphyr::options! {
        non_finite_float_policy: serde_saphyr::NonFiniteFloatPolicy::PassThrough,
    };
    let node: Node = serde_saphyr::from_str_with_options(text, options).map_err(|e| {
        let location = e.location().filter(|l| l.line() > 0).map(|l| Location {
            line: l.line(),
            column: l.column(),
        });
        let message = e.without_snippet().to_string();
        // The library prefixes "line L column C: "; the position is reported separately.
        let message = match message.split_once(": ") {
            Some((head, rest)) if head.starts_with("line ") && head.contains(" column ") => {
                rest.to_owned()
            }
            _ => message,
        };
        let message = match message.rfind(" at line ") {
            Some(cut) if message[cut..].contains(", column ") => message[..cut].to_owned(),
            _ => message,
        };
        // A duplicate is the user's slip, not a library setting to change.
        let (path, message) = match message.strip_prefix("duplicate mapping key: ") {
            Some(rest) => {
                let key = rest.split(',').next().unwrap_or(rest).trim().to_owned();
                let message =
                    "this key is given twice in the same mapping; give each key once".to_owned();
                (key, message)
            }
            None => (String::new(), message),
        };
        ConfigError::new(path, location, message)
    })?;
    Ok(match node.value {
        Value::Null => Node {
            value: Value::Map(Vec::new()),
            location: node.location,
        },
        _ => node,
    })
}
