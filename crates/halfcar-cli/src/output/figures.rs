//! The figures a reader of a battery-position study expects, as SVG next to the CSV files:
//! `rms_vs_position.svg`, `optimum.svg`, `optimum_histogram.svg` and, for a single case with its
//! history, `history.svg`. SVG text needs no fonts on the machine that draws it.

use std::io;
use std::path::{Path, PathBuf};

use halfcar_core::model::dof;
use halfcar_core::History;
use plotters::prelude::*;

use halfcar_study::keys::{POSITION_KEY, SPEED_KEY};
use halfcar_study::summary::Summary;
use halfcar_study::table::{Cell, Table};
use halfcar_study::Study;

use crate::output::write;

const WAVELENGTH_KEY: &str = "road.wavelength_m";
const AMPLITUDE_KEY: &str = "road.amplitude_m";
/// Panels beyond this many make a figure unreadable; it is then not drawn.
const MAX_PANELS: usize = 64;

/// One curve.
struct Series {
    label: String,
    points: Vec<(f64, f64)>,
}

/// One chart of a figure.
struct Panel {
    title: String,
    series: Vec<Series>,
}

/// Axis descriptions and scaling of a figure.
struct Axes<'a> {
    x: &'a str,
    y: &'a str,
    log_x: bool,
}

fn plot_error(e: impl std::fmt::Display) -> io::Error {
    io::Error::other(format!("cannot draw the figure: {e}"))
}

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

fn draw_panels(path: &Path, title: &str, axes: &Axes, panels: &[Panel]) -> io::Result<()> {
    let columns = (panels.len() as f64).sqrt().ceil().max(1.0) as usize;
    let rows = panels.len().div_ceil(columns).max(1);
    let (width, height) = (520 * columns as u32, 380 * rows as u32 + 40);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root.titled(title, ("sans-serif", 24)).map_err(plot_error)?;
        let areas = root.split_evenly((rows, columns));
        for (area, panel) in areas.iter().zip(panels) {
            let xs = panel
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0));
            let transform = |x: f64| if axes.log_x { x.log10() } else { x };
            let (x0, x1) = bounds(xs.map(transform));
            let (y0, y1) = bounds(
                panel
                    .series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p.1)),
            );
            let mut chart = ChartBuilder::on(area)
                .caption(&panel.title, ("sans-serif", 16))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(plot_error)?;
            let log_label = |v: &f64| format!("{:.3}", 10f64.powf(*v));
            let linear_label = |v: &f64| format!("{v:.3}");
            chart
                .configure_mesh()
                .x_desc(axes.x)
                .y_desc(axes.y)
                .x_label_formatter(if axes.log_x {
                    &log_label
                } else {
                    &linear_label
                })
                .draw()
                .map_err(plot_error)?;
            for (i, series) in panel.series.iter().enumerate() {
                let color = Palette99::pick(i).to_rgba();
                let points: Vec<(f64, f64)> = series
                    .points
                    .iter()
                    .map(|&(x, y)| (transform(x), y))
                    .collect();
                chart
                    .draw_series(LineSeries::new(
                        points.iter().copied(),
                        color.stroke_width(2),
                    ))
                    .map_err(plot_error)?
                    .label(series.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                    });
                chart
                    .draw_series(points.iter().map(|&p| Circle::new(p, 2, color.filled())))
                    .map_err(plot_error)?;
            }
            if panel.series.len() > 1 || panel.series.iter().any(|s| !s.label.is_empty()) {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .position(SeriesLabelPosition::UpperRight)
                    .draw()
                    .map_err(plot_error)?;
            }
        }
        root.present().map_err(plot_error)?;
    }
    write::atomically(path, |out| out.write_all(svg.as_bytes()))
}

/// The numeric value of axis `a` at index `i` (swept numbers), if it is one.
fn axis_value(study: &Study, a: usize, i: usize) -> Option<f64> {
    match study.axes()[a].values[i].value {
        halfcar_study::config::node::Value::Int(v) => Some(v as f64),
        halfcar_study::config::node::Value::Float(v) => Some(v),
        _ => None,
    }
}

fn scenario_title(study: &Study, axes: &[usize], index: &[usize]) -> String {
    let parts: Vec<String> = axes
        .iter()
        .map(|&a| {
            format!(
                "{} = {}",
                short(&study.axes()[a].key),
                study.axes()[a].labels[index[a]]
            )
        })
        .collect();
    if parts.is_empty() {
        "all cases".into()
    } else {
        parts.join(", ")
    }
}

/// The last part of a dotted key: `amplitude_m` for `road.amplitude_m`.
fn short(key: &str) -> &str {
    key.rsplit('.').next().unwrap_or(key)
}

/// RMS against battery position: one curve per speed, one panel per combination of the others.
fn rms_vs_position(path: &Path, study: &Study, rms: &[Option<f64>]) -> io::Result<bool> {
    let Some(position) = study.axis(POSITION_KEY) else {
        return Ok(false);
    };
    let speed = study.axis(SPEED_KEY);
    let panel_axes: Vec<usize> = (0..study.axes().len())
        .filter(|&a| a != position && Some(a) != speed)
        .collect();
    let mut panels: Vec<(Vec<usize>, Panel)> = Vec::new();
    for line in study.grid().lines_along(position) {
        let index = study.grid().unravel(line[0]);
        let key: Vec<usize> = panel_axes.iter().map(|&a| index[a]).collect();
        let label = speed
            .map(|s| format!("{} km/h", study.axes()[s].labels[index[s]]))
            .unwrap_or_default();
        let points = line
            .iter()
            .filter_map(|&flat| {
                Some((
                    axis_value(study, position, study.grid().unravel(flat)[position])?,
                    rms[flat]?,
                ))
            })
            .collect();
        let series = Series { label, points };
        match panels.iter_mut().find(|(k, _)| *k == key) {
            Some((_, panel)) => panel.series.push(series),
            None => panels.push((
                key,
                Panel {
                    title: scenario_title(study, &panel_axes, &index),
                    series: vec![series],
                },
            )),
        }
    }
    if panels.len() > MAX_PANELS {
        return Ok(false);
    }
    let panels: Vec<Panel> = panels.into_iter().map(|(_, p)| p).collect();
    let axes = Axes {
        x: "battery position from the rear axle (m)",
        y: "seat acceleration RMS (m/s²)",
        log_x: false,
    };
    draw_panels(
        path,
        "Seat acceleration RMS against battery position",
        &axes,
        &panels,
    )?;
    Ok(true)
}

fn numeric(cell: &Cell) -> Option<f64> {
    cell.as_f64().or_else(|| cell.to_text().parse().ok())
}

/// The best position against speed, or, for a sinusoid swept over wavelength, against wavelength
/// with one curve per amplitude and a panel per speed.
fn optimum_figure(path: &Path, optimum: &Table) -> io::Result<bool> {
    let column = |name: &str| optimum.columns.iter().position(|c| c == name);
    let Some(best) = column("battery_opt_m") else {
        return Ok(false);
    };
    let keys: Vec<usize> = (0..best).collect();
    let (x, log_x, x_desc, curve) = if let Some(w) = column(WAVELENGTH_KEY) {
        (w, true, "road wavelength (m)", column(AMPLITUDE_KEY))
    } else if let Some(s) = column(SPEED_KEY) {
        (s, false, "speed (km/h)", None)
    } else {
        return Ok(false);
    };
    let panel_keys: Vec<usize> = keys
        .iter()
        .copied()
        .filter(|&k| k != x && Some(k) != curve)
        .collect();
    let mut panels: Vec<(Vec<String>, Panel)> = Vec::new();
    for row in &optimum.rows {
        let (Some(xv), Some(yv)) = (numeric(&row[x]), numeric(&row[best])) else {
            continue;
        };
        let panel_key: Vec<String> = panel_keys.iter().map(|&k| row[k].to_text()).collect();
        let label = curve
            .map(|c| format!("{} = {}", short(&optimum.columns[c]), row[c].to_text()))
            .unwrap_or_default();
        let entry = match panels.iter().position(|(k, _)| *k == panel_key) {
            Some(i) => &mut panels[i].1,
            None => {
                let title: Vec<String> = panel_keys
                    .iter()
                    .map(|&k| format!("{} = {}", short(&optimum.columns[k]), row[k].to_text()))
                    .collect();
                panels.push((
                    panel_key,
                    Panel {
                        title: if title.is_empty() {
                            "best position".into()
                        } else {
                            title.join(", ")
                        },
                        series: Vec::new(),
                    },
                ));
                &mut panels.last_mut().expect("just pushed").1
            }
        };
        match entry.series.iter_mut().find(|s| s.label == label) {
            Some(s) => s.points.push((xv, yv)),
            None => entry.series.push(Series {
                label,
                points: vec![(xv, yv)],
            }),
        }
    }
    if panels.is_empty() || panels.len() > MAX_PANELS {
        return Ok(false);
    }
    for (_, panel) in &mut panels {
        for s in &mut panel.series {
            s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
    }
    let panels: Vec<Panel> = panels.into_iter().map(|(_, p)| p).collect();
    let axes = Axes {
        x: x_desc,
        y: "best battery position from the rear axle (m)",
        log_x,
    };
    draw_panels(path, "Best battery position", &axes, &panels)?;
    Ok(true)
}

/// How often each battery position is the best one over the optimum's scenarios.
fn optimum_histogram(path: &Path, study: &Study, optimum: &Table) -> io::Result<bool> {
    let (Some(position), Some(best)) = (
        study.axis(POSITION_KEY),
        optimum.columns.iter().position(|c| c == "battery_opt_m"),
    ) else {
        return Ok(false);
    };
    let positions: Vec<f64> = (0..study.axes()[position].values.len())
        .filter_map(|i| axis_value(study, position, i))
        .collect();
    let mut counts = vec![0u32; positions.len()];
    for row in &optimum.rows {
        if let Some(v) = numeric(&row[best]) {
            if let Some(i) = positions.iter().position(|&p| p == v) {
                counts[i] += 1;
            }
        }
    }
    let mut order: Vec<usize> = (0..positions.len()).collect();
    order.sort_by(|&a, &b| positions[a].total_cmp(&positions[b]));
    let max = counts.iter().copied().max().unwrap_or(1).max(1);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!(
                    "How often each battery position is best ({} scenarios)",
                    optimum.rows.len()
                ),
                ("sans-serif", 20),
            )
            .margin(14)
            .x_label_area_size(50)
            .y_label_area_size(50)
            .build_cartesian_2d((0..positions.len()).into_segmented(), 0u32..max + 1)
            .map_err(plot_error)?;
        let labels: Vec<String> = order.iter().map(|&i| format!("{}", positions[i])).collect();
        chart
            .configure_mesh()
            .x_desc("battery position from the rear axle (m)")
            .y_desc("scenarios in which it is best")
            .x_labels(positions.len().min(40))
            .x_label_formatter(&|v| match v {
                SegmentValue::CenterOf(i) | SegmentValue::Exact(i) => {
                    labels.get(*i).cloned().unwrap_or_default()
                }
                SegmentValue::Last => String::new(),
            })
            .draw()
            .map_err(plot_error)?;
        // One bar per position, left to right: drawn in that order, so that the file is the same
        // from run to run (plotters' histogram collects its bars in a hash map).
        let bars = order.iter().enumerate().map(|(k, &i)| {
            let mut bar = Rectangle::new(
                [
                    (SegmentValue::Exact(k), 0),
                    (SegmentValue::Exact(k + 1), counts[i]),
                ],
                BLUE.mix(0.7).filled(),
            );
            bar.set_margin(0, 0, 2, 2);
            bar
        });
        chart.draw_series(bars).map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    write::atomically(path, |out| out.write_all(svg.as_bytes()))?;
    Ok(true)
}

/// Seat, body heave and pitch, axles, motors and road inputs against time.
fn history_figure(path: &Path, history: &History) -> io::Result<()> {
    let channel = |pick: &dyn Fn(usize) -> f64, label: &str| Series {
        label: label.to_owned(),
        points: (0..history.t.len())
            .map(|k| (history.t[k], pick(k)))
            .collect(),
    };
    let state = |i: usize| move |k: usize| history.states[k][i];
    let panels = vec![
        Panel {
            title: "seat acceleration (m/s²)".into(),
            series: vec![channel(&|k| history.accelerations[k][dof::SEAT], "seat")],
        },
        Panel {
            title: "body heave and seat (m)".into(),
            series: vec![
                channel(&state(dof::BODY), "body"),
                channel(&state(dof::SEAT), "seat"),
            ],
        },
        Panel {
            title: "body pitch (rad)".into(),
            series: vec![channel(&state(dof::PITCH), "pitch")],
        },
        Panel {
            title: "unsprung masses (m)".into(),
            series: vec![
                channel(&state(dof::FRONT_UNSPRUNG), "front"),
                channel(&state(dof::REAR_UNSPRUNG), "rear"),
            ],
        },
        Panel {
            title: "in-wheel motors (m)".into(),
            series: vec![
                channel(&state(dof::FRONT_MOTOR), "front"),
                channel(&state(dof::REAR_MOTOR), "rear"),
            ],
        },
        Panel {
            title: "road input (m)".into(),
            series: vec![
                channel(&|k| history.road[k].front, "front"),
                channel(&|k| history.road[k].rear, "rear"),
            ],
        },
    ];
    // A line of every output point is as fine as the eye sees: thin to about 4000 points.
    let stride = history.t.len().div_ceil(4000).max(1);
    let panels: Vec<Panel> = panels
        .into_iter()
        .map(|p| Panel {
            title: p.title,
            series: p
                .series
                .into_iter()
                .map(|s| Series {
                    label: s.label,
                    points: s.points.into_iter().step_by(stride).collect(),
                })
                .collect(),
        })
        .collect();
    let axes = Axes {
        x: "time (s)",
        y: "",
        log_x: false,
    };
    draw_panels(path, "Time histories", &axes, &panels)
}

/// Draws every figure the run calls for into `dir`; returns the files written.
pub fn draw(
    dir: &Path,
    study: &Study,
    rms: &[Option<f64>],
    summary: &Summary,
    history: Option<&History>,
) -> io::Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let path = dir.join("rms_vs_position.svg");
    if rms_vs_position(&path, study, rms)? {
        written.push(path);
    }
    if let Some(optimum) = &summary.optimum {
        let path = dir.join("optimum.svg");
        if optimum_figure(&path, optimum)? {
            written.push(path);
        }
        if study.axis(WAVELENGTH_KEY).is_some() {
            let path = dir.join("optimum_histogram.svg");
            if optimum_histogram(&path, study, optimum)? {
                written.push(path);
            }
        }
    }
    if let Some(history) = history {
        let path = dir.join("history.svg");
        history_figure(&path, history)?;
        written.push(path);
    }
    Ok(written)
}
