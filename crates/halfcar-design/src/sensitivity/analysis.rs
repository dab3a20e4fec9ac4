//! What the ridden samples say: per output, the Sobol' indices, the Morris measures or the
//! spread, and, for Monte Carlo, how often each of `design.constraints` breaks.

use crate::evaluate::Evaluated;
use crate::sensitivity::morris::{measures, MorrisMeasures};
use crate::sensitivity::ride::Samples;
use crate::sensitivity::settings::{Method, SensitivitySettings};
use crate::sensitivity::sobol::{indices, SobolIndices};
use crate::sensitivity::uncertainty::{spread, Spread};

/// A constraint's spread over the Monte Carlo sample.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintSpread {
    /// The spread of the constrained column's worst case over each sample's duty cycle.
    pub spread: Option<Spread>,
    /// The fraction of the samples that break it (a failed sample counts as breaking).
    pub breaks: f64,
}

/// The study's answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Analysis {
    /// Per output, its Sobol' indices; `None` where a sample failed.
    Sobol(Vec<Option<SobolIndices>>),
    /// Per output, its Morris measures; `None` where a sample failed.
    Morris(Vec<Option<MorrisMeasures>>),
    /// Per output, its spread over the samples that rode; per constraint, its spread and how
    /// often it breaks.
    MonteCarlo {
        /// Per output.
        outputs: Vec<Option<Spread>>,
        /// Per constraint of `design.constraints`.
        constraints: Vec<ConstraintSpread>,
    },
}

/// How many samples failed (a case of their duty cycle did not ride).
pub fn failed_samples(evaluated: &[Evaluated]) -> usize {
    evaluated.iter().filter(|e| !e.rode()).count()
}

/// Analyses `evaluated`, the samples `samples` ridden in order.
pub fn analyse(
    settings: &SensitivitySettings,
    samples: &Samples,
    evaluated: &[Evaluated],
) -> Analysis {
    let d = settings.factors.len();
    let output =
        |j: usize| -> Option<Vec<f64>> { evaluated.iter().map(|e| e.objectives[j]).collect() };
    let outputs = 0..settings.outputs.len();
    match settings.method {
        Method::Sobol => Analysis::Sobol(
            outputs
                .map(|j| {
                    indices(
                        &output(j)?,
                        d,
                        settings.second_order,
                        settings.bootstrap,
                        settings.confidence,
                        settings.seed,
                    )
                })
                .collect(),
        ),
        Method::Morris => Analysis::Morris(
            outputs
                .map(|j| {
                    measures(
                        &samples.units,
                        &output(j)?,
                        d,
                        settings.levels,
                        settings.bootstrap,
                        settings.confidence,
                        settings.seed,
                    )
                })
                .collect(),
        ),
        Method::MonteCarlo => {
            let rode =
                |values: Vec<Option<f64>>| -> Vec<f64> { values.into_iter().flatten().collect() };
            Analysis::MonteCarlo {
                outputs: outputs
                    .map(|j| spread(&rode(evaluated.iter().map(|e| e.objectives[j]).collect())))
                    .collect(),
                constraints: settings
                    .constraints
                    .iter()
                    .enumerate()
                    .map(|(k, c)| {
                        let worst: Vec<Option<f64>> =
                            evaluated.iter().map(|e| e.constraints[k]).collect();
                        let breaking = worst
                            .iter()
                            .filter(|w| w.is_none_or(|w| c.violation(w) > 0.0))
                            .count();
                        ConstraintSpread {
                            spread: spread(&rode(worst)),
                            breaks: breaking as f64 / evaluated.len().max(1) as f64,
                        }
                    })
                    .collect(),
            }
        }
    }
}
