//! The half-car driven from outside between two instants: forces between its body corners and
//! unsprung masses, and the road under each tyre when it is not built in — what a co-simulation
//! master sets at a communication point and holds until the next (a zero-order hold).

use crate::model::{CornerForces, HalfCar, State};
use crate::ode::Problem;
use crate::ode::{OdeSystem, Stats, Stop};
use crate::road::{RecentRoad, RoadAt, RoadInput, RoadSignal};
use crate::stepping::integrate;
use crate::{Error, Solver};

/// Where a [`DrivenRide`] takes the road from.
#[derive(Debug)]
enum Source<'a> {
    /// The configured road's signal, evaluated at every stage.
    Built(RecentRoad<'a>),
    /// Heights and rates given from outside, held over the interval.
    Held(RoadInput),
}

/// The 14-state system of [`crate::simulate::Ride`] with corner forces held over an interval.
#[derive(Debug)]
pub struct DrivenRide<'a> {
    car: &'a HalfCar,
    road: Source<'a>,
    forces: CornerForces,
}

impl<'a> DrivenRide<'a> {
    /// `car` over its configured road `signal`, pushed by `forces`.
    pub fn over(car: &'a HalfCar, signal: &'a RoadSignal, forces: CornerForces) -> Self {
        Self {
            car,
            road: Source::Built(RecentRoad::new(signal)),
            forces,
        }
    }

    /// `car` over the road input `road` held constant, pushed by `forces`.
    pub fn held(car: &'a HalfCar, road: RoadInput, forces: CornerForces) -> Self {
        Self {
            car,
            road: Source::Held(road),
            forces,
        }
    }

    /// The road under both tyres at `t`.
    #[inline(always)]
    pub fn road_at(&self, t: f64) -> RoadInput {
        match &self.road {
            Source::Built(signal) => signal.at(t),
            Source::Held(input) => *input,
        }
    }

    /// Integrates from `x0` at `t0` to `t1` with the method and settings of `solver`, landing on
    /// `breakpoints` in between: RK4 on the grid `t0 + k h` (so that intervals of one step each
    /// retrace [`crate::simulate()`]'s grid), an adaptive pair from a fresh step-size estimate.
    /// Ends with [`Error::Stopped`] soon after `stop` is requested.
    pub fn advance(
        &self,
        solver: &Solver,
        t0: f64,
        x0: &State,
        t1: f64,
        breakpoints: &[f64],
        stop: Stop<'_>,
    ) -> Result<(State, Stats), Error> {
        let problem = Problem::new(*x0, t1).from(t0).with_breakpoints(breakpoints);
        integrate(solver, self, &problem, stop, |_, _, _| {})
    }
}

impl OdeSystem<14> for DrivenRide<'_> {
    #[inline(always)]
    fn rhs(&self, t: f64, y: &State) -> State {
        self.car
            .derivative_with_corner_forces(t, y, &self.road_at(t), self.forces)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::equilibrium;
    use crate::simulate::simulate_with_history;
    use crate::{Case, Road, SineSquaredRoad};

    fn short_humps() -> Case {
        let mut case = Case::default();
        case.speed_kmh = 30.0;
        case.road = Road::SineSquared(SineSquaredRoad {
            count: 2,
            obstacle_length_m: 10.0,
            length_m: 20.0,
            ..SineSquaredRoad::default()
        });
        case
    }

    /// One RK4 step per interval, without forces, is the ride of `simulate` at every grid point.
    #[test]
    fn intervals_of_one_step_retrace_the_simulated_ride() {
        let case = short_humps();
        let (_, history) = simulate_with_history(&case).unwrap();
        let car = case.model();
        let signal = case.road_signal();
        let breakpoints = signal.breakpoints();
        let ride = DrivenRide::over(&car, &signal, CornerForces::default());
        let mut x = equilibrium::solve(&car).unwrap().state();
        assert_eq!(x, history.states[0]);
        let h = case.solver.step_s;
        for k in 1..history.t.len() {
            let (t0, t1) = (history.t[k - 1], history.t[k]);
            assert!((t1 - t0 - h).abs() < 1e-9 * h || k + 1 == history.t.len());
            x = ride
                .advance(&case.solver, t0, &x, t1, &breakpoints, Stop::NEVER)
                .unwrap()
                .0;
            let reference = &history.states[k];
            for i in 0..14 {
                let scale = reference.abs().max();
                assert!(
                    (x[i] - reference[i]).abs() <= 1e-12 * scale,
                    "t = {t1}: state {i} {} vs {}",
                    x[i],
                    reference[i]
                );
            }
        }
    }

    /// A held road and held forces: the ride settles where the forces and the road put it.
    #[test]
    fn a_held_force_and_road_settle_at_their_static_balance() {
        let mut case = short_humps();
        case.model.motor_unbalance = false;
        let car = case.model();
        let rest = equilibrium::solve(&car).unwrap().state();
        let road = RoadInput {
            front: 0.01,
            rear: 0.01,
            ..RoadInput::default()
        };
        let push = CornerForces {
            rear_n: 500.0,
            front_n: 500.0,
        };
        let ride = DrivenRide::held(&car, road, push);
        let mut solver = case.solver.clone();
        solver.method = crate::Method::Dopri5;
        let (x, _) = ride
            .advance(&solver, 0.0, &rest, 30.0, &[], Stop::NEVER)
            .unwrap();
        let dx = ride.rhs(30.0, &x);
        // At rest again: no velocity, no acceleration.
        assert!(dx.iter().all(|v| v.abs() < 1e-6), "{dx:?}");
        // The tyres carry the same weight; the wheels are 1 cm higher, the body more than that
        // (the corners pushed apart).
        let (rear, front) = car.tire_loads(&x, &road);
        let (rear0, front0) = car.tire_loads(&rest, &RoadInput::default());
        assert!(((rear + front) - (rear0 + front0)).abs() < 1e-6 * (rear0 + front0));
        let body = crate::model::dof::BODY;
        assert!(x[body] - rest[body] > 0.01);
    }
}
