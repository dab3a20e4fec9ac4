//! `battery_fds.svg`: the battery's fatigue damage spectrum and extreme response spectrum
//! against the oscillators' natural frequency, log–log, one curve per battery position — the duty
//! cycle's life spectra when the study has a cycle (`position_mean.csv`), with the qualification
//! test's dashed; otherwise the first cases' own.

use std::io;
use std::path::Path;

use halfcar_study::keys::POSITION_KEY;
use halfcar_study::table::battery_fds::{cycle_spectra, test_spectrum, Spectra};
use halfcar_study::table::{position_members, write_compact};
use halfcar_study::Study;
use plotters::coord::CoordTranslate;
use plotters::prelude::*;

use crate::output::figures::style::{colour, key_value, COLOURS};
use crate::output::write;

/// One curve: its label and `(f0, FDS, ERS)` points.
struct Curve {
    label: String,
    points: Vec<(f64, f64, f64)>,
    dashed: bool,
}

/// Draws the figure to `path`; `false` when no case has a spectrum.
pub fn draw(path: &Path, study: &Study, spectra: &Spectra) -> io::Result<bool> {
    let curves = curves(study, spectra);
    if curves.is_empty() {
        return Ok(false);
    }
    let svg = render(study, &curves)
        .map_err(|e| io::Error::other(format!("cannot draw battery_fds.svg: {e}")))?;
    write::atomically(path, |out| out.write_all(svg.as_bytes()))?;
    Ok(true)
}

/// The life spectra of the first line of `position_mean.csv` (every battery position of its
/// first scenario) and the test's, or the first cases' spectra.
fn curves(study: &Study, spectra: &Spectra) -> Vec<Curve> {
    let mut curves = Vec::new();
    let life = study
        .battery_duty
        .as_ref()
        .and_then(|duty| Some((duty, cycle_spectra(study, duty, spectra)?)));
    if let (Some((duty, life)), Some(members), Some(options)) = (
        life,
        position_members(study),
        study.first_case().metrics.battery_fds.as_ref(),
    ) {
        let frequencies = options.frequencies();
        let positions = study
            .axis(POSITION_KEY)
            .map_or(1, |a| study.axes()[a].values.len());
        // The first scenario's positions, at most as many as there are colours, evenly spread.
        let shown = positions.min(COLOURS.len());
        let picked: Vec<usize> = (0..shown)
            .map(|k| {
                if shown > 1 {
                    (k * (positions - 1) + (shown - 1) / 2) / (shown - 1)
                } else {
                    0
                }
            })
            .collect();
        for (row, fds) in picked.iter().map(|&k| (&members[k], &life[k])) {
            let (Some(fds), Some(&(flat, _))) = (fds, row.first()) else {
                continue;
            };
            // The life's ERS is the worst of its roads'.
            let ers: Vec<f64> = (0..frequencies.len())
                .map(|k| {
                    row.iter()
                        .filter_map(|&(c, _)| {
                            Some(spectra.get(c)?.as_ref()?.points.get(k)?.ers_m_s2)
                        })
                        .fold(0.0, f64::max)
                })
                .collect();
            curves.push(Curve {
                label: key_value(POSITION_KEY, &format!("{}", study.battery_position_m(flat))),
                points: frequencies
                    .iter()
                    .zip(fds)
                    .zip(&ers)
                    .map(|((&f, &d), &e)| (f, d, e))
                    .collect(),
                dashed: false,
            });
        }
        if let Some(test) = &duty.test {
            let spectrum = test_spectrum(options, test);
            curves.push(Curve {
                label: format!("test {} for {} h", test.file, test.duration_h),
                points: spectrum
                    .points
                    .iter()
                    .map(|p| (p.f0_hz, p.fds, p.ers_m_s2))
                    .collect(),
                dashed: true,
            });
        }
        return curves;
    }
    for (flat, spectrum) in spectra.iter().enumerate() {
        if curves.len() >= COLOURS.len() {
            break;
        }
        let Some(spectrum) = spectrum else { continue };
        let parts: Vec<String> = study
            .keyed_labels(flat)
            .into_iter()
            .map(|(key, label)| key_value(key, label))
            .collect();
        curves.push(Curve {
            label: if parts.is_empty() {
                study.source_name.clone()
            } else {
                parts.join(", ")
            },
            points: spectrum
                .points
                .iter()
                .map(|p| (p.f0_hz, p.fds, p.ers_m_s2))
                .collect(),
            dashed: false,
        });
    }
    curves
}

fn render(study: &Study, curves: &[Curve]) -> Result<String, Box<dyn std::error::Error>> {
    let legend_rows = curves.len().div_ceil(2) as u32;
    let (width, height) = (1100, 440 + 28 * legend_rows + 30);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let over = if study.battery_duty.is_some() && position_members(study).is_some() {
            "over the duty cycle's life"
        } else {
            "over each ride"
        };
        let root = root.titled(
            &format!("Battery: fatigue damage and extreme response spectra {over}"),
            ("sans-serif", 22),
        )?;
        let (charts, legend) = root.split_vertically(440);
        let panels = charts.split_evenly((1, 2));
        decades_panel(&panels[0], curves, "fatigue damage spectrum (relative)")?;
        panel(
            &panels[1],
            curves,
            |p| p.2,
            "extreme response spectrum (m/s²)",
        )?;
        let style = ("sans-serif", 15).into_font().color(&BLACK);
        for (i, curve) in curves.iter().enumerate() {
            let (x, y) = (20 + 540 * (i % 2) as i32, 10 + 28 * (i / 2) as i32);
            let color = if curve.dashed {
                BLACK.to_rgba()
            } else {
                colour(i).to_rgba()
            };
            if curve.dashed {
                for s in 0..3 {
                    area_dash(&legend, x + 12 * s, y + 8, color)?;
                }
            } else {
                legend.draw(&PathElement::new(
                    vec![(x, y + 8), (x + 30, y + 8)],
                    color.stroke_width(3),
                ))?;
            }
            legend.draw(&Text::new(curve.label.clone(), (x + 38, y), style.clone()))?;
        }
        root.present()?;
    }
    Ok(svg)
}

fn area_dash<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    x: i32,
    y: i32,
    color: RGBAColor,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    area.draw(&PathElement::new(
        vec![(x, y), (x + 7, y)],
        color.stroke_width(3),
    ))?;
    Ok(())
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    curves: &[Curve],
    value: fn(&(f64, f64, f64)) -> f64,
    caption: &str,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let points = || {
        curves
            .iter()
            .flat_map(|c| c.points.iter())
            .filter(|p| value(p) > 0.0 && value(p).is_finite())
    };
    let (f0, f1) = points().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
        (lo.min(p.0), hi.max(p.0))
    });
    let top = points().fold(0.0f64, |hi, p| hi.max(value(p)));
    if !(top > 0.0 && f1 > f0) {
        return Ok(());
    }
    let bottom = points().map(value).fold(top, f64::min).max(top * 1e-6);
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d((f0..f1).log_scale(), (bottom / 1.5..top * 1.5).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("natural frequency f0 (Hz)")
        .x_label_formatter(&|v| compact(*v))
        .y_label_formatter(&|v| compact(*v))
        .draw()?;
    draw_curves(&mut chart, curves, |curve| {
        curve
            .points
            .iter()
            .filter(|p| value(p) > 0.0 && value(p).is_finite())
            .map(|p| (p.0, value(p).max(bottom / 1.5)))
            .collect()
    })
}

/// Each curve's `line`, the test's dashed black, the others in their colours.
fn draw_curves<DB: DrawingBackend, CT: CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'_, DB, CT>,
    curves: &[Curve],
    line: impl Fn(&Curve) -> Vec<(f64, f64)>,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    for (i, curve) in curves.iter().enumerate() {
        if curve.dashed {
            chart.draw_series(DashedLineSeries::new(
                line(curve),
                8,
                5,
                BLACK.stroke_width(2),
            ))?;
        } else {
            chart.draw_series(LineSeries::new(
                line(curve),
                colour(i).to_rgba().stroke_width(2),
            ))?;
        }
    }
    Ok(())
}

/// The FDS against `f0`: its tens of decades (the damage goes as `ω0^-2b` at a given
/// acceleration) on a scale of decades, labelled `1e-20` … `1e2`, where a log axis would label
/// only a few of them.
fn decades_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    curves: &[Curve],
    caption: &str,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let decades = || {
        curves
            .iter()
            .flat_map(|c| c.points.iter())
            .filter(|p| p.1 > 0.0 && p.1.is_finite())
            .map(|p| (p.0, p.1.log10()))
    };
    let (f0, f1) = decades().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
        (lo.min(p.0), hi.max(p.0))
    });
    let top = decades().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    if !(top.is_finite() && f1 > f0) {
        return Ok(());
    }
    // Down to 10^-40 of the largest: below, nothing a fatigue judgement reads.
    let bottom = decades()
        .map(|p| p.1)
        .fold(top, f64::min)
        .max(top - 40.0)
        .floor();
    let top = top.ceil();
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d((f0..f1).log_scale(), bottom..top + 0.5)?;
    let step = ((top - bottom) / 10.0).ceil().max(1.0);
    chart
        .configure_mesh()
        .x_desc("natural frequency f0 (Hz)")
        .x_label_formatter(&|v| compact(*v))
        .y_labels(((top - bottom) / step) as usize + 1)
        .y_label_formatter(&|v| format!("1e{}", v.round()))
        .draw()?;
    for (i, curve) in curves.iter().enumerate() {
        let line: Vec<(f64, f64)> = curve
            .points
            .iter()
            .map(|p| {
                (
                    p.0,
                    if p.1 > 0.0 {
                        p.1.log10().max(bottom)
                    } else {
                        bottom
                    },
                )
            })
            .collect();
        if curve.dashed {
            chart.draw_series(DashedLineSeries::new(line, 8, 5, BLACK.stroke_width(2)))?;
        } else {
            chart.draw_series(LineSeries::new(line, colour(i).to_rgba().stroke_width(2)))?;
        }
    }
    Ok(())
}

/// A log axis' tick label in its shortest form.
fn compact(v: f64) -> String {
    let mut text = String::new();
    write_compact(&mut text, v, 3);
    text
}
