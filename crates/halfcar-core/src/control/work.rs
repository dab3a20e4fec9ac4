//! What the control costs and does over a ride: each damper's force RMS and mean dissipated
//! power, each actuator's largest force and its mean and peak power `|F · δ̇_S|`.

use crate::control::SuspensionForces;

/// One axle's damper over a ride.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DamperMetrics {
    /// RMS of the damper's force, N.
    pub force_rms_n: f64,
    /// Mean power the damper dissipates, `c · δ̇_S²` (never negative), W.
    pub power_mean_w: f64,
}

/// One axle's actuator over a ride.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorMetrics {
    /// Largest `|F|`, N.
    pub force_max_n: f64,
    /// Mean of `|F · δ̇_S|`: the energy an electric vehicle pays for it, per second, W.
    pub power_mean_w: f64,
    /// Largest `|F · δ̇_S|`, W.
    pub power_peak_w: f64,
}

/// The dampers and actuators over a ride (rear and front reordered front first, as named).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlMetrics {
    /// The front suspension's damper.
    pub front_damper: DamperMetrics,
    /// The rear suspension's damper.
    pub rear_damper: DamperMetrics,
    /// The front actuator, for an active law.
    pub front_actuator: Option<ActuatorMetrics>,
    /// The rear actuator, for an active law.
    pub rear_actuator: Option<ActuatorMetrics>,
}

impl ControlMetrics {
    /// Metrics that a ride did not compute (the spectral method's): NaN dampers, no actuators.
    pub fn not_computed() -> Self {
        let damper = DamperMetrics {
            force_rms_n: f64::NAN,
            power_mean_w: f64::NAN,
        };
        Self {
            front_damper: damper,
            rear_damper: damper,
            front_actuator: None,
            rear_actuator: None,
        }
    }
}

/// The integrands, rear then front: damper force², damper power, actuator |power|.
const INTEGRANDS: usize = 6;

/// Accumulates [`ControlMetrics`] over output points, each weighted by the time since the last
/// (trapezoidal, as [`crate::metrics::ChassisRecorder`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct WorkRecorder {
    last: Option<(f64, [f64; INTEGRANDS])>,
    integrals: [f64; INTEGRANDS],
    duration: f64,
    actuator_force_max: [f64; 2],
    actuator_power_peak: [f64; 2],
    active: bool,
}

impl WorkRecorder {
    /// A recorder; `active` when the law drives actuators.
    pub fn new(active: bool) -> Self {
        Self {
            active,
            ..Self::default()
        }
    }

    /// Records one output point.
    #[inline(always)]
    pub fn add(&mut self, t: f64, forces: &SuspensionForces) {
        let mut values = [0.0; INTEGRANDS];
        for axle in 0..2 {
            let damper = forces.damper[axle];
            let rate = forces.rate[axle];
            values[axle] = damper * damper;
            values[2 + axle] = damper * rate;
            if self.active {
                let power = (forces.actuator[axle] * rate).abs();
                values[4 + axle] = power;
                self.actuator_force_max[axle] =
                    self.actuator_force_max[axle].max(forces.actuator[axle].abs());
                self.actuator_power_peak[axle] = self.actuator_power_peak[axle].max(power);
            }
        }
        if let Some((t0, previous)) = self.last {
            let dt = t - t0;
            for k in 0..INTEGRANDS {
                self.integrals[k] += 0.5 * dt * (previous[k] + values[k]);
            }
            self.duration += dt;
        }
        self.last = Some((t, values));
    }

    /// The metrics so far.
    pub fn finish(&self) -> ControlMetrics {
        let mean = |k: usize| {
            if self.duration > 0.0 {
                self.integrals[k] / self.duration
            } else {
                0.0
            }
        };
        let damper = |axle: usize| DamperMetrics {
            force_rms_n: mean(axle).max(0.0).sqrt(),
            power_mean_w: mean(2 + axle),
        };
        let actuator = |axle: usize| {
            self.active.then(|| ActuatorMetrics {
                force_max_n: self.actuator_force_max[axle],
                power_mean_w: mean(4 + axle),
                power_peak_w: self.actuator_power_peak[axle],
            })
        };
        ControlMetrics {
            front_damper: damper(1),
            rear_damper: damper(0),
            front_actuator: actuator(1),
            rear_actuator: actuator(0),
        }
    }
}
