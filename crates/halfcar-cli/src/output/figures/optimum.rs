//! `optimum.svg` (the best battery position against speed, or against wavelength for a sinusoid
//! sweep: the refined optimum where there is one, the grid's best marked, optima at an end of the
//! swept positions flagged) and `optimum_histogram.svg` (how often each position is best, the
//! ends of the range told apart).

use std::io;
use std::path::Path;

use plotters::prelude::*;

use halfcar_study::keys::{POSITION_KEY, SPEED_KEY};
use halfcar_study::table::Table;
use halfcar_study::Study;

use crate::output::figures::panels::{
    self, plot_error, Figure, Mark, MarkKind, Panel, Series, SharedY,
};
use crate::output::figures::style::{key_axis, key_value, metric_words};
use crate::output::figures::{numeric, swept_positions, AMPLITUDE_KEY, MAX_PANELS, WAVELENGTH_KEY};
use crate::output::write;

/// Whether `position` is the first or last of the swept `positions` (ascending).
fn at_edge(position: f64, positions: &[f64]) -> bool {
    positions.len() > 2
        && (Some(&position) == positions.first() || Some(&position) == positions.last())
}

/// The best position against speed, or, for a sinusoid swept over wavelength, against wavelength
/// with one curve per amplitude and a panel per speed. `positions` are the swept ones.
pub fn optimum(path: &Path, optimum: &Table, positions: Vec<f64>) -> io::Result<bool> {
    let column = |name: &str| optimum.columns.iter().position(|c| c == name);
    let Some(best) = column("battery_opt_m") else {
        return Ok(false);
    };
    let refined = column("battery_opt_refined_m");
    let (x, log_x, curve) = if let Some(w) = column(WAVELENGTH_KEY) {
        (w, true, column(AMPLITUDE_KEY))
    } else if let Some(s) = column(SPEED_KEY) {
        (s, false, None)
    } else {
        return Ok(false);
    };
    let panel_keys: Vec<usize> = (0..best).filter(|&k| k != x && Some(k) != curve).collect();
    let mut panels: Vec<(Vec<String>, Panel)> = Vec::new();
    for row in &optimum.rows {
        let (Some(xv), Some(grid)) = (numeric(&row[x]), numeric(&row[best])) else {
            continue;
        };
        // The refinement where it ran; the grid's best where it did not (an optimum at an end).
        let yv = refined.and_then(|r| numeric(&row[r])).unwrap_or(grid);
        let label = |k: usize| key_value(&optimum.columns[k], &row[k].to_text());
        let panel_key: Vec<String> = panel_keys.iter().map(|&k| row[k].to_text()).collect();
        let entry = match panels.iter().position(|(k, _)| *k == panel_key) {
            Some(i) => &mut panels[i].1,
            None => {
                let title: Vec<String> = panel_keys.iter().map(|&k| label(k)).collect();
                panels.push((
                    panel_key,
                    Panel {
                        title: title.join(", "),
                        series: Vec::new(),
                        axes: None,
                    },
                ));
                &mut panels.last_mut().expect("just pushed").1
            }
        };
        let series_label = curve.map(label).unwrap_or_default();
        let series = match entry.series.iter().position(|s| s.label == series_label) {
            Some(i) => &mut entry.series[i],
            None => {
                entry.series.push(Series {
                    label: series_label,
                    ..Series::default()
                });
                entry.series.last_mut().expect("just pushed")
            }
        };
        series.points.push((xv, yv));
        if at_edge(grid, &positions) {
            series.marks.push(Mark {
                at: (xv, grid),
                kind: MarkKind::LeastAtEdge,
            });
        } else if refined.is_some() && yv != grid {
            series.marks.push(Mark {
                at: (xv, grid),
                kind: MarkKind::Grid,
            });
        }
    }
    if panels.is_empty() || panels.len() > MAX_PANELS {
        return Ok(false);
    }
    let mut panels: Vec<Panel> = panels.into_iter().map(|(_, p)| p).collect();
    for s in panels.iter_mut().flat_map(|p| &mut p.series) {
        s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    let what = if refined.is_some() {
        "refined between grid points"
    } else {
        "of the grid"
    };
    let by = column("objective")
        .and_then(|c| {
            optimum
                .rows
                .first()
                .map(|row| metric_words(&row[c].to_text()))
        })
        .map(|words| format!(" by {words}"))
        .unwrap_or_default();
    let figure = Figure {
        title: format!("Best battery position{by} ({what})"),
        x: key_axis(&optimum.columns[x]),
        y: "best battery position from the rear axle (m)".into(),
        log_x,
        dots: true,
        columns: None,
        shared_y: SharedY::All,
    };
    panels::draw(path, &figure, &panels)?;
    Ok(true)
}

/// How often each battery position is the best one over the optimum's scenarios; the bars at
/// the ends of the swept range in another colour (their scenarios' best may lie beyond).
pub fn histogram(path: &Path, study: &Study, optimum: &Table) -> io::Result<bool> {
    let (Some(_), Some(best)) = (
        study.axis(POSITION_KEY),
        optimum.columns.iter().position(|c| c == "battery_opt_m"),
    ) else {
        return Ok(false);
    };
    let positions = swept_positions(study);
    let mut counts = vec![0u32; positions.len()];
    for row in &optimum.rows {
        if let Some(v) = numeric(&row[best]) {
            if let Some(i) = positions.iter().position(|&p| p == v) {
                counts[i] += 1;
            }
        }
    }
    let at_ends: u32 = (0..positions.len())
        .filter(|&i| at_edge(positions[i], &positions))
        .map(|i| counts[i])
        .sum();
    let max = counts.iter().copied().max().unwrap_or(1).max(1);
    let interior = RGBColor(31, 119, 180).mix(0.8);
    let edge = RED.mix(0.7);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 500)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let (chart_area, legend) = root.split_vertically(460);
        let mut chart = ChartBuilder::on(&chart_area)
            .caption(
                format!(
                    "How often each battery position is best ({} scenarios, {at_ends} at an end of the range)",
                    optimum.rows.len()
                ),
                ("sans-serif", 20),
            )
            .margin(14)
            .x_label_area_size(50)
            .y_label_area_size(50)
            .build_cartesian_2d((0..positions.len()).into_segmented(), 0u32..max + 1)
            .map_err(plot_error)?;
        let labels: Vec<String> = positions.iter().map(|p| format!("{p}")).collect();
        chart
            .configure_mesh()
            .x_desc("battery position from the rear axle (m)")
            .y_desc("scenarios in which it is best")
            .x_labels(positions.len().min(40))
            .y_labels(((max + 1) as usize).min(10))
            .y_label_formatter(&|v| v.to_string())
            .light_line_style(WHITE)
            .bold_line_style(BLACK.mix(0.12))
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
        let bars = (0..positions.len()).map(|k| {
            let color = if at_edge(positions[k], &positions) {
                edge
            } else {
                interior
            };
            let mut bar = Rectangle::new(
                [
                    (SegmentValue::Exact(k), 0),
                    (SegmentValue::Exact(k + 1), counts[k]),
                ],
                color.filled(),
            );
            bar.set_margin(0, 0, 2, 2);
            bar
        });
        chart.draw_series(bars).map_err(plot_error)?;
        let style = ("sans-serif", 14).into_font().color(&BLACK);
        legend
            .draw(&Rectangle::new([(20, 8), (40, 22)], edge.filled()))
            .map_err(plot_error)?;
        legend
            .draw(&Text::new(
                "best at an end of the swept positions: the true optimum may lie beyond it",
                (48, 8),
                style,
            ))
            .map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    write::atomically(path, |out| out.write_all(svg.as_bytes()))?;
    Ok(true)
}
