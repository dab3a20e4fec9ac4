//! Dormand–Prince 5(4) with FSAL, PI step-size control and a step budget.
//!
//! Coefficients: J. R. Dormand and P. J. Prince, "A family of embedded Runge–Kutta formulae",
//! J. Comput. Appl. Math. 6 (1980) 19–26. Step-size control and the initial-step heuristic follow
//! E. Hairer, S. P. Nørsett and G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed.,
//! §II.4 (eq. 4.11–4.13) and the PI ("Lund") stabilisation of §IV.2, as in their code DOPRI5.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use crate::ode::{all_finite, OdeSystem, Stats};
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
const E: [f64; 7] = [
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

#[inline(always)]
fn scaled_rms<const N: usize>(
    err: &SVector<f64, N>,
    y0: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    opts: &Dopri5Options,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..N {
        let sk = opts.atol + opts.rtol * y0[i].abs().max(y1[i].abs());
        let r = err[i] / sk;
        sum += r * r;
    }
    (sum / N as f64).sqrt()
}

/// Hairer's starting-step heuristic (Solving ODEs I, §II.4, "Starting step size").
fn initial_step<const N: usize, S: OdeSystem<N>>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    h_max: f64,
    opts: &Dopri5Options,
    stats: &mut Stats,
) -> f64 {
    let mut dnf = 0.0;
    let mut dny = 0.0;
    for i in 0..N {
        let sk = opts.atol + opts.rtol * y[i].abs();
        dnf += (f0[i] / sk).powi(2);
        dny += (y[i] / sk).powi(2);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(h_max);
    let f1 = system.rhs(t + h, &(y + f0 * h));
    stats.rhs_evals += 1;
    let mut der2 = 0.0;
    for i in 0..N {
        let sk = opts.atol + opts.rtol * y[i].abs();
        der2 += ((f1[i] - f0[i]) / sk).powi(2);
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
    mut observe: impl FnMut(f64, &SVector<f64, N>, &SVector<f64, N>),
) -> Result<(SVector<f64, N>, Stats), Error> {
    let mut stats = Stats::default();
    let mut y = y0;
    let mut t = t0;
    let mut k1 = system.rhs(t, &y);
    stats.rhs_evals += 1;
    observe(t, &y, &k1);
    let span = t_end - t0;
    let mut h = match opts.initial_step {
        Some(h) => h.min(span),
        None => initial_step(system, t, &y, &k1, span, opts, &mut stats),
    };
    // err_old^β of the PI controller, updated on acceptance only (powf is not cheap).
    let mut err_old_beta = 1e-4_f64.powf(BETA);
    let ends = breakpoints
        .iter()
        .copied()
        .filter(|&b| b > t0 && b < t_end)
        .chain(std::iter::once(t_end));
    for (segment, segment_end) in ends.enumerate() {
        if segment > 0 {
            k1 = system.rhs(t, &y);
            stats.rhs_evals += 1;
        }
        let mut rejected_last = false;
        loop {
            if stats.steps >= opts.max_steps {
                return Err(Error::MaxSteps {
                    t,
                    steps: opts.max_steps,
                });
            }
            if 0.1 * h.abs() <= t.abs() * f64::EPSILON {
                return Err(Error::StepSizeUnderflow { t, step: h });
            }
            let last = t + 1.01 * h >= segment_end;
            if last {
                h = segment_end - t;
            }
            stats.steps += 1;

            let t1 = if last { segment_end } else { t + h };
            let trial = step(system, t, &y, &k1, h, t1);
            stats.rhs_evals += 6;
            let (y1, k7, err_vec) = (trial.y, trial.derivative, trial.error);
            let err = scaled_rms(&err_vec, &y, &y1, opts);
            if !err.is_finite() || !all_finite(&y1) {
                // A non-finite trial step only tells that h is far too large while the state is finite.
                if all_finite(&y) && h.abs() > f64::EPSILON * t.abs().max(1.0) * 1e3 {
                    h *= FAC_MIN;
                    rejected_last = true;
                    stats.rejected += 1;
                    continue;
                }
                return Err(Error::Diverged { t, step: h });
            }
            // PI controller with Lund stabilisation: fac = err^α / err_old^β, bounded, with safety.
            let fac11 = err.powf(ALPHA);
            let fac = (fac11 / err_old_beta / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
            let mut h_new = h / fac;
            if err <= 1.0 {
                err_old_beta = err.max(1e-4).powf(BETA);
                stats.accepted += 1;
                k1 = k7;
                y = y1;
                t = t1;
                observe(t, &y, &k1);
                if rejected_last {
                    h_new = h_new.min(h);
                }
                rejected_last = false;
                if last {
                    h = h_new;
                    break;
                }
                h = h_new;
            } else {
                h_new = h / (1.0 / FAC_MIN).min(fac11 / SAFETY);
                rejected_last = true;
                if stats.accepted >= 1 {
                    stats.rejected += 1;
                }
                h = h_new;
            }
        }
    }
    Ok((y, stats))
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
