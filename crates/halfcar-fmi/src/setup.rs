//! What an FMU is made of: one vehicle of a halfcar configuration, its road built in or
//! (`road.kind: external`) given through the FMU's inputs, and the configuration keys it
//! exposes as parameters.

use std::path::Path;

use halfcar_core::Case;
use halfcar_study::config::error::ConfigError;
use halfcar_study::config::node::{Node, Value};
use halfcar_study::config::{read_document, Study, EXTERNAL_ROAD};
use halfcar_study::key_reference::key_reference;

/// A parameter's value: a number, a switch or a name (`model.seat_offset`).
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    /// A number (FMI `Real`).
    Real(f64),
    /// A switch (FMI `Boolean`).
    Boolean(bool),
    /// A name (FMI `String`).
    Text(String),
}

impl Start {
    /// The value as the configuration writes it.
    fn value(&self) -> Value {
        match self {
            Start::Real(x) => Value::Float(*x),
            Start::Boolean(b) => Value::Bool(*b),
            Start::Text(s) => Value::Str(s.clone()),
        }
    }
}

/// One configuration key exposed as an FMU parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// The dotted key (`vehicle.front.suspension.spring.linear`): the variable's name.
    pub key: String,
    /// The key split at its dots.
    path: Vec<String>,
    /// The configured value.
    pub start: Start,
    /// Its unit, as `halfcar keys` gives it; empty for none.
    pub unit: &'static str,
    /// What it sets, as `halfcar keys` says it.
    pub description: String,
    /// Whether it may change during a simulation (between communication steps, or in an event).
    pub tunable: bool,
}

/// An FMU's configuration, validated.
#[derive(Clone, Debug)]
pub struct Setup {
    study: Study,
    /// Whether the road comes from the inputs (`road.kind: external`).
    pub external_road: bool,
    /// The parameters, in the order of `halfcar keys`.
    pub parameters: Vec<Parameter>,
}

impl Setup {
    /// Reads and validates the configuration file at `path`.
    pub fn from_file(path: &Path) -> Result<Setup, ConfigError> {
        let name = path.display().to_string();
        let root = read_document(path)?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Setup::from_node_in(root, &base, &name)
    }

    /// Validates a parsed configuration whose road profiles are found relative to `base`.
    pub fn from_node_in(root: Node, base: &Path, source_name: &str) -> Result<Setup, ConfigError> {
        let mut root = root;
        let external_road = take_external_road(&mut root).map_err(|e| e.in_source(source_name))?;
        let study = Study::from_node_in(root, base, source_name)?;
        if study.case_count() != 1 {
            return Err(ConfigError::new(
                study.axis_keys().first().copied().unwrap_or(""),
                None,
                format!(
                    "an FMU is one vehicle, but this configuration sweeps {}: give each key one \
                     value (the FMU's parameters change them)",
                    study.axis_keys().join(", ")
                ),
            )
            .in_source(source_name));
        }
        let parameters = parameters_of(study.first_case());
        Ok(Setup {
            study,
            external_road,
            parameters,
        })
    }

    /// The configured case (its road a placeholder when the road is external).
    pub fn case(&self) -> &Case {
        self.study.first_case()
    }

    /// The case with each parameter at `values` (in the order of [`Setup::parameters`]),
    /// built and validated; an error names the key.
    pub fn case_with(&self, values: &[Start]) -> Result<Case, ConfigError> {
        let changed: Vec<(&[String], Value)> = self
            .parameters
            .iter()
            .zip(values)
            .filter(|(p, v)| p.start != **v)
            .map(|(p, v)| (p.path.as_slice(), v.value()))
            .collect();
        if changed.is_empty() {
            return Ok(self.case().clone());
        }
        self.study.case_with_values(0, &changed)
    }
}

/// Takes an external road out of `root` (so that the rest loads as a configuration of
/// halfcar's own, with its default road as an unused placeholder); whether there was one.
fn take_external_road(root: &mut Node) -> Result<bool, ConfigError> {
    let Some(road) = root.get("road") else {
        return Ok(false);
    };
    let Value::Map(entries) = &road.value else {
        return Ok(false);
    };
    let is_external = entries
        .iter()
        .any(|(k, v)| k.name == "kind" && matches!(&v.value, Value::Str(s) if s == EXTERNAL_ROAD));
    if !is_external {
        return Ok(false);
    }
    if let Some((key, _)) = entries
        .iter()
        .find(|(k, _)| k.name != "kind" && k.name != "name")
    {
        return Err(ConfigError::new(
            format!("road.{}", key.name),
            key.location,
            format!(
                "an external road takes no `{}`: the FMU's inputs u_front_m, u_rear_m, \
                 u_front_rate_m_s and u_rear_rate_m_s give it (only `kind` and `name` belong here)",
                key.name
            ),
        ));
    }
    root.take("road");
    Ok(true)
}

/// The keys an FMU exposes: every `vehicle.` and `model.` key the case has a value for, and
/// `speed_kmh`, at the case's values.
fn parameters_of(case: &Case) -> Vec<Parameter> {
    let values = serde_json::to_value(case).unwrap_or_default();
    key_reference()
        .into_iter()
        .filter(|k| {
            k.road_kind.is_none()
                && (k.key.starts_with("vehicle.")
                    || k.key.starts_with("model.")
                    || k.key == "speed_kmh")
        })
        .filter_map(|k| {
            let path: Vec<String> = k.key.split('.').map(str::to_owned).collect();
            let start = match path.iter().try_fold(&values, |v, segment| v.get(segment))? {
                serde_json::Value::Number(n) => Start::Real(n.as_f64()?),
                serde_json::Value::Bool(b) => Start::Boolean(*b),
                serde_json::Value::String(s) => Start::Text(s.clone()),
                _ => return None,
            };
            let tunable = is_element_term(&path);
            Some(Parameter {
                key: k.key,
                path,
                start,
                unit: k.unit,
                description: k.description,
                tunable,
            })
        })
        .collect()
}

/// Whether `path` is a spring's or a damper's coefficient (`….spring.linear`, `….damper.cubic`):
/// the parameters that may change while the car rides (its masses, geometry and switches fix
/// the equilibrium it starts from).
fn is_element_term(path: &[String]) -> bool {
    match path {
        [.., element, term] => {
            matches!(element.as_str(), "spring" | "damper")
                && matches!(term.as_str(), "linear" | "cubic")
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_study::config::yaml::parse;

    fn setup(text: &str) -> Result<Setup, ConfigError> {
        Setup::from_node_in(parse(text).unwrap(), Path::new(""), "<string>")
    }

    #[test]
    fn the_parameters_are_the_vehicle_and_model_keys_at_their_configured_values() {
        let s = setup("vehicle: {battery: {position_m: 1.2}}\nspeed_kmh: 30\n").unwrap();
        assert!(!s.external_road);
        let find = |key: &str| s.parameters.iter().find(|p| p.key == key).cloned();
        let battery = find("vehicle.battery.position_m").unwrap();
        assert_eq!(battery.start, Start::Real(1.2));
        assert_eq!((battery.unit, battery.tunable), ("m", false));
        assert_eq!(find("speed_kmh").unwrap().start, Start::Real(30.0));
        assert_eq!(find("model.nonlinear").unwrap().start, Start::Boolean(true));
        assert_eq!(
            find("model.seat_offset").unwrap().start,
            Start::Text("signed".into())
        );
        let spring = find("vehicle.front.suspension.spring.linear").unwrap();
        assert!(spring.tunable);
        assert_eq!(spring.unit, "N/m");
        // No stop is configured: none of its keys is a parameter.
        assert!(find("vehicle.front.suspension.bump_stop.clearance_m").is_none());
        assert!(s.parameters.iter().all(|p| !p.key.starts_with("road.")));
    }

    #[test]
    fn a_changed_parameter_changes_the_case_and_a_bad_one_is_refused_by_name() {
        let s = setup("speed_kmh: 30\n").unwrap();
        let mut values: Vec<Start> = s.parameters.iter().map(|p| p.start.clone()).collect();
        assert_eq!(&s.case_with(&values).unwrap(), s.case());
        let at = s
            .parameters
            .iter()
            .position(|p| p.key == "vehicle.battery.position_m")
            .unwrap();
        values[at] = Start::Real(1.9);
        assert_eq!(
            s.case_with(&values).unwrap().vehicle.battery.position_m,
            1.9
        );
        values[at] = Start::Real(f64::NAN);
        let error = s.case_with(&values).unwrap_err();
        assert_eq!(error.path, "vehicle.battery.position_m");
    }

    #[test]
    fn an_external_road_has_no_keys_of_its_own_and_an_fmu_sweeps_nothing() {
        let s = setup("road: {kind: external, name: test rig}\n").unwrap();
        assert!(s.external_road);
        let error = setup("road: {kind: external, height_m: 0.1}\n").unwrap_err();
        assert_eq!(error.path, "road.height_m");
        assert!(error.to_string().contains("inputs"), "{error}");
        let error = setup("speed_kmh: [30, 60]\n").unwrap_err();
        assert!(error.to_string().contains("one vehicle"), "{error}");
        // halfcar's own rides refuse the external road.
        let error = Study::from_yaml("road: {kind: external}\n", "<string>").unwrap_err();
        assert!(error.to_string().contains("halfcar fmu"), "{error}");
    }
}
