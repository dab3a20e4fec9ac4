//! The controlled suspension inside the equations of motion: each law's damper coefficient or
//! actuator force from the state, in any [`Real`] so that controlled cases ride in lanes.
//!
//! Sign conventions (spec §3): a suspension's deflection `δ_S = y_B ± arm · sin θ − y_U` grows as
//! it extends, its rate `δ̇_S` is the extension rate and its force `f_S` is counted positive in
//! tension (it pulls the body corner down and the wheel up). A damper's force `c · δ̇_S` is in
//! tension while the suspension extends, so its power `c · δ̇_S²` is never negative. An
//! actuator's force `F` pushes the corner and the wheel apart ([`crate::model::CornerForces`]):
//! it enters the equations as `f_S − F`. `v_corner` is the body corner's absolute vertical
//! velocity `ẏ_B ± arm · θ̇ cos θ`, `v_wheel` the unsprung mass's `ẏ_U`, upward positive.

use nalgebra::SMatrix;

use crate::control::settings::{Control, Law, Switching, SATURATES, SWITCHES};
use crate::lanes::{Lanes, Real};
use crate::model::dof::{self, VELOCITY};
use crate::model::{Arms, Deflections, HalfCar};
use crate::Error;

/// A semi-active law with its gains, resolved for the hot loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SemiActive {
    law: Law,
    switching: Switching,
    c_min: f64,
    c_max: f64,
    c_sky: f64,
    c_ground: f64,
    alpha: f64,
    /// SH-ADD's `α`, rad/s.
    crossover_rad_s: f64,
}

/// Full-state feedback `u = −K (x − x₀)` of the LQR.
#[derive(Clone, Debug, PartialEq)]
pub struct StateFeedback {
    /// `K`: the rear and front actuators' gains on the 14 states (history order), N per unit.
    pub gain: [[f64; 14]; 2],
    /// `x₀`: the static equilibrium the model was linearised at.
    pub rest: [f64; 14],
    /// The force limit, N (infinite: none).
    pub force_max_n: f64,
}

/// The control law of one case as the equations of motion apply it.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Controller {
    /// The vehicle's own dampers (spec §3).
    #[default]
    Passive,
    /// Each suspension damper replaced by a controlled one.
    SemiActive(SemiActive),
    /// `F = −c_sky · v_corner` in parallel with each passive suspension, limited to `force_max_n`.
    ActiveSkyhook {
        /// N·s/m.
        c_sky: f64,
        /// N (infinite: none).
        force_max_n: f64,
    },
    /// The LQR's actuators in parallel with each passive suspension.
    Lqr(StateFeedback),
}

impl Controller {
    /// The controller of every law but the LQR, whose gain comes from its design
    /// ([`crate::control::lqr::LqrDesign`]); `None` for the LQR.
    pub fn direct(control: &Control) -> Option<Self> {
        let limit = control.force_max_n.unwrap_or(f64::INFINITY);
        Some(match control.law {
            Law::Passive => Controller::Passive,
            Law::ActiveSkyhook => Controller::ActiveSkyhook {
                c_sky: control.c_sky,
                force_max_n: limit,
            },
            Law::Lqr => return None,
            law => Controller::SemiActive(SemiActive {
                law,
                switching: control.switching,
                c_min: control.c_min,
                c_max: control.c_max,
                c_sky: control.c_sky,
                c_ground: control.c_ground,
                alpha: control.alpha,
                crossover_rad_s: 2.0 * std::f64::consts::PI * control.crossover_hz,
            }),
        })
    }

    /// Whether the closed loop is linear where the model is (the frequency domain's condition);
    /// `Err` says why not.
    pub fn linearity(&self) -> Result<(), &'static str> {
        match self {
            Controller::SemiActive(_) => Err(SWITCHES),
            _ if self.force_limit().is_finite() => Err(SATURATES),
            _ => Ok(()),
        }
    }

    /// Whether the law drives actuators.
    pub fn is_active(&self) -> bool {
        matches!(self, Controller::ActiveSkyhook { .. } | Controller::Lqr(_))
    }

    /// The law's name, as configuration files give it.
    pub fn law(&self) -> &'static str {
        match self {
            Controller::Passive => Law::Passive.as_str(),
            Controller::SemiActive(semi) => semi.law.as_str(),
            Controller::ActiveSkyhook { .. } => Law::ActiveSkyhook.as_str(),
            Controller::Lqr(_) => Law::Lqr.as_str(),
        }
    }

    /// The actuators' gain `K` of a linear law as the linearised model takes it, `u = −K x`
    /// about the equilibrium whose pitch has cosine `cos_theta` (`None` for the passive car);
    /// [`Error::NotLinear`] for a law that switches or saturates.
    pub fn linear_gain(
        &self,
        car: &HalfCar,
        cos_theta: f64,
    ) -> Result<Option<SMatrix<f64, 2, 14>>, Error> {
        if let Err(why) = self.linearity() {
            return Err(Error::NotLinear {
                law: self.law(),
                why,
            });
        }
        let arms = car.arms();
        Ok(match self {
            Controller::Passive | Controller::SemiActive(_) => None,
            // F = −c_sky (ẏ_B ± arm θ̇ cos θ₀): the tangent of `v_corner` at rest.
            Controller::ActiveSkyhook { c_sky, .. } => {
                let mut k = SMatrix::<f64, 2, 14>::zeros();
                for (axle, pitch_arm) in [(0, arms.rear), (1, -arms.front)] {
                    k[(axle, VELOCITY + dof::BODY)] = *c_sky;
                    k[(axle, VELOCITY + dof::PITCH)] = c_sky * pitch_arm * cos_theta;
                }
                Some(k)
            }
            Controller::Lqr(feedback) => Some(SMatrix::from_fn(|axle, s| feedback.gain[axle][s])),
        })
    }

    fn force_limit(&self) -> f64 {
        match self {
            Controller::ActiveSkyhook { force_max_n, .. } => *force_max_n,
            Controller::Lqr(feedback) => feedback.force_max_n,
            _ => f64::INFINITY,
        }
    }
}

/// What a controlled law reads of one suspension corner.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Corner<T> {
    /// The suspension's extension rate `δ̇_S`, m/s.
    pub rate: T,
    /// The body corner's absolute velocity `v_corner`, m/s.
    pub body: T,
    /// The unsprung mass's velocity `v_wheel`, m/s.
    pub wheel: T,
    /// The body corner's acceleration with both controlled dampers at `c_min` (ADD, SH-ADD), m/s².
    pub acceleration: T,
}

impl SemiActive {
    /// Whether the law reads the body corners' accelerations.
    #[inline(always)]
    fn needs_acceleration(&self) -> bool {
        matches!(self.law, Law::Add | Law::ShAdd)
    }

    /// The damper coefficient the law sets at `corner`, within `c_min … c_max`, N·s/m.
    #[inline(always)]
    pub(crate) fn coefficient<T: Real>(&self, corner: &Corner<T>) -> T {
        let c = T::splat;
        let (low, high) = (self.c_min, self.c_max);
        let two_state = |on: T| on.select_positive(c(high), c(low));
        // Each law's force is one the damper can give only where it has the sign of `c · δ̇_S`:
        // where that force times the rate is positive.
        let sky_on = corner.body * corner.rate;
        let ground_on = -corner.wheel * corner.rate;
        // The coefficient giving `force`, clipped; `c_min` where the force cannot be given.
        let following = |force: T| {
            (force * corner.rate).select_positive((force / corner.rate).clip(low, high), c(low))
        };
        match (self.law, self.switching) {
            // Skyhook: F = c_sky · v_corner (Karnopp et al. 1974).
            (Law::Skyhook, Switching::OnOff) => two_state(sky_on),
            (Law::Skyhook, Switching::Continuous) => following(c(self.c_sky) * corner.body),
            // Groundhook: the wheel's force −c_ground · v_wheel, the damper's +f_S (Valášek 1997).
            (Law::Groundhook, Switching::OnOff) => two_state(ground_on),
            (Law::Groundhook, Switching::Continuous) => {
                following(-(c(self.c_ground) * corner.wheel))
            }
            // Hybrid: α σ_sky + (1 − α) σ_ground, each σ the part its damper can give (Ahmadian).
            (Law::Hybrid, Switching::OnOff) => {
                c(self.alpha) * two_state(sky_on) + c(1.0 - self.alpha) * two_state(ground_on)
            }
            (Law::Hybrid, Switching::Continuous) => {
                let sky = sky_on.select_positive(c(self.c_sky) * corner.body, c(0.0));
                let ground = ground_on.select_positive(-(c(self.c_ground) * corner.wheel), c(0.0));
                following(c(self.alpha) * sky + c(1.0 - self.alpha) * ground)
            }
            // ADD: c_max while z̈ · ż_def > 0 (Savaresi et al. 2005, eq. 16).
            (Law::Add, _) => two_state(corner.acceleration * corner.rate),
            // SH-ADD: ADD where z̈² − α² ż² > 0, skyhook's two states elsewhere (Savaresi and
            // Spelta 2007, eq. 12).
            (Law::ShAdd, _) => {
                let alpha = c(self.crossover_rad_s);
                let add = two_state(corner.acceleration * corner.rate);
                let fast = corner.acceleration * corner.acceleration
                    - alpha * alpha * corner.body * corner.body;
                fast.select_positive(add, two_state(sky_on))
            }
            // Not semi-active: never built ([`Controller::direct`]).
            (Law::Passive | Law::ActiveSkyhook | Law::Lqr, _) => c(low),
        }
    }
}

/// One instant of both suspensions (rear, front) as the control sees them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SuspensionForces<T = f64> {
    /// The whole suspension force in tension: spring, stops and damper, less the actuator, N.
    pub total: [T; 2],
    /// The damper's force in tension (the passive damper's, or the controlled one's), N.
    pub damper: [T; 2],
    /// A semi-active damper's coefficient, N·s/m (NaN for the other laws).
    pub coefficient: [T; 2],
    /// The actuator's force pushing corner and wheel apart, N (zero without one).
    pub actuator: [T; 2],
    /// The suspension's extension rate, m/s.
    pub rate: [T; 2],
}

impl<const L: usize> SuspensionForces<Lanes<L>> {
    /// The forces of lane `l`.
    #[inline(always)]
    pub fn lane(&self, l: usize) -> SuspensionForces {
        let pick = |v: [Lanes<L>; 2]| [v[0].0[l], v[1].0[l]];
        SuspensionForces {
            total: pick(self.total),
            damper: pick(self.damper),
            coefficient: pick(self.coefficient),
            actuator: pick(self.actuator),
            rate: pick(self.rate),
        }
    }
}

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
        let stops = |f_sr: T, f_sf: T| {
            if self.has_end_stops() {
                let [rear, front] = self.end_stops();
                (
                    f_sr + rear.force_of(d.rear_suspension - arms.rear_rest),
                    f_sf + front.force_of(d.front_suspension - arms.front_rest),
                )
            } else {
                (f_sr, f_sf)
            }
        };
        let passive_dampers = || {
            [
                self.rear_suspension.damper.force(r_sr),
                self.front_suspension.damper.force(r_sf),
            ]
        };
        let v_b = x[VELOCITY + dof::BODY];
        let pitch_rate = x[VELOCITY + dof::PITCH];
        // As the rates are formed (spec §3), so that δ̇_S = v_corner − v_wheel exactly.
        let corner_velocity = || {
            let pitch_velocity = pitch_rate * cos_theta;
            [
                v_b + arms.rear * pitch_velocity,
                v_b - arms.front * pitch_velocity,
            ]
        };
        let springs = || {
            stops(
                self.rear_suspension.spring.force(d.rear_suspension),
                self.front_suspension.spring.force(d.front_suspension),
            )
        };
        match &self.controller {
            Controller::Passive => {
                let (f_sr, f_sf) = stops(
                    self.rear_suspension.force(d.rear_suspension, r_sr),
                    self.front_suspension.force(d.front_suspension, r_sf),
                );
                SuspensionForces {
                    total: [f_sr, f_sf],
                    damper: passive_dampers(),
                    coefficient: [c(f64::NAN); 2],
                    actuator: [c(0.0); 2],
                    rate: rates,
                }
            }
            Controller::SemiActive(law) => {
                let (spring_r, spring_f) = springs();
                let acceleration = if law.needs_acceleration() {
                    // The body corners' accelerations with both dampers soft: the motion the
                    // damper is switched against, without the algebraic loop of its own force.
                    let f_sr = spring_r + c(law.c_min) * r_sr;
                    let f_sf = spring_f + c(law.c_min) * r_sf;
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
                let body = corner_velocity();
                let wheel = [
                    x[VELOCITY + dof::REAR_UNSPRUNG],
                    x[VELOCITY + dof::FRONT_UNSPRUNG],
                ];
                let coefficient = [0, 1].map(|k| {
                    law.coefficient(&Corner {
                        rate: rates[k],
                        body: body[k],
                        wheel: wheel[k],
                        acceleration: acceleration[k],
                    })
                });
                let damper = [coefficient[0] * r_sr, coefficient[1] * r_sf];
                SuspensionForces {
                    total: [spring_r + damper[0], spring_f + damper[1]],
                    damper,
                    coefficient,
                    actuator: [c(0.0); 2],
                    rate: rates,
                }
            }
            Controller::ActiveSkyhook { c_sky, force_max_n } => {
                let actuator =
                    corner_velocity().map(|v| (-(c(*c_sky) * v)).clip(-force_max_n, *force_max_n));
                with_actuators(springs(), passive_dampers(), actuator, rates)
            }
            Controller::Lqr(feedback) => {
                let actuator = [0, 1].map(|axle| {
                    let mut u = c(0.0);
                    for (s, (&k, &rest)) in
                        feedback.gain[axle].iter().zip(&feedback.rest).enumerate()
                    {
                        u = u - c(k) * (x[s] - c(rest));
                    }
                    u.clip(-feedback.force_max_n, feedback.force_max_n)
                });
                with_actuators(springs(), passive_dampers(), actuator, rates)
            }
        }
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
