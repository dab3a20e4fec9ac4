//! The one place that reads YAML text.

use crate::config::error::ConfigError;
use crate::config::node::{Location, Node, Value};

/// Parses `text` into a positioned tree. Syntax errors, duplicate keys and non-finite numbers
/// (`.nan`, `.inf`) are errors with their line and column. An empty document is an empty mapping.
pub fn parse(text: &str) -> Result<Node, ConfigError> {
    // Non-finite numbers pass through to be rejected with their key path (config.rs).
    let options = serde_saphyr::options! {
        non_finite_float_policy: serde_saphyr::NonFiniteFloatPolicy::PassThrough,
        // YAML 1.2 core: `true`/`false` only (`no`, `off`, `yes`, `on` stay text).
        strict_booleans: true,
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
            None => (String::new(), in_words(&message)),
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

/// The YAML reader's complaints that speak of its own types and calls, in a user's words.
fn in_words(message: &str) -> String {
    if message.contains("multiple YAML documents") {
        return "a configuration is one YAML document, but another follows a `---` line; put every key in one document".to_owned();
    }
    if message.starts_with("budget breached") {
        return "this configuration expands to more YAML nodes, aliases or nesting than any configuration needs; is an alias (`*name`) repeated by mistake?".to_owned();
    }
    if message.contains("recursion limit") {
        return format!(
            "the configuration nests mappings and lists too deep for any configuration (halfcar's deepest key is six levels down, the bound {})",
            crate::config::depth::MAX_DEPTH
        );
    }
    if message.contains("recursive references") {
        return "an alias refers to the anchor it stands inside (as in `&a [*a]`): a configuration cannot contain itself".to_owned();
    }
    if message.contains("as u128") || message.contains("as i128") {
        let number = message.split('`').nth(1).unwrap_or("this number");
        return format!(
            "the whole number {number} does not fit in 64 bits; give a smaller one (or write a real number as 1.0e23)"
        );
    }
    message.to_owned()
}
