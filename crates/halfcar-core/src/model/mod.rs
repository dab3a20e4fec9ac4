//! The 7-DOF nonlinear half-car: state layout, element deflections and the state derivative (spec §1–4).

mod corner_forces;
pub mod dof;
mod options;
mod small_angle;
mod suspension;
mod unbalance;

pub use corner_forces::CornerForces;
pub use options::{ModelOptions, SeatOffset, TireContact};
pub use small_angle::small_angle_sin_cos;
use small_angle::small_angle_sin_cos_of;
pub use unbalance::Unbalance;

use crate::body::BodyProperties;
use crate::control::{Controller, SuspensionForces};
use crate::element::{Spring, SpringDamper};
use crate::end_stop::AxleStops;
use crate::lanes::trig;
use crate::lanes::Real;
use crate::params::Vehicle;
use crate::road::RoadInput;
use nalgebra::SVector;

/// The 14 states: the seven coordinates of spec §1, then their seven velocities.
pub type State = SVector<f64, 14>;
/// The seven generalised coordinates (or accelerations), in the order of spec §1.
pub type Coordinates = SVector<f64, 7>;

/// The parameters that the battery's position changes (spec §2): the body's lever arms and its
/// inverse pitch inertia. Cases that differ only in the battery share everything else, so they
/// can be stepped in lock-step with these in [`Lanes`](crate::lanes::Lanes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arms<T> {
    /// `l_CG`, m.
    pub rear: T,
    /// `l − l_CG`, m.
    pub front: T,
    /// `d_S`, m.
    pub seat: T,
    /// `1 / I_B`, 1/(kg·m²).
    pub inv_inertia: T,
    /// `l_Bat − l_CG`, m: where the battery's acceleration is read (not in the equations).
    pub battery: T,
    /// The rear suspension's static deflection `δ_SR0`, m: its stops are met their clearance
    /// away from it (the load on each axle, and so `δ₀`, follows the battery).
    pub rear_rest: T,
    /// The front suspension's static deflection `δ_SF0`, m.
    pub front_rest: T,
}

/// Deflections of the seven pairs (spec §3), m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deflections<T = f64> {
    /// Rear suspension `δ_SR`.
    pub rear_suspension: T,
    /// Front suspension `δ_SF`.
    pub front_suspension: T,
    /// Rear motor isolator `δ_MR`.
    pub rear_isolator: T,
    /// Front motor isolator `δ_MF`.
    pub front_isolator: T,
    /// Rear tyre `δ_TR`.
    pub rear_tire: T,
    /// Front tyre `δ_TF`.
    pub front_tire: T,
    /// Seat `δ_St`.
    pub seat: T,
}

/// The half-car for one case, flattened for the hot loop: every mass inverted, every lever arm and the
/// unbalance at the case's speed precomputed.
#[derive(Clone, Debug, PartialEq)]
pub struct HalfCar {
    pub(crate) m_rear_motor: f64,
    pub(crate) m_front_motor: f64,
    pub(crate) m_rear_unsprung: f64,
    pub(crate) m_front_unsprung: f64,
    pub(crate) m_seat: f64,
    pub(crate) body: BodyProperties,
    inv_m_rear_motor: f64,
    inv_m_front_motor: f64,
    inv_m_rear_unsprung: f64,
    inv_m_front_unsprung: f64,
    inv_m_seat: f64,
    pub(crate) inv_m_body: f64,
    inv_i_body: f64,
    /// `l_CG`: rear-suspension lever arm, m.
    pub(crate) arm_rear: f64,
    /// `l − l_CG`: front-suspension lever arm, m.
    pub(crate) arm_front: f64,
    /// `d_S`: seat lever arm (signed or the thesis' absolute value), m.
    pub(crate) arm_seat: f64,
    /// `l_Bat − l_CG`: the battery's lever arm ahead of the body CG, m (always signed: the
    /// thesis' seat mode mirrors the seat, not the pack).
    pub(crate) arm_battery: f64,
    pub(crate) g: f64,
    pub(crate) rear_suspension: SpringDamper,
    pub(crate) front_suspension: SpringDamper,
    pub(crate) rear_isolator: SpringDamper,
    pub(crate) front_isolator: SpringDamper,
    pub(crate) rear_tire: SpringDamper,
    pub(crate) front_tire: SpringDamper,
    pub(crate) seat: SpringDamper,
    rear_unbalance: Unbalance,
    front_unbalance: Unbalance,
    /// Small-angle pitch kinematics (the linear model).
    pub(crate) linear_pitch: bool,
    /// Tyres that cannot pull on the road.
    pub(crate) unilateral: bool,
    /// The rear and front suspensions' bump and rebound stops, placed about zero travel.
    end_stops: [AxleStops; 2],
    /// The rear and front suspensions' static deflections, where travel is zero, m.
    suspension_rest: (f64, f64),
    /// Whether either suspension has a stop (the derivative skips them otherwise).
    has_end_stops: bool,
    /// The suspensions' control law (passive: the dampers above).
    pub(crate) controller: Controller,
}

impl HalfCar {
    /// The model of `vehicle` under `options`, driven at `speed_m_s` (which sets the motors' unbalance).
    /// The vehicle should have passed [`Vehicle::validate`].
    ///
    /// The suspensions' stops are placed about zero deflection until
    /// [`HalfCar::place_end_stops`] puts them about the static one (which [`crate::Case::model`]
    /// does once it knows the equilibrium).
    pub fn new(vehicle: &Vehicle, options: &ModelOptions, speed_m_s: f64) -> Self {
        let body = BodyProperties::of(vehicle);
        let signed_arm = vehicle.seat.position_m - body.cg_m;
        let arm_seat = match options.seat_offset {
            SeatOffset::Signed => signed_arm,
            SeatOffset::Thesis => signed_arm.abs(),
        };
        let tire = |t: &crate::params::Tire| SpringDamper {
            spring: t.spring,
            damper: t.damper,
        };
        let unbalance = |axle: &crate::params::Axle| {
            Unbalance::new(
                axle.motor.unbalance_mass_kg,
                axle.motor.eccentricity_m,
                axle.tire.diameter_m,
                speed_m_s,
                options.motor_unbalance,
            )
        };
        // The linear model: every element without its cubic term (spec §3 with k₃ = c₃ = 0).
        let pair = |p: SpringDamper| {
            if options.nonlinear {
                p
            } else {
                SpringDamper {
                    spring: Spring::new(p.spring.linear, 0.0),
                    damper: crate::element::Damper::new(p.damper.linear, 0.0),
                }
            }
        };
        Self {
            m_rear_motor: vehicle.rear.motor.mass_kg,
            m_front_motor: vehicle.front.motor.mass_kg,
            m_rear_unsprung: vehicle.rear.unsprung_mass_kg,
            m_front_unsprung: vehicle.front.unsprung_mass_kg,
            m_seat: vehicle.seat.mass_kg,
            body,
            inv_m_rear_motor: 1.0 / vehicle.rear.motor.mass_kg,
            inv_m_front_motor: 1.0 / vehicle.front.motor.mass_kg,
            inv_m_rear_unsprung: 1.0 / vehicle.rear.unsprung_mass_kg,
            inv_m_front_unsprung: 1.0 / vehicle.front.unsprung_mass_kg,
            inv_m_seat: 1.0 / vehicle.seat.mass_kg,
            inv_m_body: 1.0 / body.mass_kg,
            inv_i_body: 1.0 / body.pitch_inertia_kg_m2,
            arm_rear: body.cg_m,
            arm_front: vehicle.wheelbase_m - body.cg_m,
            arm_seat,
            arm_battery: vehicle.battery.position_m - body.cg_m,
            g: vehicle.gravity_m_s2,
            rear_suspension: pair(vehicle.rear.suspension.pair()),
            front_suspension: pair(vehicle.front.suspension.pair()),
            rear_isolator: pair(vehicle.rear.motor.isolator),
            front_isolator: pair(vehicle.front.motor.isolator),
            rear_tire: pair(tire(&vehicle.rear.tire)),
            front_tire: pair(tire(&vehicle.front.tire)),
            seat: pair(SpringDamper {
                spring: vehicle.seat.spring,
                damper: vehicle.seat.damper,
            }),
            rear_unbalance: unbalance(&vehicle.rear),
            front_unbalance: unbalance(&vehicle.front),
            linear_pitch: !options.nonlinear,
            unilateral: options.tire_contact == TireContact::Unilateral,
            end_stops: [&vehicle.rear, &vehicle.front].map(|axle| {
                AxleStops::placed(axle.suspension.bump_stop, axle.suspension.rebound_stop, 0.0)
            }),
            suspension_rest: (0.0, 0.0),
            has_end_stops: [&vehicle.rear, &vehicle.front].iter().any(|axle| {
                axle.suspension.bump_stop.is_some() || axle.suspension.rebound_stop.is_some()
            }),
            controller: Controller::Passive,
        }
    }

    /// Places the stops about the suspensions' static deflections `(rear, front)`, m: each stop
    /// is met its clearance away from them.
    pub fn place_end_stops(&mut self, static_deflections: (f64, f64)) {
        self.suspension_rest = static_deflections;
    }

    /// The rear and front suspensions' stops, placed about zero travel (the deflection less the
    /// static one, [`HalfCar::place_end_stops`]).
    pub fn end_stops(&self) -> [AxleStops; 2] {
        self.end_stops
    }

    /// The force magnitudes `(bump, rebound)` of the rear and front suspensions' stops at
    /// suspension deflections `(rear, front)`, N.
    pub fn end_stop_forces(&self, deflections: (f64, f64)) -> [(f64, f64); 2] {
        let (rear_rest, front_rest) = self.suspension_rest;
        [
            self.end_stops[0].forces(deflections.0 - rear_rest),
            self.end_stops[1].forces(deflections.1 - front_rest),
        ]
    }

    /// Whether either suspension has a stop.
    pub fn has_end_stops(&self) -> bool {
        self.has_end_stops
    }

    /// The rear and front unbalance forces at `t`: one sine for both when the wheels turn alike.
    #[inline(always)]
    pub fn unbalance_forces(&self, t: f64) -> (f64, f64) {
        let (r, f) = (&self.rear_unbalance, &self.front_unbalance);
        if r.omega_rad_s == f.omega_rad_s {
            if r.amplitude_n == 0.0 && f.amplitude_n == 0.0 {
                return (0.0, 0.0);
            }
            let s = trig::sin(r.omega_rad_s * t);
            (r.amplitude_n * s, f.amplitude_n * s)
        } else {
            (r.force(t), f.force(t))
        }
    }

    /// The tyre forces the road can carry: a unilateral tyre's force (compression negative, spec §3)
    /// is never tensile.
    #[inline(always)]
    fn contact<T: Real>(&self, rear: T, front: T) -> (T, T) {
        if self.unilateral {
            (rear.min_zero(), front.min_zero())
        } else {
            (rear, front)
        }
    }

    /// The rear and front tyres' total spring-and-damper forces at state `x` over `road`, before any
    /// contact condition (positive: the tyre would pull the wheel onto the road), N.
    pub fn tire_forces(&self, x: &State, road: &RoadInput) -> (f64, f64) {
        let (_, tires) = self.suspension_and_tires(x, road);
        (tires[0], tires[1])
    }

    /// The rear and front suspension deflections at state `x`, m.
    pub fn suspension_deflections(&self, x: &State) -> (f64, f64) {
        let (suspension, _) = self.suspension_and_tires(x, &RoadInput::default());
        (suspension[0], suspension[1])
    }

    /// Rear and front suspension deflections (m) and tyre forces (N, before any contact condition)
    /// at state `x` over `road`, from one evaluation of the deflections.
    #[inline]
    pub fn suspension_and_tires(&self, x: &State, road: &RoadInput) -> ([f64; 2], [f64; 2]) {
        let x: &[f64; 14] = x.as_slice().try_into().expect("fourteen states");
        self.suspension_and_tires_of(&self.arms(), x, road)
    }

    /// [`HalfCar::suspension_and_tires`] of several cases at once, laid out as in
    /// [`HalfCar::derivative_of`].
    #[inline(always)]
    pub fn suspension_and_tires_of<T: Real>(
        &self,
        arms: &Arms<T>,
        x: &[T; 14],
        road: &RoadInput<T>,
    ) -> ([T; 2], [T; 2]) {
        let (q, v) = x.split_at(7);
        let q: &[T; 7] = q.try_into().expect("seven coordinates");
        let d = deflections_of(arms, q, self.pitch_sin_cos_of(x[dof::PITCH]).0, road);
        (
            [d.rear_suspension, d.front_suspension],
            [
                self.rear_tire
                    .force(d.rear_tire, v[dof::REAR_UNSPRUNG] - road.rear_rate),
                self.front_tire
                    .force(d.front_tire, v[dof::FRONT_UNSPRUNG] - road.front_rate),
            ],
        )
    }

    /// `(sin θ, cos θ)` as the model takes them: exact, or `(θ, 1)` in the linear model.
    #[inline(always)]
    pub fn pitch_sin_cos(&self, theta: f64) -> (f64, f64) {
        self.pitch_sin_cos_of(theta)
    }

    /// [`HalfCar::pitch_sin_cos`] in every lane.
    #[inline(always)]
    pub fn pitch_sin_cos_of<T: Real>(&self, theta: T) -> (T, T) {
        if self.linear_pitch {
            (theta, T::splat(1.0))
        } else {
            small_angle_sin_cos_of(theta)
        }
    }

    /// The lumped body (spec §2).
    pub fn body(&self) -> &BodyProperties {
        &self.body
    }

    /// The seat's lever arm `d_S` actually used, m (spec §9).
    pub fn seat_arm_m(&self) -> f64 {
        self.arm_seat
    }

    /// The battery's lever arm `l_Bat − l_CG` ahead of the body CG, m.
    pub fn battery_arm_m(&self) -> f64 {
        self.arm_battery
    }

    /// The vertical acceleration of the body at the battery's centre of gravity at state `x`
    /// with derivative `dx`, m/s² ([`HalfCar::point_acceleration`] at the battery's arm).
    #[inline(always)]
    pub fn battery_acceleration(&self, x: &State, dx: &State) -> f64 {
        self.point_acceleration(
            self.arm_battery,
            x[dof::PITCH],
            x[dof::VELOCITY + dof::PITCH],
            dx[dof::VELOCITY + dof::BODY],
            dx[dof::VELOCITY + dof::PITCH],
        )
    }

    /// The vertical acceleration of the body point `arm` metres ahead of its CG: the second
    /// derivative of its height `y_B − arm · sin θ` (spec §1), `ÿ_B − arm (θ̈ cos θ − θ̇² sin θ)`
    /// — in the linear model, whose kinematics take `sin θ = θ`, `ÿ_B − arm θ̈`.
    #[inline(always)]
    pub fn point_acceleration(
        &self,
        arm: f64,
        pitch: f64,
        pitch_rate: f64,
        body_acceleration: f64,
        pitch_acceleration: f64,
    ) -> f64 {
        self.point_acceleration_at(
            arm,
            self.pitch_sin_cos(pitch),
            pitch_rate,
            body_acceleration,
            pitch_acceleration,
        )
    }

    /// [`HalfCar::point_acceleration`] in every lane, the pitch's sine and cosine given as
    /// [`HalfCar::pitch_sin_cos`] takes them.
    #[inline(always)]
    pub fn point_acceleration_at<T: Real>(
        &self,
        arm: T,
        (sin, cos): (T, T),
        pitch_rate: T,
        body_acceleration: T,
        pitch_acceleration: T,
    ) -> T {
        if self.linear_pitch {
            body_acceleration - arm * pitch_acceleration
        } else {
            body_acceleration - arm * (pitch_acceleration * cos - pitch_rate * pitch_rate * sin)
        }
    }

    /// The rear and front motors' unbalance at this case's speed.
    pub fn unbalance(&self) -> (Unbalance, Unbalance) {
        (self.rear_unbalance, self.front_unbalance)
    }

    /// Whether either motor's unbalance force is ever non-zero.
    #[inline(always)]
    pub fn has_unbalance(&self) -> bool {
        self.rear_unbalance.amplitude_n != 0.0 || self.front_unbalance.amplitude_n != 0.0
    }

    /// The mass (or, for pitch, the inertia) of each coordinate, in the order of spec §1.
    pub fn masses(&self) -> Coordinates {
        Coordinates::from([
            self.m_rear_motor,
            self.m_front_motor,
            self.m_rear_unsprung,
            self.m_front_unsprung,
            self.m_seat,
            self.body.mass_kg,
            self.body.pitch_inertia_kg_m2,
        ])
    }

    /// The battery-dependent parameters of this case.
    #[inline(always)]
    pub fn arms(&self) -> Arms<f64> {
        Arms {
            rear: self.arm_rear,
            front: self.arm_front,
            seat: self.arm_seat,
            inv_inertia: self.inv_i_body,
            battery: self.arm_battery,
            rear_rest: self.suspension_rest.0,
            front_rest: self.suspension_rest.1,
        }
    }

    /// Deflections of the seven pairs at coordinates `q` over road heights `road` (spec §3).
    #[inline(always)]
    pub fn deflections(&self, q: &[f64], sin_theta: f64, road: &RoadInput) -> Deflections {
        let q: &[f64; 7] = q[..7].try_into().expect("seven coordinates");
        deflections_of(&self.arms(), q, sin_theta, road)
    }

    /// The state derivative `ẋ = (q̇, q̈)` at time `t`, state `x` and road input `road` (spec §3–4).
    #[inline(always)]
    pub fn derivative(&self, t: f64, x: &State, road: &RoadInput) -> State {
        let x: &[f64; 14] = x.as_slice().try_into().expect("fourteen states");
        State::from(self.derivative_of(&self.arms(), t, x, road))
    }

    /// The state derivative of several cases at once, which differ only in `arms` (their battery
    /// positions): `x[i]` holds state `i` of every case. Each case gets exactly what
    /// [`HalfCar::derivative`] gives it.
    #[inline(always)]
    pub fn derivative_of<T: Real>(
        &self,
        arms: &Arms<T>,
        t: f64,
        x: &[T; 14],
        road: &RoadInput,
    ) -> [T; 14] {
        let (rear, front) = self.unbalance_forces(t);
        self.derivative_at(arms, (T::splat(rear), T::splat(front)), x, &road.splat())
    }

    /// The state derivative of several cases, each at its own instant: `unbalance` holds the rear
    /// and front motors' unbalance forces ([`HalfCar::unbalance_forces`]) and `road` the road
    /// input of each lane's instant.
    #[inline(always)]
    pub fn derivative_at<T: Real>(
        &self,
        arms: &Arms<T>,
        unbalance: (T, T),
        x: &[T; 14],
        road: &RoadInput<T>,
    ) -> [T; 14] {
        let c = T::splat;
        let (q, v) = x.split_at(7);
        let q: &[T; 7] = q.try_into().expect("seven coordinates");
        let theta = x[dof::PITCH];
        let (sin_theta, cos_theta) = self.pitch_sin_cos_of(theta);
        let d = deflections_of(arms, q, sin_theta, road);

        // Rates: the time derivatives of the deflections (spec §3).
        let v_b = v[dof::BODY];
        let pitch_rate = v[dof::PITCH] * cos_theta;
        let r_sr = v_b + arms.rear * pitch_rate - v[dof::REAR_UNSPRUNG];
        let r_sf = v_b - arms.front * pitch_rate - v[dof::FRONT_UNSPRUNG];
        let r_mr = v[dof::REAR_MOTOR] - v[dof::REAR_UNSPRUNG];
        let r_mf = v[dof::FRONT_MOTOR] - v[dof::FRONT_UNSPRUNG];
        let r_tr = v[dof::REAR_UNSPRUNG] - road.rear_rate;
        let r_tf = v[dof::FRONT_UNSPRUNG] - road.front_rate;
        let r_st = v[dof::SEAT] - (v_b - arms.seat * pitch_rate);

        let f_st = self.seat.force(d.seat, r_st);
        let [f_sr, f_sf] = self
            .suspension_forces_at(arms, x, &d, [r_sr, r_sf], (sin_theta, cos_theta), f_st)
            .total;
        let f_mr = self.rear_isolator.force(d.rear_isolator, r_mr);
        let f_mf = self.front_isolator.force(d.front_isolator, r_mf);
        let (f_tr, f_tf) = self.contact(
            self.rear_tire.force(d.rear_tire, r_tr),
            self.front_tire.force(d.front_tire, r_tf),
        );

        let g = c(self.g);
        let (unbalance_rear, unbalance_front) = unbalance;
        // Equations of motion, spec §4.
        let a_mr = (-f_mr + unbalance_rear) * c(self.inv_m_rear_motor) - g;
        let a_mf = (-f_mf + unbalance_front) * c(self.inv_m_front_motor) - g;
        let a_ur = (f_sr + f_mr - f_tr) * c(self.inv_m_rear_unsprung) - g;
        let a_uf = (f_sf + f_mf - f_tf) * c(self.inv_m_front_unsprung) - g;
        let a_s = -f_st * c(self.inv_m_seat) - g;
        let a_b = (-f_sr - f_sf + f_st) * c(self.inv_m_body) - g;
        let a_theta = (-f_st * arms.seat + f_sf * arms.front - f_sr * arms.rear)
            * cos_theta
            * arms.inv_inertia;

        [
            v[0], v[1], v[2], v[3], v[4], v[5], v[6], a_mr, a_mf, a_ur, a_uf, a_s, a_b, a_theta,
        ]
    }

    /// Both suspensions' forces at state `x` over `road` under this case's control law: the
    /// damper's force and coefficient and the actuator's force that [`HalfCar::derivative`] uses.
    pub fn suspension_forces(&self, x: &State, road: &RoadInput) -> SuspensionForces {
        let x: &[f64; 14] = x.as_slice().try_into().expect("fourteen states");
        self.suspension_forces_of(&self.arms(), x, road)
    }

    /// [`HalfCar::suspension_forces`] of several cases at once, laid out as in
    /// [`HalfCar::derivative_of`].
    #[inline(always)]
    pub fn suspension_forces_of<T: Real>(
        &self,
        arms: &Arms<T>,
        x: &[T; 14],
        road: &RoadInput<T>,
    ) -> SuspensionForces<T> {
        let (q, v) = x.split_at(7);
        let q: &[T; 7] = q.try_into().expect("seven coordinates");
        let (sin_theta, cos_theta) = self.pitch_sin_cos_of(x[dof::PITCH]);
        let d = deflections_of(arms, q, sin_theta, road);
        let v_b = v[dof::BODY];
        let pitch_rate = v[dof::PITCH] * cos_theta;
        let r_sr = v_b + arms.rear * pitch_rate - v[dof::REAR_UNSPRUNG];
        let r_sf = v_b - arms.front * pitch_rate - v[dof::FRONT_UNSPRUNG];
        let r_st = v[dof::SEAT] - (v_b - arms.seat * pitch_rate);
        let f_st = self.seat.force(d.seat, r_st);
        self.suspension_forces_at(arms, x, &d, [r_sr, r_sf], (sin_theta, cos_theta), f_st)
    }

    /// Total mechanical energy `H` of spec §4 with the road flat (`u = 0`), J. Conserved when every
    /// damper, the road input and the unbalance are removed.
    pub fn energy(&self, x: &State) -> f64 {
        let masses = self.masses();
        let q = &x.as_slice()[..7];
        let kinetic: f64 = (0..7).map(|i| 0.5 * masses[i] * x[7 + i] * x[7 + i]).sum();
        let d = self.deflections(
            q,
            self.pitch_sin_cos(x[dof::PITCH]).0,
            &RoadInput::default(),
        );
        let springs: [(&Spring, f64); 7] = [
            (&self.rear_suspension.spring, d.rear_suspension),
            (&self.front_suspension.spring, d.front_suspension),
            (&self.rear_isolator.spring, d.rear_isolator),
            (&self.front_isolator.spring, d.front_isolator),
            (&self.rear_tire.spring, d.rear_tire),
            (&self.front_tire.spring, d.front_tire),
            (&self.seat.spring, d.seat),
        ];
        let elastic: f64 = springs
            .iter()
            .map(|(s, delta)| s.energy(*delta))
            .sum::<f64>()
            + self.end_stops[0].energy(d.rear_suspension - self.suspension_rest.0)
            + self.end_stops[1].energy(d.front_suspension - self.suspension_rest.1);
        let gravity: f64 = (0..6).map(|i| masses[i] * q[i]).sum::<f64>() * self.g;
        kinetic + elastic + gravity
    }
}

/// Deflections of the seven pairs at coordinates `q` over road heights `road` (spec §3), in any
/// [`Real`].
#[inline(always)]
fn deflections_of<T: Real>(
    arms: &Arms<T>,
    q: &[T; 7],
    sin_theta: T,
    road: &RoadInput<T>,
) -> Deflections<T> {
    let y_b = q[dof::BODY];
    Deflections {
        rear_suspension: y_b + arms.rear * sin_theta - q[dof::REAR_UNSPRUNG],
        front_suspension: y_b - arms.front * sin_theta - q[dof::FRONT_UNSPRUNG],
        rear_isolator: q[dof::REAR_MOTOR] - q[dof::REAR_UNSPRUNG],
        front_isolator: q[dof::FRONT_MOTOR] - q[dof::FRONT_UNSPRUNG],
        rear_tire: q[dof::REAR_UNSPRUNG] - road.rear,
        front_tire: q[dof::FRONT_UNSPRUNG] - road.front,
        seat: q[dof::SEAT] - (y_b - arms.seat * sin_theta),
    }
}
