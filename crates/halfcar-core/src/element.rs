//! The two nonlinear elements every pair of the half-car is built from (spec §3).

use serde::{Deserialize, Serialize};

use crate::lanes::Real;

/// A Duffing spring, `f(δ) = k δ + k₃ δ³` (spec §3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spring {
    /// Linear stiffness `k`, N/m; must be finite and > 0.
    pub linear: f64,
    /// Cubic stiffness `k₃`, N/m³; must be finite (negative softens the spring).
    pub cubic: f64,
}

/// A cubic damper, `g(v) = c v + c₃ v³` (spec §3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Damper {
    /// Linear damping `c`, N·s/m; must be finite and ≥ 0.
    pub linear: f64,
    /// Cubic damping `c₃`, N·s³/m³; must be finite and ≥ 0.
    pub cubic: f64,
}

impl Spring {
    /// A spring with linear stiffness `linear` (N/m) and cubic stiffness `cubic` (N/m³).
    pub const fn new(linear: f64, cubic: f64) -> Self {
        Self { linear, cubic }
    }

    /// Restoring force at deflection `delta` (m), N.
    #[inline(always)]
    pub fn force<T: Real>(&self, delta: T) -> T {
        delta * (T::splat(self.linear) + T::splat(self.cubic) * delta * delta)
    }

    /// Tangent stiffness `df/dδ = k + 3 k₃ δ²` at deflection `delta`, N/m.
    #[inline(always)]
    pub fn stiffness(&self, delta: f64) -> f64 {
        self.linear + 3.0 * self.cubic * delta * delta
    }

    /// Stored energy `½ k δ² + ¼ k₃ δ⁴` at deflection `delta`, J (spec §4).
    #[inline]
    pub fn energy(&self, delta: f64) -> f64 {
        let d2 = delta * delta;
        0.5 * self.linear * d2 + 0.25 * self.cubic * d2 * d2
    }
}

impl Damper {
    /// A damper with linear coefficient `linear` (N·s/m) and cubic coefficient `cubic` (N·s³/m³).
    pub const fn new(linear: f64, cubic: f64) -> Self {
        Self { linear, cubic }
    }

    /// Damping force at rate `rate` (m/s), N.
    #[inline(always)]
    pub fn force<T: Real>(&self, rate: T) -> T {
        rate * (T::splat(self.linear) + T::splat(self.cubic) * rate * rate)
    }

    /// Tangent damping `dg/dv = c + 3 c₃ v²` at rate `rate`, N·s/m.
    #[inline(always)]
    pub fn damping(&self, rate: f64) -> f64 {
        self.linear + 3.0 * self.cubic * rate * rate
    }
}

/// A spring and a damper acting in parallel across the same two points: one "pair" of spec §3.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringDamper {
    /// The Duffing spring.
    pub spring: Spring,
    /// The cubic damper.
    pub damper: Damper,
}

impl SpringDamper {
    /// Total force `F = f(δ) + g(v)` of the pair, N.
    #[inline(always)]
    pub fn force<T: Real>(&self, delta: T, rate: T) -> T {
        self.spring.force(delta) + self.damper.force(rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spring_force_is_the_derivative_of_its_energy() {
        let s = Spring::new(61000.0, 12000.0);
        for &d in &[-0.3, -0.01, 0.0, 0.02, 0.5] {
            let h = 1e-6;
            let numeric = (s.energy(d + h) - s.energy(d - h)) / (2.0 * h);
            assert!((numeric - s.force(d)).abs() <= 1e-6 * (1.0 + s.force(d).abs()));
            let numeric_k = (s.force(d + h) - s.force(d - h)) / (2.0 * h);
            assert!((numeric_k - s.stiffness(d)).abs() <= 1e-5 * s.stiffness(d));
        }
    }

    #[test]
    fn damper_tangent_is_the_derivative_of_its_force() {
        let c = Damper::new(3600.0, 720.0);
        for &v in &[-2.0, 0.0, 0.7] {
            let h = 1e-6;
            let numeric = (c.force(v + h) - c.force(v - h)) / (2.0 * h);
            assert!((numeric - c.damping(v)).abs() <= 1e-5 * c.damping(v));
        }
    }
}
