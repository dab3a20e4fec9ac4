//! What defines one simulation: the vehicle, the model options, the road, the speed, the solver and
//! the metrics asked for, with the checks that every case passes before it runs.

use serde::{Deserialize, Serialize};

use crate::control::lqr::LqrDesign;
use crate::control::{Control, Controller};
use crate::fatigue::FatigueOptions;
use crate::frequency::response::Track;
use crate::model::{HalfCar, ModelOptions};
use crate::ode::AdaptiveOptions;
use crate::params::Vehicle;
use crate::road::{Footprints, Road, RoadSignal};
use crate::validate::{join, positive, within};
use crate::Error;

/// The integration method.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Classic RK4 at the fixed step `step_s` (the thesis' method).
    #[default]
    Rk4,
    /// Dormand–Prince 5(4), adaptive, to `rtol` and `atol`.
    Dopri5,
    /// Tsitouras 5(4), adaptive, to `rtol` and `atol`.
    Tsit5,
    /// Verner's efficient 6(5), adaptive, to `rtol` and `atol`.
    Vern6,
    /// No time stepping: the RMS metrics of an ISO 8608 road from its spectrum, on the model
    /// linearised at its static equilibrium ([`crate::frequency::spectral`]).
    Spectral,
}

impl Method {
    /// Every method.
    pub const ALL: [Method; 5] = [
        Method::Rk4,
        Method::Dopri5,
        Method::Tsit5,
        Method::Vern6,
        Method::Spectral,
    ];

    /// The method of a configuration that asks for `rtol` or `atol` but names none: the fastest
    /// pair at `rtol` 1e-6 for an error no worse than Dormand–Prince's (the guide's
    /// work-precision study).
    pub const ADAPTIVE_DEFAULT: Method = Method::Vern6;

    /// The adaptive pairs, which integrate to `rtol` and `atol`.
    pub const ADAPTIVE: [Method; 3] = [Method::Dopri5, Method::Tsit5, Method::Vern6];

    /// The name used in configuration files and outputs.
    pub fn as_str(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::Tsit5 => "tsit5",
            Method::Vern6 => "vern6",
            Method::Spectral => "spectral",
        }
    }

    /// Whether the method steps adaptively to `rtol` and `atol`.
    pub fn is_adaptive(self) -> bool {
        Self::ADAPTIVE.contains(&self)
    }
}

/// Solver settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Solver {
    /// Integration method.
    pub method: Method,
    /// RK4 step, s; > 0 (the thesis: 1e-4).
    pub step_s: f64,
    /// Relative tolerance of the adaptive methods; > 0.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive methods; > 0.
    pub atol: f64,
    /// Step budget of the adaptive methods (accepted plus rejected steps); ≥ 1.
    pub max_steps: u64,
}

impl Default for Solver {
    fn default() -> Self {
        Self {
            method: Method::Rk4,
            step_s: 1e-4,
            rtol: 1e-6,
            atol: 1e-9,
            max_steps: 2_000_000,
        }
    }
}

impl Solver {
    /// The tolerances and budget of an adaptive method.
    pub fn adaptive_options(&self) -> AdaptiveOptions {
        AdaptiveOptions {
            rtol: self.rtol,
            atol: self.atol,
            max_steps: self.max_steps,
            initial_step: None,
        }
    }
}

/// The valid methods of a road without a spectrum, in words.
pub(crate) const SPECTRAL_NEEDS_A_SPECTRUM: &str =
    "rk4, dopri5, tsit5 or vern6 for this road (the spectral method needs road.kind: iso8608, whose spectrum it integrates)";

/// The most steps an RK4 ride may take: about an hour of one core's work, where the thesis' whole
/// study takes twenty seconds.
pub const MAX_RK4_STEPS: f64 = 1e10;

/// The fastest speed a case may ride, km/h.
pub const MAX_SPEED_KMH: f64 = 400.0;

/// Everything that defines one simulation: the vehicle, the model options, the road, the speed and
/// the solver. Deserialises from the configuration's top-level keys (`vehicle`, `model`, `road`,
/// `speed_kmh`, `solver`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Case {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Modelling options.
    pub model: ModelOptions,
    /// The road profile.
    pub road: Road,
    /// Forward speed `V`, km/h; > 0.
    pub speed_kmh: f64,
    /// Solver settings.
    pub solver: Solver,
    /// Which metrics to compute beyond the seat-acceleration RMS.
    pub metrics: MetricOptions,
    /// The suspensions' control law (absent: the passive car).
    #[serde(skip_serializing_if = "Control::is_default")]
    pub control: Control,
}

/// Optional metrics (each adds states to the integration).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MetricOptions {
    /// ISO 2631-1 comfort of the seat: Wk-weighted RMS, VDV, MTVV, crest factor and the Annex C
    /// label, from the Wk filter integrated alongside the vehicle.
    pub iso2631: bool,
    /// The battery's fatigue damage and extreme response spectra (`metrics.battery_fds`), from
    /// the pack's acceleration at every output point or, for a spectral ride, from its PSD.
    pub battery_fds: Option<FatigueOptions>,
}

impl Default for Case {
    /// The thesis' vehicle at 60 km/h over the speed humps, RK4 at 0.1 ms (`shared/spec/interface.md`).
    fn default() -> Self {
        Self {
            vehicle: Vehicle::default(),
            model: ModelOptions::default(),
            road: Road::default(),
            speed_kmh: 60.0,
            solver: Solver::default(),
            metrics: MetricOptions::default(),
            control: Control::default(),
        }
    }
}

impl Case {
    /// Checks every parameter of the case; errors name the offending key by its dotted path.
    pub fn validate(&self) -> Result<(), Error> {
        self.vehicle.validate("vehicle")?;
        self.road.validate("road")?;
        positive("speed_kmh", self.speed_kmh)?;
        within(
            "speed_kmh",
            self.speed_kmh,
            0.0,
            MAX_SPEED_KMH,
            "no road vehicle rides faster",
        )?;
        positive(&join("solver", "step_s"), self.solver.step_s)?;
        positive(&join("solver", "rtol"), self.solver.rtol)?;
        positive(&join("solver", "atol"), self.solver.atol)?;
        if !self.model.allow_softening {
            self.check_softening()?;
        }
        if self.solver.method == Method::Spectral && !matches!(self.road, Road::Iso8608(_)) {
            return Err(Error::InvalidChoice {
                path: "solver.method".into(),
                value: "spectral".into(),
                valid: SPECTRAL_NEEDS_A_SPECTRUM,
            });
        }
        if let Some(fds) = &self.metrics.battery_fds {
            fds.validate("metrics.battery_fds")?;
        }
        self.control.validate("control")?;
        if self.solver.method == Method::Spectral {
            self.control.check_linear()?;
        }
        if self.solver.max_steps == 0 {
            return Err(Error::InvalidParameter {
                path: "solver.max_steps".into(),
                value: 0.0,
                expected: "a whole number >= 1",
            });
        }
        Ok(())
    }

    /// The RK4 step against the ride, checked where steps are to be taken — not on loading,
    /// since a road described or a model linearised takes none: at least ten steps per passing
    /// feature of the road (fewer cannot follow the input, let alone its effect), and at most
    /// `MAX_RK4_STEPS` over the ride (RK4's steps are known before it runs; more is hours of
    /// work, a mistaken step). `max_steps` is the adaptive methods' budget, which an ordinary
    /// long road at the thesis' 0.1 ms (a 20 km road at 60 km/h: 12 million steps) must not meet.
    pub fn check_rk4_step(&self) -> Result<(), Error> {
        if self.solver.method != Method::Rk4 {
            return Ok(());
        }
        let feature_s = self.road.shortest_feature_m() / self.speed_m_s();
        let limit_s = feature_s / 10.0;
        if self.solver.step_s > limit_s {
            return Err(Error::StepTooCoarse {
                step_s: self.solver.step_s,
                feature_s,
                limit_s,
            });
        }
        let duration_s = self.road.length_m() / self.speed_m_s();
        let steps = duration_s / self.solver.step_s;
        if steps > MAX_RK4_STEPS {
            return Err(Error::StepBudget {
                step_s: self.solver.step_s,
                steps,
                duration_s,
                max_steps: MAX_RK4_STEPS as u64,
            });
        }
        Ok(())
    }

    /// Every spring with a negative cubic term must keep a positive tangent stiffness
    /// `k + 3 k₃ δ² > 0` over the deflections this case can reach, taken as the static deflection
    /// under the whole weight the spring can carry plus three road heights.
    fn check_softening(&self) -> Result<(), Error> {
        let v = &self.vehicle;
        let g = v.gravity_m_s2;
        let sprung = (v.chassis.mass_kg + v.battery.mass_kg + v.seat.mass_kg) * g;
        let road = 3.0 * self.road.height_scale_m();
        let mut springs = vec![("vehicle.seat.spring", &v.seat.spring, v.seat.mass_kg * g)];
        for (name, axle) in [("front", &v.front), ("rear", &v.rear)] {
            let unsprung = (axle.unsprung_mass_kg + axle.motor.mass_kg) * g;
            springs.push((
                if name == "front" {
                    "vehicle.front.suspension.spring"
                } else {
                    "vehicle.rear.suspension.spring"
                },
                &axle.suspension.spring,
                sprung,
            ));
            springs.push((
                if name == "front" {
                    "vehicle.front.tire.spring"
                } else {
                    "vehicle.rear.tire.spring"
                },
                &axle.tire.spring,
                sprung + unsprung,
            ));
            springs.push((
                if name == "front" {
                    "vehicle.front.motor.isolator.spring"
                } else {
                    "vehicle.rear.motor.isolator.spring"
                },
                &axle.motor.isolator.spring,
                axle.motor.mass_kg * g,
            ));
        }
        for (path, spring, load) in springs {
            if spring.cubic >= 0.0 {
                continue;
            }
            let reach = load / spring.linear + road;
            let zero_at = (spring.linear / (-3.0 * spring.cubic)).sqrt();
            if zero_at <= reach {
                return Err(Error::SofteningSpring {
                    path: format!("{path}.cubic"),
                    cubic: spring.cubic,
                    zero_stiffness_at_m: zero_at,
                    reach_m: reach,
                    minimum: -spring.linear / (3.0 * reach * reach),
                });
            }
        }
        Ok(())
    }

    /// Forward speed, m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_kmh / 3.6
    }

    /// The flattened passive model of this case (its control law is added by
    /// [`Case::controlled_model`]), its suspensions' stops placed about their static
    /// deflections (a model without an equilibrium keeps them about zero: its case fails at its
    /// own equilibrium before it rides).
    pub fn model(&self) -> HalfCar {
        let mut car = HalfCar::new(&self.vehicle, &self.model, self.speed_m_s());
        if car.has_end_stops() {
            // The equilibrium leaves the stops out: they are off there, whatever their clearance.
            if let Ok(equilibrium) = crate::equilibrium::solve(&car) {
                car.place_end_stops(car.suspension_deflections(&equilibrium.state()));
            }
        }
        car
    }

    /// [`Case::model`] under this case's control law: the LQR's gain designed on the passive
    /// car's linearisation ([`LqrDesign`]), any other law applied as it is.
    pub fn controlled_model(&self) -> Result<HalfCar, Error> {
        let car = self.model();
        let controller = match Controller::direct(&self.control) {
            Some(controller) => controller,
            None => {
                let limit = self.control.force_max_n.unwrap_or(f64::INFINITY);
                Controller::Lqr(Box::new(
                    LqrDesign::of(&car, &self.control.lqr)?.feedback(limit),
                ))
            }
        };
        Ok(car.with_controller(controller))
    }

    /// The road as a time signal at this case's speed, under the tyres' contact patches.
    pub fn road_signal(&self) -> RoadSignal {
        RoadSignal::under_patches(
            &self.road,
            self.speed_m_s(),
            self.vehicle.wheelbase_m,
            self.footprints(),
        )
    }

    /// How the road reaches both tyres at this case's speed: the rear's lag `l / V` and each
    /// tyre's patch (the frequency domain's input, [`Track`]).
    pub fn track(&self) -> Track {
        Track {
            delay_s: self.vehicle.wheelbase_m / self.speed_m_s(),
            footprints: self.footprints(),
        }
    }

    /// Each tyre's contact patch at this case's speed, in seconds of travel.
    pub fn footprints(&self) -> Footprints {
        Footprints::of_lengths(
            self.vehicle.front.tire.footprint_m,
            self.vehicle.rear.tire.footprint_m,
            self.speed_m_s(),
        )
    }
}
