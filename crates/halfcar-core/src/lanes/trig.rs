//! `sin` and `cos` of the road's and the motors' phases, in plain arithmetic.
//!
//! A sinusoidal road costs one `(sin, cos)` pair per right-hand side (spec §6), which made the
//! library's `sincos` a quarter of an adaptive sweep's time. These phases are moderate (`Ω t` stays
//! below a few thousand radians), which allows a short Cody–Waite reduction by π/2 and two Taylor
//! polynomials on `[−π/4, π/4]`, all in additions and multiplications: no table, no branch but the
//! quadrant, and the same result on every machine. The error is within a few units in the last
//! place of 1 (tested against the library).

use std::f64::consts::FRAC_2_PI;

use crate::lanes::{Lanes, Real, ROUNDER};

/// π/2 split in three: the first two parts carry 33 significant bits each, so that `n · part` is
/// exact for `|n| < 2²⁰`; the third is the rest of π/2 rounded to double.
const PI_2_HIGH: f64 = 1.570_796_326_734_125_6;
const PI_2_MID: f64 = 6.077_100_506_303_966e-11;
const PI_2_LOW: f64 = 2.022_266_248_795_950_6e-21;

/// Arguments beyond this magnitude, rad, go to the library (the split's products stop being exact
/// at `|n| = 2²⁰`, i.e. about 1.6·10⁶ rad).
const REDUCTION_LIMIT: f64 = 1.0e6;

/// `(sin x, cos x)`.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() > REDUCTION_LIMIT || x.is_nan() {
        return x.sin_cos();
    }
    // x = n π/2 + r with |r| ≤ π/4 (to rounding).
    let shifted = x * FRAC_2_PI + ROUNDER;
    let n = shifted - ROUNDER;
    let r = ((x - n * PI_2_HIGH) - n * PI_2_MID) - n * PI_2_LOW;
    let (s, c) = quarter_sin_cos(r);
    in_quadrant(shifted, s, c)
}

/// [`sin_cos`] in every lane: the same operations, so each lane's result is bit for bit the
/// scalar one's; the packed arithmetic serves several cases' road phases in one pass.
#[inline(always)]
pub fn sin_cos_lanes<const L: usize>(x: Lanes<L>) -> (Lanes<L>, Lanes<L>) {
    if !x.0.iter().all(|v| v.abs() <= REDUCTION_LIMIT) {
        return sin_cos_each_lane(x);
    }
    let shifted = x * Lanes::splat(FRAC_2_PI) + Lanes::splat(ROUNDER);
    let n = shifted - Lanes::splat(ROUNDER);
    let r = ((x - n * Lanes::splat(PI_2_HIGH)) - n * Lanes::splat(PI_2_MID))
        - n * Lanes::splat(PI_2_LOW);
    let (s, c) = quarter_sin_cos(r);
    let mut sin = [0.0; L];
    let mut cos = [0.0; L];
    for l in 0..L {
        (sin[l], cos[l]) = in_quadrant(shifted.0[l], s.0[l], c.0[l]);
    }
    (Lanes(sin), Lanes(cos))
}

/// [`sin_cos`] lane by lane: the rare phases beyond the reduction, kept out of the packed kernels.
#[cold]
#[inline(never)]
fn sin_cos_each_lane<const L: usize>(x: Lanes<L>) -> (Lanes<L>, Lanes<L>) {
    x.map2(sin_cos)
}

/// `(sin x, cos x)` from `(sin r, cos r)`, `x = n π/2 + r`, with `shifted = x · 2/π + 1.5 · 2⁵²`,
/// whose last two mantissa bits are `n mod 4` (the offset `1.5 · 2⁵²` is a multiple of 4 in units
/// of the last place). Quadrant q: (sin, cos) = (s, c), (c, −s), (−s, −c), (−c, s), chosen by bit
/// operations, since the quadrant of a road's phase is as unpredictable as a coin.
#[inline(always)]
fn in_quadrant(shifted: f64, s: f64, c: f64) -> (f64, f64) {
    let q = shifted.to_bits() & 3;
    let odd = q & 1 == 1;
    let (a, b) = if odd { (c, s) } else { (s, c) };
    let sin_sign = (q & 2) << 62;
    let cos_sign = ((q + 1) & 2) << 62;
    (
        f64::from_bits(a.to_bits() ^ sin_sign),
        f64::from_bits(b.to_bits() ^ cos_sign),
    )
}

/// `sin x` (see [`sin_cos`]).
#[inline(always)]
pub fn sin(x: f64) -> f64 {
    sin_cos(x).0
}

/// `(sin r, cos r)` for `|r| ≤ π/4` by Taylor polynomials through `r¹⁷` and `r¹⁸`: their
/// truncation, `(π/4)¹⁹/19! < 2·10⁻¹⁹` and `(π/4)²⁰/20! < 10⁻²⁰`, is far below half an ulp.
#[inline(always)]
fn quarter_sin_cos<T: Real>(r: T) -> (T, T) {
    let k = T::splat;
    let z = r * r;
    let sin_tail = z
        * (k(-1.0 / 6.0)
            + z * (k(1.0 / 120.0)
                + z * (k(-1.0 / 5040.0)
                    + z * (k(1.0 / 362_880.0)
                        + z * (k(-1.0 / 39_916_800.0)
                            + z * (k(1.0 / 6_227_020_800.0)
                                + z * (k(-1.0 / 1_307_674_368_000.0)
                                    + z * k(1.0 / 355_687_428_096_000.0))))))));
    let cos_tail = z
        * z
        * (k(1.0 / 24.0)
            + z * (k(-1.0 / 720.0)
                + z * (k(1.0 / 40_320.0)
                    + z * (k(-1.0 / 3_628_800.0)
                        + z * (k(1.0 / 479_001_600.0)
                            + z * (k(-1.0 / 87_178_291_200.0)
                                + z * (k(1.0 / 20_922_789_888_000.0)
                                    + z * k(-1.0 / 6_402_373_705_728_000.0))))))));
    // The leading terms are added last so that their rounding is the only one at full scale.
    (r + r * sin_tail, (k(1.0) - k(0.5) * z) + cos_tail)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Largest `|ours − library|` over the arguments.
    fn worst(arguments: impl Iterator<Item = f64>) -> (f64, f64) {
        let mut worst = (0.0_f64, 0.0_f64);
        for x in arguments {
            let (s, c) = sin_cos(x);
            let (s_ref, c_ref) = x.sin_cos();
            worst.0 = worst.0.max((s - s_ref).abs());
            worst.1 = worst.1.max((c - c_ref).abs());
        }
        worst
    }

    #[test]
    fn agrees_with_the_library_to_a_few_ulps_of_one_over_the_road_phases() {
        // A road phase Ω t: up to ~2000 rad on the sinusoid study, 10⁵ covers anything plausible.
        let dense = (0..2_000_000).map(|i| -50.0 + i as f64 * 5.000_03e-5);
        let wide = (0..2_000_000).map(|i| (i as f64 * 0.049_999_7) - 5.0e4);
        for (s_err, c_err) in [worst(dense), worst(wide)] {
            assert!(s_err <= 4.0 * f64::EPSILON, "sin error {s_err:e}");
            assert!(c_err <= 4.0 * f64::EPSILON, "cos error {c_err:e}");
        }
    }

    #[test]
    fn is_exact_at_zero_and_keeps_the_quadrants_signs() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let eps = 1e-9;
        for k in 0..400 {
            let centre = (k as f64 + 0.5) * std::f64::consts::FRAC_PI_2;
            for x in [centre - eps, centre + eps, -centre] {
                let (s, c) = sin_cos(x);
                let (s_ref, c_ref) = x.sin_cos();
                assert_eq!(s.signum(), s_ref.signum(), "sin sign at {x}");
                assert_eq!(c.signum(), c_ref.signum(), "cos sign at {x}");
            }
        }
        // Near multiples of π/2, where the reduction cancels most bits: the absolute error stays tiny.
        for k in 1..2000 {
            let x = k as f64 * std::f64::consts::FRAC_PI_2;
            let (s, c) = sin_cos(x);
            let (s_ref, c_ref) = x.sin_cos();
            assert!(
                (s - s_ref).abs() <= 4.0 * f64::EPSILON && (c - c_ref).abs() <= 4.0 * f64::EPSILON
            );
        }
    }

    #[test]
    fn large_and_non_finite_arguments_go_to_the_library() {
        for x in [2.0e6, -3.3e9, 1e300] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }

    #[test]
    fn lanes_give_the_scalar_bits_and_fall_back_together() {
        for start in [-3000.0, -1.0, 0.0, 7.5, 999_999.0] {
            let x = Lanes(std::array::from_fn::<f64, 8, _>(|l| {
                start + 0.377 * l as f64
            }));
            let (s, c) = sin_cos_lanes(x);
            for l in 0..8 {
                let (s1, c1) = sin_cos(x.0[l]);
                assert_eq!(
                    (s.0[l].to_bits(), c.0[l].to_bits()),
                    (s1.to_bits(), c1.to_bits())
                );
            }
        }
        // One lane beyond the reduction (or NaN) sends all to the scalar path, each still exact.
        let x = Lanes([0.3, 2.0e6, f64::NAN, -4.0]);
        let (s, c) = sin_cos_lanes(x);
        assert_eq!(s.0[1], 2.0e6_f64.sin());
        assert!(s.0[2].is_nan() && c.0[2].is_nan());
        assert_eq!((s.0[3], c.0[3]), sin_cos(-4.0));
    }
}
