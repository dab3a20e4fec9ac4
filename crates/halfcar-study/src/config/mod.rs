//! From a configuration document to validated cases: the loader the command line and Python share.

pub mod battery_duty;
mod case;
pub mod depth;
mod deserialize;
pub mod error;
pub mod expand;
mod file;
mod history;
pub mod node;
pub(crate) mod objective;
mod output;
mod profile;
pub(crate) mod road;
pub mod suggest;
pub mod weights;
pub mod yaml;
mod zip;

pub use file::{read_document, MAX_CONFIG_BYTES};
pub use history::{
    history_rows_bound, thinned_rows_bound, MAX_HISTORY_ROWS, MAX_SWEEP_HISTORY_ROWS,
};
pub use output::Output;
pub use road::EXTERNAL_ROAD;

use std::ops::Range;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

use halfcar_core::control::Law;
use halfcar_core::frequency::FrfSettings;
use halfcar_core::grid::Grid;
use halfcar_core::sweep::CaseSource;
use halfcar_core::{Case, Method};
use rayon::prelude::*;

use crate::config::battery_duty::BatteryDuty;
use crate::config::case::deserialize_case;
use crate::config::deserialize::{core_error, deserialize_at, unknown_key};
use crate::config::error::ConfigError;
use crate::config::expand::{find_axes, limit_cases, substitute, Axis};
use crate::config::node::{Node, Value};
use crate::config::profile::Profiles;
use crate::config::weights::Weights;
use crate::fingerprint::Fnv1a;
use crate::table::columns::ColumnGroups;
use halfcar_core::road::describe::RoadDescription;

/// The top-level keys a configuration may have.
pub const TOP_LEVEL_KEYS: [&str; 13] = [
    "vehicle",
    "model",
    "road",
    "speed_kmh",
    "solver",
    "metrics",
    "control",
    "output",
    "frf",
    "weights",
    "zip",
    "design",
    "sensitivity",
];

/// The top-level groups that say how to study the cases, not what they are: never swept, and
/// not part of a case.
const SETTINGS_KEYS: [&str; 6] = ["output", "frf", "weights", "zip", "design", "sensitivity"];

/// A validated configuration: its sweep axes, and the document every case is built from when a
/// sweep reaches it (each was built and validated once on loading), so that a study of a million
/// cases holds one document, not a million cases.
#[derive(Clone, Debug)]
pub struct Study {
    /// Where the configuration came from (a file name, `<string>` or `<dict>`).
    pub source_name: String,
    /// The swept keys, in file order.
    axes: Vec<Axis>,
    /// The shape of the sweep, derived from the axes (one length per axis; a single case has none).
    grid: Grid,
    /// Output settings.
    pub output: Output,
    /// Where `halfcar frf` evaluates the frequency response (`frf:`).
    pub frf: FrfSettings,
    /// The configuration without `output` and `frf`, each swept key still holding its list.
    document: Node,
    /// The road profiles it names, each read once.
    profiles: Profiles,
    /// Case 0, kept for what every case shares (the seat-offset mode when not swept, say).
    first: Case,
    /// Whether any case asks for the ISO 2631-1 metrics.
    comfort: bool,
    /// Whether any case is ridden by its spectrum (`solver.method: spectral`).
    spectral: bool,
    /// Whether any case's suspension has a bump or rebound stop.
    end_stops: bool,
    /// Whether any case's suspension is controlled (`control.law` other than `passive`).
    controlled: bool,
    /// Whether any case's law drives actuators (`active_skyhook`, `lqr`).
    actuated: bool,
    /// How much each value of a swept key counts in the position means (`weights:`).
    weights: Weights,
    /// The design study's settings (`design:`), read by `halfcar optimize`; `run` ignores them.
    design: Option<Node>,
    /// The sensitivity study's settings (`sensitivity:`), read by `halfcar sensitivity`.
    sensitivity: Option<Node>,
    /// The battery's duty cycle and qualification test (`metrics.battery_fds`), when its fatigue
    /// spectrum is asked for.
    pub battery_duty: Option<BatteryDuty>,
    /// Its roads described, on first use (by [`crate::roads::descriptions`]), shared by clones.
    pub(crate) road_descriptions: Arc<OnceLock<Vec<RoadDescription>>>,
}

impl Study {
    /// Reads and validates the configuration file at `path`.
    pub fn from_file(path: &Path) -> Result<Study, ConfigError> {
        let name = path.display().to_string();
        let root = read_document(path)?;
        // A road profile's file is found next to the configuration that names it.
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Study::from_node_in(root, &base, &name)
    }

    /// Parses and validates YAML text; `source_name` labels its errors.
    pub fn from_yaml(text: &str, source_name: &str) -> Result<Study, ConfigError> {
        let root = crate::config::yaml::parse(text).map_err(|e| e.in_source(source_name))?;
        Study::from_node(root, source_name)
    }

    /// Validates a parsed document.
    pub fn from_node(root: Node, source_name: &str) -> Result<Study, ConfigError> {
        Study::from_node_in(root, Path::new(""), source_name)
    }

    /// Validates a parsed document whose road profiles are found relative to the folder `base`
    /// (a file's folder, as [`Study::from_file`] takes it).
    pub fn from_node_in(root: Node, base: &Path, source_name: &str) -> Result<Study, ConfigError> {
        let mut study = resolve(root, base).map_err(|e| e.in_source(source_name))?;
        study.source_name = source_name.to_owned();
        Ok(study)
    }

    /// The swept keys, in file order.
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// The keys of the swept axes, in file order.
    pub fn axis_keys(&self) -> Vec<&str> {
        self.axes.iter().map(|a| a.key.as_str()).collect()
    }

    /// The shape of the sweep: one length per axis, the last axis fastest.
    pub fn grid(&self) -> &Grid {
        &self.grid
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

    /// How much each value of a swept key counts in the position means (`weights:`).
    pub fn weights(&self) -> &Weights {
        &self.weights
    }

    /// The `design:` group as written, if any (a design study's variables, objectives and
    /// constraints: `halfcar optimize` reads it).
    pub fn design(&self) -> Option<&Node> {
        self.design.as_ref()
    }

    /// The `sensitivity:` group as written, if any (`halfcar sensitivity` reads it).
    pub fn sensitivity(&self) -> Option<&Node> {
        self.sensitivity.as_ref()
    }

    /// Case `flat` with each `(path, value)` of `values` set on top of its swept values — a design
    /// study's variant of the case — built and validated; an error names the key.
    pub fn case_with(&self, flat: usize, values: &[(&[String], f64)]) -> Result<Case, ConfigError> {
        let values: Vec<(&[String], Value)> =
            values.iter().map(|&(p, x)| (p, Value::Float(x))).collect();
        self.case_with_values(flat, &values)
    }

    /// [`Study::case_with`] for values of any kind: a whole number for a key that takes one (a
    /// road's seed, say), where `case_with` sets numbers that vary continuously.
    pub fn case_with_values(
        &self,
        flat: usize,
        values: &[(&[String], Value)],
    ) -> Result<Case, ConfigError> {
        let index = self.grid.unravel(flat);
        let mut document = substitute(&self.document, &self.axes, &index);
        for (path, value) in values {
            expand::set_leaf(
                &mut document,
                path,
                Node {
                    value: value.clone(),
                    location: None,
                },
            );
        }
        let case = deserialize_case(&document, &self.profiles)?;
        case.validate().map_err(|e| core_error(&document, e))?;
        Ok(case)
    }

    /// Whether any case asks for the ISO 2631-1 metrics (`metrics.iso2631`).
    pub fn has_comfort(&self) -> bool {
        self.comfort
    }

    /// Whether any case's suspension has a bump or rebound stop (`results.csv` then reports
    /// how each was met).
    pub fn has_end_stops(&self) -> bool {
        self.end_stops
    }

    /// The optional groups of result columns this study's cases fill.
    pub fn column_groups(&self) -> ColumnGroups {
        ColumnGroups {
            iso2631: self.comfort,
            end_stops: self.end_stops,
            control: self.controlled,
            actuators: self.actuated,
        }
    }

    /// `error`, raised by one of this study's cases, located at the key it names
    /// (`error.path()`) in the configuration.
    pub fn located(&self, error: halfcar_core::Error) -> ConfigError {
        core_error(&self.document, error).in_source(&self.source_name)
    }

    /// Whether any case is ridden by its spectrum (`solver.method: spectral`), which gives no
    /// peaks, maxima, doses or lift-off times.
    pub fn has_spectral(&self) -> bool {
        self.spectral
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
                    .keyed_labels(flat)
                    .into_iter()
                    .map(|(key, label)| format!("{key} = {label}"))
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
        let swept = self.axis(crate::keys::POSITION_KEY).and_then(|axis| {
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

    /// Every swept key of case `flat` with its label, in column order (a zipped key after the
    /// key it runs with).
    pub fn keyed_labels(&self, flat: usize) -> Vec<(&str, &str)> {
        self.grid
            .unravel(flat)
            .iter()
            .zip(&self.axes)
            .flat_map(|(&i, axis)| {
                axis.members()
                    .map(move |m| (m.key.as_str(), m.labels[i].as_str()))
            })
            .collect()
    }

    /// The index of the axis that sets `key` (its own key or one zipped with it), if that key is
    /// swept.
    pub fn axis(&self, key: &str) -> Option<usize> {
        self.axes.iter().position(|a| a.sets(key))
    }

    /// A fingerprint of everything that determines the results: the resolved configuration and the
    /// contents of every road profile it reads, with the case count; a resume refuses rows of any
    /// other.
    pub fn fingerprint(&self) -> String {
        let mut hash = Fnv1a::default();
        hash.bytes(self.resolved().to_string().as_bytes());
        // Which keys run together changes the cases, not the lists: `zip` joins the fingerprint
        // (only when used, so that the fingerprints of earlier runs stand).
        for axis in self.axes.iter().filter(|a| !a.linked.is_empty()) {
            let keys: Vec<&str> = axis.members().map(|m| m.key.as_str()).collect();
            hash.bytes(format!("zip {}", keys.join(" ")).as_bytes());
        }
        self.profiles.feed(&mut hash);
        format!("{:016x}-{}", hash.finish(), self.case_count())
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
                    serde_json::to_value(self.case(self.grid.ravel(&index))).unwrap_or_default()
                })
                .collect();
            for member in axis.members() {
                let column = values
                    .iter()
                    .map(|case| json_at(case, &member.path).cloned().unwrap_or_default())
                    .collect();
                if let Some(slot) = json_at_mut(&mut resolved, &member.path) {
                    *slot = serde_json::Value::Array(column);
                }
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
    depth::check_depth(&root)?;
    reject_non_finite(&root, &mut Vec::new())?;
    let mut root = root;
    let battery_duty = battery_duty::take(&mut root, base)?;
    let output_location = |key: &str| {
        root.get("output")
            .and_then(|o| o.get(key))
            .and_then(|n| n.location)
    };
    let history_locations = [
        output_location("time_history"),
        output_location("history_every_s"),
    ];
    let objective_location = output_location("objective");
    let output: Output = match root.get("output") {
        None => Output::default(),
        Some(node) => parse_settings(node, "output")?,
    };
    let frf: FrfSettings = match root.get("frf") {
        None => FrfSettings::default(),
        Some(node) => parse_settings(node, "frf")?,
    };
    frf.validate().map_err(|e| core_error(&root, e))?;
    let axes = zip::join(root.get("zip"), find_axes(&root, &SETTINGS_KEYS)?)?;
    limit_cases(&root, &axes)?;
    let weights = weights::parse(root.get("weights"), &axes)?;
    let grid = Grid::new(axes.iter().map(|a| a.values.len()).collect());
    let design = root.get("design").cloned();
    let sensitivity = root.get("sensitivity").cloned();
    let mut document = root;
    for key in SETTINGS_KEYS {
        document.take(key);
    }
    // Each swept slot keeps only its first value: every case's build copies the document, which
    // must not carry every value of every axis (50 000 speeds would make loading quadratic).
    let document = substitute(&document, &axes, &vec![0; axes.len()]);
    let mut study = Study {
        source_name: String::new(),
        axes,
        grid,
        output,
        frf,
        document,
        profiles: Profiles::new(base),
        first: Case::default(),
        comfort: false,
        spectral: false,
        end_stops: false,
        controlled: false,
        actuated: false,
        weights,
        design,
        sensitivity,
        battery_duty,
        road_descriptions: Arc::default(),
    };
    // Every case is built and validated now, so that a bad one is reported before anything runs —
    // in parallel, the error reported being the first in sweep order whatever the threads; only
    // the first case is kept.
    study.first = study.build(0)?;
    let comfort = AtomicBool::new(study.first.metrics.iso2631);
    let spectral = AtomicBool::new(study.first.solver.method == Method::Spectral);
    let end_stops = AtomicBool::new(has_end_stops(&study.first));
    let controlled = AtomicBool::new(study.first.control.law != Law::Passive);
    let actuated = AtomicBool::new(study.first.control.law.is_active());
    let first_error = (1..study.grid.len())
        .into_par_iter()
        .find_map_first(|flat| match study.build(flat) {
            Ok(case) => {
                if case.metrics.iso2631 {
                    comfort.store(true, Ordering::Relaxed);
                }
                if case.solver.method == Method::Spectral {
                    spectral.store(true, Ordering::Relaxed);
                }
                if has_end_stops(&case) {
                    end_stops.store(true, Ordering::Relaxed);
                }
                if case.control.law != Law::Passive {
                    controlled.store(true, Ordering::Relaxed);
                }
                if case.control.law.is_active() {
                    actuated.store(true, Ordering::Relaxed);
                }
                None
            }
            Err(e) => Some(e),
        });
    if let Some(e) = first_error {
        return Err(e);
    }
    study.comfort = comfort.into_inner();
    study.spectral = spectral.into_inner();
    study.end_stops = end_stops.into_inner();
    study.controlled = controlled.into_inner();
    study.actuated = actuated.into_inner();
    history::check(&study, history_locations)?;
    objective::check(&study, objective_location)?;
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

/// A settings group (`output`, `frf`): single values only.
fn parse_settings<T: deserialize::Typed>(node: &Node, group: &str) -> Result<T, ConfigError> {
    if let Value::Map(entries) = &node.value {
        for (k, v) in entries {
            if matches!(v.value, Value::Seq(_)) {
                return Err(ConfigError::new(
                    format!("{group}.{}", k.name),
                    v.location,
                    format!("{group} settings cannot be swept; give a single value"),
                ));
            }
        }
    }
    deserialize_at(node, group)
}

/// Whether `case` has a bump or rebound stop on either suspension.
fn has_end_stops(case: &Case) -> bool {
    [&case.vehicle.front, &case.vehicle.rear]
        .iter()
        .any(|axle| axle.suspension.bump_stop.is_some() || axle.suspension.rebound_stop.is_some())
}
