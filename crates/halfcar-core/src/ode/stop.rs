//! A request to stop an integration early, so that a long case ends within a fraction of a second
//! of Ctrl-C instead of at the end of its road.

use std::sync::atomic::{AtomicBool, Ordering};

/// Whether whoever watches a run has asked it to stop: a shared flag, or none (never stop).
#[derive(Clone, Copy, Debug, Default)]
pub struct Stop<'a>(Option<&'a AtomicBool>);

impl<'a> Stop<'a> {
    /// Never asked to stop.
    pub const NEVER: Stop<'static> = Stop(None);

    /// Asked to stop once `flag` is set.
    pub fn on(flag: &'a AtomicBool) -> Self {
        Self(Some(flag))
    }

    /// Whether the stop has been asked for (a relaxed load: the integrators look at every step).
    #[inline(always)]
    pub fn requested(&self) -> bool {
        self.0.is_some_and(|flag| flag.load(Ordering::Relaxed))
    }
}
