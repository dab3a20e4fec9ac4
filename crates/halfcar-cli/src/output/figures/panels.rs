//! A figure of line charts in panels: round ticks, one legend for the whole figure below the
//! charts (never over the data), each curve's least value marked (and flagged when it lies at the
//! end of the swept range, where the true optimum may lie beyond), panels sharing their y scale
//! where they are compared.

use std::io;
use std::path::Path;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::output::figures::style::colour;
use crate::output::figures::ticks::Ticks;
use crate::output::write;

/// What a marked point says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkKind {
    /// The least value of its curve.
    Least,
    /// The least value of its curve, at the end of the swept range.
    LeastAtEdge,
    /// A value on the grid where the curve itself is a refinement between grid points.
    Grid,
    /// The configuration's own design, among a search's.
    Baseline,
}

impl MarkKind {
    fn legend(self) -> &'static str {
        match self {
            MarkKind::Least => "least of each curve",
            MarkKind::LeastAtEdge => {
                "least at an end of the swept positions: the best may lie beyond"
            }
            MarkKind::Grid => "best of the grid (the curve: refined between grid points)",
            MarkKind::Baseline => "the configuration's own values of the variables",
        }
    }
}

/// One marked point of a curve.
#[derive(Clone, Copy, Debug)]
pub struct Mark {
    /// Where.
    pub at: (f64, f64),
    /// What it says.
    pub kind: MarkKind,
}

/// One curve.
#[derive(Clone, Debug, Default)]
pub struct Series {
    /// Its entry in the legend; curves of the same label share a colour across panels.
    pub label: String,
    /// Its points, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Points marked on it.
    pub marks: Vec<Mark>,
    /// Points alone, not joined by a line (a cloud of designs).
    pub scatter: bool,
}

impl Series {
    /// Marks the curve's least value, flagged when it is its first or last point in `x`.
    pub fn mark_least(&mut self) {
        let finite = || self.points.iter().filter(|p| p.1.is_finite());
        let Some(&least) = finite().min_by(|a, b| a.1.total_cmp(&b.1)) else {
            return;
        };
        let x_min = finite().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let x_max = finite().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
        let at_edge = finite().count() > 2 && (least.0 == x_min || least.0 == x_max);
        self.marks.push(Mark {
            at: least,
            kind: if at_edge {
                MarkKind::LeastAtEdge
            } else {
                MarkKind::Least
            },
        });
    }
}

/// One chart of a figure.
#[derive(Clone, Debug, Default)]
pub struct Panel {
    /// Its title.
    pub title: String,
    /// Its curves.
    pub series: Vec<Series>,
    /// Its own x and y axis descriptions, where they differ from the figure's.
    pub axes: Option<(String, String)>,
}

/// How a figure is drawn.
#[derive(Clone, Debug)]
pub struct Figure {
    /// The title over all panels.
    pub title: String,
    /// The x axis' description.
    pub x: String,
    /// The y axis' description.
    pub y: String,
    /// Whether x is drawn in logarithms.
    pub log_x: bool,
    /// A dot at every point (a sweep's few points; not for a time history's many).
    pub dots: bool,
    /// Panels per row (a square layout when `None`).
    pub columns: Option<usize>,
    /// Which panels share one y scale.
    pub shared_y: SharedY,
}

/// Which panels of a figure share their y scale.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SharedY {
    /// Each its own (different quantities).
    No,
    /// The panels of each row (one value of the keys before the last: comparable magnitudes).
    Rows,
    /// Every panel.
    All,
}

/// A drawing error in the words of an output error.
pub fn plot_error(e: impl std::fmt::Display) -> io::Error {
    io::Error::other(format!("cannot draw the figure: {e}"))
}

/// The range of `values` with a margin, (0, 1) when there is none.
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

/// The size of one panel and of its title's font, smaller as the panels grow in number.
fn panel_size(panels: usize) -> (u32, u32, u32) {
    match panels {
        0..=4 => (560, 400, 17),
        5..=16 => (440, 320, 15),
        _ => (360, 270, 13),
    }
}

/// Draws `panels` as `figure` says into the SVG file `path`, atomically.
pub fn draw(path: &Path, figure: &Figure, panels: &[Panel]) -> io::Result<()> {
    let count = panels.len().max(1);
    let columns = figure
        .columns
        .unwrap_or_else(|| (count as f64).sqrt().ceil() as usize)
        .clamp(1, count);
    let rows = count.div_ceil(columns);
    let (panel_w, panel_h, font) = panel_size(count);
    let labels = legend_labels(panels);
    let marks = mark_kinds(panels);
    // Wide enough for the title too (about 11 px a character at its size).
    let width = (panel_w * columns as u32).max(11 * figure.title.chars().count() as u32 + 40);
    let scattered: Vec<bool> = labels
        .iter()
        .map(|l| {
            panels
                .iter()
                .flat_map(|p| &p.series)
                .any(|s| s.scatter && s.label == *l)
        })
        .collect();
    let legend = Legend::lay_out(&labels, &scattered, &marks, width);
    let height = panel_h * rows as u32 + 44 + legend.height;
    let y_ranges = y_ranges(figure, panels, columns);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root
            .titled(&figure.title, ("sans-serif", 22))
            .map_err(plot_error)?;
        let (charts, below) = root.split_vertically(panel_h * rows as u32);
        let areas = charts.split_evenly((rows, columns));
        for (k, (area, panel)) in areas.iter().zip(panels).enumerate() {
            draw_panel(area, figure, panel, &labels, y_ranges[k], font)?;
        }
        legend.draw(&below).map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    write::atomically(path, |out| out.write_all(svg.as_bytes()))
}

/// Each panel's y range: over its row when the figure shares y, else its own.
fn y_ranges(figure: &Figure, panels: &[Panel], columns: usize) -> Vec<(f64, f64)> {
    let values = |p: &Panel| -> Vec<f64> {
        p.series
            .iter()
            .flat_map(|s| s.points.iter().map(|q| q.1))
            .collect()
    };
    (0..panels.len())
        .map(|k| {
            let (start, end) = match figure.shared_y {
                SharedY::No => (k, k + 1),
                SharedY::Rows => {
                    let start = k / columns * columns;
                    (start, (start + columns).min(panels.len()))
                }
                SharedY::All => (0, panels.len()),
            };
            bounds(panels[start..end].iter().flat_map(values))
        })
        .collect()
}

/// The legend's labels, in order of first appearance: a curve's colour is its label's place here.
fn legend_labels(panels: &[Panel]) -> Vec<String> {
    let mut labels: Vec<String> = Vec::new();
    for s in panels.iter().flat_map(|p| &p.series) {
        if !labels.contains(&s.label) {
            labels.push(s.label.clone());
        }
    }
    labels
}

fn mark_kinds(panels: &[Panel]) -> Vec<MarkKind> {
    let mut kinds = Vec::new();
    for kind in [
        MarkKind::Least,
        MarkKind::LeastAtEdge,
        MarkKind::Grid,
        MarkKind::Baseline,
    ] {
        if panels
            .iter()
            .flat_map(|p| &p.series)
            .any(|s| s.marks.iter().any(|m| m.kind == kind))
        {
            kinds.push(kind);
        }
    }
    kinds
}

/// A linear axis whose ticks are [`Ticks`]' (plotters picks its own otherwise, half-decades on a
/// log axis drawn in logarithms among them); labelled by the chart's formatter.
struct Axis {
    range: RangedCoordf64,
    ticks: Vec<f64>,
}

impl Axis {
    fn new(lo: f64, hi: f64, ticks: &Ticks) -> Self {
        Self {
            range: (lo..hi).into(),
            ticks: ticks.positions.clone(),
        }
    }
}

impl Ranged for Axis {
    type ValueType = f64;
    type FormatOption = DefaultFormatting;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.range.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // The ticks are the bold mesh lines; no light ones between them.
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.range.range()
    }
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    figure: &Figure,
    panel: &Panel,
    labels: &[String],
    (y0, y1): (f64, f64),
    font: u32,
) -> io::Result<()>
where
    DB::ErrorType: 'static,
{
    let transform = |x: f64| if figure.log_x { x.log10() } else { x };
    let (x0, x1) = bounds(
        panel
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| transform(p.0))),
    );
    let x_ticks = if figure.log_x {
        Ticks::log(x0, x1)
    } else {
        Ticks::linear(x0, x1)
    };
    let y_ticks = Ticks::linear(y0, y1);
    let x_axis = Axis::new(x0, x1, &x_ticks);
    let y_axis = Axis::new(y0, y1, &y_ticks);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", font))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d(x_axis, y_axis)
        .map_err(plot_error)?;
    let (x_desc, y_desc) = match &panel.axes {
        Some((x, y)) => (x.as_str(), y.as_str()),
        None => (figure.x.as_str(), figure.y.as_str()),
    };
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| x_ticks.label(*v))
        .y_label_formatter(&|v| y_ticks.label(*v))
        .light_line_style(WHITE)
        .bold_line_style(BLACK.mix(0.12))
        .draw()
        .map_err(plot_error)?;
    for series in &panel.series {
        let i = labels.iter().position(|l| *l == series.label).unwrap_or(0);
        let color = colour(i).to_rgba();
        let points: Vec<(f64, f64)> = series
            .points
            .iter()
            .map(|&(x, y)| (transform(x), y))
            .filter(|p| p.1.is_finite())
            .collect();
        if !series.scatter {
            chart
                .draw_series(LineSeries::new(
                    points.iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(plot_error)?;
        }
        if series.scatter {
            chart
                .draw_series(points.iter().map(|&p| Circle::new(p, 3, color.filled())))
                .map_err(plot_error)?;
        } else if figure.dots {
            chart
                .draw_series(points.iter().map(|&p| Circle::new(p, 2, color.filled())))
                .map_err(plot_error)?;
        }
        // A ring round the least value, a triangle when it is at the range's end, a small cross
        // for a grid value.
        let at = |kind: MarkKind| {
            series
                .marks
                .iter()
                .filter(move |m| m.kind == kind)
                .map(move |m| (transform(m.at.0), m.at.1))
        };
        chart
            .draw_series(at(MarkKind::Least).map(|p| Circle::new(p, 7, color.stroke_width(2))))
            .map_err(plot_error)?;
        chart
            .draw_series(
                at(MarkKind::LeastAtEdge).map(|p| TriangleMarker::new(p, 9, RED.stroke_width(2))),
            )
            .map_err(plot_error)?;
        chart
            .draw_series(
                at(MarkKind::Grid).map(|p| Cross::new(p, 5, BLACK.mix(0.7).stroke_width(2))),
            )
            .map_err(plot_error)?;
        chart
            .draw_series(at(MarkKind::Baseline).map(|p| TriangleMarker::new(p, 9, BLACK.filled())))
            .map_err(plot_error)?;
    }
    Ok(())
}

/// The legend: its entries laid out in rows across the figure's width.
struct Legend<'a> {
    entries: Vec<(LegendKey, &'a str, (i32, i32))>,
    height: u32,
}

#[derive(Clone, Copy)]
enum LegendKey {
    Curve(usize),
    /// A cloud of points, by a dot of its colour.
    Dots(usize),
    Mark(MarkKind),
}

impl<'a> Legend<'a> {
    const ROW: i32 = 24;
    const CHAR: i32 = 8;

    fn lay_out(labels: &'a [String], scattered: &[bool], marks: &[MarkKind], width: u32) -> Self {
        let mut entries = Vec::new();
        let (mut x, mut y) = (20, 8);
        let named = labels.len() > 1 || labels.iter().any(|l| !l.is_empty());
        let curves = labels.iter().enumerate().filter(|_| named).map(|(i, l)| {
            let key = if scattered.get(i).copied().unwrap_or(false) {
                LegendKey::Dots(i)
            } else {
                LegendKey::Curve(i)
            };
            (key, l.as_str())
        });
        let marks = marks.iter().map(|&k| (LegendKey::Mark(k), k.legend()));
        for (key, text) in curves.chain(marks) {
            let w = 44 + Self::CHAR * text.chars().count() as i32 + 24;
            if x + w > width as i32 && x > 20 {
                x = 20;
                y += Self::ROW;
            }
            entries.push((key, text, (x, y)));
            x += w;
        }
        let height = if entries.is_empty() {
            0
        } else {
            (y + Self::ROW + 8) as u32
        };
        Self { entries, height }
    }

    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let style = ("sans-serif", 14).into_font().color(&BLACK);
        for &(key, text, (x, y)) in &self.entries {
            let centre = (x + 16, y + 8);
            match key {
                LegendKey::Dots(i) => area.draw(&Circle::new(centre, 4, colour(i).filled()))?,
                LegendKey::Curve(i) => area.draw(&PathElement::new(
                    vec![(x, y + 8), (x + 32, y + 8)],
                    colour(i).stroke_width(3),
                ))?,
                LegendKey::Mark(MarkKind::Least) => {
                    area.draw(&Circle::new(centre, 7, BLACK.stroke_width(2)))?
                }
                LegendKey::Mark(MarkKind::LeastAtEdge) => {
                    area.draw(&TriangleMarker::new(centre, 9, RED.stroke_width(2)))?
                }
                LegendKey::Mark(MarkKind::Grid) => {
                    area.draw(&Cross::new(centre, 5, BLACK.mix(0.7).stroke_width(2)))?
                }
                LegendKey::Mark(MarkKind::Baseline) => {
                    area.draw(&TriangleMarker::new(centre, 9, BLACK.filled()))?
                }
            }
            area.draw(&Text::new(text.to_owned(), (x + 42, y), style.clone()))?;
        }
        Ok(())
    }
}
