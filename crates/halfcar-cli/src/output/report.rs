//! What a run produced. Its rows are on disk, in the partial files of the output directory.

use std::time::Duration;

use std::sync::Arc;

use halfcar_core::fatigue::FatigueSpectrum;
use halfcar_core::History;
use halfcar_study::{CaseFailure, Study};

use crate::output::partial::Partial;

/// A run's account of itself: how far it got, what failed, how long it took.
#[derive(Debug)]
pub struct Report {
    /// The last checkpoint: how many cases (the first ones) have rows, and where.
    pub checkpoint: Partial,
    /// Failed cases, by case index.
    pub failures: Vec<CaseFailure>,
    /// The time history, for a single case that asked for it.
    pub history: Option<History>,
    /// Wall time of this run's simulations.
    pub wall_time: Duration,
    /// Worker threads used.
    pub threads: usize,
    /// Cases taken over from a partial run.
    pub resumed: usize,
    /// Each case's battery fatigue spectra, when the study asks for them (else empty).
    pub fatigue: Vec<Option<Arc<FatigueSpectrum>>>,
}

impl Report {
    /// How many cases failed numerically.
    pub fn failed(&self) -> usize {
        self.failures.len()
    }

    /// How many cases have rows.
    pub fn done(&self) -> usize {
        self.checkpoint.done
    }

    /// Whether every case of `study` has a row.
    pub fn is_complete(&self, study: &Study) -> bool {
        self.done() == study.case_count()
    }
}
