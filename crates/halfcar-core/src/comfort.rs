//! Whole-body vibration by ISO 2631-1:1997: the Wk frequency weighting (vertical, seated) as its
//! exact continuous filter, and the metrics computed from the weighted acceleration.
//!
//! The filter is the product of a 2nd-order Butterworth high-pass (f1 = 0.4 Hz), a 2nd-order
//! Butterworth low-pass (f2 = 100 Hz), the acceleration–velocity transition
//! `(1 + p/ω3) / (1 + p/(Q4 ω4) + p²/ω4²)` (f3 = f4 = 12.5 Hz, Q4 = 0.63) and the upward step
//! `(ω5/ω6)² (1 + p/(Q5 ω5) + p²/ω5²) / (1 + p/(Q6 ω6) + p²/ω6²)` (f5 = 2.37 Hz, Q5 = 0.91,
//! f6 = 3.35 Hz, Q6 = 0.91) — ISO 2631-1 Annex A, Table A.2. Its eight states are integrated
//! alongside whatever drives it, so the weighting is exact for any step size.

use std::f64::consts::{PI, SQRT_2};

use nalgebra::Complex;

/// One second-order section `(b2 p² + b1 p + b0) / (p² + (ω/Q) p + ω²)`, realised with states of
/// the input's own scale: `ż1 = ω z2`, `ż2 = ω (u − z1) − (ω/Q) z2`, so `z1` is the unit-gain
/// low-pass of `u` and `z2 = ż1 / ω`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Section {
    omega: f64,
    q: f64,
    b2: f64,
    b1: f64,
    b0: f64,
}

impl Section {
    /// Output coefficients on `u`, `z1`, `z2`.
    fn output(&self) -> (f64, f64, f64) {
        let w2 = self.omega * self.omega;
        (
            self.b2,
            (self.b0 - self.b2 * w2) / w2,
            (self.b1 - self.b2 * self.omega / self.q) / self.omega,
        )
    }
}

fn w(f: f64) -> f64 {
    2.0 * PI * f
}

/// The four sections of Wk, in the order the signal passes them.
fn sections() -> [Section; 4] {
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    let butterworth = 1.0 / SQRT_2;
    [
        // High-pass: p² / (p² + ω1 p /Q + ω1²)
        Section {
            omega: w1,
            q: butterworth,
            b2: 1.0,
            b1: 0.0,
            b0: 0.0,
        },
        // Low-pass: ω2² / (p² + ω2 p /Q + ω2²)
        Section {
            omega: w2,
            q: butterworth,
            b2: 0.0,
            b1: 0.0,
            b0: w2 * w2,
        },
        // a–v transition: ω4² (1 + p/ω3) / (p² + ω4 p /Q4 + ω4²)
        Section {
            omega: w4,
            q: 0.63,
            b2: 0.0,
            b1: w4 * w4 / w3,
            b0: w4 * w4,
        },
        // Upward step: (p² + ω5 p /Q5 + ω5²) / (p² + ω6 p /Q6 + ω6²)
        Section {
            omega: w6,
            q: 0.91,
            b2: 1.0,
            b1: w5 / 0.91,
            b0: w5 * w5,
        },
    ]
}

/// Number of filter states.
pub const STATES: usize = 8;

/// The Wk filter, ready to be integrated: `derivative(z, u)` gives `ż` and the weighted output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WkFilter {
    sections: [Section; 4],
    outputs: [(f64, f64, f64); 4],
}

impl Default for WkFilter {
    fn default() -> Self {
        Self::new()
    }
}

impl WkFilter {
    /// The ISO 2631-1 Wk weighting.
    pub fn new() -> Self {
        let sections = sections();
        Self {
            outputs: sections.map(|s| s.output()),
            sections,
        }
    }

    /// The weighted signal `a_w` for filter states `z` and input `u` (m/s²).
    #[inline]
    pub fn output(&self, z: &[f64; STATES], u: f64) -> f64 {
        let mut signal = u;
        for (k, (d, c1, c2)) in self.outputs.iter().enumerate() {
            signal = d * signal + c1 * z[2 * k] + c2 * z[2 * k + 1];
        }
        signal
    }

    /// `ż` for filter states `z` and input `u`, and the weighted output `a_w`.
    #[inline]
    pub fn derivative(&self, z: &[f64; STATES], u: f64) -> ([f64; STATES], f64) {
        let mut dz = [0.0; STATES];
        let mut signal = u;
        for (k, (section, (d, c1, c2))) in self.sections.iter().zip(&self.outputs).enumerate() {
            let (z1, z2) = (z[2 * k], z[2 * k + 1]);
            dz[2 * k] = section.omega * z2;
            dz[2 * k + 1] = section.omega * (signal - z1) - section.omega / section.q * z2;
            signal = d * signal + c1 * z1 + c2 * z2;
        }
        (dz, signal)
    }

    /// `|Wk(j 2π f)|`: the weighting's magnitude at frequency `f` (Hz), from the exact formula.
    pub fn magnitude(&self, f: f64) -> f64 {
        self.response(f).norm()
    }

    /// `Wk(j 2π f)`: the weighting's complex gain at frequency `f` (Hz), the product of its four
    /// sections `(b0 − b2 ω² + j b1 ω) / (ω_s² − ω² + j (ω_s/Q) ω)`.
    pub fn response(&self, f: f64) -> Complex<f64> {
        let omega = w(f);
        self.sections
            .iter()
            .fold(Complex::new(1.0, 0.0), |gain, s| {
                let num = Complex::new(s.b0 - s.b2 * omega * omega, s.b1 * omega);
                let den = Complex::new(s.omega * s.omega - omega * omega, s.omega / s.q * omega);
                gain * num / den
            })
    }
}

/// ISO 2631-1 metrics of a weighted acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComfortMetrics {
    /// Weighted RMS `a_w`, m/s² (ISO 2631-1 eq. 1).
    pub wk_rms_m_s2: f64,
    /// Vibration dose value `(∫ a_w⁴ dt)^¼`, m/s^1.75 (eq. 5; no division by time).
    pub vdv_m_s1_75: f64,
    /// Maximum transient vibration value: the largest 1 s running RMS, m/s² (eq. 3–4).
    pub mtvv_m_s2: f64,
    /// Crest factor: peak `|a_w|` over `a_w`.
    pub crest_factor: f64,
}

impl ComfortMetrics {
    /// The ISO 2631-1 Annex C likely reaction of passengers to `a_w` (its ranges overlap; each label
    /// is taken up to the upper end of its own range, so the first that holds is reported).
    pub fn comfort(&self) -> &'static str {
        comfort_label(self.wk_rms_m_s2)
    }
}

/// The ISO 2631-1 Annex C reaction label for a weighted RMS `a_w` (m/s²).
pub fn comfort_label(a_w: f64) -> &'static str {
    match a_w {
        a if a < 0.315 => "not uncomfortable",
        a if a < 0.63 => "a little uncomfortable",
        a if a < 1.0 => "fairly uncomfortable",
        a if a < 1.6 => "uncomfortable",
        a if a < 2.5 => "very uncomfortable",
        _ => "extremely uncomfortable",
    }
}

/// The running integral `I(t) = ∫₀ᵗ a_w² dt` at output points, turned into the MTVV.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunningRms {
    t: Vec<f64>,
    integral: Vec<f64>,
}

/// The window of the running RMS, s (ISO 2631-1: τ = 1 s).
pub const MTVV_WINDOW_S: f64 = 1.0;

impl RunningRms {
    /// Records `I(t)` at an output point (times increasing).
    pub fn push(&mut self, t: f64, integral: f64) {
        self.t.push(t);
        self.integral.push(integral);
    }

    /// The largest RMS over any 1 s window ending at an output point (`I` interpolated linearly at
    /// the window's start); over a record shorter than the window, its whole RMS.
    pub fn mtvv(&self) -> f64 {
        let n = self.t.len();
        if n < 2 {
            return 0.0;
        }
        let (t0, t_end) = (self.t[0], self.t[n - 1]);
        if t_end - t0 <= MTVV_WINDOW_S {
            return ((self.integral[n - 1] - self.integral[0]).max(0.0) / (t_end - t0)).sqrt();
        }
        let mut best = 0.0_f64;
        let mut j = 0;
        for k in 0..n {
            let start = self.t[k] - MTVV_WINDOW_S;
            if start < t0 {
                continue;
            }
            while self.t[j + 1] < start {
                j += 1;
            }
            let f = (start - self.t[j]) / (self.t[j + 1] - self.t[j]);
            let at_start = self.integral[j] + f * (self.integral[j + 1] - self.integral[j]);
            best = best.max((self.integral[k] - at_start).max(0.0) / MTVV_WINDOW_S);
        }
        best.sqrt()
    }
}

/// The Wk-weighted version of a signal sampled at `fs` Hz (starting from rest): the filter is
/// integrated by RK4 with the signal interpolated linearly between samples, in sub-steps short
/// enough for the filter's fastest pole (`h ω ≤ 0.25`) whatever the sampling rate.
pub fn weight_samples(signal: &[f64], fs: f64) -> Vec<f64> {
    let filter = WkFilter::new();
    let fastest = filter.sections.iter().map(|s| s.omega).fold(0.0, f64::max);
    let substeps = ((fastest / fs) / 0.25).ceil().max(1.0) as usize;
    let h = 1.0 / fs / substeps as f64;
    let add = |z: &[f64; STATES], dz: &[f64; STATES], s: f64| {
        let mut r = *z;
        for i in 0..STATES {
            r[i] += s * dz[i];
        }
        r
    };
    let mut z = [0.0; STATES];
    let mut out = Vec::with_capacity(signal.len());
    for (k, &u0) in signal.iter().enumerate() {
        out.push(filter.output(&z, u0));
        let Some(&u1) = signal.get(k + 1) else {
            break;
        };
        let at = |j: f64| u0 + (u1 - u0) * j / substeps as f64;
        for j in 0..substeps {
            let j = j as f64;
            let (k1, _) = filter.derivative(&z, at(j));
            let (k2, _) = filter.derivative(&add(&z, &k1, 0.5 * h), at(j + 0.5));
            let (k3, _) = filter.derivative(&add(&z, &k2, 0.5 * h), at(j + 0.5));
            let (k4, _) = filter.derivative(&add(&z, &k3, h), at(j + 1.0));
            for i in 0..STATES {
                z[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
            }
        }
    }
    out
}

/// The four ISO 2631-1 metrics of an already weighted signal sampled at `fs` Hz.
pub fn metrics_of_weighted(weighted: &[f64], fs: f64) -> ComfortMetrics {
    let h = 1.0 / fs;
    let mut running = RunningRms::default();
    let (mut i2, mut i4, mut peak) = (0.0, 0.0, 0.0_f64);
    for (k, &a) in weighted.iter().enumerate() {
        if k > 0 {
            let b = weighted[k - 1];
            i2 += 0.5 * h * (a * a + b * b);
            i4 += 0.5 * h * (a.powi(4) + b.powi(4));
        }
        peak = peak.max(a.abs());
        running.push(k as f64 * h, i2);
    }
    let duration = h * (weighted.len().max(2) - 1) as f64;
    let rms = (i2 / duration).sqrt();
    ComfortMetrics {
        wk_rms_m_s2: rms,
        vdv_m_s1_75: i4.powf(0.25),
        mtvv_m_s2: running.mtvv(),
        crest_factor: if rms > 0.0 { peak / rms } else { 0.0 },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wk_magnitude_is_the_standards_at_one_hertz_and_peaks_near_six_point_three() {
        let wk = WkFilter::new();
        assert!(
            (wk.magnitude(1.0) - 0.4825).abs() < 5e-4,
            "{}",
            wk.magnitude(1.0)
        );
        let (f_peak, peak) = (1..2000)
            .map(|i| 1.0 + i as f64 * 0.01)
            .map(|f| (f, wk.magnitude(f)))
            .fold((0.0, 0.0), |best, x| if x.1 > best.1 { x } else { best });
        assert!((peak - 1.054).abs() < 2e-3, "{peak} at {f_peak} Hz");
        assert!((5.5..7.0).contains(&f_peak), "{f_peak}");
    }

    #[test]
    fn wk_matches_the_standards_one_third_octave_factors() {
        // ISO 2631-1:1997 Table 3, Wk (factors × 1000), 0.5 … 80 Hz.
        let table = [
            (0.5, 418.0),
            (0.63, 459.0),
            (0.8, 477.0),
            (1.0, 482.0),
            (1.25, 484.0),
            (1.6, 494.0),
            (2.0, 531.0),
            (2.5, 631.0),
            (3.15, 804.0),
            (4.0, 967.0),
            (5.0, 1039.0),
            (6.3, 1054.0),
            (8.0, 1036.0),
            (10.0, 988.0),
            (12.5, 902.0),
            (16.0, 768.0),
            (20.0, 636.0),
            (25.0, 513.0),
            (31.5, 405.0),
            (40.0, 314.0),
            (50.0, 246.0),
            (63.0, 186.0),
            (80.0, 132.0),
        ];
        let wk = WkFilter::new();
        // The table gives the weighting at the nominal band frequencies in whole thousandths; the
        // exact formula agrees with every entry to within that last digit (at 1.25 Hz the formula
        // gives 484.55 where the table has 484: the table truncates there rather than rounds).
        for (f, factor) in table {
            let got = 1000.0 * wk.magnitude(f);
            assert!((got - factor).abs() < 1.0, "{f} Hz: {got:.3} vs {factor}");
        }
    }

    fn steady_sine_gain(f: f64) -> f64 {
        // Drive the state-space filter with a sine long enough to settle, measure the output's RMS.
        let fs = 100.0 * f.max(1.0);
        let settle = (20.0 / f).max(10.0);
        let n = ((settle + 10.0 / f) * fs) as usize;
        let signal: Vec<f64> = (0..n)
            .map(|k| (2.0 * PI * f * k as f64 / fs).sin())
            .collect();
        let out = weight_samples(&signal, fs);
        let tail = &out[(settle * fs) as usize..];
        (tail.iter().map(|a| a * a).sum::<f64>() / tail.len() as f64).sqrt() * SQRT_2
    }

    #[test]
    fn the_integrated_filter_gives_the_exact_formulas_steady_state_gain_from_half_to_eighty_hertz()
    {
        let wk = WkFilter::new();
        for f in [0.5, 1.0, 2.0, 4.0, 6.3, 10.0, 20.0, 40.0, 80.0] {
            let got = steady_sine_gain(f);
            let exact = wk.magnitude(f);
            assert!(
                (got - exact).abs() / exact < 0.01,
                "{f} Hz: {got} vs {exact}"
            );
        }
    }

    #[test]
    fn vdv_mtvv_and_crest_of_a_pure_sine_match_their_closed_forms() {
        // a(t) = A sin(ωt) over T whole periods: RMS A/√2, VDV (3 A⁴ T / 8)^¼, crest √2,
        // MTVV = RMS over whole-period windows.
        let (amplitude, f, fs, seconds) = (2.0, 5.0, 2000.0, 20.0);
        let n = (seconds * fs) as usize + 1;
        let a: Vec<f64> = (0..n)
            .map(|k| amplitude * (2.0 * PI * f * k as f64 / fs).sin())
            .collect();
        let m = metrics_of_weighted(&a, fs);
        assert!((m.wk_rms_m_s2 - amplitude / SQRT_2).abs() < 1e-6);
        let vdv = (3.0 * amplitude.powi(4) * seconds / 8.0).powf(0.25);
        assert!(
            (m.vdv_m_s1_75 - vdv).abs() / vdv < 1e-6,
            "{} vs {vdv}",
            m.vdv_m_s1_75
        );
        assert!(
            (m.mtvv_m_s2 - amplitude / SQRT_2).abs() < 1e-6,
            "{}",
            m.mtvv_m_s2
        );
        assert!((m.crest_factor - SQRT_2).abs() < 1e-6, "{}", m.crest_factor);
        assert_eq!(m.comfort(), "uncomfortable");
        assert_eq!(comfort_label(0.2), "not uncomfortable");
        assert_eq!(comfort_label(0.7), "fairly uncomfortable");
    }
}
