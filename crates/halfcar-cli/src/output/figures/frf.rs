//! `frf.svg`: each ride output's gain against frequency, log–log, one curve per case (the first
//! [`MAX_CURVES`] of a sweep), the natural frequencies of each case marked along the top.

use std::io;
use std::path::Path;

use halfcar_core::frequency::FRF_OUTPUTS;
use halfcar_study::table::{write_compact, Cell};
use halfcar_study::Study;
use plotters::prelude::*;

use crate::output::figures::style::{colour, key_value, COLOURS};
use crate::output::write;

/// More curves than this in one panel cannot be told apart.
pub const MAX_CURVES: usize = COLOURS.len();

/// A panel's gains below this fraction of its largest are not shown (they are many decades down,
/// where the model's linearisation says nothing a ride engineer uses).
const DYNAMIC_RANGE: f64 = 1e-6;

/// One case's curves.
struct Curve {
    label: String,
    /// `(frequency, gain)` of each output.
    gains: Vec<Vec<(f64, f64)>>,
    /// The case's natural frequencies, Hz.
    natural_hz: Vec<f64>,
}

/// The curves gathered as the blocks of `frf.csv` are written.
pub struct Curves<'a> {
    study: &'a Study,
    curves: Vec<Curve>,
}

impl<'a> Curves<'a> {
    /// No curve yet.
    pub fn new(study: &'a Study) -> Self {
        Self {
            study,
            curves: Vec::new(),
        }
    }

    /// Keeps case `flat`'s block (rows as in `frf.csv`) if fewer than [`MAX_CURVES`] are kept.
    pub fn add(&mut self, flat: usize, rows: &[Vec<Cell>]) {
        if self.curves.len() >= MAX_CURVES {
            return;
        }
        let first = self.study.axes().len();
        let gains = (0..FRF_OUTPUTS.len())
            .map(|k| {
                rows.iter()
                    .filter_map(|row| {
                        Some((row[first].as_f64()?, row[first + 1 + 2 * k].as_f64()?))
                    })
                    .filter(|&(f, g)| f > 0.0 && g > 0.0 && g.is_finite())
                    .collect()
            })
            .collect();
        let natural_hz = halfcar_core::modes::modes(&self.study.case(flat).model())
            .map(|modes| modes.iter().map(|m| m.frequency_hz).collect())
            .unwrap_or_default();
        self.curves.push(Curve {
            label: case_label(self.study, flat),
            gains,
            natural_hz,
        });
    }

    /// Draws the figure to `path`; `false` when no case has a response.
    pub fn draw(&self, path: &Path) -> io::Result<bool> {
        if self.curves.is_empty() {
            return Ok(false);
        }
        let svg = self
            .render()
            .map_err(|e| io::Error::other(format!("cannot draw frf.svg: {e}")))?;
        write::atomically(path, |out| out.write_all(svg.as_bytes()))?;
        Ok(true)
    }

    fn render(&self) -> Result<String, Box<dyn std::error::Error>> {
        let (columns, rows) = (2, FRF_OUTPUTS.len().div_ceil(2));
        let legend_height = 28 * self.curves.len().div_ceil(self.legend_columns()) as u32 + 20;
        let (width, height) = (1100, 300 * rows as u32 + 50 + legend_height);
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
            root.fill(&WHITE)?;
            let total = self.study.case_count();
            let title = if total > self.curves.len() {
                format!(
                    "Frequency response per metre of road ({} input), first {} of {total} cases",
                    self.study.frf.input.as_str(),
                    self.curves.len()
                )
            } else {
                format!(
                    "Frequency response per metre of road ({} input)",
                    self.study.frf.input.as_str()
                )
            };
            let root = root.titled(&title, ("sans-serif", 22))?;
            let (charts, legend) = root.split_vertically(300 * rows as u32);
            // An odd number of outputs leaves the last cell empty.
            for (k, area) in charts
                .split_evenly((rows, columns))
                .iter()
                .enumerate()
                .take(FRF_OUTPUTS.len())
            {
                self.panel(area, k)?;
            }
            self.legend(&legend)?;
            root.present()?;
        }
        Ok(svg)
    }

    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, plotters::coord::Shift>,
        k: usize,
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        DB::ErrorType: 'static,
    {
        let points = || self.curves.iter().flat_map(|c| c.gains[k].iter());
        let (f0, f1) = points().fold((f64::INFINITY, 0.0f64), |(lo, hi), &(f, _)| {
            (lo.min(f), hi.max(f))
        });
        let top = points().fold(0.0f64, |hi, &(_, g)| hi.max(g));
        if !(top > 0.0 && f1 > f0) {
            return Ok(());
        }
        let bottom = points()
            .map(|&(_, g)| g)
            .fold(top, f64::min)
            .max(top * DYNAMIC_RANGE);
        let (name, unit) = FRF_OUTPUTS[k];
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!("{} ({unit})", name.replace('_', " ")),
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(64)
            .build_cartesian_2d((f0..f1).log_scale(), (bottom / 1.5..top * 3.0).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("frequency (Hz)")
            .y_desc("gain")
            .x_label_formatter(&|v| compact(*v))
            .y_label_formatter(&|v| compact(*v))
            .draw()?;
        for (i, curve) in self.curves.iter().enumerate() {
            let color = colour(i).to_rgba();
            chart.draw_series(LineSeries::new(
                curve.gains[k]
                    .iter()
                    .map(|&(f, g)| (f, g.max(bottom / 1.5))),
                color.stroke_width(2),
            ))?;
            // Natural frequencies: a small downward triangle at the top of the panel.
            chart.draw_series(
                curve
                    .natural_hz
                    .iter()
                    .filter(|&&f| f >= f0 && f <= f1)
                    .map(|&f| TriangleMarker::new((f, top * 2.2), -6, color.filled())),
            )?;
        }
        Ok(())
    }

    /// Two columns of case labels, or one where a label would not fit half the width.
    fn legend_columns(&self) -> usize {
        if self.curves.iter().any(|c| c.label.chars().count() > 56) {
            1
        } else {
            2
        }
    }

    fn legend<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        DB::ErrorType: 'static,
    {
        let style = ("sans-serif", 15).into_font().color(&BLACK);
        area.draw(&Text::new(
            "▼ natural frequencies of each case (modes of the linearised model)",
            (20, 4),
            style.clone(),
        ))?;
        for (i, curve) in self.curves.iter().enumerate() {
            let color = colour(i).to_rgba();
            let columns = self.legend_columns();
            let (x, y) = (
                20 + 540 * (i % columns) as i32,
                26 + 28 * (i / columns) as i32,
            );
            area.draw(&PathElement::new(
                vec![(x, y + 8), (x + 30, y + 8)],
                color.stroke_width(3),
            ))?;
            area.draw(&Text::new(curve.label.clone(), (x + 38, y), style.clone()))?;
        }
        Ok(())
    }
}

/// `battery position = 1.1 m, speed = 30 km/h`: the case's swept values under their keys' names.
fn case_label(study: &Study, flat: usize) -> String {
    let parts: Vec<String> = study
        .keyed_labels(flat)
        .into_iter()
        .map(|(key, label)| key_value(key, label))
        .collect();
    if parts.is_empty() {
        study.source_name.clone()
    } else {
        parts.join(", ")
    }
}

/// A log axis' tick label in its shortest form: 0.1, 1, 10, 2000, 1e-5 (as the other figures').
fn compact(v: f64) -> String {
    let mut text = String::new();
    write_compact(&mut text, v, 3);
    text
}
