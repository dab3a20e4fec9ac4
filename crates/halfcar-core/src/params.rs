//! The vehicle's parameters, with their units, valid ranges and the thesis' defaults (spec §8).
//!
//! Every struct deserialises with serde under the key names of the configuration file
//! (`shared/spec/interface.md`); a missing key takes its default, an unknown key is an error.
//! [`Vehicle::validate`] enforces exactly the ranges the doc comments state.

use serde::{Deserialize, Serialize};

use crate::element::{Damper, Spring, SpringDamper};
use crate::end_stop::EndStop;
use crate::validate::{finite, join, mass, non_negative, positive, within};
use crate::Error;

/// The shortest and longest contact patch, m: a point (the thesis) to a metre, beyond any road
/// tyre's 10–25 cm.
pub const FOOTPRINT_RANGE_M: (f64, f64) = (0.0, 1.0);

/// The complete half-car (spec §8): body, seat, and one [`Axle`] at each end.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Vehicle {
    /// Wheelbase `l`, m; > 0. Longitudinal positions are measured from the rear axle, forward positive.
    pub wheelbase_m: f64,
    /// Gravitational acceleration `g`, m/s²; ≥ 0.
    pub gravity_m_s2: f64,
    /// The chassis: everything of the body but the battery.
    pub chassis: Chassis,
    /// The battery pack, whose position is the study's design variable.
    pub battery: Battery,
    /// The driver and seat on their seat suspension.
    pub seat: Seat,
    /// The front axle (at `x = l`).
    pub front: Axle,
    /// The rear axle (at `x = 0`).
    pub rear: Axle,
}

/// The chassis' share of the body (spec §2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Chassis {
    /// Chassis mass `m_Ch`, kg; > 0.
    pub mass_kg: f64,
    /// Chassis CG from the rear axle `l_Ch`, m; finite.
    pub cg_m: f64,
    /// Chassis pitch inertia about its own CG `I_Ch`, kg·m²; > 0.
    pub pitch_inertia_kg_m2: f64,
}

/// The battery pack (spec §2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Battery {
    /// Battery mass `m_Bat`, kg; > 0.
    pub mass_kg: f64,
    /// Battery CG from the rear axle `l_Bat`, m; finite (it may lie outside the wheelbase).
    pub position_m: f64,
    /// Battery pitch inertia about its own CG `I_Bat`, kg·m²; ≥ 0.
    pub pitch_inertia_kg_m2: f64,
}

/// Driver and seat (spec §8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Seat {
    /// Seat plus driver mass `m_S`, kg; > 0.
    pub mass_kg: f64,
    /// Seat position from the rear axle `x_seat`, m; finite.
    pub position_m: f64,
    /// Seat spring (N/m, N/m³).
    pub spring: Spring,
    /// Seat damper (N·s/m, N·s³/m³).
    pub damper: Damper,
}

/// One axle: unsprung mass, suspension, tyre, and the in-wheel motor on its isolator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Axle {
    /// Unsprung mass `m_U` (axle and wheel), kg; > 0.
    pub unsprung_mass_kg: f64,
    /// Suspension between body and unsprung mass.
    pub suspension: Suspension,
    /// Tyre between unsprung mass and road.
    pub tire: Tire,
    /// In-wheel motor on its vibration isolator.
    pub motor: Motor,
}

/// A suspension: the spring and damper between a body corner and its unsprung mass, and the stops
/// at the ends of its travel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Suspension {
    /// Suspension spring (N/m, N/m³).
    pub spring: Spring,
    /// Suspension damper (N·s/m, N·s³/m³).
    pub damper: Damper,
    /// The stop met in compression; none by default.
    pub bump_stop: Option<EndStop>,
    /// The stop met in extension; none by default.
    pub rebound_stop: Option<EndStop>,
}

impl Suspension {
    /// The spring and damper, without the stops.
    pub fn pair(&self) -> SpringDamper {
        SpringDamper {
            spring: self.spring,
            damper: self.damper,
        }
    }
}

/// A tyre: a spring–damper pair to the road and the rolling diameter that sets the wheel speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Tire {
    /// Tyre spring (N/m, N/m³).
    pub spring: Spring,
    /// Tyre damper (N·s/m, N·s³/m³).
    pub damper: Damper,
    /// Rolling diameter `D`, m; > 0.
    pub diameter_m: f64,
    /// Length `L` of the contact patch along the road, m; 0 … 1. 0 is the thesis' point contact.
    pub footprint_m: f64,
    /// How the patch sees the road under it (read only where `footprint_m > 0`).
    pub enveloping: Enveloping,
}

/// How a tyre with a contact patch of length `L` feels the road under it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Enveloping {
    /// The road under the tyre is the profile's mean over the patch, `(1/L) ∫ h dx` from
    /// `x − L/2` to `x + L/2`, with its rate `V (h(x + L/2) − h(x − L/2)) / L`: a rectangular
    /// footprint, which passes a wave of length `λ` with gain `sinc(L/λ)`.
    #[default]
    Average,
}

/// An in-wheel motor with a rotating unbalance (spec §4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Motor {
    /// Motor mass `m_M`, kg; > 0.
    pub mass_kg: f64,
    /// Unbalanced rotating mass `m_unb`, kg; ≥ 0.
    pub unbalance_mass_kg: f64,
    /// Eccentricity of the unbalance `e`, m; ≥ 0.
    pub eccentricity_m: f64,
    /// The isolator between motor and unsprung mass.
    pub isolator: SpringDamper,
}

impl Default for Vehicle {
    fn default() -> Self {
        Self {
            wheelbase_m: 2.7,
            gravity_m_s2: 9.81,
            chassis: Chassis::default(),
            battery: Battery::default(),
            seat: Seat::default(),
            front: Axle::default(),
            rear: Axle::default(),
        }
    }
}

impl Default for Chassis {
    fn default() -> Self {
        // The thesis' full-car values halved for the half-car: 1450/2 kg, 4400/2 kg·m².
        Self {
            mass_kg: 725.0,
            cg_m: 1.5,
            pitch_inertia_kg_m2: 2200.0,
        }
    }
}

impl Default for Battery {
    fn default() -> Self {
        // 385/2 kg, 140/2 kg·m²; 0.5 m is the position of the thesis' Table 2.12.
        Self {
            mass_kg: 192.5,
            position_m: 0.5,
            pitch_inertia_kg_m2: 70.0,
        }
    }
}

impl Default for Seat {
    fn default() -> Self {
        Self {
            mass_kg: 85.0,
            position_m: 1.45,
            spring: Spring::new(19000.0, 3800.0),
            damper: Damper::new(600.0, 120.0),
        }
    }
}

impl Default for Axle {
    fn default() -> Self {
        Self {
            unsprung_mass_kg: 45.0,
            suspension: Suspension {
                spring: Spring::new(61000.0, 12000.0),
                damper: Damper::new(3600.0, 720.0),
                bump_stop: None,
                rebound_stop: None,
            },
            tire: Tire::default(),
            motor: Motor::default(),
        }
    }
}

impl Default for Tire {
    fn default() -> Self {
        Self {
            spring: Spring::new(280000.0, 56000.0),
            damper: Damper::new(300.0, 60.0),
            diameter_m: 0.632,
            footprint_m: 0.0,
            enveloping: Enveloping::Average,
        }
    }
}

impl Default for Motor {
    fn default() -> Self {
        Self {
            mass_kg: 36.0,
            unbalance_mass_kg: 30.0,
            eccentricity_m: 0.015,
            isolator: SpringDamper {
                spring: Spring::new(27500.0, 5500.0),
                damper: Damper::new(1520.0, 304.0),
            },
        }
    }
}

impl Default for Spring {
    fn default() -> Self {
        // Only reached for a partly given pair; the vehicle's own defaults come from the groups above.
        Spring::new(1.0, 0.0)
    }
}

impl Default for Damper {
    fn default() -> Self {
        Damper::new(0.0, 0.0)
    }
}

fn validate_spring(path: &str, s: &Spring) -> Result<(), Error> {
    positive(&join(path, "linear"), s.linear)?;
    finite(&join(path, "cubic"), s.cubic)
}

fn validate_damper(path: &str, d: &Damper) -> Result<(), Error> {
    non_negative(&join(path, "linear"), d.linear)?;
    non_negative(&join(path, "cubic"), d.cubic)
}

fn validate_pair(path: &str, p: &SpringDamper) -> Result<(), Error> {
    validate_spring(&join(path, "spring"), &p.spring)?;
    validate_damper(&join(path, "damper"), &p.damper)
}

impl Axle {
    fn validate(&self, path: &str) -> Result<(), Error> {
        mass(&join(path, "unsprung_mass_kg"), self.unsprung_mass_kg)?;
        let suspension = join(path, "suspension");
        validate_pair(&suspension, &self.suspension.pair())?;
        if let Some(stop) = &self.suspension.bump_stop {
            stop.validate(&join(&suspension, "bump_stop"))?;
        }
        if let Some(stop) = &self.suspension.rebound_stop {
            stop.validate(&join(&suspension, "rebound_stop"))?;
        }
        let tire = join(path, "tire");
        validate_spring(&join(&tire, "spring"), &self.tire.spring)?;
        validate_damper(&join(&tire, "damper"), &self.tire.damper)?;
        positive(&join(&tire, "diameter_m"), self.tire.diameter_m)?;
        within(
            &join(&tire, "footprint_m"),
            self.tire.footprint_m,
            0.0,
            FOOTPRINT_RANGE_M.1,
            "a tyre's contact patch is 0 (a point) to a metre long",
        )?;
        let motor = join(path, "motor");
        mass(&join(&motor, "mass_kg"), self.motor.mass_kg)?;
        non_negative(
            &join(&motor, "unbalance_mass_kg"),
            self.motor.unbalance_mass_kg,
        )?;
        non_negative(&join(&motor, "eccentricity_m"), self.motor.eccentricity_m)?;
        validate_pair(&join(&motor, "isolator"), &self.motor.isolator)
    }
}

impl Vehicle {
    /// Checks every parameter against the range its doc comment states. `path` is the key under which
    /// the vehicle sits in the configuration (`"vehicle"`), used to name the offending key.
    pub fn validate(&self, path: &str) -> Result<(), Error> {
        positive(&join(path, "wheelbase_m"), self.wheelbase_m)?;
        non_negative(&join(path, "gravity_m_s2"), self.gravity_m_s2)?;
        let chassis = join(path, "chassis");
        mass(&join(&chassis, "mass_kg"), self.chassis.mass_kg)?;
        finite(&join(&chassis, "cg_m"), self.chassis.cg_m)?;
        positive(
            &join(&chassis, "pitch_inertia_kg_m2"),
            self.chassis.pitch_inertia_kg_m2,
        )?;
        let battery = join(path, "battery");
        mass(&join(&battery, "mass_kg"), self.battery.mass_kg)?;
        // Behind the rear axle and ahead of the front is allowed (the thesis sweeps −0.4 … 3.1 m);
        // further than a wheelbase beyond either axle is no place on a car.
        let (low, high) = (-self.wheelbase_m, 2.0 * self.wheelbase_m);
        let reach = "the battery must lie within a wheelbase of the axles (wheelbase_m)";
        within(
            &join(&battery, "position_m"),
            self.battery.position_m,
            low,
            high,
            reach,
        )?;
        non_negative(
            &join(&battery, "pitch_inertia_kg_m2"),
            self.battery.pitch_inertia_kg_m2,
        )?;
        let seat = join(path, "seat");
        mass(&join(&seat, "mass_kg"), self.seat.mass_kg)?;
        let reach = "the seat must lie within a wheelbase of the axles (wheelbase_m)";
        within(
            &join(&seat, "position_m"),
            self.seat.position_m,
            low,
            high,
            reach,
        )?;
        validate_spring(&join(&seat, "spring"), &self.seat.spring)?;
        validate_damper(&join(&seat, "damper"), &self.seat.damper)?;
        self.front.validate(&join(path, "front"))?;
        self.rear.validate(&join(path, "rear"))
    }

    /// The same vehicle with its battery moved to `position_m` (from the rear axle, m).
    pub fn with_battery_at(mut self, position_m: f64) -> Self {
        self.battery.position_m = position_m;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_vehicle_is_valid() {
        assert_eq!(Vehicle::default().validate("vehicle"), Ok(()));
    }

    #[test]
    fn a_negative_damper_is_named_by_its_key() {
        let mut v = Vehicle::default();
        v.rear.motor.isolator.damper.cubic = -1.0;
        let err = v.validate("vehicle").unwrap_err();
        assert_eq!(
            err,
            Error::InvalidParameter {
                path: "vehicle.rear.motor.isolator.damper.cubic".into(),
                value: -1.0,
                expected: "a finite number >= 0"
            }
        );
    }

    #[test]
    fn a_zero_linear_stiffness_and_a_nan_position_are_rejected() {
        let mut v = Vehicle::default();
        v.front.tire.spring.linear = 0.0;
        assert!(v.validate("vehicle").is_err());
        let mut v = Vehicle::default();
        v.battery.position_m = f64::NAN;
        assert!(v.validate("vehicle").is_err());
    }
}
