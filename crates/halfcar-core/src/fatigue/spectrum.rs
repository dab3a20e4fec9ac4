//! A fatigue damage spectrum and its extreme response spectrum, and their computation from a
//! sampled acceleration (the time-domain path).

use crate::fatigue::rainflow::Rainflow;
use crate::fatigue::{BaseExcitedOscillator, FatigueOptions};

/// The spectra at one natural frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FatiguePoint {
    /// The oscillator's natural frequency `f0`, Hz.
    pub f0_hz: f64,
    /// Miner's damage sum of the oscillator's response (relative to `K^b / C`).
    pub fds: f64,
    /// The extreme response `ω0² max|z|`, m/s² (a pseudo-acceleration).
    pub ers_m_s2: f64,
}

/// A fatigue damage spectrum and extreme response spectrum over the oscillators of
/// [`FatigueOptions::frequencies`], for an excitation of `duration_s`.
#[derive(Clone, Debug, PartialEq)]
pub struct FatigueSpectrum {
    /// One point per oscillator, in increasing `f0`.
    pub points: Vec<FatiguePoint>,
    /// The excitation's duration, s: damage grows in proportion to it.
    pub duration_s: f64,
}

/// One oscillator of the time-domain path: its response, rainflow counter, damage and peak.
#[derive(Clone, Debug)]
struct Tracked {
    oscillator: BaseExcitedOscillator,
    rainflow: Rainflow,
    /// `Σ nᵢ (Δzᵢ/2)^b`.
    cycle_sum: f64,
    peak: f64,
}

/// The fatigue spectra of an acceleration fed one sample at a time (each sample's time and
/// value; linear between samples), in bounded memory: each oscillator keeps its state and its
/// unclosed rainflow ranges.
#[derive(Clone, Debug)]
pub struct TimeDomainFatigue {
    options: FatigueOptions,
    tracked: Vec<Tracked>,
    last: Option<(f64, f64)>,
    start_s: f64,
}

impl TimeDomainFatigue {
    /// The oscillators of `options`, at rest.
    pub fn new(options: &FatigueOptions) -> Self {
        let zeta = options.damping_ratio();
        Self {
            options: options.clone(),
            tracked: options
                .frequencies()
                .into_iter()
                .map(|f0| Tracked {
                    oscillator: BaseExcitedOscillator::new(f0, zeta),
                    rainflow: Rainflow::new(),
                    cycle_sum: 0.0,
                    peak: 0.0,
                })
                .collect(),
            last: None,
            start_s: 0.0,
        }
    }

    /// Feeds the acceleration `a` (m/s²) at time `t` (s); times must not decrease (a repeated
    /// time is skipped).
    pub fn add(&mut self, t: f64, a: f64) {
        let b = self.options.b;
        match self.last {
            None => {
                self.start_s = t;
                for tracked in &mut self.tracked {
                    let sum = &mut tracked.cycle_sum;
                    tracked
                        .rainflow
                        .push(0.0, &mut |range, n| *sum += n * (0.5 * range).powf(b));
                }
            }
            Some((t0, a0)) => {
                let h = t - t0;
                if h.is_nan() || h <= 0.0 {
                    return;
                }
                for tracked in &mut self.tracked {
                    let z = tracked.oscillator.advance(h, a0, a);
                    tracked.peak = tracked.peak.max(z.abs());
                    let sum = &mut tracked.cycle_sum;
                    tracked
                        .rainflow
                        .push(z, &mut |range, n| *sum += n * (0.5 * range).powf(b));
                }
            }
        }
        self.last = Some((t, a));
    }

    /// The spectra of the signal so far (its residue counted as half cycles).
    pub fn finish(mut self) -> FatigueSpectrum {
        let b = self.options.b;
        let scale = self.options.damage_per_unit_cycle();
        let duration_s = self.last.map_or(0.0, |(t, _)| t - self.start_s);
        let points = self
            .tracked
            .iter_mut()
            .map(|tracked| {
                let sum = &mut tracked.cycle_sum;
                tracked
                    .rainflow
                    .finish(&mut |range, n| *sum += n * (0.5 * range).powf(b));
                let omega = tracked.oscillator.omega();
                FatiguePoint {
                    f0_hz: omega / (2.0 * std::f64::consts::PI),
                    fds: scale * tracked.cycle_sum,
                    ers_m_s2: omega * omega * tracked.peak,
                }
            })
            .collect();
        FatigueSpectrum { points, duration_s }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The spectra of `amplitude · sin 2πft` sampled every 0.1 ms for `duration` seconds.
    fn sine_spectrum(
        options: &FatigueOptions,
        amplitude: f64,
        f: f64,
        duration: f64,
    ) -> FatigueSpectrum {
        let mut fatigue = TimeDomainFatigue::new(options);
        let h = 1e-4;
        let n = (duration / h).round() as usize;
        for k in 0..=n {
            let t = k as f64 * h;
            fatigue.add(t, amplitude * (2.0 * PI * f * t).sin());
        }
        fatigue.finish()
    }

    #[test]
    fn a_steady_sine_has_lalannes_sine_damage_and_response() {
        // Lalanne vol. 5 eq. 3.19 (acceleration input): D = K^b/C · f T · z_m^b with the
        // steady amplitude z_m = A / (ω0² sqrt((1 − h²)² + (h/Q)²)), h = f/f0; ERS ≥ ω0² z_m.
        // The start-up transient's cycles are the same in a long ride and a longer one, so the
        // difference of their damage is the steady cycles' alone.
        let options = FatigueOptions {
            f_min_hz: 5.0,
            f_max_hz: 40.0,
            points: 7,
            k: 3.0,
            c: 2.0,
            ..FatigueOptions::default()
        };
        let (amplitude, f) = (2.0, 12.0);
        let short = sine_spectrum(&options, amplitude, f, 30.0);
        let long = sine_spectrum(&options, amplitude, f, 90.0);
        for (p, q) in short.points.iter().zip(&long.points) {
            let ratio = f / p.f0_hz;
            let omega0 = 2.0 * PI * p.f0_hz;
            let z_m = amplitude
                / (omega0
                    * omega0
                    * ((1.0 - ratio * ratio).powi(2) + (ratio / options.q).powi(2)).sqrt());
            let damage = options.damage_per_unit_cycle() * f * 60.0 * z_m.powf(options.b);
            let steady = q.fds - p.fds;
            assert!(
                (steady / damage - 1.0).abs() < 1e-3,
                "{}: {steady} vs {damage}",
                p.f0_hz
            );
            assert!(q.ers_m_s2 >= omega0 * omega0 * z_m * 0.999, "{}", p.f0_hz);
        }
        assert!((long.duration_s - 90.0).abs() < 1e-9);
    }
}
