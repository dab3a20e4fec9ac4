//! An embedded pair ([`EmbeddedPair`]) on several cases at once, each lane on its own clock.
//!
//! One pass of the equations evaluates a stage for every lane ([`Lanes`]), but each lane keeps
//! its own time, step size, controller memory and budget ([`Clock`]): a lane accepts, rejects,
//! lands on a breakpoint or finishes when its own case would, so its numbers are exactly those of
//! [`embedded::integrate`] on its case alone, whatever its neighbours do. A lane that has finished
//! idles with a zero step until the last one is done.

use crate::lanes::{Lanes, Real};
use crate::ode::embedded::{self, AdaptiveOptions, Clock, ControllerPowers, Plan, Verdict};
use crate::ode::tableau::EmbeddedPair;
use crate::ode::{Problem, Stats, Stop};
use crate::Error;

/// `N` states of `L` lanes: `block[s]` holds state `s` of every lane.
pub type Block<const L: usize, const N: usize> = [Lanes<L>; N];

/// A first-order system of dimension `N` evaluated for `L` lanes, each at its own time.
pub trait LaneSystem<const L: usize, const N: usize> {
    /// `f(t_l, y_l)` in every lane `l`.
    fn rhs(&self, t: Lanes<L>, y: &Block<L, N>) -> Block<L, N>;
}

/// Lane `l` of `block`.
#[inline(always)]
pub fn lane<const L: usize, const N: usize>(block: &Block<L, N>, l: usize) -> [f64; N] {
    let mut out = [0.0; N];
    for (o, b) in out.iter_mut().zip(block) {
        *o = b.0[l];
    }
    out
}

/// Copies the lanes of `from` whose `mask` is all ones into `to`, the others kept: bit for bit,
/// every lane at once.
#[inline(always)]
fn take_lanes<const L: usize, const N: usize>(
    to: &mut Block<L, N>,
    from: &Block<L, N>,
    mask: &[u64; L],
) {
    for (t, f) in to.iter_mut().zip(from) {
        for ((t, f), m) in t.0.iter_mut().zip(f.0).zip(mask) {
            *t = f64::from_bits((f.to_bits() & m) | (t.to_bits() & !m));
        }
    }
}

/// Copies lane `l` of `from` into `to`.
#[inline(always)]
fn copy_lane<const L: usize, const N: usize>(to: &mut Block<L, N>, from: &Block<L, N>, l: usize) {
    for (t, f) in to.iter_mut().zip(from) {
        t.0[l] = f.0[l];
    }
}

/// `Σ_j w_j k_j[s]` over the non-zero `w_j` of `weights[..upto]`, left to right, as
/// [`embedded::step`] sums its vectors; `None` when every weight is zero.
#[inline(always)]
fn combination<const L: usize, const N: usize, const S: usize>(
    weights: &[f64; S],
    upto: usize,
    k: &[Block<L, N>; S],
    s: usize,
) -> Option<Lanes<L>> {
    let mut sum: Option<Lanes<L>> = None;
    for j in 0..upto {
        if weights[j] != 0.0 {
            let term = k[j][s] * Lanes::splat(weights[j]);
            sum = Some(match sum {
                None => term,
                Some(x) => x + term,
            });
        }
    }
    sum
}

/// Stage `ROW`'s argument `y + (Σ_j a_ij k_j) h` into `out` (`y + k₁ (h a₂₁)` for a row of one
/// term), operation for operation as [`embedded::step`] forms it. `ROW` is a constant so that
/// each row's sum is unrolled with its coefficients, the zero ones dropped.
#[inline(always)]
fn stage_argument<
    const L: usize,
    const N: usize,
    const S: usize,
    P: EmbeddedPair<S>,
    const ROW: usize,
>(
    out: &mut Block<L, N>,
    y: &Block<L, N>,
    h: Lanes<L>,
    k: &[Block<L, N>; S],
) {
    if ROW >= S {
        return;
    }
    let row = &P::A[ROW];
    if embedded::terms_in_row::<S, P>(ROW) == 1 {
        let j = (0..ROW).find(|&j| row[j] != 0.0).unwrap_or(0);
        let factor = h * Lanes::splat(row[j]);
        for (s, o) in out.iter_mut().enumerate() {
            *o = y[s] + k[j][s] * factor;
        }
        return;
    }
    for (s, o) in out.iter_mut().enumerate() {
        *o = match combination(row, ROW, k, s) {
            Some(sum) => y[s] + sum * h,
            None => y[s],
        };
    }
}

/// The stages of one trial in every lane, kept from trial to trial so that none of them is
/// copied: `k[0]` is the derivative at the lanes' current states (FSAL), `k[S − 1]` the one at the
/// trial's end and `end` the trial's solution.
struct Stages<const L: usize, const N: usize, const S: usize> {
    k: [Block<L, N>; S],
    end: Block<L, N>,
}

/// One trial of pair `P` in every lane from `y` (whose derivative is `stages.k[0]`) over `h` to
/// `t1`: fills `stages` and returns the local error estimate — lane by lane the operations of
/// [`embedded::step`].
///
/// The stages go round a loop rather than being written out, so that the (large) derivative is
/// compiled once per kernel rather than once per stage; each stage's sum is unrolled with its
/// constant coefficients.
#[inline(always)]
fn step<
    const L: usize,
    const N: usize,
    const S: usize,
    P: EmbeddedPair<S>,
    Sys: LaneSystem<L, N>,
>(
    system: &Sys,
    t: Lanes<L>,
    y: &Block<L, N>,
    h: Lanes<L>,
    t1: Lanes<L>,
    stages: &mut Stages<L, N, S>,
) -> Block<L, N> {
    let Stages { k, end: argument } = stages;
    for stage in 1..S {
        // The derivative after the `match`, so that it is still compiled once. Rows 1 to 9 cover
        // the pairs of up to ten stages.
        match stage {
            1 => stage_argument::<L, N, S, P, 1>(argument, y, h, k),
            2 => stage_argument::<L, N, S, P, 2>(argument, y, h, k),
            3 => stage_argument::<L, N, S, P, 3>(argument, y, h, k),
            4 => stage_argument::<L, N, S, P, 4>(argument, y, h, k),
            5 => stage_argument::<L, N, S, P, 5>(argument, y, h, k),
            6 => stage_argument::<L, N, S, P, 6>(argument, y, h, k),
            7 => stage_argument::<L, N, S, P, 7>(argument, y, h, k),
            8 => stage_argument::<L, N, S, P, 8>(argument, y, h, k),
            _ => stage_argument::<L, N, S, P, 9>(argument, y, h, k),
        }
        let at = embedded::stage_time::<S, P, Lanes<L>>(stage, t, h, t1, Lanes::splat);
        k[stage] = system.rhs(at, argument);
    }
    let mut error = [Lanes::splat(0.0); N];
    for (s, e) in error.iter_mut().enumerate() {
        if let Some(sum) = combination(&P::E, S, k, s) {
            *e = sum * h;
        }
    }
    error
}

/// Every lane's [`embedded::scaled_rms`] of the trial's error estimate — each lane's sum in the
/// scalar order, so the same bits, the lanes side by side — and whether its trial state is finite.
#[inline(always)]
fn judged<const L: usize, const N: usize>(
    error: &Block<L, N>,
    start: &Block<L, N>,
    end: &Block<L, N>,
    opts: &AdaptiveOptions,
) -> ([f64; L], [bool; L]) {
    let mut sum = [0.0; L];
    let mut finite = [true; L];
    for s in 0..N {
        for l in 0..L {
            sum[l] += embedded::scaled_square(error[s].0[l], start[s].0[l], end[s].0[l], opts);
            finite[l] &= end[s].0[l].is_finite();
        }
    }
    (sum.map(|x| (x / N as f64).sqrt()), finite)
}

/// Where a lane stands.
#[derive(Clone, Debug, PartialEq)]
enum Progress {
    /// Integrating segment `segment`.
    Running { segment: usize },
    /// Done: its final state and work, or its error.
    Finished(Result<Stats, Error>),
}

/// What [`integrate`] calls after each trial: `observe(seen, t, y, f)`. Any closure is one; a hot
/// observer of its own type with an `#[inline(always)]` method is compiled into the integrator's
/// loop (as [`crate::ode::Observer`] for the fixed-step integrator).
pub trait LaneObserver<const L: usize, const N: usize> {
    /// Observes the lanes `seen` at their times `t`, states `y` and derivatives `dy`.
    fn observe(&mut self, seen: &[bool; L], t: Lanes<L>, y: &Block<L, N>, dy: &Block<L, N>);
}

impl<const L: usize, const N: usize, F> LaneObserver<L, N> for F
where
    F: FnMut(&[bool; L], Lanes<L>, &Block<L, N>, &Block<L, N>),
{
    #[inline(always)]
    fn observe(&mut self, seen: &[bool; L], t: Lanes<L>, y: &Block<L, N>, dy: &Block<L, N>) {
        self(seen, t, y, dy)
    }
}

/// [`embedded::integrate`] of `L` cases at once, each from its lane of the problem's `y0` at `t0` to
/// `t_end` over the same breakpoints and options. `observer` is called at `t0` with every lane
/// seen, and after each trial with the lanes `seen` that have just accepted a step: for those
/// lanes, `t`, `y` and `f` hold their new time, state and derivative (the other lanes hold values
/// to be ignored). A lane is seen exactly where [`embedded::integrate`] observes its case alone. Returns each lane's
/// final state and work, or its error — exactly what [`embedded::integrate`] returns for that case
/// alone.
#[allow(clippy::type_complexity)]
#[inline(always)]
pub fn integrate<
    const L: usize,
    const N: usize,
    const S: usize,
    P: EmbeddedPair<S>,
    Sys: LaneSystem<L, N>,
>(
    system: &Sys,
    problem: &Problem<'_, Block<L, N>>,
    opts: &AdaptiveOptions,
    stop: Stop<'_>,
    observer: &mut impl LaneObserver<L, N>,
) -> [Result<([f64; N], Stats), Error>; L] {
    let Problem {
        t0,
        y0,
        t_end,
        breakpoints,
    } = *problem;
    let ends: Vec<f64> = embedded::segment_ends(t0, t_end, breakpoints).collect();
    let span = t_end - t0;
    let mut y = y0;
    let mut stages = Stages {
        k: [system.rhs(Lanes::splat(t0), &y); S],
        end: y,
    };
    observer.observe(&[true; L], Lanes::splat(t0), &y, &stages.k[0]);
    let mut spent = Stats {
        rhs_evals: 1,
        ..Stats::default()
    };
    let first_steps: [f64; L] = match opts.initial_step {
        Some(h) => [h.min(span); L],
        None => {
            // Hairer's heuristic in every lane, its probe evaluations done together.
            let probes: [(f64, f64); L] = std::array::from_fn(|l| {
                embedded::probe_step(&lane(&y, l), &lane(&stages.k[0], l), span, opts)
            });
            let h0 = Lanes(probes.map(|p| p.0));
            let probe_y: Block<L, N> = std::array::from_fn(|s| y[s] + stages.k[0][s] * h0);
            let f1 = system.rhs(Lanes::splat(t0) + h0, &probe_y);
            spent.rhs_evals += 1;
            std::array::from_fn(|l| {
                embedded::initial_step_from_probe(
                    P::ORDER,
                    probes[l],
                    &lane(&y, l),
                    &lane(&stages.k[0], l),
                    &lane(&f1, l),
                    span,
                    opts,
                )
            })
        }
    };
    let mut clocks: [Clock; L] = std::array::from_fn(|l| Clock::new(t0, first_steps[l], spent));
    let mut progress: [Progress; L] = std::array::from_fn(|_| Progress::Running { segment: 0 });
    let mut plans: [Option<Plan>; L] = [None; L];
    loop {
        let mut t = Lanes::splat(0.0);
        let mut h = Lanes::splat(0.0);
        let mut t1 = Lanes::splat(0.0);
        for l in 0..L {
            t.0[l] = clocks[l].t;
            t1.0[l] = clocks[l].t;
            plans[l] = None;
            let Progress::Running { segment } = progress[l] else {
                continue;
            };
            match clocks[l].plan(ends[segment], opts, stop) {
                Ok(plan) => {
                    h.0[l] = clocks[l].h;
                    t1.0[l] = plan.t1;
                    plans[l] = Some(plan);
                }
                Err(e) => finish(&mut progress[l], &mut y, &y0, l, Err(e)),
            }
        }
        if plans.iter().all(Option::is_none) {
            break;
        }
        let error = step::<L, N, S, P, Sys>(system, t, &y, h, t1, &mut stages);
        let (errs, finite) = judged(&error, &y, &stages.end, opts);
        let powers = ControllerPowers::of_lanes::<L, S, P>(errs);
        let mut restarting = [false; L];
        let mut accepted = [false; L];
        for l in 0..L {
            let Some(plan) = plans[l] else {
                continue;
            };
            let clock = &mut clocks[l];
            clock.stats.rhs_evals += S as u64 - 1;
            let verdict = clock.judge(plan, errs[l], powers[l], finite[l], || {
                y.iter().all(|v| v.0[l].is_finite())
            });
            match verdict {
                Err(e) => finish(&mut progress[l], &mut y, &y0, l, Err(e)),
                Ok(Verdict::Rejected) => {}
                Ok(Verdict::Accepted) => {
                    accepted[l] = true;
                    if plan.last {
                        let Progress::Running { segment } = progress[l] else {
                            unreachable!("only running lanes have a plan")
                        };
                        if segment + 1 == ends.len() {
                            let stats = clock.stats;
                            progress[l] = Progress::Finished(Ok(stats));
                        } else {
                            progress[l] = Progress::Running {
                                segment: segment + 1,
                            };
                            clock.start_segment();
                            restarting[l] = true;
                        }
                    }
                }
            }
        }
        if accepted.contains(&true) {
            // The accepted lanes move to their trial's end (FSAL: its last stage is their f).
            let mask = accepted.map(|a| if a { u64::MAX } else { 0 });
            let Stages { k, end } = &mut stages;
            take_lanes(&mut y, end, &mask);
            let (first, rest) = k.split_at_mut(1);
            take_lanes(&mut first[0], &rest[S - 2], &mask);
            let t_now = Lanes(std::array::from_fn(|l| clocks[l].t));
            observer.observe(&accepted, t_now, &y, &stages.k[0]);
        }
        if restarting.contains(&true) {
            // A breakpoint restarts the method with a fresh f (the input may have a kink there):
            // one evaluation serves every lane that has just landed on one.
            let t_now = Lanes(std::array::from_fn(|l| clocks[l].t));
            let fresh = system.rhs(t_now, &y);
            for l in (0..L).filter(|&l| restarting[l]) {
                copy_lane(&mut stages.k[0], &fresh, l);
                clocks[l].stats.rhs_evals += 1;
            }
        }
    }
    let mut l = 0;
    progress.map(|p| {
        let result = match p {
            Progress::Finished(Ok(stats)) => Ok((lane(&y, l), stats)),
            Progress::Finished(Err(e)) => Err(e),
            Progress::Running { .. } => unreachable!("the loop ends when every lane has finished"),
        };
        l += 1;
        result
    })
}

/// Marks lane `l` finished with `result`; a failed lane's state is reset to its start, so that
/// the idle lane keeps the others' arithmetic on its fast, finite path.
#[inline(always)]
fn finish<const L: usize, const N: usize>(
    progress: &mut Progress,
    y: &mut Block<L, N>,
    y0: &Block<L, N>,
    l: usize,
    result: Result<Stats, Error>,
) {
    if result.is_err() {
        copy_lane(y, y0, l);
    }
    *progress = Progress::Finished(result);
}
