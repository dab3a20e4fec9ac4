//! Ride-comfort figures (spec §7).

use crate::comfort::ComfortMetrics;
use crate::control::ControlMetrics;
use crate::end_stop::AxleStops;

/// The metrics of one case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// RMS of the seat's vertical acceleration `ÿ_S` over the simulated time, m/s² (spec §7).
    pub seat_acc_rms_m_s2: f64,
    /// Largest `|ÿ_S|` at the integrator's output points, m/s².
    pub seat_acc_peak_m_s2: f64,
    /// ISO 2631-1 metrics of the seat, when asked for (`metrics.iso2631`).
    pub comfort: Option<ComfortMetrics>,
    /// Body pitch, suspension travel, road holding and tyre lift-off.
    pub chassis: ChassisMetrics,
    /// What the dampers and actuators do and cost.
    pub control: ControlMetrics,
}

/// What the ride does to the body, the suspensions and the tyres' grip, from the output points.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChassisMetrics {
    /// RMS of the body's pitch acceleration `θ̈`, rad/s².
    pub body_pitch_acc_rms_rad_s2: f64,
    /// RMS of the vertical acceleration at the battery's centre of gravity, m/s².
    pub battery_acc_rms_m_s2: f64,
    /// Largest `|a|` at the battery's centre of gravity, m/s².
    pub battery_acc_peak_m_s2: f64,
    /// Largest front suspension travel from its static deflection, m.
    pub front_suspension_travel_max_m: f64,
    /// Largest rear suspension travel from its static deflection, m.
    pub rear_suspension_travel_max_m: f64,
    /// RMS of the front suspension travel from its static deflection, m.
    pub front_suspension_travel_rms_m: f64,
    /// RMS of the rear suspension travel from its static deflection, m.
    pub rear_suspension_travel_rms_m: f64,
    /// RMS of the front tyre's dynamic load over its static load (road holding).
    pub front_tire_load_rms_ratio: f64,
    /// RMS of the rear tyre's dynamic load over its static load.
    pub rear_tire_load_rms_ratio: f64,
    /// Time the front tyre is (or, with bilateral contact, would be) off the road, s.
    pub front_tire_lift_off_s: f64,
    /// Time the rear tyre is (or would be) off the road, s.
    pub rear_tire_lift_off_s: f64,
    /// How the front suspension met its bump stop (`None`: it has none, or the method gives no
    /// time history).
    pub front_bump_stop: Option<StopContact>,
    /// How the rear suspension met its bump stop.
    pub rear_bump_stop: Option<StopContact>,
    /// How the front suspension met its rebound stop.
    pub front_rebound_stop: Option<StopContact>,
    /// How the rear suspension met its rebound stop.
    pub rear_rebound_stop: Option<StopContact>,
}

/// How a ride met one suspension stop, from the output points.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StopContact {
    /// Time the suspension is on the stop (past its clearance), s.
    pub contact_s: f64,
    /// The stop's largest force, N.
    pub force_max_n: f64,
}

/// Accumulates [`ChassisMetrics`] over output points, each weighted by the time since the last
/// (trapezoidal for the mean squares).
#[derive(Clone, Copy, Debug, Default)]
pub struct ChassisRecorder {
    /// The last output point: its time and its squares (pitch acceleration, rear and front
    /// dynamic tyre load, rear and front suspension travel, battery acceleration).
    last: Option<(f64, [f64; 6])>,
    integrals: [f64; 6],
    battery_peak: f64,
    duration: f64,
    travel: [f64; 2],
    lift_off: [f64; 2],
    static_travel: [f64; 2],
    static_load: [f64; 2],
    /// The rear and front suspensions' stops, and how each was met so far: `[axle][bump, rebound]`.
    end_stops: [AxleStops; 2],
    stop_contact: [[Option<StopContact>; 2]; 2],
}

impl ChassisRecorder {
    /// A recorder for a ride starting from static suspension deflections (rear, front) and static
    /// tyre forces (rear, front).
    pub fn new(static_travel: [f64; 2], static_load: [f64; 2]) -> Self {
        Self {
            static_travel,
            static_load,
            ..Self::default()
        }
    }

    /// Also records how the suspensions meet their stops (rear, front).
    pub fn with_end_stops(mut self, end_stops: [AxleStops; 2]) -> Self {
        self.end_stops = end_stops;
        for (contact, stops) in self.stop_contact.iter_mut().zip(&end_stops) {
            for (c, present) in contact
                .iter_mut()
                .zip([stops.bump.is_some(), stops.rebound.is_some()])
            {
                if present {
                    *c = Some(StopContact::default());
                }
            }
        }
        self
    }

    /// Records one output point: time, pitch acceleration, the battery's acceleration,
    /// suspension deflections and tyre forces (rear, front).
    pub fn add(
        &mut self,
        t: f64,
        pitch_acc: f64,
        battery_acc: f64,
        suspension: [f64; 2],
        tire: [f64; 2],
    ) {
        let dynamic = [tire[0] - self.static_load[0], tire[1] - self.static_load[1]];
        let travel = [
            suspension[0] - self.static_travel[0],
            suspension[1] - self.static_travel[1],
        ];
        let squares = [
            pitch_acc * pitch_acc,
            dynamic[0] * dynamic[0],
            dynamic[1] * dynamic[1],
            travel[0] * travel[0],
            travel[1] * travel[1],
            battery_acc * battery_acc,
        ];
        self.battery_peak = self.battery_peak.max(battery_acc.abs());
        for ((travel, &now), &rest) in self
            .travel
            .iter_mut()
            .zip(&suspension)
            .zip(&self.static_travel)
        {
            *travel = travel.max((now - rest).abs());
        }
        if let Some((t0, previous)) = self.last {
            let dt = t - t0;
            for k in 0..6 {
                self.integrals[k] += 0.5 * dt * (previous[k] + squares[k]);
            }
            for (airborne, &force) in self.lift_off.iter_mut().zip(&tire) {
                if force > 0.0 {
                    *airborne += dt;
                }
            }
            self.add_stop_contact(dt, suspension);
            self.duration += dt;
        } else {
            self.add_stop_contact(0.0, suspension);
        }
        self.last = Some((t, squares));
    }

    /// Counts `dt` for each stop the suspensions (`deflections`, rear and front) are on, and its
    /// force towards the largest.
    #[inline(always)]
    fn add_stop_contact(&mut self, dt: f64, deflections: [f64; 2]) {
        let axles = self
            .end_stops
            .iter()
            .zip(self.stop_contact.iter_mut())
            .zip(deflections.iter().zip(&self.static_travel));
        for ((stops, contacts), (&deflection, &rest)) in axles {
            if !stops.any() {
                continue;
            }
            // The stops are placed about zero travel, the static deflection the ride starts from.
            let (bump, rebound) = stops.forces(deflection - rest);
            for (contact, force) in contacts
                .iter_mut()
                .zip([bump, rebound])
                .filter_map(|(c, f)| Some((c.as_mut()?, f)))
            {
                if force > 0.0 {
                    contact.contact_s += dt;
                }
                contact.force_max_n = contact.force_max_n.max(force);
            }
        }
    }

    /// The metrics so far (rear and front reordered front first, as named).
    pub fn finish(&self) -> ChassisMetrics {
        let rms = |k: usize| {
            if self.duration > 0.0 {
                (self.integrals[k] / self.duration).sqrt()
            } else {
                0.0
            }
        };
        let ratio =
            |k: usize, axle: usize| rms(k) / self.static_load[axle].abs().max(f64::MIN_POSITIVE);
        ChassisMetrics {
            body_pitch_acc_rms_rad_s2: rms(0),
            battery_acc_rms_m_s2: rms(5),
            battery_acc_peak_m_s2: self.battery_peak,
            front_suspension_travel_max_m: self.travel[1],
            rear_suspension_travel_max_m: self.travel[0],
            front_suspension_travel_rms_m: rms(4),
            rear_suspension_travel_rms_m: rms(3),
            front_tire_load_rms_ratio: ratio(2, 1),
            rear_tire_load_rms_ratio: ratio(1, 0),
            front_tire_lift_off_s: self.lift_off[1],
            rear_tire_lift_off_s: self.lift_off[0],
            front_bump_stop: self.stop_contact[1][0],
            rear_bump_stop: self.stop_contact[0][0],
            front_rebound_stop: self.stop_contact[1][1],
            rear_rebound_stop: self.stop_contact[0][1],
        }
    }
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
