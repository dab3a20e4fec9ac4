//! The classic fourth-order Runge–Kutta method at a fixed step: the thesis' integrator.

use nalgebra::SVector;

use crate::ode::{all_finite, interior, Observer, OdeSystem, Problem, Stats, Stop};
use crate::Error;

/// One classic RK4 step of size `h` from `(t, y)`, given `k1 = f(t, y)` (Kutta 1901; Hairer,
/// Nørsett & Wanner, *Solving ODEs I*, Table II.1.2).
#[inline(always)]
pub fn step<const N: usize, S: OdeSystem<N>>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    let half = 0.5 * h;
    let k2 = system.rhs(t + half, &(y + k1 * half));
    let k3 = system.rhs(t + half, &(y + k2 * half));
    let k4 = system.rhs(t + h, &(y + k3 * h));
    y + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0)
}

/// Steps between two looks at the stop request: a few milliseconds of work.
const STOP_EVERY: u64 = 1024;

/// Integrates `problem` at step `h` on the uniform grid `t_k = t0 + k h`, ending with a shorter
/// step when `t_end` is not on the grid. A step that straddles a breakpoint is split there, so that
/// no stage samples across a kink of the input, while the grid itself stays uniform. Ends with
/// [`Error::Stopped`] soon after `stop` is requested.
///
/// `observe(t, y, f(t, y))` is called at every grid point, `t0` and `t_end` included; the
/// derivative it receives is the first stage of the next step, so observing costs nothing.
#[inline(always)]
pub fn integrate<const N: usize, S: OdeSystem<N>>(
    system: &S,
    problem: &Problem<'_, SVector<f64, N>>,
    h: f64,
    stop: Stop<'_>,
    mut observe: impl FnMut(f64, &SVector<f64, N>, &SVector<f64, N>),
) -> Result<(SVector<f64, N>, Stats), Error> {
    integrate_observed(system, problem, h, stop, &mut observe)
}

/// [`integrate`] with any [`Observer`].
#[inline(always)]
pub fn integrate_observed<const N: usize, S: OdeSystem<N>>(
    system: &S,
    problem: &Problem<'_, SVector<f64, N>>,
    h: f64,
    stop: Stop<'_>,
    observer: &mut impl Observer<N>,
) -> Result<(SVector<f64, N>, Stats), Error> {
    let Problem {
        t0: start,
        y0,
        t_end,
        breakpoints,
    } = *problem;
    // A grid point within a millionth of a step of t_end is t_end: that absorbs the rounding in L / V.
    let ratio = (t_end - start) / h;
    let n_steps = if (ratio - ratio.round()).abs() < 1e-6 {
        ratio.round() as u64
    } else {
        ratio.ceil() as u64
    };
    let eps = 1e-9 * h;
    let mut stats = Stats::default();
    let mut y = y0;
    let mut k1 = system.rhs(start, &y);
    stats.rhs_evals += 1;
    observer.observe(start, &y, &k1);
    for k in 0..n_steps {
        // From t0 = 0 this is k h exactly, the thesis' grid.
        let t0 = start + k as f64 * h;
        if k % STOP_EVERY == 0 && stop.requested() {
            return Err(Error::Stopped { t: t0 });
        }
        let t1 = if k + 1 == n_steps {
            t_end
        } else {
            start + (k + 1) as f64 * h
        };
        // To each breakpoint inside the step, then to the grid point, by one call of the step:
        // the equations are compiled into this loop once, not once per kind of step.
        let mut t = t0;
        for end in interior(breakpoints, t0, t1, eps).chain(std::iter::once(t1)) {
            y = step(system, t, &y, &k1, end - t);
            stats.rhs_evals += 4;
            stats.steps += 1;
            if end == t1 && !all_finite(&y) {
                return Err(Error::Diverged { t: t0, step: h });
            }
            t = end;
            k1 = system.rhs(t, &y);
        }
        observer.observe(t1, &y, &k1);
    }
    stats.accepted = stats.steps;
    Ok((y, stats))
}
