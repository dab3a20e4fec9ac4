//! Ride metrics on ISO 8608 random roads from the road's spectrum (`solver.method: spectral`):
//! the model linearised at its static equilibrium, each output's variance
//! `σ² = ∫ |H(f)|² G(f) df` over the road's band, with the temporal PSD of the road under the
//! front tyre `G(f) = Gd(f/V) / V` and the rear following the same track `τ = l / V` later.
//!
//! With `Gd(n) = Gd(n0) (n0/n)²` (ISO 8608, waviness 2) and `s = ln f`,
//! `G(f) df = Gd(n0) n0² V / f ds`; the integral is taken by adaptive Gauss–Kronrod in `s`, the
//! band split at every natural frequency, to a relative error estimate of [`RTOL`] on every
//! output (the estimate bounds the 7-point Gauss rule's error, so the 15-point value kept is far
//! more accurate). The motors' unbalance, when on, is a deterministic line at the wheel's
//! rotation frequency; its mean square `|Y|²/2` adds to the road's variance (uncorrelated).

use nalgebra::Complex;

use crate::comfort::{ComfortMetrics, WkFilter};
use crate::control::ControlMetrics;
use crate::fatigue::{psd_spectrum, FatigueOptions, FatigueSpectrum};
use crate::frequency::quadrature::integrate;
use crate::frequency::response::{gains, outputs, FrfInput, Track, OUTPUT_COUNT};
use crate::frequency::Linearised;
use crate::metrics::{ChassisMetrics, Metrics};
use crate::road::random::N0;
use crate::{Case, Error, Road, RoadInput};

/// Relative error estimate the quadrature reaches on every output.
pub const RTOL: f64 = 1e-6;
/// At most this many intervals (a resonance needs a few dozen).
const MAX_INTERVALS: usize = 4000;

/// Index of each output in [`SpectralRms::rms`] (as in
/// [`FRF_OUTPUTS`](crate::frequency::FRF_OUTPUTS)).
mod output {
    pub const SEAT: usize = 0;
    pub const SEAT_WK: usize = 1;
    pub const PITCH: usize = 3;
    pub const FRONT_TRAVEL: usize = 4;
    pub const REAR_TRAVEL: usize = 5;
    pub const FRONT_TIRE: usize = 6;
    pub const REAR_TIRE: usize = 7;
    pub const BATTERY: usize = 8;
}

/// The RMS of every ride output on one random road.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpectralRms {
    /// RMS of each output of [`FRF_OUTPUTS`](crate::frequency::FRF_OUTPUTS), road and unbalance
    /// together.
    pub rms: [f64; OUTPUT_COUNT],
    /// The road's share alone, as a variance.
    pub road_variance: [f64; OUTPUT_COUNT],
    /// The unbalance lines' mean square.
    pub unbalance_mean_square: [f64; OUTPUT_COUNT],
    /// Frequencies evaluated.
    pub evaluations: usize,
    /// Intervals of the final partition.
    pub intervals: usize,
}

/// The road of a spectral case: its temporal band under the front tyre (Hz), the natural
/// frequencies of the model within it, and `Gd(n0) n0² V`, the road's temporal PSD times `f²`.
struct RoadSpectrum {
    band_hz: (f64, f64),
    modes_hz: Vec<f64>,
    density: f64,
    track: Track,
}

impl RoadSpectrum {
    fn of(case: &Case) -> Result<Self, Error> {
        let Road::Iso8608(road) = &case.road else {
            return Err(Error::InvalidChoice {
                path: "solver.method".into(),
                value: "spectral".into(),
                valid: crate::case::SPECTRAL_NEEDS_A_SPECTRUM,
            });
        };
        let gd0 = road.gd_n0().unwrap_or(0.0);
        let v = case.speed_m_s();
        let band_hz = (
            v * road.band_min_cycles_per_m,
            v * road.band_max_cycles_per_m,
        );
        let modes_hz = crate::modes::modes(&case.model())
            .map(|modes| {
                modes
                    .iter()
                    .map(|m| m.frequency_hz)
                    .filter(|&f| f > band_hz.0 && f < band_hz.1)
                    .collect()
            })
            .unwrap_or_default();
        Ok(Self {
            band_hz,
            modes_hz,
            density: gd0 * N0 * N0 * v,
            track: case.track(),
        })
    }
}

/// The RMS of every output of `case`, which must ride an ISO 8608 road.
pub fn spectral_rms(case: &Case, model: &Linearised) -> Result<SpectralRms, Error> {
    let RoadSpectrum {
        band_hz: (f1, f2),
        modes_hz,
        density,
        track,
    } = RoadSpectrum::of(case)?;
    let wk = WkFilter::new();
    let mut breaks: Vec<f64> = (0..=16)
        .map(|i| f1.ln() + (f2 / f1).ln() * f64::from(i) / 16.0)
        .collect();
    breaks.extend(modes_hz.iter().map(|f| f.ln()));
    breaks.sort_by(f64::total_cmp);
    let integral = integrate(
        |s| {
            let f = s.exp();
            let g = gains(model, &wk, f, FrfInput::Wheelbase, &track)
                .unwrap_or([Complex::new(f64::NAN, 0.0); OUTPUT_COUNT]);
            g.map(|h| h.norm_sqr() * density / f)
        },
        &breaks,
        RTOL,
        [f64::MIN_POSITIVE; OUTPUT_COUNT],
        MAX_INTERVALS,
    );
    if integral.value.iter().any(|v| !v.is_finite()) {
        return Err(Error::Diverged { t: 0.0, step: 0.0 });
    }
    let mut unbalance_mean_square = [0.0; OUTPUT_COUNT];
    for (_, line) in unbalance_lines(case, model, &wk) {
        for k in 0..OUTPUT_COUNT {
            unbalance_mean_square[k] += line[k];
        }
    }
    let rms = std::array::from_fn(|k| (integral.value[k] + unbalance_mean_square[k]).sqrt());
    Ok(SpectralRms {
        rms,
        road_variance: integral.value,
        unbalance_mean_square,
        evaluations: integral.evaluations,
        intervals: integral.intervals,
    })
}

/// The battery's fatigue spectra on an ISO 8608 road, from the PSD of its acceleration
/// `|H_bat(f)|² G(f)` under the road and the motors' unbalance lines
/// ([`crate::fatigue::psd_spectrum`]), over the ride's duration.
pub fn spectral_fatigue(
    case: &Case,
    model: &Linearised,
    options: &FatigueOptions,
) -> Result<FatigueSpectrum, Error> {
    let road = RoadSpectrum::of(case)?;
    let wk = WkFilter::new();
    let lines: Vec<(f64, f64)> = unbalance_lines(case, model, &wk)
        .into_iter()
        .map(|(f, mean_square)| (f, mean_square[output::BATTERY]))
        .collect();
    let duration_s = case.road.length_m() / case.speed_m_s();
    let spectrum = psd_spectrum(
        options,
        road.band_hz,
        &road.modes_hz,
        &lines,
        duration_s,
        |f| {
            gains(model, &wk, f, FrfInput::Wheelbase, &road.track).map_or(f64::NAN, |g| {
                g[output::BATTERY].norm_sqr() * road.density / (f * f)
            })
        },
    );
    if spectrum.points.iter().any(|p| !p.fds.is_finite()) {
        return Err(Error::Diverged { t: 0.0, step: 0.0 });
    }
    Ok(spectrum)
}

/// The frequency (Hz) and mean square `|Y|²/2` of each output of each line the motors'
/// unbalance draws: one line when both wheels turn alike (the forces in phase, as the time
/// domain drives them), else one per motor.
fn unbalance_lines(
    case: &Case,
    model: &Linearised,
    wk: &WkFilter,
) -> Vec<(f64, [f64; OUTPUT_COUNT])> {
    let car = case.model();
    let (rear, front) = car.unbalance();
    let lines: Vec<(f64, [Complex<f64>; 2])> = if rear.omega_rad_s == front.omega_rad_s {
        vec![(
            rear.omega_rad_s,
            [rear.amplitude_n, front.amplitude_n].map(|a| Complex::new(a, 0.0)),
        )]
    } else {
        vec![
            (
                rear.omega_rad_s,
                [Complex::new(rear.amplitude_n, 0.0), Complex::new(0.0, 0.0)],
            ),
            (
                front.omega_rad_s,
                [Complex::new(0.0, 0.0), Complex::new(front.amplitude_n, 0.0)],
            ),
        ]
    };
    let mut drawn = Vec::new();
    for (omega, forces) in lines {
        if forces.iter().all(|f| f.norm() == 0.0) {
            continue;
        }
        let Some(x) = model.unbalance_response(omega, forces) else {
            continue;
        };
        let flat = nalgebra::SVector::<Complex<f64>, 4>::zeros();
        let f_hz = omega / (2.0 * std::f64::consts::PI);
        let y = outputs(model, wk, f_hz, &x, &flat);
        drawn.push((f_hz, y.map(|y| 0.5 * y.norm_sqr())));
    }
    drawn
}

/// The metrics of `case` from its spectral RMS, as a ride reports them: every peak, maximum,
/// dose and lift-off time (which only a time history gives) NaN.
pub fn spectral_metrics(case: &Case, model: &Linearised, spectral: &SpectralRms) -> Metrics {
    let car = case.model();
    let (rear_load, front_load) =
        car.tire_forces(&model.equilibrium.state(), &RoadInput::default());
    let ratio = |rms: f64, load: f64| rms / load.abs().max(f64::MIN_POSITIVE);
    let rms = spectral.rms;
    let comfort = case.metrics.iso2631.then_some(ComfortMetrics {
        wk_rms_m_s2: rms[output::SEAT_WK],
        vdv_m_s1_75: f64::NAN,
        mtvv_m_s2: f64::NAN,
        crest_factor: f64::NAN,
    });
    Metrics {
        seat_acc_rms_m_s2: rms[output::SEAT],
        seat_acc_peak_m_s2: f64::NAN,
        comfort,
        chassis: ChassisMetrics {
            body_pitch_acc_rms_rad_s2: rms[output::PITCH],
            battery_acc_rms_m_s2: rms[output::BATTERY],
            battery_acc_peak_m_s2: f64::NAN,
            front_suspension_travel_max_m: f64::NAN,
            rear_suspension_travel_max_m: f64::NAN,
            front_suspension_travel_rms_m: rms[output::FRONT_TRAVEL],
            rear_suspension_travel_rms_m: rms[output::REAR_TRAVEL],
            front_tire_load_rms_ratio: ratio(rms[output::FRONT_TIRE], front_load),
            rear_tire_load_rms_ratio: ratio(rms[output::REAR_TIRE], rear_load),
            front_tire_lift_off_s: f64::NAN,
            rear_tire_lift_off_s: f64::NAN,
            front_bump_stop: None,
            rear_bump_stop: None,
            front_rebound_stop: None,
            rear_rebound_stop: None,
        },
        control: ControlMetrics::not_computed(),
    }
}
