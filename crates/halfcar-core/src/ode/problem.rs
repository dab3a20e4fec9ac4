//! An initial-value problem as every integrator takes it.

/// `ẏ = f(t, y)` from `(t0, y0)` to `t_end`, landing exactly on each breakpoint in between (where
/// the input may have a kink, so that no step straddles one). `Y` is the state: one case's vector,
/// or a block of lanes.
#[derive(Clone, Copy, Debug)]
pub struct Problem<'a, Y> {
    /// Start time, s.
    pub t0: f64,
    /// State at `t0`.
    pub y0: Y,
    /// End time, s; after `t0`.
    pub t_end: f64,
    /// Times the integration lands on, s (increasing; those outside `(t0, t_end)` are ignored).
    pub breakpoints: &'a [f64],
}

impl<Y> Problem<'static, Y> {
    /// From `(0, y0)` to `t_end` with no breakpoint.
    pub fn new(y0: Y, t_end: f64) -> Self {
        Problem {
            t0: 0.0,
            y0,
            t_end,
            breakpoints: &[],
        }
    }
}

impl<Y> Problem<'_, Y> {
    /// The same problem landing on `breakpoints`.
    pub fn with_breakpoints(self, breakpoints: &[f64]) -> Problem<'_, Y> {
        Problem {
            t0: self.t0,
            y0: self.y0,
            t_end: self.t_end,
            breakpoints,
        }
    }

    /// The same problem starting at `t0`.
    pub fn from(self, t0: f64) -> Self {
        Problem { t0, ..self }
    }
}
