//! `rms_vs_position.svg` (each case's objective, the seat RMS by default, against battery position, a curve per speed, a
//! panel per combination of the other swept keys) and `position_mean.svg` (the RMS averaged over
//! the speeds: the study's headline answer), each curve's least value marked.

use std::io;
use std::path::Path;

use halfcar_study::keys::{POSITION_KEY, SPEED_KEY};
use halfcar_study::objective::mean_column;
use halfcar_study::table::Table;
use halfcar_study::Study;

use crate::output::figures::panels::{self, Figure, Panel, Series, SharedY};
use crate::output::figures::style::{axis_label, key_name, key_value, metric_axis, metric_title};
use crate::output::figures::{axis_value, numeric, MAX_PANELS};

/// The x axis of both figures.
const POSITION_AXIS: &str = "battery position from the rear axle (m)";

/// Curves of more labels than this are not told apart by colour: the key is then a panel key.
const MAX_CURVES: usize = 10;

/// Points gathered into panels (by the values of the panel keys, in order of first appearance)
/// and curves (by label).
#[derive(Default)]
struct Gathered {
    panels: Vec<(Vec<String>, Panel)>,
}

impl Gathered {
    fn add(
        &mut self,
        panel: Vec<String>,
        title: impl FnOnce() -> String,
        label: String,
        point: (f64, f64),
    ) {
        let entry = match self.panels.iter().position(|(k, _)| *k == panel) {
            Some(i) => &mut self.panels[i].1,
            None => {
                self.panels.push((
                    panel,
                    Panel {
                        title: title(),
                        series: Vec::new(),
                        axes: None,
                    },
                ));
                &mut self.panels.last_mut().expect("just pushed").1
            }
        };
        match entry.series.iter_mut().find(|s| s.label == label) {
            Some(s) => s.points.push(point),
            None => entry.series.push(Series {
                label,
                points: vec![point],
                marks: Vec::new(),
                scatter: false,
            }),
        }
    }

    /// The panels with each curve sorted in x and its least value marked; `None` when there are
    /// none or too many to read.
    fn finish(self) -> Option<Vec<Panel>> {
        if self.panels.is_empty() || self.panels.len() > MAX_PANELS {
            return None;
        }
        let mut panels: Vec<Panel> = self.panels.into_iter().map(|(_, p)| p).collect();
        for s in panels.iter_mut().flat_map(|p| &mut p.series) {
            s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
            s.mark_least();
        }
        Some(panels)
    }
}

/// Panels per row: with two panel keys or more, one per value of the last when that makes rows of
/// a few, so that the panels form a table, each row one value of the keys before it; a square
/// otherwise.
fn columns(panel_keys: usize, values_of_last_key: usize, panels: usize) -> Option<usize> {
    (panel_keys >= 2 && panels > 3 && (2..=8).contains(&values_of_last_key))
        .then_some(values_of_last_key)
}

/// What the title says of the shared scales (rows share: see [`SharedY::Rows`]).
fn title_suffix(panels: usize, columns: Option<usize>) -> &'static str {
    let columns = columns.unwrap_or_else(|| (panels as f64).sqrt().ceil() as usize);
    match panels {
        0..=1 => "",
        _ if columns < panels => " (the panels of a row share their scale)",
        _ => " (the panels share their scale)",
    }
}

/// RMS against battery position: one curve per speed, one panel per combination of the others.
pub fn rms_vs_position(path: &Path, study: &Study, rms: &[Option<f64>]) -> io::Result<bool> {
    let Some(position) = study.axis(POSITION_KEY) else {
        return Ok(false);
    };
    let speed = study.axis(SPEED_KEY);
    let panel_axes: Vec<usize> = (0..study.axes().len())
        .filter(|&a| a != position && Some(a) != speed)
        .collect();
    let mut gathered = Gathered::default();
    for (flat, &rms) in rms.iter().enumerate() {
        let index = study.grid().unravel(flat);
        let (Some(x), Some(y)) = (axis_value(study, position, index[position]), rms) else {
            continue;
        };
        let label = |a: usize| axis_label(&study.axes()[a], index[a]);
        let key = panel_axes
            .iter()
            .map(|&a| study.axes()[a].labels[index[a]].clone())
            .collect();
        let title = || {
            panel_axes
                .iter()
                .map(|&a| label(a))
                .collect::<Vec<_>>()
                .join(", ")
        };
        gathered.add(key, title, speed.map(label).unwrap_or_default(), (x, y));
    }
    let Some(panels) = gathered.finish() else {
        return Ok(false);
    };
    let last = panel_axes
        .last()
        .map_or(1, |&a| study.axes()[a].values.len());
    let columns = columns(panel_axes.len(), last, panels.len());
    let objective = &study.output.objective;
    let figure = Figure {
        title: format!(
            "{} against battery position{}",
            metric_title(objective),
            title_suffix(panels.len(), columns)
        ),
        x: POSITION_AXIS.into(),
        y: metric_axis(objective),
        log_x: false,
        dots: true,
        columns,
        shared_y: SharedY::Rows,
    };
    panels::draw(path, &figure, &panels)?;
    Ok(true)
}

/// `position_mean.csv` drawn: the mean RMS over the speeds against battery position, a curve per
/// value of the last other key (a road, say) when it has few, a panel per combination of the rest.
pub fn position_mean(path: &Path, mean: &Table, objective: &str, over: &str) -> io::Result<bool> {
    let column = |name: &str| mean.columns.iter().position(|c| c == name);
    let (Some(position), Some(value)) = (column(POSITION_KEY), column(&mean_column(objective)))
    else {
        return Ok(false);
    };
    let others: Vec<usize> = (0..position).collect();
    let distinct = |c: usize| {
        let mut seen: Vec<String> = Vec::new();
        for row in &mean.rows {
            let t = row[c].to_text();
            if !seen.contains(&t) {
                seen.push(t);
            }
        }
        seen.len()
    };
    let curve = others
        .last()
        .copied()
        .filter(|&c| distinct(c) <= MAX_CURVES);
    let panel_keys: Vec<usize> = others
        .iter()
        .copied()
        .filter(|&c| Some(c) != curve)
        .collect();
    let mut gathered = Gathered::default();
    for row in &mean.rows {
        let (Some(x), Some(y)) = (numeric(&row[position]), numeric(&row[value])) else {
            continue;
        };
        let label = |c: usize| key_value(&mean.columns[c], &row[c].to_text());
        let key = panel_keys.iter().map(|&c| row[c].to_text()).collect();
        let title = || {
            panel_keys
                .iter()
                .map(|&c| label(c))
                .collect::<Vec<_>>()
                .join(", ")
        };
        gathered.add(key, title, curve.map(label).unwrap_or_default(), (x, y));
    }
    let Some(panels) = gathered.finish() else {
        return Ok(false);
    };
    let last = panel_keys.last().map_or(1, |&c| distinct(c));
    let columns = columns(panel_keys.len(), last, panels.len());
    let curves = match curve {
        Some(c) if panels.len() == 1 => format!(", a curve per {}", key_name(&mean.columns[c])),
        _ => String::new(),
    };
    let figure = Figure {
        title: format!(
            "{} {over}{curves}{}",
            metric_title(objective),
            title_suffix(panels.len(), columns)
        ),
        x: POSITION_AXIS.into(),
        y: format!("mean {}", metric_axis(objective)),
        log_x: false,
        dots: true,
        columns,
        shared_y: SharedY::Rows,
    };
    panels::draw(path, &figure, &panels)?;
    Ok(true)
}
