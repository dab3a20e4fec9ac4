//! The `road:` mapping: its `kind` chooses the road, the other keys are that kind's.

use halfcar_core::{CrgRoad, ProfileRoad, Road};

use crate::config::deserialize::deserialize_at;
use crate::config::error::ConfigError;
use crate::config::node::{Node, Value};
use crate::config::profile::Profiles;
use crate::config::suggest::nearest;

/// The road kinds a configuration may name (`road.kind`).
pub const ROAD_KINDS: [&str; 5] = ["sine_squared", "sine", "iso8608", "profile", "crg"];

/// The road kind of an FMU whose road comes from its inputs (`halfcar fmu`): no ride of
/// halfcar's own can take it.
pub const EXTERNAL_ROAD: &str = "external";

/// A road mapping: `kind` (default `sine_squared`) chooses the profile; the other keys are that
/// profile's. Parsed here rather than by serde's tagged enum so that errors keep their key path.
pub(crate) fn parse_road(node: &Node, profiles: &Profiles) -> Result<Road, ConfigError> {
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
    let kind = match rest.take("kind") {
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
        "crg" => {
            let mut road: CrgRoad = deserialize_at(&rest, "road")?;
            let at = node.get("file").and_then(|f| f.location).or(node.location);
            if road.file.is_empty() {
                return Err(ConfigError::new(
                    "road.file",
                    at,
                    "a crg road needs `file`: an ASAM OpenCRG surface (.crg), cut at `v_m`",
                ));
            }
            if !road.v_m.is_finite() {
                let at = node.get("v_m").and_then(|v| v.location).or(at);
                return Err(ConfigError::new(
                    "road.v_m",
                    at,
                    format!("road.v_m = {} must be a finite lateral offset, m", road.v_m),
                ));
            }
            let surface = profiles
                .crg_surface(&road.file)
                .map_err(|message| ConfigError::new("road.file", at, message))?;
            let (right, left) = surface.v_span();
            if !(right..=left).contains(&road.v_m) {
                return Err(ConfigError::new(
                    "road.v_m",
                    node.get("v_m").and_then(|v| v.location).or(at),
                    format!(
                        "v_m = {} m lies outside the surface in {}, whose long sections span \
                         v = {right} … {left} m (positive to the left); choose an offset within it",
                        road.v_m, road.file
                    ),
                ));
            }
            road.stations = profiles
                .crg_cut(&road.file, road.v_m)
                .map_err(|message| ConfigError::new("road.file", at, message))?;
            Ok(Road::Crg(road))
        }
        EXTERNAL_ROAD => Err(ConfigError::new(
            "road.kind",
            node.get("kind").and_then(|k| k.location),
            format!(
                "`external` is the road of an FMU, set through its inputs u_front_m, u_rear_m, \
                 u_front_rate_m_s and u_rear_rate_m_s (`halfcar fmu`); a ride of halfcar's own \
                 needs a road it can drive: {}",
                ROAD_KINDS.join(", ")
            ),
        )),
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
