//! One case from its document: the defaults, the given keys laid over them, and the road.

use halfcar_core::Case;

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
    }
    let mut case: Case = deserialize_over(&rest, "", Some(defaults))?;
    if let Some(road) = road {
        case.road = parse_road(&road, profiles)?;
    }
    Ok(case)
}
