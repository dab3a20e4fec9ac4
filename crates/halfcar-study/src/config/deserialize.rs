//! From a document to a typed value by serde, with serde's complaint turned into one that names the
//! key, its position, and what would be valid.

use halfcar_core::control::{Law, Switching};
use halfcar_core::frequency::FrfInput;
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
            let mut expected: Vec<&str> = expected.iter().map(String::as_str).collect();
            if path == "metrics.battery_fds" {
                // The life and the test are the study's, read before the case.
                expected.extend(crate::config::battery_duty::DUTY_KEYS);
            }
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
        if let Some(missing) = between(&inner, "missing field `", "`") {
            // A group given without a key it has no default for (a stop's stiffness, say).
            return ConfigError::new(
                path.clone(),
                at.location,
                format!(
                    "`{missing}` is missing: a {} needs it (it has no default)",
                    segments.last().copied().unwrap_or("group")
                ),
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
        } else if inner.contains("expected map with a single key") {
            // A choice given as a mapping of several keys.
            format!("expected one name of {}, not a mapping", choices(field))
        } else if inner.ends_with("expected unit") {
            // Settings given to a choice that takes none (`method: {rk4: 3}`).
            format!("`{field}` takes no settings: give it as a plain name")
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
            friendly_type_message(&inner, field)
        };
        ConfigError::new(path, at.location, message)
    })
}

/// The range of a whole-number key, in the words its validation uses.
fn whole_number_range(field: &str) -> &'static str {
    match field {
        "count" => "a whole number from 1 to 4294967295",
        "max_steps" => "a whole number >= 1",
        "points" => "a whole number from 1 to 100000",
        // A configuration's whole numbers are read as signed 64-bit ones.
        "seed" => "a whole number from 0 to 9223372036854775807",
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
    // A control character in a key (a NUL, a tab) is shown as its escape, not printed raw.
    let field: String = field
        .chars()
        .map(|c| match c {
            '\0' => "\\0".to_owned(),
            '\t' => "\\t".to_owned(),
            '\n' => "\\n".to_owned(),
            '\r' => "\\r".to_owned(),
            c if c.is_control() => format!("\\x{:02X}", u32::from(c)),
            c => c.to_string(),
        })
        .collect();
    ConfigError::new(
        join(parent, &field),
        location,
        format!("unknown key `{field}`{hint}; {valid}"),
    )
}

fn friendly_type_message(message: &str, field: &str) -> String {
    let yaml_11 = ["\"yes\"", "\"no\"", "\"on\"", "\"off\"", "\"y\"", "\"n\""];
    if message.contains("expected a boolean")
        && yaml_11
            .iter()
            .any(|word| message.to_lowercase().contains(word))
    {
        return format!(
            "{}; halfcar reads YAML 1.2, where only true and false are booleans (yes, no, on and off are text)",
            friendly_words(message, field)
        );
    }
    friendly_words(message, field)
}

/// serde's "invalid type: <given>, expected <wanted>" in a user's words: no type of Rust's.
fn friendly_words(message: &str, field: &str) -> String {
    let Some((given, expected)) = message
        .strip_prefix("invalid type: ")
        .and_then(|rest| rest.split_once(", expected "))
    else {
        return message.to_owned();
    };
    format!(
        "wrong type: {}, expected {}",
        kind_in_words(given),
        wanted_in_words(expected, field)
    )
}

/// What serde expected, as a user would say it.
fn wanted_in_words(expected: &str, field: &str) -> String {
    match expected {
        "usize" | "u8" | "u16" | "u32" | "u64" => whole_number_range(field).to_owned(),
        "i8" | "i16" | "i32" | "i64" | "isize" => "a whole number".to_owned(),
        "f32" | "f64" => "a number".to_owned(),
        "unit" => "nothing".to_owned(),
        "a boolean" => "true or false".to_owned(),
        "path string" => "a folder name (text)".to_owned(),
        "a string" | "a borrowed string" => "text".to_owned(),
        "map with a single key" => "a mapping with a single key, the choice's name".to_owned(),
        "a sequence" => "a list".to_owned(),
        other if other.starts_with("a map") => "a mapping".to_owned(),
        other => other.to_owned(),
    }
}

/// serde's name of a value it was given, as a user calls it.
fn kind_in_words(kind: &str) -> String {
    let quoted = |prefix: &str| kind.strip_prefix(prefix).map(|v| v.trim_matches('`'));
    if let Some(v) = quoted("floating point ") {
        return format!("the number {v}");
    }
    if let Some(v) = quoted("integer ") {
        return format!("the whole number {v}");
    }
    if let Some(v) = quoted("boolean ") {
        return v.to_owned();
    }
    if let Some(v) = kind.strip_prefix("string ") {
        return format!("the text {v}");
    }
    match kind {
        "null" | "unit value" => "nothing (null)".to_owned(),
        "map" => "a mapping".to_owned(),
        "sequence" => "a list".to_owned(),
        other => other.to_owned(),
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
        "input" => names(&FrfInput::ALL),
        "law" => names(&Law::ALL),
        "switching" => names(&[Switching::Continuous, Switching::OnOff]),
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
