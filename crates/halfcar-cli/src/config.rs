//! From a configuration document to validated cases: the loader the command line and Python share.

use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use halfcar_core::grid::Grid;
use halfcar_core::profile_road::Stations;
use halfcar_core::sweep::CaseSource;
use halfcar_core::{Case, Error as CoreError, ProfileRoad, Road};
use rayon::prelude::*;
use serde::Deserialize;

use crate::error::ConfigError;
use crate::expand::{find_axes, substitute, Axis};
use crate::node::{Location, Node, Value};
use crate::suggest::nearest;

/// The top-level keys a configuration may have.
pub const TOP_LEVEL_KEYS: [&str; 7] = [
    "vehicle",
    "model",
    "road",
    "speed_kmh",
    "solver",
    "metrics",
    "output",
];

/// Where and what to write (`output:`); not sweepable.
#[derive(Clone, Debug, PartialEq, Deserialize, serde::Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Output {
    /// Output directory; the command line's `--out` overrides it.
    pub dir: PathBuf,
    /// For a single case, also write `history.csv` (and `history.svg`).
    pub time_history: bool,
    /// Draw the study's figures as SVG next to the CSV files.
    pub figures: bool,
    /// Refine each optimum between the grid's neighbours by Brent's method (a few more
    /// simulations per scenario) and report it in `optimum.csv`.
    pub refine_optimum: bool,
}

impl Default for Output {
    fn default() -> Self {
        Self {
            dir: PathBuf::from("out"),
            time_history: false,
            figures: true,
            refine_optimum: true,
        }
    }
}

/// A validated configuration: its sweep axes, and the document every case is built from when a
/// sweep reaches it (each was built and validated once on loading), so that a study of a million
/// cases holds one document, not a million cases.
#[derive(Clone, Debug)]
pub struct Study {
    /// Where the configuration came from (a file name, `<string>` or `<dict>`).
    pub source_name: String,
    /// The swept keys, in file order.
    pub axes: Vec<Axis>,
    /// The shape of the sweep (one length per axis; a single case has none).
    pub grid: Grid,
    /// Output settings.
    pub output: Output,
    /// The configuration without `output`, each swept key still holding its list.
    document: Node,
    /// The road profiles it names, each read once.
    profiles: Profiles,
    /// Case 0, kept for what every case shares (the seat-offset mode when not swept, say).
    first: Case,
    /// Whether any case asks for the ISO 2631-1 metrics.
    comfort: bool,
}

/// Measured road profiles by file name, read on first use and shared by every case (and every
/// clone of the study) that names them.
#[derive(Clone, Debug, Default)]
struct Profiles {
    /// The folder relative file names are taken from.
    base: PathBuf,
    read: Arc<Mutex<BTreeMap<String, Arc<Stations>>>>,
}

impl Profiles {
    fn stations(&self, file: &str) -> Result<Arc<Stations>, String> {
        let mut read = self
            .read
            .lock()
            .map_err(|_| "a profile reader panicked".to_owned())?;
        if let Some(stations) = read.get(file) {
            return Ok(Arc::clone(stations));
        }
        let stations = Arc::new(crate::profile::read(&self.base.join(file), file)?);
        read.insert(file.to_owned(), Arc::clone(&stations));
        Ok(stations)
    }
}

impl Study {
    /// Reads and validates the configuration file at `path`.
    pub fn from_file(path: &Path) -> Result<Study, ConfigError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| {
            ConfigError::new("", None, format!("cannot read the configuration: {e}"))
                .in_source(&name)
        })?;
        let root = crate::yaml::parse(&text).map_err(|e| e.in_source(&name))?;
        // A road profile's file is found next to the configuration that names it.
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let mut study = resolve(root, &base).map_err(|e| e.in_source(&name))?;
        study.source_name = name;
        Ok(study)
    }

    /// Parses and validates YAML text; `source_name` labels its errors.
    pub fn from_yaml(text: &str, source_name: &str) -> Result<Study, ConfigError> {
        let root = crate::yaml::parse(text).map_err(|e| e.in_source(source_name))?;
        Study::from_node(root, source_name)
    }

    /// Validates a parsed document.
    pub fn from_node(root: Node, source_name: &str) -> Result<Study, ConfigError> {
        let mut study = resolve(root, Path::new("")).map_err(|e| e.in_source(source_name))?;
        study.source_name = source_name.to_owned();
        Ok(study)
    }

    /// How many cases the sweep runs.
    pub fn case_count(&self) -> usize {
        self.grid.len()
    }

    /// Case `flat`, in sweep order (last axis fastest).
    pub fn case(&self, flat: usize) -> Case {
        self.build(flat)
            .expect("every case was built and validated when the study was loaded")
    }

    /// Cases `range` (within `0..case_count()`) as a sweep's source, numbered from 0, each built
    /// when the sweep reaches it.
    pub fn cases(&self, range: Range<usize>) -> CaseRange<'_> {
        CaseRange { study: self, range }
    }

    /// Case 0 (the only one of a study that sweeps nothing).
    pub fn first_case(&self) -> &Case {
        &self.first
    }

    /// Whether any case asks for the ISO 2631-1 metrics (`metrics.iso2631`).
    pub fn has_comfort(&self) -> bool {
        self.comfort
    }

    /// Builds and validates case `flat`; an error names the key and, in a sweep, the case.
    fn build(&self, flat: usize) -> Result<Case, ConfigError> {
        let index = self.grid.unravel(flat);
        let document = substitute(&self.document, &self.axes, &index);
        let case = deserialize_case(&document, &self.profiles).and_then(|case| {
            case.validate().map_err(|e| core_error(&document, e))?;
            Ok(case)
        });
        case.map_err(|mut e| {
            if !self.axes.is_empty() {
                let which: Vec<String> = self
                    .axes
                    .iter()
                    .zip(&index)
                    .map(|(a, &i)| format!("{} = {}", a.key, a.labels[i]))
                    .collect();
                e.message = format!(
                    "{} (in case {} of {}: {})",
                    e.message,
                    flat + 1,
                    self.grid.len(),
                    which.join(", ")
                );
            }
            e
        })
    }

    /// The battery position of case `flat`: its swept value, read off the axis without building
    /// the case when the position is swept.
    pub fn battery_position_m(&self, flat: usize) -> f64 {
        let swept = self.axis(crate::table::POSITION_KEY).and_then(|axis| {
            match self.axes[axis].values[self.grid.unravel(flat)[axis]].value {
                Value::Float(x) => Some(x),
                Value::Int(i) => Some(i as f64),
                _ => None,
            }
        });
        swept.unwrap_or_else(|| self.case(flat).vehicle.battery.position_m)
    }

    /// The labels of case `flat`, one per axis.
    pub fn labels(&self, flat: usize) -> Vec<&str> {
        self.grid
            .unravel(flat)
            .iter()
            .zip(&self.axes)
            .map(|(&i, axis)| axis.labels[i].as_str())
            .collect()
    }

    /// The index of the axis with column name `key`, if that key is swept.
    pub fn axis(&self, key: &str) -> Option<usize> {
        self.axes.iter().position(|a| a.key == key)
    }

    /// The resolved configuration: the first case with every default filled in, each swept key
    /// replaced by the list of its resolved values.
    pub fn resolved(&self) -> serde_json::Value {
        let mut resolved = serde_json::to_value(&self.first).unwrap_or_default();
        for (a, axis) in self.axes.iter().enumerate() {
            let values: Vec<serde_json::Value> = (0..axis.values.len())
                .map(|i| {
                    let mut index = vec![0; self.axes.len()];
                    index[a] = i;
                    let case = serde_json::to_value(self.case(self.grid.ravel(&index)))
                        .unwrap_or_default();
                    json_at(&case, &axis.path).cloned().unwrap_or_default()
                })
                .collect();
            if let Some(slot) = json_at_mut(&mut resolved, &axis.path) {
                *slot = serde_json::Value::Array(values);
            }
        }
        if let serde_json::Value::Object(map) = &mut resolved {
            map.insert(
                "output".into(),
                serde_json::to_value(&self.output).unwrap_or_default(),
            );
        }
        resolved
    }
}

fn json_at<'a>(value: &'a serde_json::Value, path: &[String]) -> Option<&'a serde_json::Value> {
    path.iter().try_fold(value, |v, k| v.get(k))
}

fn json_at_mut<'a>(
    value: &'a mut serde_json::Value,
    path: &[String],
) -> Option<&'a mut serde_json::Value> {
    path.iter().try_fold(value, |v, k| v.get_mut(k))
}

/// `base` is the folder relative file names (road profiles) are taken from.
fn resolve(root: Node, base: &Path) -> Result<Study, ConfigError> {
    let Value::Map(entries) = &root.value else {
        return Err(ConfigError::new(
            "",
            root.location,
            format!(
                "a configuration is a mapping of keys ({}), not {}",
                TOP_LEVEL_KEYS.join(", "),
                root.kind()
            ),
        ));
    };
    for (key, _) in entries {
        if !TOP_LEVEL_KEYS.contains(&key.name.as_str()) {
            return Err(unknown_key(&key.name, key.location, "", &TOP_LEVEL_KEYS));
        }
    }
    reject_non_finite(&root, &mut Vec::new())?;
    let output = match root.get("output") {
        None => Output::default(),
        Some(node) => parse_output(node)?,
    };
    let axes = find_axes(&root, &["output"])?;
    let grid = Grid::new(axes.iter().map(|a| a.values.len()).collect());
    let mut document = root;
    take_key(&mut document, "output");
    let mut study = Study {
        source_name: String::new(),
        axes,
        grid,
        output,
        document,
        profiles: Profiles {
            base: base.to_path_buf(),
            ..Profiles::default()
        },
        first: Case::default(),
        comfort: false,
    };
    // Every case is built and validated now, so that a bad one is reported before anything runs —
    // in parallel, the error reported being the first in sweep order whatever the threads; only
    // the first case is kept.
    study.first = study.build(0)?;
    let comfort = AtomicBool::new(study.first.metrics.iso2631);
    let first_error = (1..study.grid.len())
        .into_par_iter()
        .find_map_first(|flat| match study.build(flat) {
            Ok(case) => {
                if case.metrics.iso2631 {
                    comfort.store(true, Ordering::Relaxed);
                }
                None
            }
            Err(e) => Some(e),
        });
    if let Some(e) = first_error {
        return Err(e);
    }
    study.comfort = comfort.into_inner();
    Ok(study)
}

impl CaseSource for Study {
    fn count(&self) -> usize {
        self.case_count()
    }

    fn case(&self, i: usize) -> Case {
        Study::case(self, i)
    }
}

/// Some consecutive cases of a study ([`Study::cases`]).
#[derive(Clone, Debug)]
pub struct CaseRange<'a> {
    study: &'a Study,
    range: Range<usize>,
}

impl CaseSource for CaseRange<'_> {
    fn count(&self) -> usize {
        self.range.len()
    }

    fn case(&self, i: usize) -> Case {
        self.study.case(self.range.start + i)
    }
}

fn reject_non_finite(node: &Node, path: &mut Vec<String>) -> Result<(), ConfigError> {
    match &node.value {
        Value::Float(f) if !f.is_finite() => Err(ConfigError::new(
            path.join("."),
            node.location,
            format!("{f} is not a finite number; give a finite value"),
        )),
        Value::Seq(items) => items
            .iter()
            .try_for_each(|item| reject_non_finite(item, path)),
        Value::Map(entries) => entries.iter().try_for_each(|(k, v)| {
            path.push(k.name.clone());
            let result = reject_non_finite(v, path);
            path.pop();
            result
        }),
        _ => Ok(()),
    }
}

fn parse_output(node: &Node) -> Result<Output, ConfigError> {
    if let Value::Map(entries) = &node.value {
        for (k, v) in entries {
            if matches!(v.value, Value::Seq(_)) {
                return Err(ConfigError::new(
                    format!("output.{}", k.name),
                    v.location,
                    "output settings cannot be swept; give a single value",
                ));
            }
        }
    }
    deserialize_at(node, "output")
}

/// The road kinds a configuration may name (`road.kind`).
pub const ROAD_KINDS: [&str; 4] = ["sine_squared", "sine", "iso8608", "profile"];

/// Takes `key` out of a mapping, returning its value.
fn take_key(node: &mut Node, key: &str) -> Option<Node> {
    let Value::Map(entries) = &mut node.value else {
        return None;
    };
    let at = entries.iter().position(|(k, _)| k.name == key)?;
    Some(entries.remove(at).1)
}

/// A road mapping: `kind` (default `sine_squared`) chooses the profile; the other keys are that
/// profile's. Parsed here rather than by serde's tagged enum so that errors keep their key path.
fn parse_road(node: &Node, profiles: &Profiles) -> Result<Road, ConfigError> {
    let mut rest = node.clone();
    if !matches!(rest.value, Value::Map(_)) {
        return Err(ConfigError::new(
            "road",
            node.location,
            format!(
                "a road is a mapping with `kind` and its parameters, not {}",
                node.kind()
            ),
        ));
    }
    let kind = match take_key(&mut rest, "kind") {
        None => "sine_squared".to_owned(),
        Some(Node {
            value: Value::Str(s),
            ..
        }) => s,
        Some(other) => {
            return Err(ConfigError::new(
                "road.kind",
                other.location,
                format!(
                    "the road kind is a name ({}), not {}",
                    ROAD_KINDS.join(", "),
                    other.kind()
                ),
            ))
        }
    };
    match kind.as_str() {
        "sine_squared" => Ok(Road::SineSquared(deserialize_at(&rest, "road")?)),
        "sine" => Ok(Road::Sine(deserialize_at(&rest, "road")?)),
        "iso8608" => Ok(Road::Iso8608(deserialize_at(&rest, "road")?)),
        "profile" => {
            let mut road: ProfileRoad = deserialize_at(&rest, "road")?;
            let at = node.get("file").and_then(|f| f.location).or(node.location);
            if road.file.is_empty() {
                return Err(ConfigError::new(
                    "road.file",
                    at,
                    "a profile road needs `file`: a CSV of `x_m,height_m` rows",
                ));
            }
            road.stations = profiles
                .stations(&road.file)
                .map_err(|message| ConfigError::new("road.file", at, message))?;
            Ok(Road::Profile(road))
        }
        other => {
            let hint = nearest(other, ROAD_KINDS)
                .map(|n| format!(" (did you mean `{n}`?)"))
                .unwrap_or_default();
            Err(ConfigError::new(
                "road.kind",
                node.get("kind").and_then(|k| k.location),
                format!(
                    "unknown road kind `{other}`{hint}; valid: {}",
                    ROAD_KINDS.join(", ")
                ),
            ))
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

fn deserialize_case(document: &Node, profiles: &Profiles) -> Result<Case, ConfigError> {
    let mut rest = document.clone();
    let road = take_key(&mut rest, "road");
    let mut defaults = serde_json::to_value(Case::default()).unwrap_or_default();
    if let serde_json::Value::Object(map) = &mut defaults {
        map.remove("road");
    }
    let mut case: Case = deserialize_over(&rest, "", Some(defaults))?;
    if let Some(road) = road {
        case.road = parse_road(&road, profiles)?;
    }
    Ok(case)
}

/// Deserialises `node` (found at dotted `prefix`) into `T`, turning serde's message into one that
/// names the key, its position, and what would be valid.
fn deserialize_at<T: serde::de::DeserializeOwned>(
    node: &Node,
    prefix: &str,
) -> Result<T, ConfigError> {
    deserialize_over(node, prefix, None)
}

/// As [`deserialize_at`], with `node` laid over the `defaults` document first.
fn deserialize_over<T: serde::de::DeserializeOwned>(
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
        ConfigError::new(path, at.location, friendly_type_message(&inner))
    })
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

fn unknown_key(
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
    message
        .replace("expected f64", "expected a number")
        .replace("expected u32", "expected a whole number >= 0")
        .replace("expected u64", "expected a whole number >= 0")
        .replace("expected a boolean", "expected true or false")
        .replace("invalid type: ", "wrong type: ")
}

fn core_error(document: &Node, error: CoreError) -> ConfigError {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_file_runs_the_default_case() {
        let study = Study::from_yaml("", "empty.yaml").unwrap();
        assert_eq!(study.case_count(), 1);
        assert_eq!(study.case(0), Case::default());
        assert!(study.axes.is_empty());
    }

    #[test]
    fn unknown_key_is_rejected_with_its_line_and_a_suggestion() {
        let err = Study::from_yaml("vehicle:\n  seat:\n    mass_gk: 80\n", "c.yaml").unwrap_err();
        assert_eq!(err.path, "vehicle.seat.mass_gk");
        assert_eq!(err.location, Some(Location { line: 3, column: 5 }));
        assert!(err.message.contains("did you mean `mass_kg`?"), "{err}");
        assert!(
            err.to_string()
                .starts_with("c.yaml:3:5: `vehicle.seat.mass_gk`: unknown key"),
            "{err}"
        );
    }

    #[test]
    fn a_negative_mass_is_named_with_its_position() {
        let err = Study::from_yaml("vehicle:\n  seat: {mass_kg: -85}\n", "c.yaml").unwrap_err();
        assert_eq!(err.path, "vehicle.seat.mass_kg");
        assert_eq!(err.location.map(|l| l.line), Some(2));
        assert!(err.message.contains("must be a finite number > 0"), "{err}");
    }

    #[test]
    fn a_wrong_type_names_the_key() {
        let err = Study::from_yaml("speed_kmh: fast\n", "c.yaml").unwrap_err();
        assert_eq!(err.path, "speed_kmh");
        assert!(err.message.contains("expected a number"), "{err}");
    }

    #[test]
    fn an_unknown_road_kind_points_at_kind() {
        let err = Study::from_yaml("road:\n  kind: sinus\n", "c.yaml").unwrap_err();
        assert_eq!(err.path, "road.kind");
        assert_eq!(err.location.map(|l| l.line), Some(2));
        assert!(err.message.contains("did you mean `sine`?"), "{err}");
    }

    #[test]
    fn a_misspelt_road_key_is_found_inside_the_tagged_road() {
        let err =
            Study::from_yaml("road:\n  kind: sine\n  amplitud_m: 0.1\n", "c.yaml").unwrap_err();
        assert_eq!(err.path, "road.amplitud_m");
        assert_eq!(err.location.map(|l| l.line), Some(3));
    }

    #[test]
    fn a_bad_value_in_a_sweep_names_its_case() {
        let err = Study::from_yaml("speed_kmh: [30, -5, 60]\n", "c.yaml").unwrap_err();
        assert_eq!(err.path, "speed_kmh");
        assert_eq!(
            err.location,
            Some(Location {
                line: 1,
                column: 17
            })
        );
        assert!(err.message.contains("case 2 of 3"), "{err}");
    }

    #[test]
    fn a_list_of_roads_sweeps_the_road_by_name() {
        let study = Study::from_yaml(
            "road:\n  - {name: humps, height_m: 0.12}\n  - {name: waves, kind: sine, amplitude_m: 0.02}\nspeed_kmh: [30, 40]\n",
            "c.yaml",
        )
        .unwrap();
        assert_eq!(study.case_count(), 4);
        assert_eq!(study.labels(2), ["waves", "30"]);
        assert_eq!(study.case(2).road.name(), Some("waves"));
    }

    #[test]
    fn a_partly_given_group_keeps_the_defaults_of_the_rest() {
        let study = Study::from_yaml(
            "vehicle:\n  front:\n    suspension:\n      spring: {linear: 50000}\n",
            "c.yaml",
        )
        .unwrap();
        let front = &study.first_case().vehicle.front.suspension;
        assert_eq!(front.spring.linear, 50000.0);
        assert_eq!(front.spring.cubic, 12000.0);
        assert_eq!(
            front.damper,
            Case::default().vehicle.front.suspension.damper
        );
        assert_eq!(study.case(0).vehicle.rear, Case::default().vehicle.rear);
    }

    #[test]
    fn a_softening_spring_is_rejected_unless_allowed() {
        let text = "vehicle:\n  seat:\n    spring: {linear: 19000, cubic: -90000}\n";
        let err = Study::from_yaml(text, "c.yaml").unwrap_err();
        assert_eq!(err.path, "vehicle.seat.spring.cubic");
        assert!(err.message.contains("allow_softening"), "{err}");
        let allowed = format!("{text}model: {{allow_softening: true}}\n");
        assert!(Study::from_yaml(&allowed, "c.yaml").is_ok());
        // A mild softening term that stays stiff over the reachable deflections is fine.
        assert!(Study::from_yaml(
            "vehicle:\n  seat:\n    spring: {linear: 19000, cubic: -3800}\n",
            "c.yaml"
        )
        .is_ok());
    }

    #[test]
    fn an_rk4_step_too_coarse_for_the_road_is_rejected_with_the_limit() {
        let err = Study::from_yaml(
            "road: {kind: sine, wavelength_m: 0.01}\nspeed_kmh: 120\n",
            "c.yaml",
        )
        .unwrap_err();
        assert_eq!(err.path, "solver.step_s");
        assert!(err.message.contains("step_s <= 3.0000e-5"), "{err}");
        assert!(Study::from_yaml(
            "road: {kind: sine, wavelength_m: 0.01}\nspeed_kmh: 120\nsolver: {method: dopri5}\n",
            "c.yaml"
        )
        .is_ok());
    }

    #[test]
    fn nan_and_duplicate_keys_are_rejected() {
        assert!(Study::from_yaml("speed_kmh: .nan\n", "c.yaml").is_err());
        let err = Study::from_yaml("speed_kmh: 30\nspeed_kmh: 40\n", "c.yaml").unwrap_err();
        assert_eq!(err.location.map(|l| l.line), Some(2));
    }
}
