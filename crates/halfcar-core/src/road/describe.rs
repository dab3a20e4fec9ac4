//! What a road is, in the numbers road people use: its length, RMS height, International
//! Roughness Index and ISO 8608 class (from the displacement PSD fitted at `n0 = 0.1 cycles/m`).
//!
//! Every road kind is described the same way: its height `u(x)` sampled every
//! [`FINEST_SPACING_M`] metres from the start to the end, exactly as the front tyre meets it.

use std::f64::consts::PI;

use realfft::RealFftPlanner;
use serde::Serialize;

use crate::road::iri::iri_m_km;
use crate::road::random::{CLASSES, N0};
use crate::road::{Road, RoadSignal};

/// The finest sampling of a road, m: five samples over the IRI's 250 mm base.
pub const FINEST_SPACING_M: f64 = 0.05;
/// The most samples a description holds at once (200 km at the finest spacing); a longer road is
/// described window by window, each as long, so that memory stays bounded and the spacing still
/// resolves every wave.
pub const MAX_SAMPLES: usize = 4_000_000;
/// The ISO 8608 band the class is fitted over, cycles/m (wavelengths from 0.35 m to 91 m).
pub const ISO_BAND_CYCLES_PER_M: (f64, f64) = (0.011, 2.83);
/// The upper bound of class A's `Gd(n0)`, m³; each next class's bound is four times the last.
pub const CLASS_A_BOUND_M3: f64 = 32e-6;

/// A road described (`halfcar road`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoadDescription {
    /// The driven length, m.
    pub length_m: f64,
    /// Root mean square of the height over the length (relative to the start level), m.
    pub rms_height_m: f64,
    /// International Roughness Index (ASTM E1926), m/km.
    pub iri_m_km: f64,
    /// ISO 8608 class, `A` … `H`, of the fitted `Gd(n0)`.
    pub iso8608_class: &'static str,
    /// The displacement PSD at `n0 = 0.1 cycles/m` of the fit `Gd(n) = Gd(n0) (n/n0)^-2`, m³.
    pub psd_gd0_m3: f64,
}

/// How many samples every `dx` metres a road of `length_m` has, its start and (or the last sample
/// before) its end included.
fn sample_count(length_m: f64, dx: f64) -> usize {
    (length_m / dx + 1e-9).floor() as usize + 1
}

/// The road's heights at samples `range` of a sampling every `dx` metres from its start.
fn heights_at(signal: &RoadSignal, range: std::ops::Range<usize>, dx: f64) -> Vec<f64> {
    range.map(|i| signal.at(i as f64 * dx).front).collect()
}

/// The road's height every `dx` metres from its start to its end (or the last sample before it).
pub fn sampled_heights(road: &Road, dx: f64) -> Vec<f64> {
    // Driven at 1 m/s by a car of no wheelbase, the front input at time t is the height at x = t.
    let signal = RoadSignal::new(road, 1.0, 0.0);
    heights_at(&signal, 0..sample_count(road.length_m(), dx), dx)
}

/// Describes `road`, sampled every [`FINEST_SPACING_M`]: a road of more than [`MAX_SAMPLES`]
/// samples window by window, its RMS over every sample, its IRI the mean of the windows' by their
/// lengths (each window's golden car starts afresh, as a profiler's run does), its PSD fitted to
/// the first window.
pub fn describe(road: &Road) -> RoadDescription {
    let length_m = road.length_m();
    let dx = FINEST_SPACING_M;
    let signal = RoadSignal::new(road, 1.0, 0.0);
    let count = sample_count(length_m, dx);
    let mut sum_of_squares = 0.0;
    // Each window's IRI and the intervals it spans.
    let mut iris: Vec<(f64, f64)> = Vec::new();
    let mut first = None;
    let mut start = 0;
    while start < count {
        let end = (start + MAX_SAMPLES).min(count);
        let window = heights_at(&signal, start..end, dx);
        sum_of_squares += window.iter().map(|h| h * h).sum::<f64>();
        let intervals = (window.len() - 1) as f64;
        if intervals > 0.0 {
            iris.push((iri_m_km(&window, dx), intervals));
        }
        first.get_or_insert(window);
        start = end;
    }
    let heights = first.unwrap_or_default();
    let mean_square = sum_of_squares / count as f64;
    let iri = match iris.as_slice() {
        [] => iri_m_km(&heights, dx),
        // One window's IRI as it is, not weighted by its own length (which would round it).
        [(iri, _)] => *iri,
        many => {
            let length: f64 = many.iter().map(|(_, n)| n).sum();
            many.iter().map(|(iri, n)| iri * n).sum::<f64>() / length
        }
    };
    // A generated road is fitted over the band it was generated in (within ISO 8608's).
    let band = match road {
        Road::Iso8608(r) => (
            r.band_min_cycles_per_m.max(ISO_BAND_CYCLES_PER_M.0),
            r.band_max_cycles_per_m.min(ISO_BAND_CYCLES_PER_M.1),
        ),
        _ => ISO_BAND_CYCLES_PER_M,
    };
    let psd_gd0_m3 = fitted_gd0_m3(&heights, dx, band);
    RoadDescription {
        length_m,
        rms_height_m: mean_square.sqrt(),
        iri_m_km: iri,
        iso8608_class: iso8608_class(psd_gd0_m3),
        psd_gd0_m3,
    }
}

/// The ISO 8608 class of a road whose displacement PSD at `n0` is `gd0_m3`: A below 32·10⁻⁶ m³,
/// each next class up to four times the last bound, H beyond G's.
pub fn iso8608_class(gd0_m3: f64) -> &'static str {
    let mut bound = CLASS_A_BOUND_M3;
    for class in &CLASSES[..CLASSES.len() - 1] {
        if gd0_m3 < bound {
            return class;
        }
        bound *= 4.0;
    }
    CLASSES[CLASSES.len() - 1]
}

/// `Gd(n0)` of the fit `Gd(n) = Gd(n0) (n/n0)^-2` to the displacement PSD of `heights` (sampled
/// every `dx`) over `band`, as ISO 8608 fits a measured road: the periodogram (linear trend
/// removed, Hann window) averaged in third-octave bands, then the line of slope −2 fitted to the
/// bands' logarithms by least squares — each band's `log(G_b (n_b/n0)²)`, averaged. Bins within
/// the window's main lobe of zero (`n < 3/L`) carry the trend's leakage and are left out.
/// Zero for a road with no usable band (too short, or flat).
pub fn fitted_gd0_m3(heights: &[f64], dx: f64, band: (f64, f64)) -> f64 {
    let n = heights.len();
    if n < 8 || dx <= 0.0 {
        return 0.0;
    }
    let length = n as f64 * dx;
    let mut signal = detrended(heights);
    // Hann window; its mean square normalises the periodogram.
    let mut window_power = 0.0;
    for (i, x) in signal.iter_mut().enumerate() {
        let w = (PI * (i as f64 + 0.5) / n as f64).sin().powi(2);
        *x *= w;
        window_power += w * w;
    }
    let mut planner = RealFftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(n);
    let mut spectrum = forward.make_output_vec();
    if forward.process(&mut signal, &mut spectrum).is_err() {
        return 0.0;
    }
    // One-sided PSD, m³: G_k = 2 |X_k|² dx / Σw², at n_k = k / (N dx).
    let psd = |k: usize| 2.0 * spectrum[k].norm_sqr() * dx / window_power;
    let dn = 1.0 / length;
    let lowest = band.0.max(3.0 / length);
    let highest = band.1.min(0.25 / dx);
    if lowest >= highest {
        return 0.0;
    }
    // Third-octave bands from the lowest frequency up: [f, f·2^(1/3)).
    let step = 2f64.powf(1.0 / 3.0);
    let mut logs = Vec::new();
    let mut lower = lowest;
    while lower < highest {
        let upper = (lower * step).min(highest);
        let first = (lower / dn).ceil() as usize;
        let last = ((upper / dn).ceil() as usize).min(spectrum.len());
        if last > first {
            let mean = (first..last).map(psd).sum::<f64>() / (last - first) as f64;
            let centre = (lower * upper).sqrt();
            if mean > 0.0 {
                logs.push((mean * (centre / N0).powi(2)).ln());
            }
        }
        lower = upper;
    }
    if logs.is_empty() {
        return 0.0;
    }
    (logs.iter().sum::<f64>() / logs.len() as f64).exp()
}

/// `heights` less their least-squares line.
fn detrended(heights: &[f64]) -> Vec<f64> {
    let n = heights.len() as f64;
    let mean_i = (n - 1.0) / 2.0;
    let mean_h = heights.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, h) in heights.iter().enumerate() {
        let di = i as f64 - mean_i;
        sxy += di * (h - mean_h);
        sxx += di * di;
    }
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    heights
        .iter()
        .enumerate()
        .map(|(i, h)| h - mean_h - slope * (i as f64 - mean_i))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{Iso8608Road, SineRoad};

    #[test]
    fn class_bounds_are_powers_of_four_from_class_a() {
        assert_eq!(iso8608_class(0.0), "A");
        assert_eq!(iso8608_class(31.9e-6), "A");
        assert_eq!(iso8608_class(32e-6), "B");
        assert_eq!(iso8608_class(256e-6), "C");
        assert_eq!(iso8608_class(131_071e-6), "G");
        assert_eq!(iso8608_class(131_072e-6), "H");
        assert_eq!(iso8608_class(1.0), "H");
    }

    #[test]
    fn a_sine_road_has_the_rms_of_its_amplitude() {
        let road = Road::Sine(SineRoad {
            amplitude_m: 0.01,
            wavelength_m: 5.0,
            length_m: 100.0,
            ..SineRoad::default()
        });
        let d = describe(&road);
        assert_eq!(d.length_m, 100.0);
        assert!((d.rms_height_m - 0.01 / 2f64.sqrt()).abs() < 1e-5, "{d:?}");
    }

    #[test]
    fn the_fit_of_a_road_generated_with_exactly_the_class_spectrum_recovers_its_gd0() {
        // A long road: many bins in every third-octave band.
        let road = Iso8608Road {
            class: "D".into(),
            length_m: 2000.0,
            fade_in_m: 0.0,
            ..Iso8608Road::default()
        };
        let gd0 = fitted_gd0_m3(
            &sampled_heights(&Road::Iso8608(road.clone()), 0.05),
            0.05,
            ISO_BAND_CYCLES_PER_M,
        );
        let want = road.gd_n0().unwrap();
        assert!((gd0 / want - 1.0).abs() < 0.1, "{gd0} against {want}");
    }
}
