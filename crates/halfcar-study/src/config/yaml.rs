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
            // The reader names no key; the line it stopped at does (but a second document is
            // about the file, not a key).
            None if message.contains("multiple YAML documents") => {
                (String::new(), in_words(&message))
            }
            None => (
                location.map_or_else(String::new, |l| {
                    key_path_at(text, usize::try_from(l.line).unwrap_or(0))
                }),
                in_words(&message),
            ),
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

/// The dotted key whose `key:` starts line `line` (1-based) of block-style `text`, found with its
/// parents by indentation; empty where the line starts no key (a list item, a flow mapping's
/// continuation).
fn key_path_at(text: &str, line: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let Some(target) = line.checked_sub(1).and_then(|i| lines.get(i)) else {
        return String::new();
    };
    let Some((mut indent, key)) = key_of(target) else {
        return String::new();
    };
    let mut path = vec![key];
    for earlier in lines[..line - 1].iter().rev() {
        if indent == 0 {
            break;
        }
        if let Some((depth, key)) = key_of(earlier) {
            if depth < indent {
                path.push(key);
                indent = depth;
            }
        }
    }
    path.reverse();
    path.join(".")
}

/// The indentation and the key of a `key: …` line (a `- key: …` list item's key counts at the
/// dash); `None` for any other line.
fn key_of(line: &str) -> Option<(usize, &str)> {
    let body = line.trim_start_matches(' ');
    let indent = line.len() - body.len();
    let body = body.strip_prefix("- ").unwrap_or(body);
    let (key, _) = body.split_once(':')?;
    let key = key.trim();
    let plain = !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.');
    plain.then_some((indent, key))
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
    if message.contains("too large a whole number") {
        return format!(
            "{message}: the largest halfcar reads is {} (write a real number as 1.0e23)",
            i64::MAX
        );
    }
    if message.contains("string scalar") || message.contains("Option<") {
        return "a key must be a name (text), not empty (null), a number, a list or a mapping"
            .to_owned();
    }
    message.to_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_names_its_key_with_the_parents_above_it() {
        let text = "vehicle:\n  seat:\n    mass_kg: 1\n  battery:\n    x_m: 2\nspeed_kmh: [1, 2]\n";
        assert_eq!(key_path_at(text, 3), "vehicle.seat.mass_kg");
        assert_eq!(key_path_at(text, 5), "vehicle.battery.x_m");
        assert_eq!(key_path_at(text, 6), "speed_kmh");
        assert_eq!(key_path_at(text, 9), "");
    }

    #[test]
    fn a_number_beyond_64_bits_names_its_key() {
        let e = parse("road:\n  seed: 99999999999999999999999\n").unwrap_err();
        assert_eq!(e.path, "road.seed", "{e}");
        let e =
            parse("output:\n  objective: x\nroad:\n  seed: 18446744073709551615\n").unwrap_err();
        assert_eq!(e.path, "road.seed", "{e}");
        assert!(
            e.to_string().contains("the largest halfcar reads is"),
            "{e}"
        );
    }
}
