//! One batch of designs: every case of the study's sweep (its duty cycle) ridden with each design's
//! values, all in one parallel sweep, and each design's objectives and constraints drawn from its
//! cases.

use halfcar_core::sweep::{run_controlled, Control};
use halfcar_core::Case;
use halfcar_study::config::node::Value;
use halfcar_study::objective::{column_indices, row_values};
use halfcar_study::Study;

use halfcar_core::fatigue::{FatigueOptions, FatigueSpectrum};
use halfcar_study::table::battery_fds::{
    damage, damage_value, life_spectrum, test_spectrum, Damage, DESIGN_DAMAGE_COLUMNS,
};

use crate::robust::Robust;
use crate::settings::{Aggregate, Bound, DesignSettings};

pub use crate::evaluated::Evaluated;

/// Each case's weight in a mean: the product of its swept values' `weights` (1 where a key has
/// none).
pub fn case_weights(study: &Study) -> Vec<f64> {
    (0..study.case_count())
        .map(|flat| {
            study
                .grid()
                .unravel(flat)
                .iter()
                .enumerate()
                .map(|(a, &i)| study.weights().of(a).map_or(1.0, |w| w[i]))
                .product()
        })
        .collect()
}

/// Rides every design of `designs` (one value per variable each) over every case of `study`, in
/// one sweep on the current rayon pool; `on_case` is called as each case finishes. Entry `d` is
/// `None` where `control` was cancelled before design `d`'s cases all rode. `generation` is
/// recorded in each result. A robust design (`design.uncertain`) rides each design over its
/// uncertain samples, its objectives their statistic.
pub fn evaluate(
    study: &Study,
    settings: &DesignSettings,
    designs: &[Vec<f64>],
    generation: usize,
    control: &Control,
    on_case: &(dyn Fn() + Sync),
) -> Vec<Option<Evaluated>> {
    if let Some(robust) = &settings.robust {
        return evaluate_robust(
            study, settings, robust, designs, generation, control, on_case,
        );
    }
    let per_design = study.case_count();
    // The cases of every design that make a valid vehicle; a design that does not fails its case.
    let mut cases: Vec<Case> = Vec::new();
    let mut slots: Vec<Result<usize, String>> = Vec::with_capacity(designs.len() * per_design);
    for design in designs {
        let values: Vec<(&[String], Value)> = settings
            .variables
            .iter()
            .zip(design)
            .map(|(v, &x)| {
                let value = if v.whole {
                    Value::Int(x as i64)
                } else {
                    Value::Float(x)
                };
                (v.path.as_slice(), value)
            })
            .collect();
        for flat in 0..per_design {
            match study.case_with_values(flat, &values) {
                Ok(case) => {
                    slots.push(Ok(cases.len()));
                    cases.push(case);
                }
                Err(e) => slots.push(Err(format!("case {}: {}", flat + 1, e.message))),
            }
        }
    }
    let outcomes = run_controlled(&cases, control, |_, _| on_case());
    let columns = settings.value_columns();
    let indices = column_indices(study, &columns);
    let duty = DutyColumns::of(study, &columns);
    let weights = case_weights(study);
    let objectives = settings.objectives.len();
    designs
        .iter()
        .enumerate()
        .map(|(d, design)| {
            let mut rows: Vec<Vec<Option<f64>>> = Vec::with_capacity(per_design);
            let mut failed = 0;
            let mut first_failure = None;
            for flat in 0..per_design {
                let (row, why) = match &slots[d * per_design + flat] {
                    Ok(k) => {
                        let outcome = outcomes[*k].as_ref()?;
                        if matches!(outcome, Err(halfcar_core::Error::Stopped { .. })) {
                            return None;
                        }
                        let why = outcome.as_ref().err().map_or_else(
                            || format!("case {}: a value it needs is empty", flat + 1),
                            |e| format!("case {}: {e}", flat + 1),
                        );
                        let mut row = row_values(study, flat, outcome, &indices);
                        if outcome.is_ok() {
                            // A duty-cycle column is the whole cycle's, drawn below.
                            for (value, _) in
                                row.iter_mut().zip(&columns).filter(|(_, c)| duty.has(c))
                            {
                                *value = Some(0.0);
                            }
                        }
                        (row, why)
                    }
                    Err(why) => (vec![None; columns.len()], why.clone()),
                };
                if row.iter().any(Option::is_none) {
                    failed += 1;
                    first_failure.get_or_insert(why);
                }
                rows.push(row);
            }
            let aggregate = |j: usize| -> Option<f64> {
                let values: Option<Vec<f64>> = rows.iter().map(|r| r[j]).collect();
                let values = values?;
                Some(match settings.aggregate {
                    Aggregate::Mean => {
                        let (mut sum, mut total) = (0.0, 0.0);
                        for (v, w) in values.iter().zip(&weights) {
                            sum += w * v;
                            total += w;
                        }
                        sum / total
                    }
                    Aggregate::Max => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                })
            };
            let worst = |j: usize, bound: Bound| -> Option<f64> {
                let values: Option<Vec<f64>> = rows.iter().map(|r| r[j]).collect();
                let values = values?;
                Some(match bound {
                    Bound::Max(_) => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                    Bound::Min(_) => values.iter().copied().fold(f64::INFINITY, f64::min),
                })
            };
            let mut objective_values: Vec<Option<f64>> = (0..objectives).map(aggregate).collect();
            let mut constraint_values: Vec<Option<f64>> = settings
                .constraints
                .iter()
                .enumerate()
                .map(|(k, c)| worst(objectives + k, c.bound))
                .collect();
            if duty.any() {
                let members: Vec<(usize, f64)> =
                    (0..per_design).map(|flat| (flat, weights[flat])).collect();
                let spectrum_of = |flat: usize| -> Option<&FatigueSpectrum> {
                    let k = *slots[d * per_design + flat].as_ref().ok()?;
                    outcomes[k].as_ref()?.as_ref().ok()?.fatigue.as_deref()
                };
                let found = duty.damage(study, &members, spectrum_of);
                for (j, column) in columns.iter().enumerate().filter(|(_, c)| duty.has(c)) {
                    let value = found.as_ref().and_then(|f| damage_value(column, f));
                    if j < objectives {
                        objective_values[j] = value;
                    } else {
                        constraint_values[j - objectives] = value;
                    }
                }
            }
            let holds = settings
                .constraints
                .iter()
                .zip(&constraint_values)
                .all(|(c, v)| v.is_some_and(|v| c.violation(v) <= 0.0));
            Some(Evaluated {
                values: design.clone(),
                feasible: failed == 0 && holds,
                objectives: objective_values,
                constraints: constraint_values,
                failed_cases: failed,
                generation,
                first_failure,
            })
        })
        .collect()
}

/// [`evaluate`] of a robust design: every design of `designs` ridden over every uncertain sample
/// (one sweep), its objectives and constrained columns the statistic over them.
fn evaluate_robust(
    study: &Study,
    settings: &DesignSettings,
    robust: &Robust,
    designs: &[Vec<f64>],
    generation: usize,
    control: &Control,
    on_case: &(dyn Fn() + Sync),
) -> Vec<Option<Evaluated>> {
    let uncertain = robust.sample_values();
    let mut inner = settings.clone();
    inner.robust = None;
    inner
        .variables
        .extend(robust.factors.iter().map(|f| f.as_variable()));
    let expanded: Vec<Vec<f64>> = designs
        .iter()
        .flat_map(|d| {
            uncertain
                .iter()
                .map(move |u| d.iter().chain(u).copied().collect())
        })
        .collect();
    let ridden = evaluate(study, &inner, &expanded, generation, control, on_case);
    let s = robust.samples;
    designs
        .iter()
        .enumerate()
        .map(|(d, design)| {
            let group: Option<Vec<&Evaluated>> = ridden[d * s..(d + 1) * s]
                .iter()
                .map(Option::as_ref)
                .collect();
            let group = group?;
            // An objective is minimised: its statistic is taken as under a `max`.
            let statistic = |values: Option<Vec<f64>>, upper: bool| {
                values.map(|v| robust.statistic.of(&v, upper))
            };
            let objectives = (0..settings.objectives.len())
                .map(|j| statistic(group.iter().map(|e| e.objectives[j]).collect(), true))
                .collect();
            let constraints: Vec<Option<f64>> = settings
                .constraints
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    statistic(
                        group.iter().map(|e| e.constraints[k]).collect(),
                        matches!(c.bound, Bound::Max(_)),
                    )
                })
                .collect();
            let failed_cases = group.iter().map(|e| e.failed_cases).sum::<usize>();
            let holds = settings
                .constraints
                .iter()
                .zip(&constraints)
                .all(|(c, v)| v.is_some_and(|v| c.violation(v) <= 0.0));
            Some(Evaluated {
                values: design.clone(),
                objectives,
                constraints,
                feasible: failed_cases == 0 && holds,
                failed_cases,
                generation,
                first_failure: group.iter().find_map(|e| e.first_failure.clone()),
            })
        })
        .collect()
}

/// The duty-cycle damage columns among a design's value columns, with what drawing them needs:
/// the oscillators and the test's spectrum, computed once per batch.
struct DutyColumns {
    named: Vec<String>,
    options: Option<FatigueOptions>,
    test: Option<(FatigueSpectrum, (f64, f64))>,
}

impl DutyColumns {
    fn of(study: &Study, columns: &[String]) -> Self {
        let named: Vec<String> = columns
            .iter()
            .filter(|c| DESIGN_DAMAGE_COLUMNS.contains(&c.as_str()))
            .cloned()
            .collect();
        let options = study.first_case().metrics.battery_fds.clone();
        let test = match (
            &options,
            study.battery_duty.as_ref().and_then(|d| d.test.as_ref()),
        ) {
            (Some(options), Some(test)) if !named.is_empty() => {
                Some((test_spectrum(options, test), test.band_hz()))
            }
            _ => None,
        };
        Self {
            named,
            options,
            test,
        }
    }

    fn any(&self) -> bool {
        !self.named.is_empty()
    }

    fn has(&self, column: &str) -> bool {
        self.named.iter().any(|c| c == column)
    }

    /// The damage of the life made of `members` (every case of one design, with its weight).
    fn damage<'a>(
        &self,
        study: &Study,
        members: &[(usize, f64)],
        spectrum_of: impl Fn(usize) -> Option<&'a FatigueSpectrum>,
    ) -> Option<Damage> {
        let duty = study.battery_duty.as_ref()?;
        let life = life_spectrum(study, duty, members, spectrum_of)?;
        let frequencies = self.options.as_ref()?.frequencies();
        Some(damage(
            &life,
            &frequencies,
            self.test.as_ref().map(|(t, band)| (t, *band)),
        ))
    }
}
