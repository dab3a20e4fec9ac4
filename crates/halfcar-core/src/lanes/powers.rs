//! The step-size controller's powers `err^α` and `err^β`, in plain arithmetic.
//!
//! Hairer's PI controller raises every trial's error norm to two fixed, fractional powers
//! (Solving ODEs I, §IV.2). The library's `pow` is correctly rounded and costly: two calls per trial
//! were about a tenth of an adaptive sweep's time. The controller needs nothing like its last
//! bit — the step it proposes is a safety-factored guess — so `x^a = exp(a ln x)` by short
//! polynomials does, within a few ulps, with the same operations for one case and for a group's
//! lanes side by side.

use crate::lanes::{Lanes, Real, ROUNDER};

/// ln 2, split so that `k · LN_2_HIGH` is exact for the `|k| < 2¹⁰` that occur here.
const LN_2_HIGH: f64 = 0.693_147_180_369_123_8;
const LN_2_LOW: f64 = 1.908_214_929_270_587_7e-10;

const MANTISSA: u64 = (1 << 52) - 1;
const ONE_BITS: u64 = 1023 << 52;
const TWO_52: f64 = 4_503_599_627_370_496.0;
const TWO_52_BITS: u64 = 0x4330_0000_0000_0000;

/// `x^a` for a normal, positive `x` and `|a ln x| < 700` (the caller keeps to them).
#[inline(always)]
pub fn pow_positive(x: f64, a: f64) -> f64 {
    let (exponent, m) = split(x);
    let y = a * (exponent * LN_2_HIGH + (exponent * LN_2_LOW + ln_near_one(m)));
    exp_of(y)
}

/// [`pow_positive`] in every lane, each lane's bits the scalar ones'.
#[inline(always)]
pub fn pow_positive_lanes<const L: usize>(x: Lanes<L>, a: f64) -> Lanes<L> {
    let mut exponent = [0.0; L];
    let mut m = [0.0; L];
    for l in 0..L {
        (exponent[l], m[l]) = split(x.0[l]);
    }
    let (exponent, m) = (Lanes(exponent), Lanes(m));
    let ln_m = ln_near_one(m);
    let k = Lanes::<L>::splat;
    let y = k(a) * (exponent * k(LN_2_HIGH) + (exponent * k(LN_2_LOW) + ln_m));
    let mut out = y.0;
    for o in out.iter_mut() {
        *o = exp_of(*o);
    }
    Lanes(out)
}

/// `x = 2^e · m` with `m` in `[√½, √2)`, as `(e, m)`.
#[inline(always)]
fn split(x: f64) -> (f64, f64) {
    let bits = x.to_bits();
    // The biased exponent E as a double, 2⁵² + E − (2⁵² + 1023), by bits rather than a
    // conversion, which packed AVX2 arithmetic lacks.
    let e = f64::from_bits(TWO_52_BITS | (bits >> 52)) - (TWO_52 + 1023.0);
    let m = f64::from_bits((bits & MANTISSA) | ONE_BITS);
    // Halving is exact; chosen without a branch on the mantissa, which is as good as random.
    let big = m > std::f64::consts::SQRT_2;
    let m = if big { m * 0.5 } else { m };
    (e + if big { 1.0 } else { 0.0 }, m)
}

/// `1/3, 1/5, …, 1/19`: the series of `atanh s / s − 1` in `s²`.
const ATANH_SERIES: [f64; 9] = [
    1.0 / 3.0,
    1.0 / 5.0,
    1.0 / 7.0,
    1.0 / 9.0,
    1.0 / 11.0,
    1.0 / 13.0,
    1.0 / 15.0,
    1.0 / 17.0,
    1.0 / 19.0,
];

/// `1/2!, 1/3!, …, 1/13!`: the series of `(eʳ − 1 − r) / r²` in `r`.
const EXP_SERIES: [f64; 12] = [
    1.0 / 2.0,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5040.0,
    1.0 / 40_320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
    1.0 / 6_227_020_800.0,
];

/// `ln m` for `m` in `[√½, √2]`: `2 atanh s`, `s = (m − 1)/(m + 1)`, `|s| ≤ 0.172`, by its series
/// through `s¹⁹` (the next term is below `10⁻¹⁷` of the sum), in Horner's form.
#[inline(always)]
fn ln_near_one<T: Real + Quotient>(m: T) -> T {
    let k = T::splat;
    let s = (m - k(1.0)).over(m + k(1.0));
    let z = s * s;
    let mut p = k(ATANH_SERIES[ATANH_SERIES.len() - 1]);
    for &c in ATANH_SERIES.iter().rev().skip(1) {
        p = k(c) + z * p;
    }
    let two_s = s + s;
    two_s + two_s * (z * p)
}

/// `e^y` for `|y| < 700`: `2^n e^r` with `r = y − n ln 2`, `|r| ≤ ln 2 / 2`, by Taylor through
/// `r¹³` (the next term is below `10⁻¹⁷`), in Horner's form.
#[inline(always)]
fn exp_of(y: f64) -> f64 {
    let shifted = y * std::f64::consts::LOG2_E + ROUNDER;
    let n = shifted - ROUNDER;
    let r = (y - n * LN_2_HIGH) - n * LN_2_LOW;
    let mut p = EXP_SERIES[EXP_SERIES.len() - 1];
    for &c in EXP_SERIES.iter().rev().skip(1) {
        p = c + r * p;
    }
    // 2ⁿ by bits: `shifted`'s mantissa ends in n + 2⁵¹.
    let biased = (shifted.to_bits() & MANTISSA)
        .wrapping_sub(1 << 51)
        .wrapping_add(1023);
    let scale = f64::from_bits(biased << 52);
    ((1.0 + r) + r * r * p) * scale
}

/// Division, for the one quotient of [`ln_near_one`].
trait Quotient {
    fn over(self, divisor: Self) -> Self;
}

impl Quotient for f64 {
    #[inline(always)]
    fn over(self, divisor: Self) -> Self {
        self / divisor
    }
}

impl<const L: usize> Quotient for Lanes<L> {
    #[inline(always)]
    fn over(self, divisor: Self) -> Self {
        let mut out = self.0;
        for (o, d) in out.iter_mut().zip(divisor.0) {
            *o /= d;
        }
        Lanes(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_the_library_to_a_few_ulps_over_the_controllers_range() {
        let mut worst = 0.0_f64;
        for a in [0.17, 0.04, 0.2] {
            for i in 0..200_000 {
                // 1e-12 … 1e12 in geometric steps, and the busy decade around 1 densely.
                let x = 10f64.powf(-12.0 + 24.0 * i as f64 / 200_000.0);
                let near = 0.05 + i as f64 * 1e-5;
                for x in [x, near] {
                    let want = x.powf(a);
                    worst = worst.max(((pow_positive(x, a) - want) / want).abs());
                }
            }
        }
        assert!(worst < 8.0 * f64::EPSILON, "worst relative error {worst:e}");
        assert_eq!(pow_positive(1.0, 0.17), 1.0);
    }

    #[test]
    fn lanes_give_the_scalar_bits() {
        let x = Lanes([1e-12, 3.3e-5, 0.999, 1.0, 1.414, 1.415, 77.0, 6.9e3]);
        for a in [0.17, 0.04] {
            let lanes = pow_positive_lanes(x, a);
            for l in 0..8 {
                assert_eq!(lanes.0[l].to_bits(), pow_positive(x.0[l], a).to_bits());
            }
        }
    }
}
