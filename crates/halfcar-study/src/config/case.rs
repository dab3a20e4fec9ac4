//! One case from its document: the defaults, the given keys laid over them, and the road.

use halfcar_core::{Case, Method};

use crate::config::deserialize::deserialize_over;
use crate::config::error::ConfigError;
use crate::config::node::Node;
use crate::config::profile::Profiles;
use crate::config::road::parse_road;

pub(crate) fn deserialize_case(document: &Node, profiles: &Profiles) -> Result<Case, ConfigError> {
    let mut rest = document.clone();
    let road = rest.take("road");
    let mut defaults = serde_json::to_value(Case::default()).unwrap_or_default();
    if let serde_json::Value::Object(map) = &mut defaults {
        map.remove("road");
        if asks_for_a_tolerance(document) {
            // A tolerance and no method: the adaptive default, not RK4, which has no tolerance.
            if let Some(serde_json::Value::Object(solver)) = map.get_mut("solver") {
                solver.insert("method".into(), Method::ADAPTIVE_DEFAULT.as_str().into());
            }
        }
    }
    let mut case: Case = deserialize_over(&rest, "", Some(defaults))?;
    if let Some(road) = road {
        case.road = parse_road(&road, profiles)?;
    }
    Ok(case)
}

/// Whether the document's `solver` gives `rtol` or `atol` but no `method`.
fn asks_for_a_tolerance(document: &Node) -> bool {
    document.get("solver").is_some_and(|solver| {
        solver.get("method").is_none()
            && (solver.get("rtol").is_some() || solver.get("atol").is_some())
    })
}
