//! The tables of a sensitivity study:
//!
//! - `samples.csv`: every sample's factor values and outputs, in that order (then its constrained
//!   columns' worst cases and its status, as `design.csv` has them), in the method's layout, so
//!   that an output column goes to SALib's `analyze` unchanged;
//! - `sensitivity.csv`: per output and factor, `S1, S1_conf, ST, ST_conf` (Sobol) or
//!   `mu, mu_star, mu_star_conf, sigma` (Morris);
//! - `sensitivity_s2.csv`: per output and pair of factors, `S2, S2_conf`;
//! - `uncertainty.csv`: per output (and per constrained column's worst case), `mean, sd, p5, p50,
//!   p95`, and for a constraint its limit and the fraction of samples breaking it.

use halfcar_study::table::{Cell, Table};

use crate::evaluate::Evaluated;
use crate::sensitivity::analysis::Analysis;
use crate::sensitivity::settings::SensitivitySettings;
use crate::sensitivity::uncertainty::Spread;
use crate::settings::Bound;
use crate::table::{constraint_column, design_table};

/// `samples.csv`.
pub fn samples_table(settings: &SensitivitySettings, evaluated: &[Evaluated]) -> Table {
    design_table(&settings.as_design(), evaluated)
}

fn number(x: f64) -> Cell {
    if x.is_finite() {
        Cell::Number(x)
    } else {
        Cell::Empty
    }
}

/// `sensitivity.csv`; `None` for a Monte Carlo study.
pub fn sensitivity_table(settings: &SensitivitySettings, analysis: &Analysis) -> Option<Table> {
    let head = |rest: &[&str]| -> Vec<String> {
        ["output", "factor"]
            .iter()
            .chain(rest)
            .map(|c| c.to_string())
            .collect()
    };
    let mut rows = Vec::new();
    let columns = match analysis {
        Analysis::Sobol(per_output) => {
            for (output, found) in settings.outputs.iter().zip(per_output) {
                for (j, factor) in settings.factors.iter().enumerate() {
                    let mut row = vec![Cell::Text(output.clone()), Cell::Text(factor.key.clone())];
                    row.extend(match found {
                        Some(s) => [s.s1[j], s.s1_conf[j], s.st[j], s.st_conf[j]].map(number),
                        None => [(); 4].map(|_| Cell::Empty),
                    });
                    rows.push(row);
                }
            }
            head(&["S1", "S1_conf", "ST", "ST_conf"])
        }
        Analysis::Morris(per_output) => {
            for (output, found) in settings.outputs.iter().zip(per_output) {
                for (j, factor) in settings.factors.iter().enumerate() {
                    let mut row = vec![Cell::Text(output.clone()), Cell::Text(factor.key.clone())];
                    row.extend(match found {
                        Some(m) => {
                            [m.mu[j], m.mu_star[j], m.mu_star_conf[j], m.sigma[j]].map(number)
                        }
                        None => [(); 4].map(|_| Cell::Empty),
                    });
                    rows.push(row);
                }
            }
            head(&["mu", "mu_star", "mu_star_conf", "sigma"])
        }
        Analysis::MonteCarlo { .. } => return None,
    };
    Some(Table { columns, rows })
}

/// `sensitivity_s2.csv`; `None` unless the study estimates the second order.
pub fn second_order_table(settings: &SensitivitySettings, analysis: &Analysis) -> Option<Table> {
    let Analysis::Sobol(per_output) = analysis else {
        return None;
    };
    if !settings.second_order {
        return None;
    }
    let d = settings.factors.len();
    let mut rows = Vec::new();
    for (output, found) in settings.outputs.iter().zip(per_output) {
        let mut pairs = found.as_ref().map(|s| s.s2.iter());
        for j in 0..d {
            for k in j + 1..d {
                let mut row = vec![
                    Cell::Text(output.clone()),
                    Cell::Text(settings.factors[j].key.clone()),
                    Cell::Text(settings.factors[k].key.clone()),
                ];
                match pairs.as_mut().and_then(Iterator::next) {
                    Some(&(_, _, s2, conf)) => row.extend([number(s2), number(conf)]),
                    None => row.extend([Cell::Empty, Cell::Empty]),
                }
                rows.push(row);
            }
        }
    }
    Some(Table {
        columns: ["output", "factor_1", "factor_2", "S2", "S2_conf"]
            .map(String::from)
            .to_vec(),
        rows,
    })
}

/// `uncertainty.csv`; `None` unless a Monte Carlo study.
pub fn uncertainty_table(settings: &SensitivitySettings, analysis: &Analysis) -> Option<Table> {
    let Analysis::MonteCarlo {
        outputs,
        constraints,
    } = analysis
    else {
        return None;
    };
    let spread_cells = |s: &Option<Spread>| -> Vec<Cell> {
        match s {
            Some(s) => [s.mean, s.sd, s.p5, s.p50, s.p95].map(number).to_vec(),
            None => vec![Cell::Empty; 5],
        }
    };
    let mut rows = Vec::new();
    for (output, s) in settings.outputs.iter().zip(outputs) {
        let mut row = vec![Cell::Text(output.clone())];
        row.extend(spread_cells(s));
        row.extend([Cell::Empty, Cell::Empty, Cell::Empty]);
        rows.push(row);
    }
    let design = settings.as_design();
    for (c, found) in settings.constraints.iter().zip(constraints) {
        let mut row = vec![Cell::Text(constraint_column(&design, &c.column))];
        row.extend(spread_cells(&found.spread));
        let (side, limit) = match c.bound {
            Bound::Max(x) => ("max", x),
            Bound::Min(x) => ("min", x),
        };
        row.extend([
            Cell::Text(side.into()),
            Cell::Number(limit),
            Cell::Number(found.breaks),
        ]);
        rows.push(row);
    }
    Some(Table {
        columns: [
            "output",
            "mean",
            "sd",
            "p5",
            "p50",
            "p95",
            "limit_side",
            "limit",
            "breaks_fraction",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    })
}
