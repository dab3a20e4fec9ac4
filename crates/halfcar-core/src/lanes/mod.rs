//! Several cases' numbers side by side, so that one pass of the equations advances them all.
//!
//! The derivative is written once, over any [`Real`]: `f64` for one case, [`Lanes`] for several
//! cases stepped in lock-step. A lane sees exactly the operations, in exactly the order, that the
//! `f64` version performs, so each lane's result is bit for bit the single case's; the compiler
//! turns the per-lane loops into packed instructions.

pub mod lockstep;
pub(crate) mod powers;
mod recording;
pub mod trig;

use std::ops::{Add, Div, Mul, Neg, Sub};

/// `1.5 · 2⁵²`: adding and subtracting it rounds a double below 2⁵¹ to the nearest integer (the
/// argument reductions of [`trig`] and of the powers).
pub(crate) const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// A number the model's equations can be evaluated on.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The same value in every lane.
    fn splat(value: f64) -> Self;
    /// `min(x, 0)` in every lane.
    fn min_zero(self) -> Self;
    /// Whether every lane's magnitude is at most `bound`.
    fn all_within(self, bound: f64) -> bool;
    /// `f` applied lane by lane.
    fn map2(self, f: impl Fn(f64) -> (f64, f64)) -> (Self, Self);
    /// In every lane, `if_positive` where `self > 0` and `otherwise` elsewhere (NaN included).
    fn select_positive(self, if_positive: Self, otherwise: Self) -> Self;
    /// `self` clipped to `[low, high]` in every lane (`low ≤ high`; NaN becomes `low`).
    fn clip(self, low: f64, high: f64) -> Self;
    /// `self` clipped to `[low, high]` lane by lane (`low ≤ high`; NaN stays NaN).
    fn clamp_between(self, low: Self, high: Self) -> Self;
    /// Lane `l` from `values[l]`: a parameter that differs from case to case, laid side by side
    /// (`values` holds at least as many numbers as there are lanes).
    fn from_lanes(values: &[f64]) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(value: f64) -> Self {
        value
    }

    #[inline(always)]
    fn min_zero(self) -> Self {
        self.min(0.0)
    }

    #[inline(always)]
    fn all_within(self, bound: f64) -> bool {
        self.abs() <= bound
    }

    #[inline(always)]
    fn map2(self, f: impl Fn(f64) -> (f64, f64)) -> (Self, Self) {
        f(self)
    }

    #[inline(always)]
    fn select_positive(self, if_positive: Self, otherwise: Self) -> Self {
        if self > 0.0 {
            if_positive
        } else {
            otherwise
        }
    }

    #[inline(always)]
    fn clip(self, low: f64, high: f64) -> Self {
        self.max(low).min(high)
    }

    #[inline(always)]
    fn clamp_between(self, low: Self, high: Self) -> Self {
        if self < low {
            low
        } else if self > high {
            high
        } else {
            self
        }
    }

    #[inline(always)]
    fn from_lanes(values: &[f64]) -> Self {
        values[0]
    }
}

/// The most lanes a group rides ([`lockstep::WIDE_LANES`]): what a per-case parameter laid side
/// by side makes room for.
pub const MAX_LANES: usize = 8;

/// `L` numbers, one per case, operated on lane by lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes<const L: usize>(pub [f64; L]);

/// `f(l)` in every lane `l`, by a plain loop: `array::map` and `array::from_fn` go through a
/// closure wrapper that the optimiser may leave out of line, and a function out of line loses
/// the AVX2 of the group kernel it is called from.
#[inline(always)]
fn lane_by_lane<const L: usize>(f: impl Fn(usize) -> f64) -> Lanes<L> {
    let mut out = [0.0; L];
    for (l, o) in out.iter_mut().enumerate() {
        *o = f(l);
    }
    Lanes(out)
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt) => {
        #[allow(clippy::assign_op_pattern)]
        impl<const L: usize> $trait for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                let mut out = self.0;
                for (o, r) in out.iter_mut().zip(rhs.0) {
                    *o = *o $op r;
                }
                Lanes(out)
            }
        }
    };
}

lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        lane_by_lane(|l| -self.0[l])
    }
}

impl<const L: usize> Real for Lanes<L> {
    #[inline(always)]
    fn splat(value: f64) -> Self {
        Lanes([value; L])
    }

    #[inline(always)]
    fn min_zero(self) -> Self {
        lane_by_lane(|l| self.0[l].min(0.0))
    }

    #[inline(always)]
    fn all_within(self, bound: f64) -> bool {
        self.0.iter().all(|v| v.abs() <= bound)
    }

    #[inline(always)]
    fn map2(self, f: impl Fn(f64) -> (f64, f64)) -> (Self, Self) {
        let mut a = [0.0; L];
        let mut b = [0.0; L];
        for l in 0..L {
            (a[l], b[l]) = f(self.0[l]);
        }
        (Lanes(a), Lanes(b))
    }

    #[inline(always)]
    fn select_positive(self, if_positive: Self, otherwise: Self) -> Self {
        lane_by_lane(|l| self.0[l].select_positive(if_positive.0[l], otherwise.0[l]))
    }

    #[inline(always)]
    fn clip(self, low: f64, high: f64) -> Self {
        lane_by_lane(|l| self.0[l].clip(low, high))
    }

    #[inline(always)]
    fn clamp_between(self, low: Self, high: Self) -> Self {
        lane_by_lane(|l| self.0[l].clamp_between(low.0[l], high.0[l]))
    }

    #[inline(always)]
    fn from_lanes(values: &[f64]) -> Self {
        let values: &[f64; L] = values[..L].try_into().expect("a number for every lane");
        Lanes(*values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_lane_computes_what_f64_computes() {
        let a = Lanes([1.5, -2.0, 0.1, 7.0]);
        let b = Lanes([0.3, 4.0, -0.2, 1e-3]);
        let c = (a * b - a + (-b)).min_zero();
        for l in 0..4 {
            let (x, y) = (a.0[l], b.0[l]);
            assert_eq!(c.0[l], (x * y - x + (-y)).min(0.0));
        }
        assert!(a.all_within(7.0) && !a.all_within(6.9));
        assert_eq!(Lanes::<3>::splat(2.0), Lanes([2.0; 3]));
        let picked = (a - Lanes::splat(1.0)).select_positive(b, a / b);
        let clipped = (a / b).clip(-1.0, 2.0);
        let clamped = a.clamp_between(-b, b);
        for l in 0..4 {
            let (x, y) = (a.0[l], b.0[l]);
            assert_eq!(picked.0[l], if x - 1.0 > 0.0 { y } else { x / y });
            assert_eq!(clipped.0[l], (x / y).clamp(-1.0, 2.0));
            if -y <= y {
                assert_eq!(clamped.0[l], x.clamp(-y, y));
            }
        }
    }
}
