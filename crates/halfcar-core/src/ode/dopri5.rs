//! Dormand–Prince 5(4) with FSAL, PI step-size control and a step budget.
//!
//! Coefficients: J. R. Dormand and P. J. Prince, "A family of embedded Runge–Kutta formulae",
//! J. Comput. Appl. Math. 6 (1980) 19–26. Step-size control and the initial-step heuristic follow
//! E. Hairer, S. P. Nørsett and G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed.,
//! §II.4 (eq. 4.11–4.13) and the PI ("Lund") stabilisation of §IV.2, as in their code DOPRI5.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use crate::lanes::powers;
use crate::lanes::Lanes;
use crate::ode::{all_finite, OdeSystem, Stats, Stop};
use crate::Error;

/// Nodes `c_i`.
pub const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// Coupling coefficients `a_ij` (row i, lower triangle).
pub const A: [[f64; 6]; 7] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// Fifth-order weights `b_i` (equal to the last row of `A`: first same as last).
pub const B: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];

/// Embedded fourth-order weights `b̂_i`.
pub const B_HAT: [f64; 7] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

/// Error weights `e_i = b_i − b̂_i`.
pub(crate) const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Controller constants of DOPRI5: safety factor, step-ratio bounds and the PI exponents.
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;
const ALPHA: f64 = 0.2 - 0.75 * BETA;

/// Tolerances and limits of the adaptive integration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Dopri5Options {
    /// Relative tolerance; > 0.
    pub rtol: f64,
    /// Absolute tolerance; > 0.
    pub atol: f64,
    /// Step budget (accepted plus rejected steps); ≥ 1.
    pub max_steps: u64,
    /// First step size, s; `None` chooses it by Hairer's heuristic (eq. II.4.14).
    pub initial_step: Option<f64>,
}

impl Default for Dopri5Options {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: 1e-9,
            max_steps: 1_000_000,
            initial_step: None,
        }
    }
}

/// One Dormand–Prince trial step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trial<const N: usize> {
    /// The fifth-order solution at `t + h`.
    pub y: SVector<f64, N>,
    /// `f(t + h, y)`: the seventh stage, which is the next step's first (FSAL).
    pub derivative: SVector<f64, N>,
    /// The local error estimate `h Σ (b_i − b̂_i) k_i`.
    pub error: SVector<f64, N>,
}

/// One Dormand–Prince 5(4) step of size `h` from `(t, y)` given `k1 = f(t, y)`: six new stages.
/// `t_end` is `t + h`, passed so that a step landing on a breakpoint evaluates exactly there.
#[inline(always)]
pub fn step<const N: usize, S: OdeSystem<N>>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    t_end: f64,
) -> Trial<N> {
    let k1 = *k1;
    let k2 = system.rhs(t + C[1] * h, &(y + k1 * (h * A[1][0])));
    let k3 = system.rhs(t + C[2] * h, &(y + (k1 * A[2][0] + k2 * A[2][1]) * h));
    let k4 = system.rhs(
        t + C[3] * h,
        &(y + (k1 * A[3][0] + k2 * A[3][1] + k3 * A[3][2]) * h),
    );
    let k5 = system.rhs(
        t + C[4] * h,
        &(y + (k1 * A[4][0] + k2 * A[4][1] + k3 * A[4][2] + k4 * A[4][3]) * h),
    );
    let k6 = system.rhs(
        t_end,
        &(y + (k1 * A[5][0] + k2 * A[5][1] + k3 * A[5][2] + k4 * A[5][3] + k5 * A[5][4]) * h),
    );
    let y1 = y + (k1 * A[6][0] + k3 * A[6][2] + k4 * A[6][3] + k5 * A[6][4] + k6 * A[6][5]) * h;
    let k7 = system.rhs(t_end, &y1);
    Trial {
        y: y1,
        derivative: k7,
        error: (k1 * E[0] + k3 * E[2] + k4 * E[3] + k5 * E[4] + k6 * E[5] + k7 * E[6]) * h,
    }
}

/// Hairer's scaled RMS norm of an error estimate (Solving ODEs I, eq. II.4.11): component `i` of
/// `n` is `at(i) = (error, y at the step's start, y at its end)`.
#[inline(always)]
pub(crate) fn scaled_rms(
    n: usize,
    at: impl Fn(usize) -> (f64, f64, f64),
    opts: &Dopri5Options,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..n {
        let (err, y0, y1) = at(i);
        sum += scaled_square(err, y0, y1, opts);
    }
    (sum / n as f64).sqrt()
}

/// One component's term of [`scaled_rms`]: `(err / sk)²`, `sk = atol + rtol · max(|y₀|, |y₁|)`.
#[inline(always)]
pub(crate) fn scaled_square(err: f64, y0: f64, y1: f64, opts: &Dopri5Options) -> f64 {
    let sk = opts.atol + opts.rtol * y0.abs().max(y1.abs());
    let r = err / sk;
    r * r
}

/// The first half of Hairer's starting-step heuristic (Solving ODEs I, §II.4, "Starting step
/// size"): the explicit Euler probe step `h₀` from `y` and `f₀ = f(t, y)`, and `‖f₀‖²`. The caller
/// evaluates `f₁ = f(t + h₀, y + h₀ f₀)` for [`initial_step_from_probe`].
pub(crate) fn probe_step(y: &[f64], f0: &[f64], h_max: f64, opts: &Dopri5Options) -> (f64, f64) {
    let mut dnf = 0.0;
    let mut dny = 0.0;
    for (y, f) in y.iter().zip(f0) {
        let sk = opts.atol + opts.rtol * y.abs();
        dnf += (f / sk).powi(2);
        dny += (y / sk).powi(2);
    }
    let h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    (h.min(h_max), dnf)
}

/// The second half of the heuristic: the first step from the probe `(h₀, ‖f₀‖²)` and `f₁`.
pub(crate) fn initial_step_from_probe(
    (h, dnf): (f64, f64),
    y: &[f64],
    f0: &[f64],
    f1: &[f64],
    h_max: f64,
    opts: &Dopri5Options,
) -> f64 {
    let mut der2 = 0.0;
    for ((y, f0), f1) in y.iter().zip(f0).zip(f1) {
        let sk = opts.atol + opts.rtol * y.abs();
        der2 += ((f1 - f0) / sk).powi(2);
    }
    let der2 = der2.sqrt() / h;
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / 5.0)
    };
    (100.0 * h).min(h1).min(h_max)
}

/// Hairer's starting step for `(t, y)` with `f0 = f(t, y)`: one probe evaluation.
fn initial_step<const N: usize, S: OdeSystem<N>>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    h_max: f64,
    opts: &Dopri5Options,
    stats: &mut Stats,
) -> f64 {
    let probe = probe_step(y.as_slice(), f0.as_slice(), h_max, opts);
    let f1 = system.rhs(t + probe.0, &(y + f0 * probe.0));
    stats.rhs_evals += 1;
    initial_step_from_probe(
        probe,
        y.as_slice(),
        f0.as_slice(),
        f1.as_slice(),
        h_max,
        opts,
    )
}

/// The next trial step, as [`Clock::plan`] sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Plan {
    /// Where the trial step ends: `t + h`, or exactly the segment's end.
    pub(crate) t1: f64,
    /// Whether it ends the segment.
    pub(crate) last: bool,
}

/// What the error control made of a trial step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Verdict {
    /// Taken: the solution moves to the trial's end.
    Accepted,
    /// Refused: the same start is tried again with the smaller step now in the clock.
    Rejected,
}

/// The two powers of a trial's error norm that Hairer's PI controller takes:
/// `err^α` and `max(err, 10⁻⁴)^β` (Solving ODEs I, §IV.2).
#[derive(Clone, Copy, Debug)]
pub(crate) struct ControllerPowers {
    /// `err^α`.
    pub(crate) alpha: f64,
    /// `max(err, 10⁻⁴)^β`, the next trial's `err_old^β` if this one is accepted.
    pub(crate) beta: f64,
}

/// Below this error norm the step-size factor sits at its lower bound whatever `err^α` is
/// (`TINY_ERR^α / (10⁻⁴)^β / SAFETY < 1/FAC_MAX`), so the power may take it instead of zero.
const TINY_ERR: f64 = 1e-12;

impl ControllerPowers {
    /// The powers of `err` (any value: a non-finite one gives numbers the controller never uses).
    #[inline(always)]
    pub(crate) fn of(err: f64) -> Self {
        Self {
            alpha: powers::pow_positive(err.max(TINY_ERR), ALPHA),
            beta: powers::pow_positive(err.max(1e-4), BETA),
        }
    }

    /// [`ControllerPowers::of`] in every lane, each lane's bits the scalar ones'.
    #[inline(always)]
    pub(crate) fn of_lanes<const L: usize>(errs: [f64; L]) -> [Self; L] {
        let alpha = powers::pow_positive_lanes(Lanes(errs.map(|e| e.max(TINY_ERR))), ALPHA);
        let beta = powers::pow_positive_lanes(Lanes(errs.map(|e| e.max(1e-4))), BETA);
        std::array::from_fn(|l| Self {
            alpha: alpha.0[l],
            beta: beta.0[l],
        })
    }
}

/// One integration's time, step size and controller memory: everything of Dormand–Prince but
/// the states, so that cases integrated side by side keep each its own ([`crate::ode::dopri5_lanes`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Clock {
    /// The current time.
    pub(crate) t: f64,
    /// The next trial's step size.
    pub(crate) h: f64,
    /// `err_old^β` of the PI controller, updated on acceptance only.
    err_old_beta: f64,
    /// Whether the last trial was rejected (the step may then not grow, Hairer's rule).
    rejected_last: bool,
    /// Work so far.
    pub(crate) stats: Stats,
}

impl Clock {
    /// A clock at `t` with first step `h`, having spent `stats`.
    pub(crate) fn new(t: f64, h: f64, stats: Stats) -> Self {
        Self {
            t,
            h,
            err_old_beta: 1e-4_f64.powf(BETA),
            rejected_last: false,
            stats,
        }
    }

    /// A new segment begins at a breakpoint: its first trial may grow the step again.
    pub(crate) fn start_segment(&mut self) {
        self.rejected_last = false;
    }

    /// Sets up the next trial towards `segment_end`, stretching the step to land on it when it is
    /// within 1 % of reach, or fails when the budget is spent, the step has underflowed or `stop`
    /// is requested.
    #[inline(always)]
    pub(crate) fn plan(
        &mut self,
        segment_end: f64,
        opts: &Dopri5Options,
        stop: Stop<'_>,
    ) -> Result<Plan, Error> {
        let t = self.t;
        if stop.requested() {
            return Err(Error::Stopped { t });
        }
        if self.stats.steps >= opts.max_steps {
            return Err(Error::MaxSteps {
                t,
                steps: opts.max_steps,
            });
        }
        if 0.1 * self.h.abs() <= t.abs() * f64::EPSILON {
            return Err(Error::StepSizeUnderflow { t, step: self.h });
        }
        let last = t + 1.01 * self.h >= segment_end;
        if last {
            self.h = segment_end - t;
        }
        self.stats.steps += 1;
        let t1 = if last { segment_end } else { t + self.h };
        Ok(Plan { t1, last })
    }

    /// Judges the trial `plan` by its scaled error `err`; `trial_finite` tells whether its solution
    /// is finite and `start_finite()` whether the state it started from is. On acceptance the
    /// clock moves to `plan.t1`; either way it holds the next step size.
    #[inline(always)]
    pub(crate) fn judge(
        &mut self,
        plan: Plan,
        err: f64,
        powers: ControllerPowers,
        trial_finite: bool,
        start_finite: impl FnOnce() -> bool,
    ) -> Result<Verdict, Error> {
        let h = self.h;
        if !err.is_finite() || !trial_finite {
            // A non-finite trial step only tells that h is far too large while the state is finite.
            if start_finite() && h.abs() > f64::EPSILON * self.t.abs().max(1.0) * 1e3 {
                self.h = h * FAC_MIN;
                self.rejected_last = true;
                self.stats.rejected += 1;
                return Ok(Verdict::Rejected);
            }
            return Err(Error::Diverged { t: self.t, step: h });
        }
        // PI controller with Lund stabilisation: fac = err^α / err_old^β, bounded, with safety.
        let fac11 = powers.alpha;
        let fac = (fac11 / self.err_old_beta / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
        let mut h_new = h / fac;
        if err <= 1.0 {
            self.err_old_beta = powers.beta;
            self.stats.accepted += 1;
            self.t = plan.t1;
            if self.rejected_last {
                h_new = h_new.min(h);
            }
            self.rejected_last = false;
            self.h = h_new;
            Ok(Verdict::Accepted)
        } else {
            self.h = h / (1.0 / FAC_MIN).min(fac11 / SAFETY);
            self.rejected_last = true;
            if self.stats.accepted >= 1 {
                self.stats.rejected += 1;
            }
            Ok(Verdict::Rejected)
        }
    }
}

/// The segment ends of an integration from `t0` to `t_end`: the breakpoints strictly inside, then
/// `t_end`.
pub(crate) fn segment_ends(
    t0: f64,
    t_end: f64,
    breakpoints: &[f64],
) -> impl Iterator<Item = f64> + '_ {
    breakpoints
        .iter()
        .copied()
        .filter(move |&b| b > t0 && b < t_end)
        .chain(std::iter::once(t_end))
}

/// Integrates from `(t0, y0)` to `t_end`, landing exactly on every breakpoint in between (each one
/// restarts the method there with a fresh `f`, since the input may have a kink).
///
/// `observe(t, y, f(t, y))` is called at `t0` and after every accepted step; the derivative is the
/// FSAL stage, so observing costs nothing.
pub fn integrate<const N: usize, S: OdeSystem<N>>(
    system: &S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    breakpoints: &[f64],
    opts: &Dopri5Options,
    observe: impl FnMut(f64, &SVector<f64, N>, &SVector<f64, N>),
) -> Result<(SVector<f64, N>, Stats), Error> {
    integrate_until(
        system,
        t0,
        y0,
        t_end,
        breakpoints,
        opts,
        Stop::NEVER,
        observe,
    )
}

/// As [`integrate`], ending with [`Error::Stopped`] at the first trial after `stop` is requested.
#[allow(clippy::too_many_arguments)]
pub fn integrate_until<const N: usize, S: OdeSystem<N>>(
    system: &S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    breakpoints: &[f64],
    opts: &Dopri5Options,
    stop: Stop<'_>,
    mut observe: impl FnMut(f64, &SVector<f64, N>, &SVector<f64, N>),
) -> Result<(SVector<f64, N>, Stats), Error> {
    let mut stats = Stats::default();
    let mut y = y0;
    let mut k1 = system.rhs(t0, &y);
    stats.rhs_evals += 1;
    observe(t0, &y, &k1);
    let span = t_end - t0;
    let h = match opts.initial_step {
        Some(h) => h.min(span),
        None => initial_step(system, t0, &y, &k1, span, opts, &mut stats),
    };
    let mut clock = Clock::new(t0, h, stats);
    for (segment, segment_end) in segment_ends(t0, t_end, breakpoints).enumerate() {
        if segment > 0 {
            k1 = system.rhs(clock.t, &y);
            clock.stats.rhs_evals += 1;
            clock.start_segment();
        }
        loop {
            let plan = clock.plan(segment_end, opts, stop)?;
            let trial = step(system, clock.t, &y, &k1, clock.h, plan.t1);
            clock.stats.rhs_evals += 6;
            let err = scaled_rms(N, |i| (trial.error[i], y[i], trial.y[i]), opts);
            let powers = ControllerPowers::of(err);
            match clock.judge(plan, err, powers, all_finite(&trial.y), || all_finite(&y))? {
                Verdict::Accepted => {
                    k1 = trial.derivative;
                    y = trial.y;
                    observe(clock.t, &y, &k1);
                    if plan.last {
                        break;
                    }
                }
                Verdict::Rejected => {}
            }
        }
    }
    Ok((y, clock.stats))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dot(w: &[f64; 7], v: impl Fn(usize) -> f64) -> f64 {
        (0..7).map(|i| w[i] * v(i)).sum()
    }

    fn a_times(v: impl Fn(usize) -> f64) -> [f64; 7] {
        let mut out = [0.0; 7];
        for (i, row) in A.iter().enumerate() {
            out[i] = (0..6).map(|j| row[j] * v(j)).sum();
        }
        out
    }

    #[test]
    fn rows_of_a_sum_to_the_nodes() {
        for i in 0..7 {
            let s: f64 = A[i].iter().sum();
            assert!((s - C[i]).abs() < 1e-15, "row {i}");
        }
    }

    #[test]
    fn fifth_order_weights_satisfy_all_seventeen_order_conditions() {
        let b = &B;
        let c = |i: usize| C[i];
        let ac = a_times(c);
        let ac2 = a_times(|j| C[j] * C[j]);
        let ac3 = a_times(|j| C[j].powi(3));
        let aac = a_times(|j| ac[j]);
        let acac = a_times(|j| C[j] * ac[j]);
        let aac2 = a_times(|j| ac2[j]);
        let aaac = a_times(|j| aac[j]);
        let conditions: [(f64, f64); 17] = [
            (dot(b, |_| 1.0), 1.0),
            (dot(b, c), 1.0 / 2.0),
            (dot(b, |i| c(i).powi(2)), 1.0 / 3.0),
            (dot(b, |i| ac[i]), 1.0 / 6.0),
            (dot(b, |i| c(i).powi(3)), 1.0 / 4.0),
            (dot(b, |i| c(i) * ac[i]), 1.0 / 8.0),
            (dot(b, |i| ac2[i]), 1.0 / 12.0),
            (dot(b, |i| aac[i]), 1.0 / 24.0),
            (dot(b, |i| c(i).powi(4)), 1.0 / 5.0),
            (dot(b, |i| c(i).powi(2) * ac[i]), 1.0 / 10.0),
            (dot(b, |i| ac[i] * ac[i]), 1.0 / 20.0),
            (dot(b, |i| c(i) * ac2[i]), 1.0 / 15.0),
            (dot(b, |i| ac3[i]), 1.0 / 20.0),
            (dot(b, |i| c(i) * aac[i]), 1.0 / 30.0),
            (dot(b, |i| acac[i]), 1.0 / 40.0),
            (dot(b, |i| aac2[i]), 1.0 / 60.0),
            (dot(b, |i| aaac[i]), 1.0 / 120.0),
        ];
        for (k, (got, want)) in conditions.iter().enumerate() {
            assert!((got - want).abs() < 1e-14, "condition {k}: {got} vs {want}");
        }
    }

    #[test]
    fn embedded_weights_are_fourth_order_but_not_fifth() {
        let b = &B_HAT;
        let c = |i: usize| C[i];
        let ac = a_times(c);
        let ac2 = a_times(|j| C[j] * C[j]);
        let aac = a_times(|j| ac[j]);
        let conditions: [(f64, f64); 8] = [
            (dot(b, |_| 1.0), 1.0),
            (dot(b, c), 1.0 / 2.0),
            (dot(b, |i| c(i).powi(2)), 1.0 / 3.0),
            (dot(b, |i| ac[i]), 1.0 / 6.0),
            (dot(b, |i| c(i).powi(3)), 1.0 / 4.0),
            (dot(b, |i| c(i) * ac[i]), 1.0 / 8.0),
            (dot(b, |i| ac2[i]), 1.0 / 12.0),
            (dot(b, |i| aac[i]), 1.0 / 24.0),
        ];
        for (k, (got, want)) in conditions.iter().enumerate() {
            assert!((got - want).abs() < 1e-14, "condition {k}: {got} vs {want}");
        }
        assert!((dot(b, |i| c(i).powi(4)) - 0.2).abs() > 1e-4);
        for i in 0..7 {
            assert!((B[i] - B_HAT[i] - E[i]).abs() < 1e-16);
        }
    }
}
