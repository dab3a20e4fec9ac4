//! The suspensions' forces under the case's control law ([`crate::control`]): the vehicle's
//! own springs and dampers, a semi-active damper in place of the damper, or an actuator in
//! parallel. Sign conventions as in [`crate::control`]: `f_S` in tension, an actuator's `F`
//! pushing the corner and the wheel apart, entering as `f_S − F`.

use crate::control::{Controller, Corner, SuspensionForces};
use crate::lanes::Real;
use crate::model::dof::{self, VELOCITY};
use crate::model::{Arms, Deflections, HalfCar};

impl HalfCar {
    /// The rear and front suspension forces of spec §3 under this case's control law.
    ///
    /// `rates` are the suspensions' extension rates, `pitch` the model's `(sin θ, cos θ)` and
    /// `seat_force` the seat's force (which enters the body's acceleration that ADD reads).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn suspension_forces_at<T: Real>(
        &self,
        arms: &Arms<T>,
        x: &[T; 14],
        d: &Deflections<T>,
        rates: [T; 2],
        (sin_theta, cos_theta): (T, T),
        seat_force: T,
    ) -> SuspensionForces<T> {
        let c = T::splat;
        let [r_sr, r_sf] = rates;
        let pitch_rate = x[VELOCITY + dof::PITCH];
        // The helpers are methods rather than closures: a closure called from several arms may
        // be left out of line (and so out of the group kernel's AVX2).
        match &self.controller {
            Controller::Passive => {
                let (f_sr, f_sf) = self.with_stops(
                    arms,
                    d,
                    self.rear_suspension.force(d.rear_suspension, r_sr),
                    self.front_suspension.force(d.front_suspension, r_sf),
                );
                SuspensionForces {
                    total: [f_sr, f_sf],
                    damper: self.passive_dampers(rates),
                    coefficient: [c(f64::NAN); 2],
                    actuator: [c(0.0); 2],
                    rate: rates,
                }
            }
            Controller::SemiActive(law) => {
                let (spring_r, spring_f) = self.springs(arms, d);
                let acceleration = if law.needs_acceleration() {
                    // The body corners' accelerations with both dampers soft: the motion the
                    // damper is switched against, without the algebraic loop of its own force.
                    let f_sr = spring_r + c(law.c_min()) * r_sr;
                    let f_sf = spring_f + c(law.c_min()) * r_sf;
                    let a_b = (-f_sr - f_sf + seat_force) * c(self.inv_m_body) - c(self.g);
                    let a_theta = (-seat_force * arms.seat + f_sf * arms.front - f_sr * arms.rear)
                        * cos_theta
                        * arms.inv_inertia;
                    let at = |arm: T| {
                        self.point_acceleration_at(
                            arm,
                            (sin_theta, cos_theta),
                            pitch_rate,
                            a_b,
                            a_theta,
                        )
                    };
                    [at(-arms.rear), at(arms.front)]
                } else {
                    [c(0.0); 2]
                };
                let body = corner_velocities(arms, x, cos_theta);
                let wheel = [
                    x[VELOCITY + dof::REAR_UNSPRUNG],
                    x[VELOCITY + dof::FRONT_UNSPRUNG],
                ];
                // Written out rather than by `array::map`, which may be left out of line (and
                // so out of the group kernel's AVX2).
                let damper_at = |k: usize| {
                    law.damper(&Corner {
                        rate: rates[k],
                        body: body[k],
                        wheel: wheel[k],
                        acceleration: acceleration[k],
                    })
                };
                let ((rear, rear_coefficient), (front, front_coefficient)) =
                    (damper_at(0), damper_at(1));
                let (damper, coefficient) = ([rear, front], [rear_coefficient, front_coefficient]);
                SuspensionForces {
                    total: [spring_r + damper[0], spring_f + damper[1]],
                    damper,
                    coefficient,
                    actuator: [c(0.0); 2],
                    rate: rates,
                }
            }
            Controller::ActiveSkyhook { c_sky, force_max_n } => {
                let [rear, front] = corner_velocities(arms, x, cos_theta);
                let force = |v: T| (-(c(*c_sky) * v)).clip(-force_max_n, *force_max_n);
                let actuator = [force(rear), force(front)];
                with_actuators(
                    self.springs(arms, d),
                    self.passive_dampers(rates),
                    actuator,
                    rates,
                )
            }
            Controller::Lqr(feedback) => with_actuators(
                self.springs(arms, d),
                self.passive_dampers(rates),
                feedback.commands(x),
                rates,
            ),
        }
    }

    /// The suspension springs' forces, end stops included (rear, front).
    #[inline(always)]
    fn springs<T: Real>(&self, arms: &Arms<T>, d: &Deflections<T>) -> (T, T) {
        self.with_stops(
            arms,
            d,
            self.rear_suspension.spring.force(d.rear_suspension),
            self.front_suspension.spring.force(d.front_suspension),
        )
    }

    /// `f_sr`, `f_sf` with the end stops' forces added, where the car has stops.
    #[inline(always)]
    fn with_stops<T: Real>(&self, arms: &Arms<T>, d: &Deflections<T>, f_sr: T, f_sf: T) -> (T, T) {
        if self.has_end_stops() {
            let [rear, front] = self.end_stops();
            (
                f_sr + rear.force_of(d.rear_suspension - arms.rear_rest),
                f_sf + front.force_of(d.front_suspension - arms.front_rest),
            )
        } else {
            (f_sr, f_sf)
        }
    }

    /// The vehicle's own dampers' forces at the extension rates `rates` (rear, front).
    #[inline(always)]
    fn passive_dampers<T: Real>(&self, [r_sr, r_sf]: [T; 2]) -> [T; 2] {
        [
            self.rear_suspension.damper.force(r_sr),
            self.front_suspension.damper.force(r_sf),
        ]
    }

    /// The case's control law.
    pub fn controller(&self) -> &Controller {
        &self.controller
    }

    /// This model under `controller` (the model is otherwise unchanged: the controller adds no
    /// force at the static equilibrium, so the equilibrium is the passive car's).
    pub fn with_controller(mut self, controller: Controller) -> Self {
        self.controller = controller;
        self
    }
}

/// The body corners' absolute velocities `v_corner` (rear, front), formed as the rates are
/// (spec §3) so that `δ̇_S = v_corner − v_wheel` exactly.
#[inline(always)]
fn corner_velocities<T: Real>(arms: &Arms<T>, x: &[T; 14], cos_theta: T) -> [T; 2] {
    let v_b = x[VELOCITY + dof::BODY];
    let pitch_velocity = x[VELOCITY + dof::PITCH] * cos_theta;
    [
        v_b + arms.rear * pitch_velocity,
        v_b - arms.front * pitch_velocity,
    ]
}

/// The passive suspension (springs with stops, `dampers`) with an actuator in parallel: `f_S − F`.
#[inline(always)]
fn with_actuators<T: Real>(
    (spring_r, spring_f): (T, T),
    damper: [T; 2],
    actuator: [T; 2],
    rate: [T; 2],
) -> SuspensionForces<T> {
    SuspensionForces {
        total: [
            spring_r + damper[0] - actuator[0],
            spring_f + damper[1] - actuator[1],
        ],
        damper,
        coefficient: [T::splat(f64::NAN); 2],
        actuator,
        rate,
    }
}
