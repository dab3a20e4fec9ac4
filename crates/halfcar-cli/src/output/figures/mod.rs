//! The figures a reader of a battery-position study expects, as SVG next to the CSV files:
//! `rms_vs_position.svg`, `position_mean.svg`, `optimum.svg`, `optimum_histogram.svg` and, for a
//! single case with its history, `history.svg` (and `frf.svg` of `halfcar frf`). SVG text needs
//! no fonts on the machine that draws it.

pub mod battery_fds;
pub mod frf;
mod history;
mod optimum;
mod panels;
pub mod pareto;
mod position;
pub mod sensitivity;
mod style;
mod ticks;

use std::io;
use std::path::{Path, PathBuf};

use halfcar_core::History;
use halfcar_study::keys::POSITION_KEY;
use halfcar_study::summary::Summary;
use halfcar_study::table::{averaged_axes, Cell};
use halfcar_study::Study;

/// The sinusoid's keys, for the figures of a wavelength sweep.
const WAVELENGTH_KEY: &str = "road.wavelength_m";
const AMPLITUDE_KEY: &str = "road.amplitude_m";

/// Panels beyond this many make a figure unreadable; it is then not drawn.
const MAX_PANELS: usize = 64;

/// Draws every figure the run calls for into `dir`; returns the files written.
pub fn draw(
    dir: &Path,
    study: &Study,
    rms: &[Option<f64>],
    summary: &Summary,
    history: Option<&History>,
) -> io::Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let mut keep = |drawn: bool, path: PathBuf| {
        if drawn {
            written.push(path);
        }
    };
    let path = dir.join("rms_vs_position.svg");
    keep(position::rms_vs_position(&path, study, rms)?, path);
    if let Some(mean) = &summary.position_mean {
        let path = dir.join("position_mean.svg");
        let averaged: Vec<String> = averaged_axes(study)
            .into_iter()
            .map(|a| style::axis_name(&study.axes()[a]))
            .collect();
        let over = if study.weights().any() {
            format!("weighted over {}", averaged.join(" and "))
        } else {
            format!("averaged over {}", averaged.join(" and "))
        };
        keep(
            position::position_mean(&path, mean, &summary.objective, &over)?,
            path,
        );
    }
    if let Some(optimum) = &summary.optimum {
        let range = swept_positions(study);
        let path = dir.join("optimum.svg");
        keep(optimum::optimum(&path, optimum, range)?, path);
        if study.axis(WAVELENGTH_KEY).is_some() {
            let path = dir.join("optimum_histogram.svg");
            keep(optimum::histogram(&path, study, optimum)?, path);
        }
    }
    if let Some(history) = history {
        let path = dir.join("history.svg");
        history::history(&path, study, history)?;
        keep(true, path);
    }
    Ok(written)
}

/// The numeric value of axis `a` at index `i` (swept numbers), if it is one.
fn axis_value(study: &Study, a: usize, i: usize) -> Option<f64> {
    match study.axes()[a].values[i].value {
        halfcar_study::config::node::Value::Int(v) => Some(v as f64),
        halfcar_study::config::node::Value::Float(v) => Some(v),
        _ => None,
    }
}

/// The swept battery positions, ascending.
fn swept_positions(study: &Study) -> Vec<f64> {
    let Some(position) = study.axis(POSITION_KEY) else {
        return Vec::new();
    };
    let mut values: Vec<f64> = (0..study.axes()[position].values.len())
        .filter_map(|i| axis_value(study, position, i))
        .collect();
    values.sort_by(f64::total_cmp);
    values
}

/// A table cell as a number, if it holds one.
fn numeric(cell: &Cell) -> Option<f64> {
    cell.as_f64().or_else(|| cell.to_text().parse().ok())
}
