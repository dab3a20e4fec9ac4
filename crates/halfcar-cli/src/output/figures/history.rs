//! `history.svg`: a single case's ride against time — seat, body heave and pitch, axles, motors
//! and the road under each tyre — under a title that says which case it is.

use std::io;
use std::path::Path;

use halfcar_core::model::dof;
use halfcar_core::{History, Road};
use halfcar_study::Study;

use crate::output::figures::panels::{self, Figure, Panel, Series, SharedY};
use crate::output::history::FIGURE_POINTS;

/// The road in words: its name, or its kind.
fn road_words(road: &Road) -> String {
    if let Some(name) = road.name() {
        return format!("road \"{name}\"");
    }
    match road {
        Road::SineSquared(_) => "speed humps",
        Road::Sine(_) => "sinusoidal road",
        Road::Iso8608(_) => "ISO 8608 random road",
        Road::Profile(_) => "measured profile",
        Road::Crg(_) => "OpenCRG road",
    }
    .into()
}

/// Draws `history` of `study`'s single case to `path`.
pub fn history(path: &Path, study: &Study, history: &History) -> io::Result<()> {
    // A line of every output point is no finer to the eye than one of a few thousand.
    let stride = history.t.len().div_ceil(FIGURE_POINTS).max(1);
    let channel = |pick: &dyn Fn(usize) -> f64, label: &str| Series {
        label: label.to_owned(),
        points: (0..history.t.len())
            .step_by(stride)
            .map(|k| (history.t[k], pick(k)))
            .collect(),
        marks: Vec::new(),
        scatter: false,
    };
    let state = |i: usize| move |k: usize| history.states[k][i];
    let panel = |title: &str, series: Vec<Series>| Panel {
        title: title.into(),
        series,
        axes: None,
    };
    let panels = vec![
        panel(
            "seat acceleration (m/s²)",
            vec![channel(&|k| history.accelerations[k][dof::SEAT], "seat")],
        ),
        panel(
            "body heave and seat (m)",
            vec![
                channel(&state(dof::BODY), "body"),
                channel(&state(dof::SEAT), "seat"),
            ],
        ),
        panel(
            "body pitch, rear up (rad)",
            vec![channel(&state(dof::PITCH), "pitch")],
        ),
        panel(
            "unsprung masses (m)",
            vec![
                channel(&state(dof::FRONT_UNSPRUNG), "front"),
                channel(&state(dof::REAR_UNSPRUNG), "rear"),
            ],
        ),
        panel(
            "in-wheel motors (m)",
            vec![
                channel(&state(dof::FRONT_MOTOR), "front"),
                channel(&state(dof::REAR_MOTOR), "rear"),
            ],
        ),
        panel(
            "road under each tyre (m)",
            vec![
                channel(&|k| history.road[k].front, "front"),
                channel(&|k| history.road[k].rear, "rear"),
            ],
        ),
    ];
    let case = study.first_case();
    let source = Path::new(&study.source_name)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| study.source_name.clone());
    let figure = Figure {
        title: format!(
            "Time history of {source}: {} at {} km/h, battery at {} m",
            road_words(&case.road),
            case.speed_kmh,
            case.vehicle.battery.position_m
        ),
        x: "time (s)".into(),
        y: String::new(),
        log_x: false,
        dots: false,
        columns: Some(2),
        shared_y: SharedY::No,
    };
    panels::draw(path, &figure, &panels)
}
