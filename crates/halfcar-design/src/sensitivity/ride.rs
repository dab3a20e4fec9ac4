//! A sensitivity study's samples ridden: each sample a design of the factors' values over every
//! case of the study's sweep (its duty cycle), by [`evaluate`] — the
//! machinery of `halfcar optimize` — in batches, so that an interrupted study keeps what rode and a
//! resumed one rides only the rest.

use halfcar_core::sweep::Control;
use halfcar_study::fingerprint::Fnv1a;
use halfcar_study::Study;

use crate::evaluate::{evaluate, Evaluated};
use crate::memo::key;
use crate::sensitivity::sample::{monte_carlo, morris, saltelli};
use crate::sensitivity::settings::{Method, SensitivitySettings};

/// The cases a batch rides, about: enough to keep every thread busy, few enough that an
/// interrupted study loses little.
const CASES_PER_BATCH: usize = 1024;

/// The samples of a study: the unit points and the factors' values there.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    /// One point of the unit hypercube per sample, in the method's layout.
    pub units: Vec<Vec<f64>>,
    /// The factors' values at each point (their quantile functions).
    pub values: Vec<Vec<f64>>,
}

/// The samples `settings` asks for.
pub fn samples(settings: &SensitivitySettings) -> Samples {
    let d = settings.factors.len();
    let units = match settings.method {
        Method::Sobol => saltelli(d, settings.samples, settings.second_order, settings.seed),
        Method::Morris => morris(d, settings.levels, settings.trajectories, settings.seed),
        Method::MonteCarlo => monte_carlo(d, settings.samples, settings.seed),
    };
    let values = units
        .iter()
        .map(|u| {
            settings
                .factors
                .iter()
                .zip(u)
                .map(|(f, &x)| f.law.at(x))
                .collect()
        })
        .collect();
    Samples { units, values }
}

/// The samples ridden, in order.
#[derive(Clone, Debug)]
pub struct Ridden {
    /// Each sample ridden so far, in the samples' order (all of them unless stopped).
    pub evaluated: Vec<Evaluated>,
    /// Whether the control was cancelled before every sample rode.
    pub stopped: bool,
}

/// How many of `previous` (read back from an interrupted study) are the study's own first
/// samples, value for value: those are kept, the rest ridden again.
pub fn resumable(samples: &Samples, previous: &[Evaluated]) -> usize {
    previous
        .iter()
        .zip(&samples.values)
        .take_while(|(e, v)| key(&e.values) == key(v))
        .count()
}

/// Rides every sample of `samples` after the first `previous.len()` (already ridden), batch by
/// batch on the current rayon pool; `on_case` is called as each case finishes, `on_batch` with
/// every sample ridden so far after each batch (the checkpoint).
pub fn ride(
    study: &Study,
    settings: &SensitivitySettings,
    samples: &Samples,
    previous: Vec<Evaluated>,
    control: &Control,
    on_case: &(dyn Fn() + Sync),
    on_batch: &dyn Fn(&[Evaluated]),
) -> Ridden {
    let design = settings.as_design();
    let per_batch = (CASES_PER_BATCH / study.case_count().max(1)).max(1);
    let mut evaluated = previous;
    while evaluated.len() < samples.values.len() {
        let start = evaluated.len();
        let end = (start + per_batch).min(samples.values.len());
        let batch = evaluate(
            study,
            &design,
            &samples.values[start..end],
            0,
            control,
            on_case,
        );
        // A stopped batch keeps the samples that rode before its first unfinished one: the
        // checkpoint stays a prefix of the study's samples, and an interrupt loses less than a
        // batch.
        let complete = batch.len();
        let rode: Vec<Evaluated> = batch.into_iter().map_while(|e| e).collect();
        let stopped = rode.len() < complete;
        evaluated.extend(rode);
        on_batch(&evaluated);
        if stopped {
            return Ridden {
                evaluated,
                stopped: true,
            };
        }
    }
    Ridden {
        evaluated,
        stopped: false,
    }
}

/// A fingerprint of everything that changes a sample's numbers: the study's own (its cases, roads
/// and files, zipped keys), the weights of its duty cycle and every sensitivity setting. A resumed
/// study refuses samples ridden under any other.
pub fn fingerprint(study: &Study, settings: &SensitivitySettings) -> String {
    let mut hash = Fnv1a::default();
    hash.bytes(study.fingerprint().as_bytes());
    hash.bytes(format!("weights {:?}", study.weights()).as_bytes());
    hash.bytes(format!("sensitivity {settings:?}").as_bytes());
    format!("{:016x}", hash.finish())
}
