//! Where the active laws' actuators act: each between its body corner and its unsprung mass.

use nalgebra::SMatrix;

use crate::model::dof::{self, VELOCITY};
use crate::model::HalfCar;

/// `∂ẋ/∂u` of the two actuators at the pitch whose cosine is `cos_theta`: each pushes its body
/// corner up and its unsprung mass down (it enters spec §4 as `f_S − F`).
pub fn actuator_input(car: &HalfCar, cos_theta: f64) -> SMatrix<f64, 14, 2> {
    let masses = car.masses();
    let arms = car.arms();
    let mut b = SMatrix::<f64, 14, 2>::zeros();
    for (axle, unsprung, pitch_arm) in [
        (0, dof::REAR_UNSPRUNG, arms.rear),
        (1, dof::FRONT_UNSPRUNG, -arms.front),
    ] {
        b[(VELOCITY + unsprung, axle)] = -1.0 / masses[unsprung];
        b[(VELOCITY + dof::BODY, axle)] = 1.0 / masses[dof::BODY];
        // The pitch equation takes `−f_SR l_CG + f_SF (l − l_CG)`, times cos θ.
        b[(VELOCITY + dof::PITCH, axle)] = pitch_arm * cos_theta / masses[dof::PITCH];
    }
    b
}
