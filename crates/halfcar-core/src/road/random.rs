//! ISO 8608 random roads: a single track of a given class as a sum of harmonics on the road's own
//! frequency grid, with seeded random phases, tabulated along the road by an inverse real FFT for
//! fast, smooth (cubic Hermite) evaluation.
//!
//! Convention: the displacement PSD is `Gd(n) = Gd(n0) (n/n0)^-2` with `n0 = 0.1 cycles/m` and
//! `Gd(n0)` the **geometric mean** of the class (ISO 8608:2016 Table 1: A 16, B 64, C 256, D 1024,
//! E 4096, F 16384, G 65536, H 262144 × 10⁻⁶ m³) — some codes use the class's upper bound instead,
//! which is twice these.
//!
//! The harmonics sit at `n_k = k / L`, so they are orthogonal over the road's length `L`: harmonic
//! `k` carries exactly the power of its bin `[(k − ½)/L, (k + ½)/L]` within the band `[n1, n2]`,
//! `A_k²/2 = ∫ Gd dn = Gd(n0) n0² (1/a_k − 1/b_k)`, and the road's mean square over its length is
//! the band's, `Gd(n0) n0² (1/n1 − 1/n2)`, whatever the seed (a band reaching below `1/(2L)`, a
//! wavelength beyond twice the road, loses that part: a road cannot carry it). Phases come from
//! SplitMix64, so a seed gives the same road on every machine.

use std::f64::consts::PI;

use realfft::num_complex::Complex;
use realfft::RealFftPlanner;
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
    /// No longer a setting: the road carries one harmonic per `1/L` of its band. Refused when
    /// given, with that explanation.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub harmonics: Option<f64>,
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
            harmonics: None,
            fade_in_m: 5.0,
        }
    }
}

/// The longest random road, m: its table holds a node every centimetre.
pub const MAX_LENGTH_M: f64 = 100_000.0;
/// The table's largest node spacing, m (35 nodes per shortest ISO 8608 wave).
pub const TABLE_SPACING_M: f64 = 0.01;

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
        if let Some(harmonics) = self.harmonics {
            return Err(Error::InvalidParameter {
                path: join(path, "harmonics"),
                value: harmonics,
                expected: "left out: a random road now carries one harmonic per 1/length_m cycles/m of its band, as many as the band holds, so that every realisation has exactly the class's variance",
            });
        }
        if self.band_max_cycles_per_m >= 0.5 / TABLE_SPACING_M {
            return Err(Error::InvalidParameter {
                path: join(path, "band_max_cycles_per_m"),
                value: self.band_max_cycles_per_m,
                expected: "below 50 cycles/m, the Nyquist frequency of the road's centimetre table",
            });
        }
        crate::validate::non_negative(&join(path, "fade_in_m"), self.fade_in_m)
    }

    /// The harmonics on the road's frequency grid `n_k = k / L`: index `k`, spatial frequency
    /// (cycles/m), amplitude (m) and phase (rad), one per bin that meets the band.
    pub fn harmonics(&self) -> Vec<(usize, f64, f64, f64)> {
        let gd = self.gd_n0().unwrap_or(0.0);
        let (n1, n2, length) = (
            self.band_min_cycles_per_m,
            self.band_max_cycles_per_m,
            self.length_m,
        );
        let first = ((n1 * length - 0.5).ceil().max(1.0)) as usize;
        let last = ((n2 * length + 0.5).floor()) as usize;
        let mut rng = SplitMix64(self.seed);
        (first..=last)
            .filter_map(|k| {
                let a = ((k as f64 - 0.5) / length).max(n1);
                let b = ((k as f64 + 0.5) / length).min(n2);
                let phase = 2.0 * PI * rng.unit();
                (b > a).then(|| {
                    let power = gd * N0 * N0 * (1.0 / a - 1.0 / b);
                    (k, k as f64 / length, (2.0 * power).sqrt(), phase)
                })
            })
            .collect()
    }

    /// The road tabulated from 0 to its end at nodes at most `max_dx` apart (height and slope at
    /// each node): the harmonics summed at every node at once by two inverse real FFTs of
    /// `N` points over the road's length, then faded in.
    pub fn tabulate(&self, max_dx: f64) -> Table {
        // An even number of intervals over one period L, so that the grid's Nyquist bin is real.
        let intervals = 2 * ((self.length_m / max_dx / 2.0).ceil() as usize).max(1);
        let dx = self.length_m / intervals as f64;
        let mut planner = RealFftPlanner::<f64>::new();
        let inverse = planner.plan_fft_inverse(intervals);
        let mut height_spectrum = inverse.make_input_vec();
        let mut slope_spectrum = inverse.make_input_vec();
        let nyquist = intervals / 2;
        for (k, n, amplitude, phase) in self.harmonics() {
            if k >= nyquist {
                continue;
            }
            // Σ_k X_k e^{2πi kj/N} + conjugates = Σ_k A_k cos(2π k j/N + φ_k) for X_k = A_k e^{iφ_k}/2;
            // the slope's spectrum is the height's times i 2π n_k.
            let x = Complex::from_polar(0.5 * amplitude, phase);
            height_spectrum[k] = x;
            slope_spectrum[k] = x * Complex::new(0.0, 2.0 * PI * n);
        }
        let mut height = inverse.make_output_vec();
        let mut slope = inverse.make_output_vec();
        // Both spectra are Hermitian with real end bins, the only condition the transform has.
        let _ = inverse.process(&mut height_spectrum, &mut height);
        let _ = inverse.process(&mut slope_spectrum, &mut slope);
        // The table runs one node past the end (periodically: the road repeats with period L).
        height.extend_from_within(..2);
        slope.extend_from_within(..2);
        // Raised-cosine fade-in w(x) = sin²(πx / 2F) on [0, F]: the profile becomes w u.
        let fade = self.fade_in_m;
        if fade > 0.0 {
            for k in 0..height.len() {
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

    /// The mean height over `[a, b]` (m, `a < b`): the exact integral of the cubic Hermite
    /// interpolant that [`Table::at`] rides (zero before the start, flat after the end), over
    /// `b − a`, summed cell by cell inside the window.
    pub fn mean(&self, a: f64, b: f64) -> f64 {
        let last = self.height.len() - 1;
        let end = last as f64 * self.dx;
        let mut integral = 0.0;
        if b > end {
            integral += self.height[last] * (b - a.max(end));
        }
        let (low, high) = (a.max(0.0), b.min(end));
        if low < high {
            let mut k = ((low / self.dx).floor() as usize).min(last - 1);
            let mut from = low;
            while from < high && k < last {
                let cell_end = (k + 1) as f64 * self.dx;
                let to = cell_end.min(high);
                let s0 = (from / self.dx - k as f64).clamp(0.0, 1.0);
                let s1 = (to / self.dx - k as f64).clamp(0.0, 1.0);
                integral += self.cell_integral(k, s0, s1);
                from = to;
                k += 1;
            }
        }
        integral / (b - a)
    }

    /// `∫ u dx` over the fraction `[s0, s1]` of cell `k`: the Hermite basis' antiderivatives,
    /// `∫ h00 = s⁴/2 − s³ + s`, `∫ h10 = s⁴/4 − 2s³/3 + s²/2`, `∫ h01 = −s⁴/2 + s³`,
    /// `∫ h11 = s⁴/4 − s³/3`, times the cell's length.
    fn cell_integral(&self, k: usize, s0: f64, s1: f64) -> f64 {
        let (h0, h1) = (self.height[k], self.height[k + 1]);
        let (m0, m1) = (self.slope[k] * self.dx, self.slope[k + 1] * self.dx);
        let antiderivative = |s: f64| {
            let (s2, s3, s4) = (s * s, s * s * s, s * s * s * s);
            h0 * (0.5 * s4 - s3 + s)
                + m0 * (0.25 * s4 - 2.0 / 3.0 * s3 + 0.5 * s2)
                + h1 * (-0.5 * s4 + s3)
                + m1 * (0.25 * s4 - s3 / 3.0)
        };
        (antiderivative(s1) - antiderivative(s0)) * self.dx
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
        let sum: f64 = road
            .harmonics()
            .iter()
            .map(|(_, _, a, _)| a * a / 2.0)
            .sum();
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

    #[test]
    fn the_mean_over_a_window_is_the_integral_of_the_interpolant() {
        let road = Iso8608Road {
            length_m: 30.0,
            fade_in_m: 2.0,
            ..Iso8608Road::default()
        };
        let table = road.tabulate(TABLE_SPACING_M);
        // Three-point Gauss–Legendre per cell is exact for the cubic Hermite pieces.
        let gauss = |a: f64, b: f64| {
            let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
            let r = (0.6f64).sqrt();
            h * (5.0 * table.at(m - h * r).0 + 8.0 * table.at(m).0 + 5.0 * table.at(m + h * r).0)
                / 9.0
        };
        for (a, b) in [
            (1.003, 1.153),
            (-0.07, 0.08),
            (0.0, 0.2),
            (12.3456, 12.5),
            (29.95, 30.1),
        ] {
            // The window cut at the table's own nodes.
            let mut cuts = vec![a];
            let mut k = (a / table.dx).floor() + 1.0;
            while k * table.dx < b {
                cuts.push(k * table.dx);
                k += 1.0;
            }
            cuts.push(b);
            let end = (table.height.len() - 1) as f64 * table.dx;
            let reference: f64 = cuts
                .windows(2)
                .map(|w| {
                    let (lo, hi) = (w[0].max(0.0), w[1].max(0.0));
                    if lo >= end {
                        table.height[table.height.len() - 1] * (hi - lo)
                    } else {
                        gauss(lo, hi.min(end))
                            + table.height[table.height.len() - 1] * (hi - hi.min(end))
                    }
                })
                .sum::<f64>()
                / (b - a);
            let got = table.mean(a, b);
            assert!(
                (got - reference).abs() < 1e-15,
                "[{a}, {b}]: {got} against {reference}"
            );
        }
    }
}
