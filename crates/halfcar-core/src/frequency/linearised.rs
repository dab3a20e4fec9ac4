//! The half-car linearised at its static equilibrium, with the road as its input:
//! `ẋ = A x + B u`, `u = (z_R, z_F, ż_R, ż_F)` — the tangent model of spec §3–5 that the modes
//! come from, plus the four road inputs that enter through the tyres.

use nalgebra::{Complex, SMatrix, SVector};

use crate::control::actuator::actuator_input;
use crate::equilibrium::{self, deflection_gradient, Equilibrium};
use crate::frequency::hessenberg::Reduced;
use crate::model::{dof, HalfCar};
use crate::modes::{state_matrix, StateMatrix};
use crate::Error;

/// The input matrix `B = ∂ẋ/∂u` of the four road inputs.
pub type InputMatrix = SMatrix<f64, 14, 4>;

/// Index of each road input in `u`.
pub mod input {
    /// Rear road height `z_R`, m.
    pub const REAR_HEIGHT: usize = 0;
    /// Front road height `z_F`, m.
    pub const FRONT_HEIGHT: usize = 1;
    /// Rear road rate `ż_R`, m/s.
    pub const REAR_RATE: usize = 2;
    /// Front road rate `ż_F`, m/s.
    pub const FRONT_RATE: usize = 3;
}

/// Index of each pair's row in [`Linearised::deflection_gradient`] (spec §3 order).
pub mod pair {
    /// Rear suspension `δ_SR`.
    pub const REAR_SUSPENSION: usize = 0;
    /// Front suspension `δ_SF`.
    pub const FRONT_SUSPENSION: usize = 1;
    /// Rear tyre `δ_TR`.
    pub const REAR_TIRE: usize = 4;
    /// Front tyre `δ_TF`.
    pub const FRONT_TIRE: usize = 5;
}

/// The linearised model of one case.
#[derive(Clone, Debug)]
pub struct Linearised {
    /// The static equilibrium it is linearised at.
    pub equilibrium: Equilibrium,
    /// `A = ∂ẋ/∂x` at the equilibrium (zero velocities): cubic springs enter by their tangent
    /// stiffness `k + 3 k₃ δ₀²`, cubic dampers by `c` (their tangent at rest).
    pub a: StateMatrix,
    /// `B = ∂ẋ/∂u`.
    pub b: InputMatrix,
    /// `∂δ/∂q` of the seven pairs at the equilibrium's pitch.
    pub deflection_gradient: SMatrix<f64, 7, 7>,
    /// Rear and front tyres' tangent stiffness at their static deflection, N/m.
    pub tire_stiffness: [f64; 2],
    /// Rear and front tyres' damping at rest, N·s/m.
    pub tire_damping: [f64; 2],
    /// The battery's lever arm as its acceleration takes the pitch acceleration at the
    /// equilibrium, `(l_Bat − l_CG) cos θ₀` (the tangent of `ÿ_B − arm (θ̈ cos θ − θ̇² sin θ)` at
    /// rest), m.
    pub battery_arm: f64,
    /// `∂ẋ/∂F` of the rear and front motors' unbalance forces (spec §4: `1/m_M` on each motor).
    pub unbalance_input: SMatrix<f64, 14, 2>,
    /// `A` reduced once for fast responses at many frequencies.
    reduced: Reduced,
}

impl Linearised {
    /// `car` linearised at its static equilibrium.
    pub fn of(car: &HalfCar) -> Result<Self, Error> {
        let equilibrium = equilibrium::solve(car)?;
        let q = equilibrium.coordinates;
        let (sin_theta, cos_theta) = car.pitch_sin_cos(q[dof::PITCH]);
        // An active law closes the loop `u = −K x` through its actuators: `A − B_u K`.
        let arms = car.arms();
        let a = match car
            .controller()
            .linear_gain((arms.rear, arms.front), cos_theta)?
        {
            Some(gain) => state_matrix(car, &equilibrium) - actuator_input(car, cos_theta) * gain,
            None => state_matrix(car, &equilibrium),
        };
        let d = car.deflections(q.as_slice(), sin_theta, &crate::road::RoadInput::default());
        let tire_stiffness = [
            car.rear_tire.spring.stiffness(d.rear_tire),
            car.front_tire.spring.stiffness(d.front_tire),
        ];
        let tire_damping = [car.rear_tire.damper.linear, car.front_tire.damper.linear];
        // The tyre force f_T(δ_T, δ̇_T) with δ_T = y_U − z (spec §3) enters the unsprung mass's
        // equation with a minus sign (spec §4), so ∂ÿ_U/∂z = k_T/m_U and ∂ÿ_U/∂ż = c_T/m_U.
        let masses = car.masses();
        let mut b = InputMatrix::zeros();
        for (axle, unsprung, height, rate) in [
            (0, dof::REAR_UNSPRUNG, input::REAR_HEIGHT, input::REAR_RATE),
            (
                1,
                dof::FRONT_UNSPRUNG,
                input::FRONT_HEIGHT,
                input::FRONT_RATE,
            ),
        ] {
            b[(dof::VELOCITY + unsprung, height)] = tire_stiffness[axle] / masses[unsprung];
            b[(dof::VELOCITY + unsprung, rate)] = tire_damping[axle] / masses[unsprung];
        }
        let mut unbalance_input = SMatrix::<f64, 14, 2>::zeros();
        unbalance_input[(dof::VELOCITY + dof::REAR_MOTOR, 0)] = 1.0 / masses[dof::REAR_MOTOR];
        unbalance_input[(dof::VELOCITY + dof::FRONT_MOTOR, 1)] = 1.0 / masses[dof::FRONT_MOTOR];
        Ok(Self {
            equilibrium,
            unbalance_input,
            reduced: Reduced::new(&a, &b),
            a,
            b,
            deflection_gradient: deflection_gradient(car, cos_theta),
            battery_arm: car.battery_arm_m() * cos_theta,
            tire_stiffness,
            tire_damping,
        })
    }

    /// The complex state amplitude `X` of the steady response `x = Re(X e^{jωt})` to the road
    /// input amplitude `u`, from the Hessenberg form (the same numbers as
    /// [`Linearised::state_response`] to rounding, an order of magnitude faster).
    pub fn response(
        &self,
        omega: f64,
        u: &SVector<Complex<f64>, 4>,
    ) -> Option<SVector<Complex<f64>, 14>> {
        self.reduced.state_response(omega, u)
    }

    /// The complex state amplitude `X` of the steady response `x = Re(X e^{jωt})` to the road
    /// input amplitude `u`: the solution of `(jω I − A) X = B u` by LU factorisation, or `None`
    /// where `jω` is an eigenvalue of `A`.
    pub fn state_response(
        &self,
        omega: f64,
        u: &SVector<Complex<f64>, 4>,
    ) -> Option<SVector<Complex<f64>, 14>> {
        let m = self.shifted(omega);
        let rhs = self.b.map(|v| Complex::new(v, 0.0)) * u;
        m.lu().solve(&rhs)
    }

    /// `jωI − A`.
    fn shifted(&self, omega: f64) -> SMatrix<Complex<f64>, 14, 14> {
        let jw = Complex::new(0.0, omega);
        SMatrix::from_fn(|i, j| {
            let diagonal = if i == j { jw } else { Complex::new(0.0, 0.0) };
            diagonal - Complex::new(self.a[(i, j)], 0.0)
        })
    }

    /// The state amplitude of the steady response to the motors' unbalance forces of complex
    /// amplitudes `forces` (rear, front) at `omega`, the road flat.
    pub fn unbalance_response(
        &self,
        omega: f64,
        forces: [Complex<f64>; 2],
    ) -> Option<SVector<Complex<f64>, 14>> {
        let m = self.shifted(omega);
        let rhs = self.unbalance_input.map(|v| Complex::new(v, 0.0))
            * SVector::<Complex<f64>, 2>::from(forces);
        m.lu().solve(&rhs)
    }
}
