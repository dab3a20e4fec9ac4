//! The distinct roads of a study: one per combination of its swept road keys (a road list's
//! `road.name`, or swept keys under `road.`), each described once (`halfcar road`, and the
//! `iri_m_km` column of `results.csv` where roads are swept).

use halfcar_core::road::describe::{describe, RoadDescription};
use halfcar_core::Road;

use crate::config::Study;
use crate::sub_sweep::SubSweep;

/// One road of a study.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyRoad {
    /// The swept road keys and this road's label under each (empty when roads are not swept).
    pub keys: Vec<(String, String)>,
    /// The road, as every case that drives it has it.
    pub road: Road,
}

/// Each of the study's roads described, in the order of [`study_roads`]: computed once, on first
/// use, and shared by every clone of the study.
pub fn descriptions(study: &Study) -> &[RoadDescription] {
    study.road_descriptions.get_or_init(|| {
        study_roads(study)
            .iter()
            .map(|r| describe(&r.road))
            .collect()
    })
}

/// Whether the swept key `key` chooses the road.
pub fn is_road_key(key: &str) -> bool {
    key == "road" || key.starts_with("road.")
}

/// The swept keys that choose the road, and their combinations.
pub fn road_sweep(study: &Study) -> SubSweep {
    SubSweep::of(study, is_road_key)
}

/// Whether the study drives more than one road configuration (some road key is swept).
pub fn sweeps_roads(study: &Study) -> bool {
    !road_sweep(study).axes.is_empty()
}

/// Every distinct road of the study, in sweep order (the last swept road key fastest).
pub fn study_roads(study: &Study) -> Vec<StudyRoad> {
    let roads = road_sweep(study);
    (0..roads.len())
        .map(|r| StudyRoad {
            keys: roads.labels(study, r),
            road: study.case(roads.case_of(study, r)).road,
        })
        .collect()
}

/// The index in [`study_roads`] of the road case `flat` drives.
pub fn road_index(study: &Study, flat: usize) -> usize {
    road_sweep(study).combination_of(study, flat)
}

/// What `halfcar road --json` prints (and `halfcar.road` returns): one object for a study of one
/// road, a list of one object per road where roads are swept. Each object holds the swept road
/// keys with this road's labels, the road's `kind` (and `name`, when it has one), and its
/// description: `length_m`, `rms_height_m`, `iri_m_km`, `iso8608_class`, `psd_gd0_m3`.
pub fn roads_json(study: &Study) -> serde_json::Value {
    let objects: Vec<serde_json::Value> = study_roads(study)
        .iter()
        .zip(descriptions(study))
        .map(|(road, description)| road_json(road, description))
        .collect();
    if sweeps_roads(study) {
        serde_json::Value::Array(objects)
    } else {
        objects.into_iter().next().unwrap_or_default()
    }
}

fn road_json(road: &StudyRoad, description: &RoadDescription) -> serde_json::Value {
    let mut object = serde_json::Map::new();
    for (key, label) in &road.keys {
        object.insert(key.clone(), serde_json::Value::String(label.clone()));
    }
    let configured = serde_json::to_value(&road.road).unwrap_or_default();
    // The name, unless a road list's `road.name` already says it.
    let named = road.keys.iter().any(|(k, _)| k == "road.name");
    for key in ["kind", "name"] {
        match configured.get(key) {
            Some(_) if key == "name" && named => {}
            Some(value) => {
                object.insert(key.to_owned(), value.clone());
            }
            None => {}
        }
    }
    if let serde_json::Value::Object(described) =
        serde_json::to_value(description).unwrap_or_default()
    {
        object.extend(described);
    }
    serde_json::Value::Object(object)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_road_list_and_swept_road_keys_give_one_road_per_combination_whatever_else_is_swept() {
        let study = Study::from_yaml(
            "road:\n  kind: sine\n  amplitude_m: [0.01, 0.02]\n  wavelength_m: [2, 5, 10]\nspeed_kmh: [30, 60]\n",
            "<test>",
        )
        .unwrap();
        let roads = study_roads(&study);
        assert_eq!(roads.len(), 6);
        assert_eq!(
            roads[4].keys,
            [
                ("road.amplitude_m".to_owned(), "0.02".to_owned()),
                ("road.wavelength_m".to_owned(), "5".to_owned())
            ]
        );
        for flat in 0..study.case_count() {
            assert_eq!(study.case(flat).road, roads[road_index(&study, flat)].road);
        }
        let json = roads_json(&study);
        assert_eq!(json.as_array().map(Vec::len), Some(6));
        assert_eq!(json[4]["road.wavelength_m"], "5");
        assert_eq!(json[4]["kind"], "sine");
        // a sinusoid of amplitude A has the RMS A/√2
        let rms = json[4]["rms_height_m"].as_f64().unwrap();
        assert!((rms - 0.02 / 2f64.sqrt()).abs() < 1e-4, "{rms}");

        let single = Study::from_yaml("speed_kmh: [30, 60]\n", "<test>").unwrap();
        let json = roads_json(&single);
        assert_eq!(json["kind"], "sine_squared");
        assert_eq!(json["length_m"], 140.0);
        assert!(json.get("iso8608_class").is_some());
    }
}
