//! `metrics.battery_fds`: the oscillators and the material law of the pack's fatigue spectrum.

use serde::{Deserialize, Serialize};

use crate::frequency::log_spaced;
use crate::validate::{join, positive, within};
use crate::Error;

/// The most oscillators one spectrum may have.
pub const MAX_POINTS: usize = 2000;

/// The oscillators (`f0` log-spaced from `f_min_hz` to `f_max_hz`, quality factor `q`) and
/// Basquin's law (`N σ^b = C`, `σ = K z`) of a fatigue damage spectrum.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FatigueOptions {
    /// Lowest natural frequency, Hz; > 0.
    pub f_min_hz: f64,
    /// Highest natural frequency, Hz; ≥ `f_min_hz`.
    pub f_max_hz: f64,
    /// Oscillators, log-spaced; 1 … [`MAX_POINTS`].
    pub points: usize,
    /// Quality factor `Q = 1/(2ξ)`; > 0.5 (an underdamped oscillator).
    pub q: f64,
    /// Basquin exponent `b`; > 0.
    pub b: f64,
    /// Stress per relative displacement `K`; > 0.
    pub k: f64,
    /// Basquin constant `C`; > 0.
    pub c: f64,
}

impl Default for FatigueOptions {
    /// Lalanne's usual relative spectrum: 1–100 Hz in 100 oscillators, `Q = 10`, `b = 8`,
    /// `K = C = 1`.
    fn default() -> Self {
        Self {
            f_min_hz: 1.0,
            f_max_hz: 100.0,
            points: 100,
            q: 10.0,
            b: 8.0,
            k: 1.0,
            c: 1.0,
        }
    }
}

impl FatigueOptions {
    /// Checks every field; errors name the key under `path` (`metrics.battery_fds`).
    pub fn validate(&self, path: &str) -> Result<(), Error> {
        positive(&join(path, "f_min_hz"), self.f_min_hz)?;
        positive(&join(path, "f_max_hz"), self.f_max_hz)?;
        within(
            &join(path, "f_max_hz"),
            self.f_max_hz,
            self.f_min_hz,
            1e5,
            "at least f_min_hz, and at most 100 kHz",
        )?;
        if self.points == 0 || self.points > MAX_POINTS {
            return Err(Error::InvalidParameter {
                path: join(path, "points"),
                value: self.points as f64,
                expected: "a whole number of oscillators from 1 to 2000",
            });
        }
        within(
            &join(path, "q"),
            self.q,
            0.5,
            1e4,
            "a quality factor above 0.5 (an oscillator that rings), at most 10 000",
        )?;
        if self.q <= 0.5 {
            return Err(Error::InvalidParameter {
                path: join(path, "q"),
                value: self.q,
                expected: "a quality factor above 0.5 (an oscillator that rings)",
            });
        }
        within(
            &join(path, "b"),
            self.b,
            0.0,
            100.0,
            "a Basquin exponent above 0, at most 100 (metals: 3 to 12)",
        )?;
        positive(&join(path, "b"), self.b)?;
        positive(&join(path, "k"), self.k)?;
        positive(&join(path, "c"), self.c)?;
        Ok(())
    }

    /// The oscillators' natural frequencies, Hz.
    pub fn frequencies(&self) -> Vec<f64> {
        log_spaced(self.f_min_hz, self.f_max_hz, self.points)
    }

    /// The damping ratio `ξ = 1/(2Q)`.
    pub fn damping_ratio(&self) -> f64 {
        0.5 / self.q
    }

    /// `K^b / C`: the damage of a cycle of unit relative-displacement amplitude.
    pub fn damage_per_unit_cycle(&self) -> f64 {
        self.k.powf(self.b) / self.c
    }
}
