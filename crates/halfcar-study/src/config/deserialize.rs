//! From a document to a typed value by serde, with serde's complaint turned into one that names the
//! key, its position, and what would be valid.

use halfcar_core::{Error as CoreError, Method, SeatOffset, TireContact};

use crate::config::error::ConfigError;
use crate::config::node::{Location, Node};
use crate::config::suggest::nearest;

/// Deserialises `node` (found at dotted `prefix`) into `T`, turning serde's message into one that
/// names the key, its position, and what would be valid.
pub(crate) fn deserialize_at<T: Typed>(node: &Node, prefix: &str) -> Result<T, ConfigError> {
    deserialize_over(node, prefix, None)
}

/// What a configuration group is read into: deserialised by serde, and with a default whose
/// serialised form tells the keys a mapping takes.
pub(crate) trait Typed: serde::de::DeserializeOwned + serde::Serialize + Default {}

impl<T: serde::de::DeserializeOwned + serde::Serialize + Default> Typed for T {}

/// As [`deserialize_at`], with `node` laid over the `defaults` document first.
pub(crate) fn deserialize_over<T: Typed>(
    node: &Node,
    prefix: &str,
    defaults: Option<serde_json::Value>,
) -> Result<T, ConfigError> {
    let json = match defaults {
        Some(mut base) => {
            merge(&mut base, node.to_json());
            base
        }
        None => node.to_json(),
    };
    serde_path_to_error::deserialize::<_, T>(&json).map_err(|e| {
        let inner = e.inner().to_string();
        let relative = e.path().to_string();
        let relative = if relative == "." {
            String::new()
        } else {
            relative
        };
        let segments: Vec<&str> = relative.split('.').filter(|s| !s.is_empty()).collect();
        let at = node.deepest(&segments);
        let path = join(prefix, &relative);
        if let Some(field) = between(&inner, "unknown field `", "`") {
            // The path ends at the unknown key itself; the key is looked up in its parent.
            let parent_segments = match segments.split_last() {
                Some((last, rest)) if *last == field => rest,
                _ => &segments[..],
            };
            let at = node.deepest(parent_segments);
            let path = join(prefix, &parent_segments.join("."));
            let expected = expected_names(&inner);
            let location = at.key(field).and_then(|k| k.location).or(at.location);
            let expected: Vec<&str> = expected.iter().map(String::as_str).collect();
            return unknown_key(field, location, &path, &expected);
        }
        if let Some(variant) = between(&inner, "unknown variant `", "`") {
            let valid = expected_names(&inner).join(", ");
            let (path, location) = match at.get("kind") {
                Some(kind) => (join(&path, "kind"), kind.location),
                None => (path, at.location),
            };
            let hint = nearest(variant, expected_names(&inner).iter().map(String::as_str))
                .map(|n| format!(" (did you mean `{n}`?)"))
                .unwrap_or_default();
            return ConfigError::new(
                path,
                location,
                format!("unknown value `{variant}`{hint}; valid: {valid}"),
            );
        }
        let field = segments.last().copied().unwrap_or_default();
        let message = if inner.contains("expected struct ") {
            // A scalar or a list where a group belongs: say which keys the group takes.
            let shape = serde_json::to_value(T::default()).unwrap_or_default();
            let keys: Vec<String> = segments
                .iter()
                .try_fold(&shape, |v, k| v.get(k))
                .and_then(|v| v.as_object())
                .map(|o| o.keys().cloned().collect())
                .unwrap_or_default();
            format!(
                "expected a mapping of {}, not {}",
                keys.join(", "),
                at.kind()
            )
        } else if inner.starts_with("invalid value: integer") {
            // A negative or oversized whole number: the key's own range, as validation says it.
            let given = between(&inner, "`", "`").unwrap_or_default();
            format!(
                "{given} is invalid: it must be {}",
                whole_number_range(field)
            )
        } else if inner.contains("expected string or map") {
            // A choice given as something other than one of its names.
            let given = inner
                .strip_prefix("invalid type: ")
                .and_then(|rest| rest.split(',').next())
                .unwrap_or("this value");
            format!(
                "wrong type: {}; expected one of {}",
                kind_in_words(given),
                choices(field)
            )
        } else {
            friendly_type_message(&inner)
        };
        ConfigError::new(path, at.location, message)
    })
}

/// The range of a whole-number key, in the words its validation uses.
fn whole_number_range(field: &str) -> &'static str {
    match field {
        "count" | "max_steps" => "a whole number >= 1",
        "seed" => "a whole number from 0 to 18446744073709551615",
        _ => "a whole number >= 0",
    }
}

fn join(prefix: &str, key: &str) -> String {
    match (prefix.is_empty(), key.is_empty()) {
        (true, _) => key.to_owned(),
        (_, true) => prefix.to_owned(),
        _ => format!("{prefix}.{key}"),
    }
}

fn between<'a>(text: &'a str, start: &str, end: &str) -> Option<&'a str> {
    let rest = &text[text.find(start)? + start.len()..];
    Some(&rest[..rest.find(end)?])
}

/// The names serde lists after "expected one of" (or "expected").
fn expected_names(message: &str) -> Vec<String> {
    let Some(pos) = message.find("expected") else {
        return Vec::new();
    };
    message[pos..]
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_owned)
        .collect()
}

pub(crate) fn unknown_key(
    field: &str,
    location: Option<Location>,
    parent: &str,
    valid: &[&str],
) -> ConfigError {
    let hint = nearest(field, valid.iter().copied())
        .map(|n| format!(" (did you mean `{n}`?)"))
        .unwrap_or_default();
    let valid = if valid.is_empty() {
        "this key takes no sub-keys".to_owned()
    } else {
        format!("valid keys here: {}", valid.join(", "))
    };
    ConfigError::new(
        join(parent, field),
        location,
        format!("unknown key `{field}`{hint}; {valid}"),
    )
}

fn friendly_type_message(message: &str) -> String {
    let yaml_11 = ["\"yes\"", "\"no\"", "\"on\"", "\"off\"", "\"y\"", "\"n\""];
    if message.contains("expected a boolean")
        && yaml_11
            .iter()
            .any(|word| message.to_lowercase().contains(word))
    {
        return format!(
            "{}; halfcar reads YAML 1.2, where only true and false are booleans (yes, no, on and off are text)",
            friendly_words(message)
        );
    }
    friendly_words(message)
}

fn friendly_words(message: &str) -> String {
    let message = match message
        .strip_prefix("invalid type: ")
        .and_then(|rest| rest.split_once(", "))
    {
        Some((given, expected)) => format!("invalid type: {}, {expected}", kind_in_words(given)),
        None => message.to_owned(),
    };
    message
        .replace("expected f64", "expected a number")
        .replace("expected u32", "expected a whole number >= 0")
        .replace("expected u64", "expected a whole number >= 0")
        .replace("expected a boolean", "expected true or false")
        .replace("expected path string", "expected a folder name (text)")
        .replace("expected a string", "expected text")
        .replace("invalid type: ", "wrong type: ")
}

/// serde's name of a kind of YAML value, as a user calls it.
fn kind_in_words(kind: &str) -> &str {
    match kind {
        "null" => "nothing (null)",
        "map" => "a mapping",
        "sequence" => "a list",
        other => other,
    }
}

/// The names a choice key takes, from the core's own list of its variants.
fn choices(field: &str) -> String {
    fn names<T: serde::Serialize>(all: &[T]) -> String {
        let names: Vec<String> = all
            .iter()
            .filter_map(|v| serde_json::to_value(v).ok()?.as_str().map(str::to_owned))
            .collect();
        names.join(", ")
    }
    match field {
        "method" => names(&Method::ALL),
        "seat_offset" => names(&SeatOffset::ALL),
        "tire_contact" => names(&TireContact::ALL),
        _ => "its names".to_owned(),
    }
}

pub(crate) fn core_error(document: &Node, error: CoreError) -> ConfigError {
    match error {
        CoreError::InvalidParameter {
            path,
            value,
            expected,
        } => {
            let segments: Vec<&str> = path.split('.').collect();
            let location = document.deepest(&segments).location.or(document.location);
            ConfigError::new(
                path,
                location,
                format!("{value} is invalid: it must be {expected}"),
            )
        }
        other => {
            let path = other.path().unwrap_or_default().to_owned();
            let segments: Vec<&str> = path.split('.').collect();
            let location = document.deepest(&segments).location.or(document.location);
            let message = other.to_string();
            let message = message
                .strip_prefix(&format!("{path} = "))
                .or_else(|| message.strip_prefix(&format!("{path} ")))
                .unwrap_or(&message)
                .to_owned();
            ConfigError::new(path, location, message)
        }
    }
}

/// Lays `over` onto `base` key by key, so that a partly given group keeps the defaults of the keys
/// it does not give.
fn merge(base: &mut serde_json::Value, over: serde_json::Value) {
    match (base, over) {
        (serde_json::Value::Object(base), serde_json::Value::Object(over)) => {
            for (key, value) in over {
                match base.get_mut(&key) {
                    Some(slot) => merge(slot, value),
                    None => {
                        base.insert(key, value);
                    }
                }
            }
        }
        (slot, value) => *slot = value,
    }
}
