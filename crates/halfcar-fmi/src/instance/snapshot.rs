//! The outputs at one instant.

use halfcar_core::model::{dof, CornerForces, State};
use halfcar_core::road::RoadInput;

use super::Built;
use crate::variables::Quantity;

/// What the outputs read at one instant: the state, its derivative, the road and what follows
/// from them.
pub(super) struct Snapshot {
    x: State,
    dx: State,
    road: RoadInput,
    battery: f64,
    loads: [f64; 2],
    travel: [f64; 2],
}

impl Snapshot {
    pub(super) fn of(
        built: &Built,
        t: f64,
        x: &State,
        road: RoadInput,
        forces: CornerForces,
    ) -> Self {
        let car = &built.car;
        let dx = car.derivative_with_corner_forces(t, x, &road, forces);
        let (rear_load, front_load) = car.tire_loads(x, &road);
        let (rear, front) = car.suspension_deflections(x);
        let (rear0, front0) = built.rest_deflections;
        Snapshot {
            x: *x,
            battery: car.battery_acceleration(x, &dx),
            dx,
            road,
            loads: [rear_load, front_load],
            travel: [rear - rear0, front - front0],
        }
    }

    pub(super) fn value(&self, quantity: Quantity) -> f64 {
        match quantity {
            Quantity::State(i) => self.x[i],
            Quantity::Acceleration(i) => self.dx[dof::VELOCITY + i],
            Quantity::Road(i) => road_entry(&self.road, i),
            Quantity::BatteryAcceleration => self.battery,
            Quantity::TireLoad(axle) => self.loads[axle.min(1)],
            Quantity::SuspensionTravel(axle) => self.travel[axle.min(1)],
            Quantity::CornerForce(_) | Quantity::Parameter(_) => f64::NAN,
        }
    }
}

/// Entry `i` of the road in the order of `history.csv`: front height, rear height, front rate,
/// rear rate.
pub(super) fn road_entry(road: &RoadInput, i: usize) -> f64 {
    [road.front, road.rear, road.front_rate, road.rear_rate][i.min(3)]
}
