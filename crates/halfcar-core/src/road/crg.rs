//! A road cut from an ASAM OpenCRG surface: the heights along the reference line at a lateral
//! offset `v`, driven exactly like a measured profile (linear between the file's stations).

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::road::profile::Stations;

/// A longitudinal cut of an OpenCRG road surface (`road.kind: crg`).
///
/// The loader reads the file and fills `stations` with the cut's heights at every u station
/// (the grid's heights interpolated linearly across v, plus the reference line's own elevation
/// and banking); from there it is the `profile` kind: heights relative to the first station,
/// every station a breakpoint, the rear axle on the same track.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CrgRoad {
    /// Label of the road in the results (`road.name`); optional.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The `.crg` file, as configured (a relative path is taken from the configuration's folder).
    pub file: String,
    /// Lateral offset of the cut from the reference line, m; positive to the left (OpenCRG's v).
    pub v_m: f64,
    /// How much of the road to drive, m; `None`: all of it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// The cut's stations, relative to the first: filled by the loader from `file`.
    #[serde(skip)]
    pub stations: Arc<Stations>,
}

impl Default for CrgRoad {
    fn default() -> Self {
        Self {
            name: None,
            file: String::new(),
            v_m: 0.0,
            length_m: None,
            stations: Arc::new(Stations::default()),
        }
    }
}
