//! Static equilibrium (spec §5): Newton's method on the analytic Jacobian of the static forces.

use nalgebra::{SMatrix, SVector};

use crate::model::{dof, Coordinates, HalfCar, State};
use crate::road::RoadInput;
use crate::Error;

/// The seven pairs' deflection gradients `∂δ/∂q` at pitch `θ`: rows are the pairs in the order
/// rear suspension, front suspension, rear isolator, front isolator, rear tyre, front tyre, seat
/// (spec §3); columns the coordinates of spec §1.
pub(crate) fn deflection_gradient(car: &HalfCar, cos_theta: f64) -> SMatrix<f64, 7, 7> {
    use dof::*;
    let mut d = SMatrix::<f64, 7, 7>::zeros();
    d[(0, BODY)] = 1.0;
    d[(0, REAR_UNSPRUNG)] = -1.0;
    d[(0, PITCH)] = car.arm_rear * cos_theta;
    d[(1, BODY)] = 1.0;
    d[(1, FRONT_UNSPRUNG)] = -1.0;
    d[(1, PITCH)] = -car.arm_front * cos_theta;
    d[(2, REAR_MOTOR)] = 1.0;
    d[(2, REAR_UNSPRUNG)] = -1.0;
    d[(3, FRONT_MOTOR)] = 1.0;
    d[(3, FRONT_UNSPRUNG)] = -1.0;
    d[(4, REAR_UNSPRUNG)] = 1.0;
    d[(5, FRONT_UNSPRUNG)] = 1.0;
    d[(6, SEAT)] = 1.0;
    d[(6, BODY)] = -1.0;
    d[(6, PITCH)] = car.arm_seat * cos_theta;
    d
}

/// The static residual `r(q) = −(∂δ/∂q)ᵀ f(δ(q)) − m g` (spec §4 with velocities, road and unbalance
/// zero) and its Jacobian `∂r/∂q`.
pub(crate) fn residual_and_jacobian(
    car: &HalfCar,
    q: &Coordinates,
) -> (Coordinates, SMatrix<f64, 7, 7>) {
    let (sin_theta, cos_theta) = car.pitch_sin_cos(q[dof::PITCH]);
    let d = car.deflections(q.as_slice(), sin_theta, &RoadInput::default());
    let pairs = [
        (&car.rear_suspension.spring, d.rear_suspension),
        (&car.front_suspension.spring, d.front_suspension),
        (&car.rear_isolator.spring, d.rear_isolator),
        (&car.front_isolator.spring, d.front_isolator),
        (&car.rear_tire.spring, d.rear_tire),
        (&car.front_tire.spring, d.front_tire),
        (&car.seat.spring, d.seat),
    ];
    let force = SVector::<f64, 7>::from_fn(|i, _| pairs[i].0.force(pairs[i].1));
    let stiffness = SVector::<f64, 7>::from_fn(|i, _| pairs[i].0.stiffness(pairs[i].1));
    let grad = deflection_gradient(car, cos_theta);
    let weights = car.masses() * car.g;
    let mut residual = -grad.transpose() * force;
    for i in 0..dof::PITCH {
        residual[i] -= weights[i];
    }
    let mut jacobian = -grad.transpose() * SMatrix::<f64, 7, 7>::from_diagonal(&stiffness) * grad;
    // ∂²δ/∂θ² = −sin θ · (lever arm): the only coordinate the gradient itself depends on is θ.
    jacobian[(dof::PITCH, dof::PITCH)] +=
        sin_theta * (force[0] * car.arm_rear - force[1] * car.arm_front + force[6] * car.arm_seat);
    (residual, jacobian)
}

/// The static equilibrium of a case: coordinates, and how Newton's method got there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Equilibrium {
    /// The coordinates, in the order of spec §1 (m, and rad for pitch).
    pub coordinates: Coordinates,
    /// Newton iterations taken.
    pub iterations: usize,
    /// Largest remaining force residual, N.
    pub residual_n: f64,
}

impl Equilibrium {
    /// The equilibrium as a 14-state initial condition: these coordinates, zero velocities.
    pub fn state(&self) -> State {
        let mut x = State::zeros();
        x.fixed_rows_mut::<7>(0).copy_from(&self.coordinates);
        x
    }
}

const MAX_ITERATIONS: usize = 50;

/// Solves the seven static equations of spec §5 from all-zero coordinates.
///
/// Converges when the largest force residual falls below 10⁻¹² of the vehicle's weight (the rounding
/// level of the forces themselves); a singular Jacobian or 50 iterations without that is
/// [`Error::EquilibriumNotConverged`].
pub fn solve(car: &HalfCar) -> Result<Equilibrium, Error> {
    let weight: f64 = car.masses().rows(0, dof::PITCH).sum() * car.g;
    let tolerance = 1e-12 * weight.max(1.0);
    let mut q = Coordinates::zeros();
    let mut residual = f64::INFINITY;
    for iteration in 0..=MAX_ITERATIONS {
        let (r, jacobian) = residual_and_jacobian(car, &q);
        residual = r.amax();
        if residual <= tolerance {
            return Ok(Equilibrium {
                coordinates: q,
                iterations: iteration,
                residual_n: residual,
            });
        }
        if !residual.is_finite() || iteration == MAX_ITERATIONS {
            break;
        }
        let Some(step) = jacobian.lu().solve(&r) else {
            break;
        };
        q -= step;
    }
    Err(Error::EquilibriumNotConverged {
        iterations: MAX_ITERATIONS,
        residual,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ModelOptions;
    use crate::params::Vehicle;

    #[test]
    fn analytic_jacobian_matches_central_differences() {
        let car = HalfCar::new(
            &Vehicle::default().with_battery_at(2.9),
            &ModelOptions::default(),
            20.0,
        );
        let q = Coordinates::from([-0.03, -0.035, -0.02, -0.022, -0.15, -0.1, 0.04]);
        let (_, jacobian) = residual_and_jacobian(&car, &q);
        for j in 0..7 {
            let h = 1e-7;
            let mut qp = q;
            let mut qm = q;
            qp[j] += h;
            qm[j] -= h;
            let column = (residual_and_jacobian(&car, &qp).0 - residual_and_jacobian(&car, &qm).0)
                / (2.0 * h);
            for i in 0..7 {
                let scale = jacobian[(i, j)].abs().max(1.0);
                assert!(
                    (column[i] - jacobian[(i, j)]).abs() < 1e-5 * scale,
                    "({i},{j})"
                );
            }
        }
    }

    #[test]
    fn equilibrium_makes_every_acceleration_vanish() {
        let car = HalfCar::new(&Vehicle::default(), &ModelOptions::default(), 10.0);
        let eq = solve(&car).unwrap();
        assert!(eq.iterations < 10);
        let xdot = car.derivative(0.0, &eq.state(), &RoadInput::default());
        // Unbalance is sin(ω·0) = 0 at t = 0, so the whole derivative vanishes.
        assert!(xdot.amax() < 1e-12, "{xdot}");
    }
}
