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
use crate::lanes::{Lanes, Real, MAX_LANES};
use crate::model::dof::{self, VELOCITY};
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
    /// `x₀`'s coordinates: the static equilibrium the model was linearised at (its velocities
    /// are zero).
    pub rest: [f64; 7],
    /// The force limit, N (infinite: none).
    pub force_max_n: f64,
    /// The gains and rests of every lane, at indices fixed when compiled.
    packed: Packed,
}

/// [`StateFeedback`]'s numbers laid side by side, each as [`MAX_LANES`] numbers (one per case,
/// the first case's repeated in lanes no case fills), so that lanes of cases whose battery
/// positions (and so designs) differ each read their own.
#[derive(Clone, Debug, PartialEq)]
struct Packed {
    /// `K[axle][s]`.
    gain: [[[f64; MAX_LANES]; 14]; 2],
    /// `x₀[s]` of the seven coordinates.
    rest: [[f64; MAX_LANES]; 7],
}

impl StateFeedback {
    /// The feedback of one case about the equilibrium coordinates `rest`.
    pub fn new(gain: [[f64; 14]; 2], rest: [f64; 7], force_max_n: f64) -> Self {
        Self::side_by_side(&[(gain, rest)], force_max_n)
    }

    /// The feedback of one to [`MAX_LANES`] cases, one per lane, that share `force_max_n`; its
    /// own gain and rest are the first case's.
    fn side_by_side(cases: &[([[f64; 14]; 2], [f64; 7])], force_max_n: f64) -> Self {
        debug_assert!((1..=MAX_LANES).contains(&cases.len()));
        let case = |l: usize| &cases[l.min(cases.len() - 1)];
        let packed = Packed {
            gain: std::array::from_fn(|axle| {
                std::array::from_fn(|s| std::array::from_fn(|l| case(l).0[axle][s]))
            }),
            rest: std::array::from_fn(|s| std::array::from_fn(|l| case(l).1[s])),
        };
        Self {
            gain: cases[0].0,
            rest: cases[0].1,
            force_max_n,
            packed,
        }
    }

    /// The feedback of `L` cases ridden side by side, one per lane: `None` unless every one is
    /// an LQR's with the same force limit.
    pub(crate) fn lanes_of(controllers: &[&Controller]) -> Option<Self> {
        if controllers.len() > MAX_LANES {
            return None;
        }
        let mut cases = Vec::with_capacity(controllers.len());
        let mut limit = None;
        for controller in controllers {
            let Controller::Lqr(feedback) = controller else {
                return None;
            };
            if limit.is_some_and(|l: f64| l.to_bits() != feedback.force_max_n.to_bits()) {
                return None;
            }
            limit = Some(feedback.force_max_n);
            cases.push((feedback.gain, feedback.rest));
        }
        Some(Self::side_by_side(&cases, limit?))
    }

    /// The rear and front actuators' commands `u = −K (x − x₀)`, each lane with its own case's
    /// gain, limited to the force limit.
    ///
    /// Written without closures and loops over runtime indices: each of the 28 products must be
    /// compiled into the group kernel's AVX2 (a closure called 28 times was left out of line).
    #[inline(always)]
    pub(crate) fn commands<T: Real>(&self, x: &[T; 14]) -> [T; 2] {
        // The velocities are their own deviations: the equilibrium's are zero.
        let mut deviation = *x;
        for (d, rest) in deviation.iter_mut().zip(&self.packed.rest) {
            *d = *d - T::from_lanes(rest);
        }
        let [rear, front] = &self.packed.gain;
        [
            command(rear, &deviation, self.force_max_n),
            command(front, &deviation, self.force_max_n),
        ]
    }
}

/// One actuator's command `−Σ K_s (x_s − x₀_s)` from its gains laid side by side, limited to
/// `±limit` (infinite: none). The fourteen products are summed pairwise, in a fixed order that
/// one case alone follows too: four additions deep rather than a chain of fourteen.
#[inline(always)]
fn command<T: Real>(gain: &[[f64; MAX_LANES]; 14], deviation: &[T; 14], limit: f64) -> T {
    let mut t = [T::splat(0.0); 14];
    for ((t, gain), d) in t.iter_mut().zip(gain).zip(deviation) {
        *t = T::from_lanes(gain) * *d;
    }
    let first = ((t[0] + t[1]) + (t[2] + t[3])) + ((t[4] + t[5]) + (t[6] + t[7]));
    let second = ((t[8] + t[9]) + (t[10] + t[11])) + (t[12] + t[13]);
    let u = -(first + second);
    if limit.is_finite() {
        u.clip(-limit, limit)
    } else {
        u
    }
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
    Lqr(Box<StateFeedback>),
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
    /// about the equilibrium whose pitch has cosine `cos_theta`, the body's lever arms to the
    /// rear and front axles being `l_CG` and `l − l_CG` (`None` for the passive car);
    /// [`Error::NotLinear`] for a law that switches or saturates.
    pub fn linear_gain(
        &self,
        (rear_arm, front_arm): (f64, f64),
        cos_theta: f64,
    ) -> Result<Option<SMatrix<f64, 2, 14>>, Error> {
        if let Err(why) = self.linearity() {
            return Err(Error::NotLinear {
                law: self.law(),
                why,
            });
        }
        Ok(match self {
            Controller::Passive | Controller::SemiActive(_) => None,
            // F = −c_sky (ẏ_B ± arm θ̇ cos θ₀): the tangent of `v_corner` at rest.
            Controller::ActiveSkyhook { c_sky, .. } => {
                let mut k = SMatrix::<f64, 2, 14>::zeros();
                for (axle, pitch_arm) in [(0, rear_arm), (1, -front_arm)] {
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
    pub(crate) fn needs_acceleration(&self) -> bool {
        matches!(self.law, Law::Add | Law::ShAdd)
    }

    /// The softest coefficient, N·s/m.
    #[inline(always)]
    pub(crate) fn c_min(&self) -> f64 {
        self.c_min
    }

    /// The damper's force in tension, N, and the coefficient the law sets at `corner`, within
    /// `c_min … c_max`, N·s/m: the force is the coefficient times the rate `δ̇_S`.
    #[inline(always)]
    pub(crate) fn damper<T: Real>(&self, corner: &Corner<T>) -> (T, T) {
        let c = T::splat;
        let (low, high) = (self.c_min, self.c_max);
        let rate = corner.rate;
        let two_state = |on: T| on.select_positive(c(high), c(low));
        let coefficient = |coefficient: T| (coefficient * rate, coefficient);
        // Each law's force is one the damper can give only where it has the sign of `c · δ̇_S`:
        // where that force times the rate is positive.
        let sky_on = corner.body * rate;
        let ground_on = -corner.wheel * rate;
        // The force clipped to what `c_min … c_max` give at this rate (compared as forces, so the
        // equations need no division), `c_min`'s where the force cannot be given at all.
        let following = |force: T| {
            let (soft, hard) = (c(low) * rate, c(high) * rate);
            let extending = rate.select_positive(soft, hard);
            let given = force.clamp_between(extending, rate.select_positive(hard, soft));
            let can = force * rate;
            (
                can.select_positive(given, soft),
                can.select_positive((force / rate).clip(low, high), c(low)),
            )
        };
        match (self.law, self.switching) {
            // Skyhook: F = c_sky · v_corner (Karnopp et al. 1974).
            (Law::Skyhook, Switching::OnOff) => coefficient(two_state(sky_on)),
            (Law::Skyhook, Switching::Continuous) => following(c(self.c_sky) * corner.body),
            // Groundhook: the wheel's force −c_ground · v_wheel, the damper's +f_S (Valášek 1997).
            (Law::Groundhook, Switching::OnOff) => coefficient(two_state(ground_on)),
            (Law::Groundhook, Switching::Continuous) => {
                following(-(c(self.c_ground) * corner.wheel))
            }
            // Hybrid: α σ_sky + (1 − α) σ_ground, each σ the part its damper can give (Ahmadian).
            (Law::Hybrid, Switching::OnOff) => coefficient(
                c(self.alpha) * two_state(sky_on) + c(1.0 - self.alpha) * two_state(ground_on),
            ),
            (Law::Hybrid, Switching::Continuous) => {
                let sky = sky_on.select_positive(c(self.c_sky) * corner.body, c(0.0));
                let ground = ground_on.select_positive(-(c(self.c_ground) * corner.wheel), c(0.0));
                following(c(self.alpha) * sky + c(1.0 - self.alpha) * ground)
            }
            // ADD: c_max while z̈ · ż_def > 0 (Savaresi et al. 2005, eq. 16).
            (Law::Add, _) => coefficient(two_state(corner.acceleration * rate)),
            // SH-ADD: ADD where z̈² − α² ż² > 0, skyhook's two states elsewhere (Savaresi and
            // Spelta 2007, eq. 12).
            (Law::ShAdd, _) => {
                let alpha = c(self.crossover_rad_s);
                let add = two_state(corner.acceleration * rate);
                let fast = corner.acceleration * corner.acceleration
                    - alpha * alpha * corner.body * corner.body;
                coefficient(fast.select_positive(add, two_state(sky_on)))
            }
            // Not semi-active: never built ([`Controller::direct`]).
            (Law::Passive | Law::ActiveSkyhook | Law::Lqr, _) => coefficient(c(low)),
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A made-up design of case `l`: every lane's gains and rest differ.
    fn design(l: usize, force_max_n: f64) -> StateFeedback {
        let scale = (l + 1) as f64;
        StateFeedback::new(
            [1.0, -0.7].map(|axle| std::array::from_fn(|s| axle * scale * (s as f64 - 6.5) * 1e3)),
            std::array::from_fn(|s| 0.01 * (s as f64 + 1.0) * scale),
            force_max_n,
        )
    }

    /// The packed, pairwise sum is the matrix product `−K (x − x₀)` (with `x₀`'s velocities
    /// zero), and an infinite limit leaves it as it is.
    #[test]
    fn the_command_is_minus_k_times_the_deviation() {
        let feedback = design(2, f64::INFINITY);
        let x: [f64; 14] = std::array::from_fn(|s| 0.03 * (s as f64 - 4.2).sin());
        let k = SMatrix::<f64, 2, 14>::from_fn(|axle, s| feedback.gain[axle][s]);
        let deviation = nalgebra::SVector::<f64, 14>::from_fn(|s, _| {
            x[s] - feedback.rest.get(s).copied().unwrap_or(0.0)
        });
        let expected = -(k * deviation);
        let commands = feedback.commands(&x);
        for axle in 0..2 {
            let scale: f64 = (0..14).map(|s| (k[(axle, s)] * deviation[s]).abs()).sum();
            assert!(
                (commands[axle] - expected[axle]).abs() <= 1e-15 * scale,
                "axle {axle}: {} vs {}",
                commands[axle],
                expected[axle]
            );
        }
        assert!(
            commands[0].abs() > 100.0,
            "{commands:?} is large enough to clip"
        );
        let limited = design(2, 100.0).commands(&x);
        assert_eq!(limited[0].abs(), 100.0);
    }

    #[test]
    fn each_lane_commands_what_its_case_alone_commands() {
        let alone: Vec<StateFeedback> = (0..4).map(|l| design(l, 60.0)).collect();
        let controllers: Vec<Controller> = alone
            .iter()
            .map(|f| Controller::Lqr(Box::new(f.clone())))
            .collect();
        let side_by_side =
            StateFeedback::lanes_of(&controllers.iter().collect::<Vec<_>>()).expect("four LQRs");
        let x = |l: usize| -> [f64; 14] {
            std::array::from_fn(|s| {
                alone[l].rest.get(s).copied().unwrap_or(0.0)
                    + 1e-4 * (s as f64 + 1.0) * (l as f64 - 1.5)
            })
        };
        let lanes: [Lanes<4>; 14] =
            std::array::from_fn(|s| Lanes(std::array::from_fn(|l| x(l)[s])));
        let mut clipped = 0;
        for (l, feedback) in alone.iter().enumerate() {
            for axle in 0..2 {
                let own = feedback.commands::<f64>(&x(l))[axle];
                assert_eq!(
                    side_by_side.commands(&lanes)[axle].0[l].to_bits(),
                    own.to_bits()
                );
                clipped += usize::from(own.abs() == 60.0);
            }
        }
        assert!(
            clipped > 0 && clipped < 8,
            "{clipped} of 8 commands at the limit"
        );
        // Lanes share one force limit, and only LQRs ride side by side.
        let other_limit = Controller::Lqr(Box::new(design(1, 900.0)));
        assert!(StateFeedback::lanes_of(&[&controllers[0], &other_limit]).is_none());
        assert!(StateFeedback::lanes_of(&[&controllers[0], &Controller::Passive]).is_none());
    }
}
