//! Forces put between each body corner and its unsprung mass from outside the model — an
//! actuator in parallel with the suspension, a controller in the loop — and the tyre loads the
//! road carries.

use crate::model::{dof, HalfCar, State};
use crate::road::RoadInput;

/// Forces between the body corners and the unsprung masses, N. Positive pushes the two apart,
/// as a suspension that extends does: the body corner up, the wheel down.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CornerForces {
    /// Between the rear body corner and the rear unsprung mass, N.
    pub rear_n: f64,
    /// Between the front body corner and the front unsprung mass, N.
    pub front_n: f64,
}

impl HalfCar {
    /// The state derivative of spec §4 with `forces` acting in parallel with the suspensions.
    ///
    /// A force `F` pushing a corner and its wheel apart enters the equations of motion as a
    /// suspension force `f_S − F` would (spec §4, the suspension's force counted positive in
    /// tension): `ÿ_B += (F_R + F_F) / m_B`, `θ̈ += (F_R l_CG − F_F (l − l_CG)) cos θ / I_B`,
    /// `ÿ_UR −= F_R / m_UR`, `ÿ_UF −= F_F / m_UF`. Without forces it is [`HalfCar::derivative`].
    #[inline]
    pub fn derivative_with_corner_forces(
        &self,
        t: f64,
        x: &State,
        road: &RoadInput,
        forces: CornerForces,
    ) -> State {
        let mut dx = self.derivative(t, x, road);
        if forces == CornerForces::default() {
            return dx;
        }
        let (_, cos_theta) = self.pitch_sin_cos(x[dof::PITCH]);
        let CornerForces { rear_n, front_n } = forces;
        dx[dof::VELOCITY + dof::BODY] += (rear_n + front_n) * self.inv_m_body;
        dx[dof::VELOCITY + dof::PITCH] +=
            (rear_n * self.arm_rear - front_n * self.arm_front) * cos_theta * self.inv_i_body;
        dx[dof::VELOCITY + dof::REAR_UNSPRUNG] -= rear_n * self.inv_m_rear_unsprung;
        dx[dof::VELOCITY + dof::FRONT_UNSPRUNG] -= front_n * self.inv_m_front_unsprung;
        dx
    }

    /// The rear and front tyre loads at state `x` over `road`: the force the road carries,
    /// compression positive, N (a unilateral tyre's load is never below zero).
    pub fn tire_loads(&self, x: &State, road: &RoadInput) -> (f64, f64) {
        let (rear, front) = self.tire_forces(x, road);
        let (rear, front) = self.contact(rear, front);
        (-rear, -front)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::equilibrium;
    use crate::params::Vehicle;
    use crate::ModelOptions;

    /// A corner force acts as an equal and opposite pair: the momentum it adds to the body is the
    /// momentum it takes from the wheel, and its moment about the body's CG is its lever arm.
    #[test]
    fn a_corner_force_is_an_equal_and_opposite_pair_at_its_corner() {
        let car = HalfCar::new(&Vehicle::default(), &ModelOptions::default(), 60.0 / 3.6);
        let mut x = equilibrium::solve(&car).unwrap().state();
        x[dof::PITCH] = 0.02;
        let road = RoadInput::default();
        let base = car.derivative(0.1, &x, &road);
        let masses = car.masses();
        for (forces, rear, front) in [
            (
                CornerForces {
                    rear_n: 800.0,
                    front_n: 0.0,
                },
                800.0,
                0.0,
            ),
            (
                CornerForces {
                    rear_n: 0.0,
                    front_n: -1200.0,
                },
                0.0,
                -1200.0,
            ),
            (
                CornerForces {
                    rear_n: 300.0,
                    front_n: 500.0,
                },
                300.0,
                500.0,
            ),
        ] {
            let dx = car.derivative_with_corner_forces(0.1, &x, &road, forces);
            let change = |i: usize| (dx[dof::VELOCITY + i] - base[dof::VELOCITY + i]) * masses[i];
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
            assert!(close(change(dof::BODY), rear + front));
            assert!(close(change(dof::REAR_UNSPRUNG), -rear));
            assert!(close(change(dof::FRONT_UNSPRUNG), -front));
            let cos = x[dof::PITCH].cos();
            let moment = (rear * car.arm_rear - front * car.arm_front) * cos;
            assert!(
                close(change(dof::PITCH), moment),
                "{} vs {moment}",
                change(dof::PITCH)
            );
            for i in [dof::REAR_MOTOR, dof::FRONT_MOTOR, dof::SEAT] {
                assert_eq!(dx[dof::VELOCITY + i], base[dof::VELOCITY + i]);
            }
        }
        assert_eq!(
            car.derivative_with_corner_forces(0.1, &x, &road, CornerForces::default()),
            base
        );
    }

    /// The same force from a corner actuator and from a stiffer suspension spring: an actuator
    /// that pushes `−Δk δ` is a spring `Δk` stiffer.
    #[test]
    fn an_actuator_pushing_against_the_deflection_is_a_stiffer_spring() {
        let options = ModelOptions {
            nonlinear: false,
            ..ModelOptions::default()
        };
        let soft = Vehicle::default();
        let mut stiff = soft.clone();
        let extra = 9000.0;
        stiff.rear.suspension.spring.linear += extra;
        let car = HalfCar::new(&soft, &options, 50.0 / 3.6);
        let stiffer = HalfCar::new(&stiff, &options, 50.0 / 3.6);
        let mut x = equilibrium::solve(&car).unwrap().state();
        x[dof::BODY] += 0.01;
        x[dof::PITCH] += 0.005;
        let road = RoadInput {
            rear: 0.003,
            ..RoadInput::default()
        };
        let (rear_deflection, _) = car.suspension_deflections(&x);
        let pushed = car.derivative_with_corner_forces(
            0.0,
            &x,
            &road,
            CornerForces {
                rear_n: -extra * rear_deflection,
                front_n: 0.0,
            },
        );
        let reference = stiffer.derivative(0.0, &x, &road);
        for i in 0..14 {
            assert!(
                (pushed[i] - reference[i]).abs() <= 1e-10 * (1.0 + reference[i].abs()),
                "{i}: {} vs {}",
                pushed[i],
                reference[i]
            );
        }
    }

    #[test]
    fn tire_loads_are_the_weight_at_rest_and_never_tensile_on_a_unilateral_tyre() {
        let vehicle = Vehicle::default();
        let car = HalfCar::new(&vehicle, &ModelOptions::default(), 60.0 / 3.6);
        let x = equilibrium::solve(&car).unwrap().state();
        let (rear, front) = car.tire_loads(&x, &RoadInput::default());
        let weight = car.masses().rows(0, dof::PITCH).sum() * car.g;
        assert!(((rear + front) - weight).abs() <= 1e-9 * weight);
        let lifted = RoadInput {
            front: -1.0,
            rear: -1.0,
            ..RoadInput::default()
        };
        let unilateral = HalfCar::new(
            &vehicle,
            &ModelOptions {
                tire_contact: crate::TireContact::Unilateral,
                ..ModelOptions::default()
            },
            60.0 / 3.6,
        );
        assert_eq!(unilateral.tire_loads(&x, &lifted), (0.0, 0.0));
        assert!(car.tire_loads(&x, &lifted).0 < 0.0);
    }
}
