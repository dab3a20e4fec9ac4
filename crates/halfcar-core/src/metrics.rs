//! Ride-comfort figures (spec §7).

use crate::comfort::ComfortMetrics;

/// The metrics of one case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// RMS of the seat's vertical acceleration `ÿ_S` over the simulated time, m/s² (spec §7).
    pub seat_acc_rms_m_s2: f64,
    /// Largest `|ÿ_S|` at the integrator's output points, m/s².
    pub seat_acc_peak_m_s2: f64,
    /// ISO 2631-1 metrics of the seat, when asked for (`metrics.iso2631`).
    pub comfort: Option<ComfortMetrics>,
}

/// Running RMS and peak of a signal sampled on a uniform grid, as the thesis takes it: every sample
/// weighs the same, `t = 0` and the last one included (spec §7).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SampledRms {
    sum_of_squares: f64,
    samples: u64,
    peak: f64,
}

impl SampledRms {
    /// Adds one sample.
    #[inline(always)]
    pub fn add(&mut self, value: f64) {
        self.sum_of_squares += value * value;
        self.samples += 1;
        self.peak = self.peak.max(value.abs());
    }

    /// `sqrt(mean(a²))` of the samples so far (0 for none).
    pub fn rms(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            (self.sum_of_squares / self.samples as f64).sqrt()
        }
    }

    /// Largest `|a|` so far.
    pub fn peak(&self) -> f64 {
        self.peak
    }
}

/// `sqrt((1/T) ∫ a² dt)`: the RMS from a quadrature of `a²` over a duration `T` (spec §7).
pub fn rms_from_integral(integral_of_square: f64, duration_s: f64) -> f64 {
    (integral_of_square.max(0.0) / duration_s).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sampled_rms_of_a_sine_over_whole_periods_is_amplitude_over_root_two() {
        let mut acc = SampledRms::default();
        let n = 10_000;
        for k in 0..n {
            acc.add(3.0 * (2.0 * std::f64::consts::PI * k as f64 / n as f64).sin());
        }
        assert!((acc.rms() - 3.0 / 2f64.sqrt()).abs() < 1e-12);
        assert!((acc.peak() - 3.0).abs() < 1e-9);
    }

    #[test]
    fn integral_rms_of_a_constant_is_the_constant() {
        assert!((rms_from_integral(4.0 * 2.5, 2.5) - 2.0).abs() < 1e-15);
    }
}
