//! The in-wheel motors' rotating unbalance (spec §4).

use crate::lanes::trig;

/// The rotating-unbalance force of one motor, `F = m_unb ω² e sin(ω t)` (spec §4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unbalance {
    /// Force amplitude `m_unb ω² e`, N.
    pub amplitude_n: f64,
    /// Wheel speed `ω = V / (D/2)`, rad/s.
    pub omega_rad_s: f64,
}

impl Unbalance {
    pub(crate) fn new(
        unbalance_mass_kg: f64,
        eccentricity_m: f64,
        diameter_m: f64,
        speed_m_s: f64,
        on: bool,
    ) -> Self {
        let omega = speed_m_s / (0.5 * diameter_m);
        let amplitude = if on {
            unbalance_mass_kg * omega * omega * eccentricity_m
        } else {
            0.0
        };
        Self {
            amplitude_n: amplitude,
            omega_rad_s: omega,
        }
    }

    #[inline]
    pub(crate) fn force(&self, t: f64) -> f64 {
        if self.amplitude_n == 0.0 {
            0.0
        } else {
            self.amplitude_n * trig::sin(self.omega_rad_s * t)
        }
    }
}
