//! `pareto.svg`: a design search's result. Two objectives: every feasible design as a dot, the
//! front as a line through its designs, the configuration's own design marked. More: a panel per
//! pair of objectives. One: the objective against each variable, the optimum ringed.

use std::io;
use std::path::Path;

use halfcar_design::{DesignSettings, Evaluated, Optimized};

use crate::output::figures::panels::{self, Figure, Mark, MarkKind, Panel, Series, SharedY};
use crate::output::figures::style::{key_axis, metric_axis, metric_title};

/// Draws `found`'s result into `path`; `baseline` is the configuration's own design, where it
/// rode.
pub fn pareto(
    path: &Path,
    settings: &DesignSettings,
    found: &Optimized,
    baseline: Option<&Evaluated>,
) -> io::Result<()> {
    let designs = found.memo.designs();
    let feasible: Vec<&Evaluated> = designs.iter().filter(|d| d.feasible).collect();
    let best: Vec<&Evaluated> = found.best.iter().map(|&i| &designs[i]).collect();
    let objective = |d: &Evaluated, j: usize| d.objectives[j].unwrap_or(f64::NAN);
    let m = settings.objectives.len();
    let mut panels = Vec::new();
    if m == 1 {
        for (k, variable) in settings.variables.iter().enumerate() {
            let mut points: Vec<(f64, f64)> = feasible
                .iter()
                .map(|d| (d.values[k], objective(d, 0)))
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut marks: Vec<Mark> = best
                .iter()
                .map(|d| Mark {
                    at: (d.values[k], objective(d, 0)),
                    kind: MarkKind::Least,
                })
                .collect();
            marks.extend(baseline.filter(|b| b.rode()).map(|b| Mark {
                at: (b.values[k], objective(b, 0)),
                kind: MarkKind::Baseline,
            }));
            panels.push(Panel {
                title: String::new(),
                series: vec![Series {
                    label: "feasible designs".into(),
                    points,
                    marks,
                    scatter: true,
                }],
                axes: Some((
                    key_axis(&variable.key),
                    metric_axis(&settings.objectives[0]),
                )),
            });
        }
    } else {
        for a in 0..m {
            for b in a + 1..m {
                let cloud: Vec<(f64, f64)> = feasible
                    .iter()
                    .map(|d| (objective(d, a), objective(d, b)))
                    .collect();
                let mut front: Vec<(f64, f64)> = best
                    .iter()
                    .map(|d| (objective(d, a), objective(d, b)))
                    .collect();
                front.sort_by(|p, q| p.0.total_cmp(&q.0));
                let marks: Vec<Mark> = baseline
                    .filter(|b| b.rode())
                    .map(|base| Mark {
                        at: (objective(base, a), objective(base, b)),
                        kind: MarkKind::Baseline,
                    })
                    .into_iter()
                    .collect();
                panels.push(Panel {
                    title: String::new(),
                    series: vec![
                        Series {
                            label: "feasible designs".into(),
                            points: cloud,
                            marks: Vec::new(),
                            scatter: true,
                        },
                        Series {
                            label: if m == 2 {
                                "Pareto front".into()
                            } else {
                                "non-dominated in all objectives".into()
                            },
                            points: front,
                            marks,
                            scatter: m > 2,
                        },
                    ],
                    axes: Some((
                        metric_axis(&settings.objectives[a]),
                        metric_axis(&settings.objectives[b]),
                    )),
                });
            }
        }
    }
    let title = if m == 1 {
        format!(
            "{}: the optimum among {} designs",
            metric_title(&settings.objectives[0]),
            designs.len()
        )
    } else {
        format!("The Pareto front of {} designs", designs.len())
    };
    let figure = Figure {
        title,
        x: String::new(),
        y: String::new(),
        log_x: false,
        dots: false,
        columns: None,
        shared_y: SharedY::No,
    };
    panels::draw(path, &figure, &panels)
}
