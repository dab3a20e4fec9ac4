//! The figures of `halfcar sensitivity`: `sensitivity.svg` — per output, a bar per factor, ranked,
//! of its first- and total-order Sobol' indices (or Morris' μ* and σ) with their confidence
//! intervals — and `uncertainty.svg`, per output a histogram of its values over a Monte Carlo
//! sample with its 5th, 50th and 95th percentiles.

use std::io;
use std::path::Path;

use halfcar_design::sensitivity::uncertainty::spread;
use halfcar_design::sensitivity::Analysis;
use halfcar_design::{Evaluated, SensitivitySettings};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::output::figures::panels::plot_error;
use crate::output::figures::style::{colour, key_name, metric_axis, metric_title};
use crate::output::write;

const WIDTH: u32 = 900;
/// Room for the factors' names left of the bars.
const NAMES: u32 = 250;
/// A panel's height beside its bars: its title and its axis.
const PANEL_FRAME: u32 = 90;
/// The height of one factor's bars.
const PER_FACTOR: u32 = 34;
const LEGEND: u32 = 36;

/// One factor's two bars: the first measure with its interval, the second with its own (NaN: none).
struct Bars {
    factor: String,
    first: (f64, f64),
    second: (f64, f64),
}

/// Draws `sensitivity.svg` of a Sobol or Morris study.
pub fn bars(path: &Path, settings: &SensitivitySettings, analysis: &Analysis) -> io::Result<()> {
    let names: Vec<String> = settings.factors.iter().map(|f| key_name(&f.key)).collect();
    let (legend, panels): ([&str; 2], Vec<Option<Vec<Bars>>>) = match analysis {
        Analysis::Sobol(per_output) => (
            ["first order S1", "total order ST"],
            per_output
                .iter()
                .map(|s| {
                    s.as_ref().map(|s| {
                        (0..names.len())
                            .map(|j| Bars {
                                factor: names[j].clone(),
                                first: (s.s1[j], s.s1_conf[j]),
                                second: (s.st[j], s.st_conf[j]),
                            })
                            .collect()
                    })
                })
                .collect(),
        ),
        Analysis::Morris(per_output) => (
            [
                "mean absolute effect μ*",
                "standard deviation of the effects σ",
            ],
            per_output
                .iter()
                .map(|m| {
                    m.as_ref().map(|m| {
                        (0..names.len())
                            .map(|j| Bars {
                                factor: names[j].clone(),
                                first: (m.mu_star[j], m.mu_star_conf[j]),
                                second: (m.sigma[j], f64::NAN),
                            })
                            .collect()
                    })
                })
                .collect(),
        ),
        Analysis::MonteCarlo { .. } => return Ok(()),
    };
    let morris = matches!(analysis, Analysis::Morris(_));
    let d = names.len() as u32;
    let panel_height = PANEL_FRAME + PER_FACTOR * d;
    let height = panel_height * panels.len() as u32 + LEGEND;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let (body, legend_area) = root.split_vertically(height - LEGEND);
        let areas = body.split_evenly((panels.len(), 1));
        for ((area, output), bars) in areas.iter().zip(&settings.outputs).zip(panels) {
            let axis = if morris {
                format!("effect on the {} per unit range", metric_axis(output))
            } else {
                "share of the output's variance".to_owned()
            };
            match bars {
                Some(mut bars) => {
                    // Ranked: the factor that matters most on top.
                    bars.sort_by(|a, b| b.second.0.total_cmp(&a.second.0));
                    if morris {
                        bars.sort_by(|a, b| b.first.0.total_cmp(&a.first.0));
                    }
                    panel(area, &metric_title(output), &axis, &bars, morris)?;
                }
                None => {
                    area.draw(&Text::new(
                        format!(
                            "{}: a sample failed, so its indices are not estimated",
                            metric_title(output)
                        ),
                        (20, 30),
                        ("sans-serif", 16).into_font().color(&BLACK),
                    ))
                    .map_err(plot_error)?;
                }
            }
        }
        let style = ("sans-serif", 14).into_font().color(&BLACK);
        let mut x = NAMES as i32;
        for (i, label) in legend.iter().enumerate() {
            legend_area
                .draw(&Rectangle::new(
                    [(x, 10), (x + 18, 24)],
                    colour(i).mix(0.85).filled(),
                ))
                .map_err(plot_error)?;
            legend_area
                .draw(&Text::new(label.to_string(), (x + 24, 10), style.clone()))
                .map_err(plot_error)?;
            x += 30 + 8 * label.chars().count() as i32;
        }
        legend_area
            .draw(&Text::new(
                "whiskers: bootstrap confidence interval",
                (x, 10),
                style,
            ))
            .map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    write::atomically(path, |out| out.write_all(svg.as_bytes()))
}

fn panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    title: &str,
    axis: &str,
    bars: &[Bars],
    morris: bool,
) -> io::Result<()> {
    let d = bars.len() as f64;
    let extent = |(v, c): (f64, f64)| -> (f64, f64) {
        let c = if c.is_finite() { c } else { 0.0 };
        (v - c, v + c)
    };
    let (mut low, mut high) = (0.0f64, if morris { 0.0 } else { 1.0f64 });
    for b in bars {
        for m in [b.first, b.second] {
            let (l, h) = extent(m);
            if l.is_finite() && h.is_finite() {
                low = low.min(l);
                high = high.max(h);
            }
        }
    }
    if high <= low {
        high = low + 1.0;
    }
    let pad = 0.04 * (high - low);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(NAMES)
        .build_cartesian_2d(
            (low - if low < 0.0 { pad } else { 0.0 })..(high + pad),
            0.0..d,
        )
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(axis)
        .disable_y_mesh()
        .y_labels(0)
        .light_line_style(WHITE)
        .bold_line_style(BLACK.mix(0.12))
        .draw()
        .map_err(plot_error)?;
    for (k, b) in bars.iter().enumerate() {
        // Top to bottom: factor k's band is [d − k − 1, d − k].
        let top = d - k as f64;
        for (i, (m, offset)) in [(b.first, 0.12), (b.second, 0.52)].into_iter().enumerate() {
            let (value, conf) = m;
            if !value.is_finite() {
                continue;
            }
            let (y0, y1) = (top - offset - 0.36, top - offset);
            chart
                .draw_series([Rectangle::new(
                    [(0.0, y0), (value, y1)],
                    colour(i).mix(0.85).filled(),
                )])
                .map_err(plot_error)?;
            if conf.is_finite() && conf > 0.0 {
                // The interval as a whisker with end caps (no marker: the bar's end is the value).
                let y = (y0 + y1) / 2.0;
                let cap = 0.1;
                let whisker = BLACK.stroke_width(1);
                chart
                    .draw_series([
                        PathElement::new(vec![(value - conf, y), (value + conf, y)], whisker),
                        PathElement::new(
                            vec![(value - conf, y - cap), (value - conf, y + cap)],
                            whisker,
                        ),
                        PathElement::new(
                            vec![(value + conf, y - cap), (value + conf, y + cap)],
                            whisker,
                        ),
                    ])
                    .map_err(plot_error)?;
            }
        }
        let (x, y) = chart.backend_coord(&(low - if low < 0.0 { pad } else { 0.0 }, top - 0.5));
        area.draw(&Text::new(
            b.factor.clone(),
            (x - area.get_base_pixel().0 - 8, y - area.get_base_pixel().1),
            ("sans-serif", 14)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Right, VPos::Center)),
        ))
        .map_err(plot_error)?;
    }
    Ok(())
}

/// Draws `uncertainty.svg` of a Monte Carlo study: per output, a histogram of its values.
pub fn histograms(
    path: &Path,
    settings: &SensitivitySettings,
    evaluated: &[Evaluated],
) -> io::Result<()> {
    let panel_height = 300u32;
    let height = panel_height * settings.outputs.len() as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let areas = root.split_evenly((settings.outputs.len(), 1));
        for (j, (area, output)) in areas.iter().zip(&settings.outputs).enumerate() {
            let values: Vec<f64> = evaluated.iter().filter_map(|e| e.objectives[j]).collect();
            let Some(s) = spread(&values) else {
                continue;
            };
            let (min, max) = values
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v), b.max(v))
                });
            let bins = ((values.len() as f64).sqrt().round() as usize).clamp(10, 40);
            let width = if max > min {
                (max - min) / bins as f64
            } else {
                1.0
            };
            let mut counts = vec![0usize; bins];
            for v in &values {
                let b = (((v - min) / width) as usize).min(bins - 1);
                counts[b] += 1;
            }
            let most = counts.iter().copied().max().unwrap_or(1) as f64;
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!(
                        "{} over {} samples: mean {:.4}, sd {:.4}",
                        metric_title(output),
                        values.len(),
                        s.mean,
                        s.sd
                    ),
                    ("sans-serif", 18),
                )
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(min..(min + width * bins as f64), 0.0..most * 1.1)
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .x_desc(metric_axis(output))
                .y_desc("samples")
                .light_line_style(WHITE)
                .bold_line_style(BLACK.mix(0.12))
                .draw()
                .map_err(plot_error)?;
            chart
                .draw_series(counts.iter().enumerate().map(|(b, &c)| {
                    let x0 = min + b as f64 * width;
                    Rectangle::new(
                        [(x0, 0.0), (x0 + width, c as f64)],
                        colour(0).mix(0.8).filled(),
                    )
                }))
                .map_err(plot_error)?;
            for (label, x) in [("5 %", s.p5), ("median", s.p50), ("95 %", s.p95)] {
                chart
                    .draw_series([PathElement::new(
                        vec![(x, 0.0), (x, most * 1.05)],
                        colour(3).stroke_width(2),
                    )])
                    .map_err(plot_error)?;
                chart
                    .draw_series([Text::new(
                        label.to_string(),
                        (x, most * 1.08),
                        ("sans-serif", 13)
                            .into_font()
                            .color(&BLACK)
                            .pos(Pos::new(HPos::Center, VPos::Center)),
                    )])
                    .map_err(plot_error)?;
            }
        }
        root.present().map_err(plot_error)?;
    }
    write::atomically(path, |out| out.write_all(svg.as_bytes()))
}
