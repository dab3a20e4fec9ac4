//! The fatigue spectra of a stationary Gaussian acceleration given by its power spectral density:
//! each oscillator's response moments, then Rayleigh-distributed peaks (the narrow-band
//! assumption, which a Q = 10 oscillator's response meets well).

use statrs::function::gamma::gamma;

use crate::fatigue::{FatigueOptions, FatiguePoint, FatigueSpectrum};
use crate::frequency::quadrature::integrate;

/// The response variances of one oscillator.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Moments {
    /// `z_rms²`, m².
    pub displacement: f64,
    /// `ż_rms²`, m²/s².
    pub velocity: f64,
}

/// The spectra at `f0_hz` of a response with `moments` over `duration_s` (Lalanne vol. 4
/// eq. 4.41, vol. 3 eq. 7.34): `FDS = K^b/C · n0⁺ T (√2 z_rms)^b Γ(1 + b/2)`,
/// `ERS = ω0² z_rms √(2 ln(n0⁺ T))` with `n0⁺ = ż_rms / (2π z_rms)`. The ERS formula holds for
/// many crossings; below one expected crossing (`n0⁺ T < 1`) it is 0.
pub fn narrow_band(
    options: &FatigueOptions,
    f0_hz: f64,
    moments: Moments,
    duration_s: f64,
) -> FatiguePoint {
    let omega0 = 2.0 * std::f64::consts::PI * f0_hz;
    let z_rms = moments.displacement.max(0.0).sqrt();
    let v_rms = moments.velocity.max(0.0).sqrt();
    let crossings = if z_rms > 0.0 {
        v_rms / (2.0 * std::f64::consts::PI * z_rms) * duration_s
    } else {
        0.0
    };
    let b = options.b;
    FatiguePoint {
        f0_hz,
        fds: options.damage_per_unit_cycle()
            * crossings
            * (std::f64::consts::SQRT_2 * z_rms).powf(b)
            * gamma(1.0 + 0.5 * b),
        ers_m_s2: omega0 * omega0 * z_rms * (2.0 * crossings.max(1.0).ln()).sqrt(),
    }
}

/// `|z/a|²` of a base-excited oscillator at `f_hz`: `1 / ((ω0² − ω²)² + (2ξω0ω)²)`.
fn transmissibility_squared(omega0: f64, zeta: f64, f_hz: f64) -> f64 {
    let omega = 2.0 * std::f64::consts::PI * f_hz;
    let stiffness = omega0 * omega0 - omega * omega;
    let damping = 2.0 * zeta * omega0 * omega;
    1.0 / (stiffness * stiffness + damping * damping)
}

/// Relative error the moments' quadrature reaches.
const RTOL: f64 = 1e-7;
/// At most this many intervals per oscillator.
const MAX_INTERVALS: usize = 2000;

/// The spectra of an acceleration of one-sided PSD `psd(f)` ((m/s²)²/Hz) over the band
/// `band_hz`, plus deterministic `lines` (frequency, mean square (m/s²)²) each treated as a
/// narrow Gaussian component of its mean square, over `duration_s`. The moments are taken by
/// adaptive Gauss–Kronrod in `ln f`, the band split at `breaks_hz` (where the PSD bends: its
/// knots, the vehicle's modes) and at each oscillator's half-power points.
pub fn psd_spectrum(
    options: &FatigueOptions,
    band_hz: (f64, f64),
    breaks_hz: &[f64],
    lines: &[(f64, f64)],
    duration_s: f64,
    psd: impl Fn(f64) -> f64,
) -> FatigueSpectrum {
    let zeta = options.damping_ratio();
    let (low, high) = (band_hz.0.ln(), band_hz.1.ln());
    let points = options
        .frequencies()
        .into_iter()
        .map(|f0| {
            let omega0 = 2.0 * std::f64::consts::PI * f0;
            let mut breaks: Vec<f64> = (0..=8)
                .map(|i| low + (high - low) * f64::from(i) / 8.0)
                .collect();
            breaks.extend(
                breaks_hz
                    .iter()
                    .chain(&[f0 * (1.0 - zeta), f0, f0 * (1.0 + zeta)])
                    .map(|f| f.ln())
                    .filter(|s| *s > low && *s < high),
            );
            breaks.sort_by(f64::total_cmp);
            let moments = if high > low {
                integrate(
                    |s| {
                        let f = s.exp();
                        let w = 2.0 * std::f64::consts::PI * f;
                        // G(f) df = G(f) f ds.
                        let g = psd(f) * transmissibility_squared(omega0, zeta, f) * f;
                        [g, w * w * g]
                    },
                    &breaks,
                    RTOL,
                    [f64::MIN_POSITIVE; 2],
                    MAX_INTERVALS,
                )
                .value
            } else {
                [0.0; 2]
            };
            let mut m = Moments {
                displacement: moments[0],
                velocity: moments[1],
            };
            for &(f, mean_square) in lines {
                let w = 2.0 * std::f64::consts::PI * f;
                let z2 = mean_square * transmissibility_squared(omega0, zeta, f);
                m.displacement += z2;
                m.velocity += w * w * z2;
            }
            narrow_band(options, f0, m, duration_s)
        })
        .collect();
    FatigueSpectrum { points, duration_s }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn white_noise_gives_miles_response_variance() {
        // Miles: a white PSD G through a base-excited oscillator gives z_rms² = G / (8 ξ ω0³)
        // and ż_rms² = ω0² z_rms².
        let options = FatigueOptions {
            f_min_hz: 10.0,
            f_max_hz: 10.0,
            points: 1,
            ..FatigueOptions::default()
        };
        let g = 0.5;
        let spectrum = psd_spectrum(&options, (1e-7, 1e7), &[], &[], 100.0, |_| g);
        let omega0 = 2.0 * std::f64::consts::PI * 10.0;
        let zeta = options.damping_ratio();
        // ∫₀^∞ dω / ((ω0² − ω²)² + (2ξω0ω)²) = π / (4ξω0³), and df = dω / 2π.
        let z2 = g / (8.0 * zeta * omega0.powi(3));
        let expected = narrow_band(
            &options,
            10.0,
            Moments {
                displacement: z2,
                velocity: omega0 * omega0 * z2,
            },
            100.0,
        );
        let p = spectrum.points[0];
        assert!(
            (p.fds / expected.fds - 1.0).abs() < 1e-5,
            "{} vs {}",
            p.fds,
            expected.fds
        );
        assert!((p.ers_m_s2 / expected.ers_m_s2 - 1.0).abs() < 1e-6);
    }
}
