//! ISO 8608 random roads: a single track of a given class as a sum of harmonics with seeded random
//! phases, tabulated along the road for fast, smooth (cubic Hermite) evaluation.
//!
//! Convention: the displacement PSD is `Gd(n) = Gd(n0) (n/n0)^-2` with `n0 = 0.1 cycles/m` and
//! `Gd(n0)` the **geometric mean** of the class (ISO 8608:2016 Table 1: A 16, B 64, C 256, D 1024,
//! E 4096, F 16384, G 65536, H 262144 × 10⁻⁶ m³) — some codes use the class's upper bound instead,
//! which is twice these. The band `[n1, n2]` is split into harmonics of equal width in log(n); each
//! carries exactly the power of its band, `A_i²/2 = ∫ Gd dn = Gd(n0) n0² (1/a_i − 1/b_i)`, so the
//! profile's variance is `Gd(n0) n0² (1/n1 − 1/n2)`. Phases come from SplitMix64, so a seed gives
//! the same road on every machine.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::validate::{join, positive};
use crate::Error;

/// The reference spatial frequency `n0`, cycles/m.
pub const N0: f64 = 0.1;

/// The ISO 8608 road classes, A (best) to H (worst).
pub const CLASSES: [&str; 8] = ["A", "B", "C", "D", "E", "F", "G", "H"];

/// A random road of ISO 8608 class `class`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Iso8608Road {
    /// Label of the road in the results (`road.name`); optional.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Road class, `A` … `H`.
    pub class: String,
    /// Seed of the random phases.
    pub seed: u64,
    /// Road length `L`, m; > 0.
    pub length_m: f64,
    /// Lowest spatial frequency `n1`, cycles/m; > 0.
    pub band_min_cycles_per_m: f64,
    /// Highest spatial frequency `n2`, cycles/m; > `n1`.
    pub band_max_cycles_per_m: f64,
    /// Number of harmonics; ≥ 1.
    pub harmonics: u32,
    /// The profile is faded in over this distance from the start (a raised-cosine ramp), so that
    /// the car leaves its static equilibrium smoothly, m; ≥ 0.
    pub fade_in_m: f64,
}

impl Default for Iso8608Road {
    fn default() -> Self {
        Self {
            name: None,
            class: "C".into(),
            seed: 1,
            length_m: 200.0,
            band_min_cycles_per_m: 0.011,
            band_max_cycles_per_m: 2.83,
            harmonics: 200,
            fade_in_m: 5.0,
        }
    }
}

/// The most harmonics a random road may sum.
pub const MAX_HARMONICS: u32 = 10_000;
/// The longest random road, m: its table holds a node every centimetre.
pub const MAX_LENGTH_M: f64 = 100_000.0;
/// The most harmonics × metres a random road may ask for: its table is that many sums per
/// centimetre, 2e9 terms at the most (about ten seconds).
pub const MAX_HARMONIC_METRES: f64 = 2.0e7;

impl Iso8608Road {
    /// `Gd(n0)` of the class, m³ (geometric mean).
    pub fn gd_n0(&self) -> Option<f64> {
        let index = CLASSES
            .iter()
            .position(|c| c.eq_ignore_ascii_case(&self.class))?;
        Some(16e-6 * 4f64.powi(index as i32))
    }

    /// The variance the profile has by construction, m²: `Gd(n0) n0² (1/n1 − 1/n2)`.
    pub fn variance_m2(&self) -> f64 {
        self.gd_n0().unwrap_or(0.0)
            * N0
            * N0
            * (1.0 / self.band_min_cycles_per_m - 1.0 / self.band_max_cycles_per_m)
    }

    /// Checks the parameters; `path` is the road's key.
    pub fn validate(&self, path: &str) -> Result<(), Error> {
        if self.gd_n0().is_none() {
            return Err(Error::InvalidChoice {
                path: join(path, "class"),
                value: self.class.clone(),
                valid: "the ISO 8608 classes A, B, C, D, E, F, G, H",
            });
        }
        positive(&join(path, "length_m"), self.length_m)?;
        if self.length_m > MAX_LENGTH_M {
            return Err(Error::InvalidParameter {
                path: join(path, "length_m"),
                value: self.length_m,
                expected: "at most 100000 m (100 km) for a random road, whose table holds a node every centimetre",
            });
        }
        positive(
            &join(path, "band_min_cycles_per_m"),
            self.band_min_cycles_per_m,
        )?;
        if !(self.band_max_cycles_per_m > self.band_min_cycles_per_m
            && self.band_max_cycles_per_m.is_finite())
        {
            return Err(Error::InvalidParameter {
                path: join(path, "band_max_cycles_per_m"),
                value: self.band_max_cycles_per_m,
                expected: "a finite number > band_min_cycles_per_m",
            });
        }
        if self.harmonics == 0 || self.harmonics > MAX_HARMONICS {
            return Err(Error::InvalidParameter {
                path: join(path, "harmonics"),
                value: f64::from(self.harmonics),
                expected: "a whole number from 1 to 10000",
            });
        }
        if f64::from(self.harmonics) * self.length_m > MAX_HARMONIC_METRES {
            return Err(Error::InvalidParameter {
                path: join(path, "harmonics"),
                value: f64::from(self.harmonics),
                expected: "at most 2e7 / length_m: the road's table sums every harmonic at every centimetre, and more would take minutes per case",
            });
        }
        crate::validate::non_negative(&join(path, "fade_in_m"), self.fade_in_m)
    }

    /// The harmonics: spatial frequency (cycles/m), amplitude (m) and phase (rad).
    pub fn harmonics(&self) -> Vec<(f64, f64, f64)> {
        let gd = self.gd_n0().unwrap_or(0.0);
        let (n1, n2) = (self.band_min_cycles_per_m, self.band_max_cycles_per_m);
        let count = self.harmonics.max(1) as usize;
        let ratio = (n2 / n1).powf(1.0 / count as f64);
        let mut rng = SplitMix64(self.seed);
        (0..count)
            .map(|i| {
                let (a, b) = (n1 * ratio.powi(i as i32), n1 * ratio.powi(i as i32 + 1));
                let power = gd * N0 * N0 * (1.0 / a - 1.0 / b);
                let phase = 2.0 * PI * rng.unit();
                ((a * b).sqrt(), (2.0 * power).sqrt(), phase)
            })
            .collect()
    }

    /// The road tabulated every `dx` metres from 0 to its end (height and slope at each node).
    pub fn tabulate(&self, dx: f64) -> Table {
        let nodes = (self.length_m / dx).ceil() as usize + 2;
        let mut height = vec![0.0; nodes];
        let mut slope = vec![0.0; nodes];
        for (n, amplitude, phase) in self.harmonics() {
            // cos(2πn x + φ) at x = k dx by rotation: no trigonometry per node.
            let k_rad = 2.0 * PI * n;
            let (step_sin, step_cos) = (k_rad * dx).sin_cos();
            let (mut s, mut c) = phase.sin_cos();
            for k in 0..nodes {
                height[k] += amplitude * c;
                slope[k] -= amplitude * k_rad * s;
                let (s_next, c_next) = (s * step_cos + c * step_sin, c * step_cos - s * step_sin);
                s = s_next;
                c = c_next;
            }
        }
        // Raised-cosine fade-in w(x) = sin²(πx / 2F) on [0, F]: the profile becomes w u.
        let fade = self.fade_in_m;
        if fade > 0.0 {
            for k in 0..nodes {
                let x = k as f64 * dx;
                if x < fade {
                    let arg = 0.5 * PI * x / fade;
                    let w = arg.sin().powi(2);
                    let dw = 0.5 * PI / fade * (2.0 * arg).sin();
                    slope[k] = w * slope[k] + dw * height[k];
                    height[k] *= w;
                }
            }
        }
        Table { dx, height, slope }
    }
}

/// A road tabulated on a uniform grid, evaluated by cubic Hermite interpolation of height and
/// slope: continuous height and slope, fourth-order accurate.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    dx: f64,
    height: Vec<f64>,
    slope: Vec<f64>,
}

impl Table {
    /// Height (m) and slope (m/m) at `x`; zero before the start and flat after the end.
    #[inline]
    pub fn at(&self, x: f64) -> (f64, f64) {
        if x <= 0.0 {
            return (0.0, 0.0);
        }
        let last = self.height.len() - 1;
        let pos = x / self.dx;
        let k = (pos.floor() as usize).min(last - 1);
        if k + 1 > last {
            return (self.height[last], 0.0);
        }
        let s = (pos - k as f64).min(1.0);
        let (h0, h1) = (self.height[k], self.height[k + 1]);
        let (m0, m1) = (self.slope[k] * self.dx, self.slope[k + 1] * self.dx);
        let (s2, s3) = (s * s, s * s * s);
        let height = (2.0 * s3 - 3.0 * s2 + 1.0) * h0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * h1
            + (s3 - s2) * m1;
        let d = (6.0 * s2 - 6.0 * s) * h0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * h1
            + (3.0 * s2 - 2.0 * s) * m1;
        (height, d / self.dx)
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny generator whose output is fixed by its definition.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_profile_variance_is_the_class_formula_within_two_percent() {
        for class in ["A", "C", "E"] {
            let road = Iso8608Road {
                class: class.into(),
                length_m: 20_000.0,
                fade_in_m: 0.0,
                ..Iso8608Road::default()
            };
            let table = road.tabulate(0.05);
            let n = (road.length_m / 0.05) as usize;
            let samples: Vec<f64> = (0..n)
                .map(|k| table.at(k as f64 * 0.05 + 0.025).0)
                .collect();
            let mean = samples.iter().sum::<f64>() / n as f64;
            let variance = samples.iter().map(|u| (u - mean).powi(2)).sum::<f64>() / n as f64;
            let expected = road.variance_m2();
            assert!(
                (variance - expected).abs() / expected < 0.02,
                "{class}: {variance:e} vs {expected:e}"
            );
        }
        // and by construction, exactly: Σ A²/2
        let road = Iso8608Road::default();
        let sum: f64 = road.harmonics().iter().map(|(_, a, _)| a * a / 2.0).sum();
        assert!((sum - road.variance_m2()).abs() < 1e-12 * sum);
        assert!((road.gd_n0().unwrap() - 256e-6).abs() < 1e-18);
    }

    #[test]
    fn a_seed_gives_the_same_road_and_another_seed_another() {
        let a = Iso8608Road::default().tabulate(0.01);
        let b = Iso8608Road::default().tabulate(0.01);
        assert_eq!(a, b);
        let c = Iso8608Road {
            seed: 2,
            ..Iso8608Road::default()
        }
        .tabulate(0.01);
        assert_ne!(a, c);
        // SplitMix64 is fixed by its definition: the first draw of seed 1.
        assert_eq!(SplitMix64(1).next(), 0x910a_2dec_8902_5cc1);
    }

    #[test]
    fn hermite_slope_is_the_derivative_of_the_height() {
        let table = Iso8608Road::default().tabulate(0.01);
        for &x in &[7.3, 55.55, 120.01] {
            let h = 1e-6;
            let numeric = (table.at(x + h).0 - table.at(x - h).0) / (2.0 * h);
            assert!((numeric - table.at(x).1).abs() < 1e-6, "{x}");
        }
    }
}
