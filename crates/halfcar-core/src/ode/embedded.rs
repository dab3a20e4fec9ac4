//! An explicit embedded Runge–Kutta pair with FSAL, PI step-size control and a step budget: the
//! integrator behind `solver.method: dopri5`, `tsit5` and `vern6`, each pair given by its tableau
//! ([`EmbeddedPair`]).
//!
//! Step-size control and the initial-step heuristic follow E. Hairer, S. P. Nørsett and G. Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., §II.4 (eq. 4.11–4.13) and the PI ("Lund")
//! stabilisation of §IV.2, as in their code DOPRI5; the exponents scale with the pair's orders.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use crate::lanes::powers;
use crate::lanes::Lanes;
use crate::ode::tableau::EmbeddedPair;
use crate::ode::{all_finite, OdeSystem, Problem, Stats, Stop};
use crate::Error;

/// Controller constants of DOPRI5: safety factor, step-ratio bounds and the PI exponent β.
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;

/// The PI controller's exponent α = 1/(q+1) − 0.75 β of a pair whose error estimate is of order q
/// (DOPRI5's 0.2 − 0.75 β for q = 4).
#[inline(always)]
const fn alpha<const S: usize, P: EmbeddedPair<S>>() -> f64 {
    1.0 / (P::ERROR_ORDER as f64 + 1.0) - 0.75 * BETA
}

/// Tolerances and limits of the adaptive integration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AdaptiveOptions {
    /// Relative tolerance; > 0.
    pub rtol: f64,
    /// Absolute tolerance; > 0.
    pub atol: f64,
    /// Step budget (accepted plus rejected steps); ≥ 1.
    pub max_steps: u64,
    /// First step size, s; `None` chooses it by Hairer's heuristic (eq. II.4.14).
    pub initial_step: Option<f64>,
}

impl Default for AdaptiveOptions {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: 1e-9,
            max_steps: 1_000_000,
            initial_step: None,
        }
    }
}

/// One trial step of an embedded pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trial<const N: usize> {
    /// The propagated solution at `t + h`.
    pub y: SVector<f64, N>,
    /// `f(t + h, y)`: the last stage, which is the next step's first (FSAL).
    pub derivative: SVector<f64, N>,
    /// The local error estimate `h Σ (b_i − b̂_i) k_i`.
    pub error: SVector<f64, N>,
}

/// `Σ_j w_j k_j` over the `w_j` of `weights[..upto]` that are not zero, left to right; `None` when
/// all are. Skipping the zero weights keeps the sums of each pair's published formula, term for
/// term ([`crate::ode::embedded_lanes`] sums its lanes in the same order).
#[inline(always)]
fn combination<const N: usize, const S: usize>(
    weights: &[f64; S],
    upto: usize,
    k: &[SVector<f64, N>; S],
) -> Option<SVector<f64, N>> {
    let mut sum: Option<SVector<f64, N>> = None;
    for j in 0..upto {
        if weights[j] != 0.0 {
            let term = k[j] * weights[j];
            sum = Some(match sum {
                None => term,
                Some(s) => s + term,
            });
        }
    }
    sum
}

/// Where stage `i` evaluates the derivative: `t + c_i h`, or exactly `t_end` for the stages at
/// the step's end (`c_i = 1`), so that a step landing on a breakpoint evaluates exactly there.
#[inline(always)]
pub(crate) fn stage_time<const S: usize, P: EmbeddedPair<S>, T>(
    stage: usize,
    t: T,
    h: T,
    t_end: T,
    splat: impl Fn(f64) -> T,
) -> T
where
    T: std::ops::Add<Output = T> + std::ops::Mul<Output = T>,
{
    if P::C[stage] == 1.0 {
        t_end
    } else {
        t + splat(P::C[stage]) * h
    }
}

/// The number of non-zero coefficients in row `row` of `A`.
#[inline(always)]
pub(crate) const fn terms_in_row<const S: usize, P: EmbeddedPair<S>>(row: usize) -> usize {
    let mut n = 0;
    let mut j = 0;
    while j < row {
        if P::A[row][j] != 0.0 {
            n += 1;
        }
        j += 1;
    }
    n
}

/// One step of pair `P` of size `h` from `(t, y)` given `k1 = f(t, y)`: `S − 1` new stages.
/// `t_end` is `t + h`, passed so that a step landing on a breakpoint evaluates exactly there.
///
/// A stage of one term is `y + k₁ (h a₂₁)`, one of several `y + (Σ a_ij k_j) h`: the forms of
/// Hairer's DOPRI5, kept so that Dormand–Prince's numbers are those it has always given.
#[inline(always)]
pub fn step<const N: usize, const S: usize, P: EmbeddedPair<S>, Sys: OdeSystem<N>>(
    system: &Sys,
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    t_end: f64,
) -> Trial<N> {
    let mut k = [*k1; S];
    let mut argument = *y;
    for stage in 1..S {
        let row = &P::A[stage];
        argument = if terms_in_row::<S, P>(stage) == 1 {
            let j = (0..stage).find(|&j| row[j] != 0.0).unwrap_or(0);
            y + k[j] * (h * row[j])
        } else {
            match combination(row, stage, &k) {
                Some(sum) => y + sum * h,
                None => *y,
            }
        };
        k[stage] = system.rhs(
            stage_time::<S, P, f64>(stage, t, h, t_end, |c| c),
            &argument,
        );
    }
    let error = combination(&P::E, S, &k).map_or(SVector::zeros(), |e| e * h);
    Trial {
        y: argument,
        derivative: k[S - 1],
        error,
    }
}

/// Hairer's scaled RMS norm of an error estimate (Solving ODEs I, eq. II.4.11): component `i` of
/// `n` is `at(i) = (error, y at the step's start, y at its end)`.
#[inline(always)]
pub(crate) fn scaled_rms(
    n: usize,
    at: impl Fn(usize) -> (f64, f64, f64),
    opts: &AdaptiveOptions,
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
pub(crate) fn scaled_square(err: f64, y0: f64, y1: f64, opts: &AdaptiveOptions) -> f64 {
    let sk = opts.atol + opts.rtol * y0.abs().max(y1.abs());
    let r = err / sk;
    r * r
}

/// The first half of Hairer's starting-step heuristic (Solving ODEs I, §II.4, "Starting step
/// size"): the explicit Euler probe step `h₀` from `y` and `f₀ = f(t, y)`, and `‖f₀‖²`. The caller
/// evaluates `f₁ = f(t + h₀, y + h₀ f₀)` for [`initial_step_from_probe`].
pub(crate) fn probe_step(y: &[f64], f0: &[f64], h_max: f64, opts: &AdaptiveOptions) -> (f64, f64) {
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

/// The second half of the heuristic: the first step from the probe `(h₀, ‖f₀‖²)` and `f₁`, for a
/// method of order `order` (Hairer's `iord`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn initial_step_from_probe(
    order: u32,
    (h, dnf): (f64, f64),
    y: &[f64],
    f0: &[f64],
    f1: &[f64],
    h_max: f64,
    opts: &AdaptiveOptions,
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
        (0.01 / der12).powf(1.0 / order as f64)
    };
    (100.0 * h).min(h1).min(h_max)
}

/// Hairer's starting step for `(t, y)` with `f0 = f(t, y)`: one probe evaluation.
#[allow(clippy::too_many_arguments)]
fn initial_step<const N: usize, Sys: OdeSystem<N>>(
    order: u32,
    system: &Sys,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    h_max: f64,
    opts: &AdaptiveOptions,
    stats: &mut Stats,
) -> f64 {
    let probe = probe_step(y.as_slice(), f0.as_slice(), h_max, opts);
    let f1 = system.rhs(t + probe.0, &(y + f0 * probe.0));
    stats.rhs_evals += 1;
    initial_step_from_probe(
        order,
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
    pub(crate) fn of<const S: usize, P: EmbeddedPair<S>>(err: f64) -> Self {
        Self {
            alpha: powers::pow_positive(err.max(TINY_ERR), alpha::<S, P>()),
            beta: powers::pow_positive(err.max(1e-4), BETA),
        }
    }

    /// [`ControllerPowers::of`] in every lane, each lane's bits the scalar ones'.
    #[inline(always)]
    pub(crate) fn of_lanes<const L: usize, const S: usize, P: EmbeddedPair<S>>(
        errs: [f64; L],
    ) -> [Self; L] {
        let alpha =
            powers::pow_positive_lanes(Lanes(errs.map(|e| e.max(TINY_ERR))), alpha::<S, P>());
        let beta = powers::pow_positive_lanes(Lanes(errs.map(|e| e.max(1e-4))), BETA);
        std::array::from_fn(|l| Self {
            alpha: alpha.0[l],
            beta: beta.0[l],
        })
    }
}

/// One integration's time, step size and controller memory: everything of the integrator but the
/// states, so that cases integrated side by side keep each its own ([`crate::ode::embedded_lanes`]).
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
        opts: &AdaptiveOptions,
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

/// Integrates `problem` with pair `P`, landing exactly on every breakpoint (each one restarts the
/// method there with a fresh `f`, since the input may have a kink); ends with [`Error::Stopped`] at
/// the first trial after `stop` is requested.
///
/// `observe(t, y, f(t, y))` is called at `t0` and after every accepted step; the derivative is the
/// FSAL stage, so observing costs nothing.
pub fn integrate<const N: usize, const S: usize, P: EmbeddedPair<S>, Sys: OdeSystem<N>>(
    system: &Sys,
    problem: &Problem<'_, SVector<f64, N>>,
    opts: &AdaptiveOptions,
    stop: Stop<'_>,
    mut observe: impl FnMut(f64, &SVector<f64, N>, &SVector<f64, N>),
) -> Result<(SVector<f64, N>, Stats), Error> {
    let Problem {
        t0,
        y0,
        t_end,
        breakpoints,
    } = *problem;
    let mut stats = Stats::default();
    let mut y = y0;
    let mut k1 = system.rhs(t0, &y);
    stats.rhs_evals += 1;
    observe(t0, &y, &k1);
    let span = t_end - t0;
    let h = match opts.initial_step {
        Some(h) => h.min(span),
        None => initial_step(P::ORDER, system, t0, &y, &k1, span, opts, &mut stats),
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
            let trial = step::<N, S, P, Sys>(system, clock.t, &y, &k1, clock.h, plan.t1);
            clock.stats.rhs_evals += S as u64 - 1;
            let err = scaled_rms(N, |i| (trial.error[i], y[i], trial.y[i]), opts);
            let powers = ControllerPowers::of::<S, P>(err);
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
