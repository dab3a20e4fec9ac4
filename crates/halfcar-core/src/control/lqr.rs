//! The LQR's design: the half-car linearised at its static equilibrium with an actuator per
//! axle, the cost `∫ yᵀ W y + ρ uᵀ u dt` written as `Q`, `R`, `N`, and the gain `K` from the
//! continuous algebraic Riccati equation ([`crate::control::riccati`]).
//!
//! The states are those of `history.csv` (spec §1: coordinates then velocities) measured from the
//! equilibrium; the inputs `u = (F_R, F_F)` are the rear and front actuators' forces pushing
//! corner and wheel apart; the outputs `y` are [`OUTPUTS`]. `ẋ = A x + B u`, `y = C x + D u`:
//! `A` is the passive car's tangent (the one `halfcar modes` and `halfcar frf` use); the body's
//! accelerations depend on `u` directly (`D ≠ 0`), the seat's does not.

use nalgebra::{Complex, DMatrix, SMatrix};

use crate::control::actuator::actuator_input;
use crate::control::riccati::solve_care;
use crate::control::settings::LqrSettings;
use crate::control::StateFeedback;
use crate::equilibrium::{self, deflection_gradient, Equilibrium};
use crate::frequency::linearised::pair;
use crate::model::dof::{self, VELOCITY};
use crate::model::HalfCar;
use crate::modes::state_matrix;
use crate::Error;

/// A matrix of the design.
pub type Matrix = DMatrix<f64>;

/// The LQR's outputs, in the order of the rows of `C` and `D`.
pub const OUTPUTS: [&str; 7] = [
    "seat_acc",
    "body_acc",
    "body_pitch_acc",
    "rear_suspension_travel",
    "front_suspension_travel",
    "rear_tire_deflection",
    "front_tire_deflection",
];

/// The LQR's inputs, in the order of the columns of `B` and `D` and the rows of `K`.
pub const INPUTS: [&str; 2] = ["rear_actuator_force", "front_actuator_force"];

/// An LQR design for one vehicle: the matrices exactly as they enter the Riccati equation, its
/// solution and the closed loop.
#[derive(Clone, Debug)]
pub struct LqrDesign {
    /// The static equilibrium the car is linearised at.
    pub equilibrium: Equilibrium,
    /// `A`, 14 × 14.
    pub a: Matrix,
    /// `B`, 14 × 2.
    pub b: Matrix,
    /// `C`, 7 × 14.
    pub c: Matrix,
    /// `D`, 7 × 2.
    pub d: Matrix,
    /// `Q = Cᵀ W C`.
    pub q: Matrix,
    /// `R = ρ I + Dᵀ W D`.
    pub r: Matrix,
    /// `N = Cᵀ W D`.
    pub n: Matrix,
    /// The stabilising solution `P`.
    pub p: Matrix,
    /// `K = R⁻¹ (Bᵀ P + Nᵀ)`, 2 × 14.
    pub k: Matrix,
    /// The eigenvalues of `A − B K`, 1/s.
    pub poles: Vec<Complex<f64>>,
    /// The Riccati equation's relative residual at `P`.
    pub relative_residual: f64,
}

impl LqrDesign {
    /// The design for the passive `car` under the cost `settings`.
    pub fn of(car: &HalfCar, settings: &LqrSettings) -> Result<Self, Error> {
        let equilibrium = equilibrium::solve(car)?;
        let a = state_matrix(car, &equilibrium);
        let (_, cos_theta) = car.pitch_sin_cos(equilibrium.coordinates[dof::PITCH]);
        let b = actuator_input(car, cos_theta);
        let gradient = deflection_gradient(car, cos_theta);
        let mut c = SMatrix::<f64, 7, 14>::zeros();
        let mut d = SMatrix::<f64, 7, 2>::zeros();
        for (row, state) in [
            (0, VELOCITY + dof::SEAT),
            (1, VELOCITY + dof::BODY),
            (2, VELOCITY + dof::PITCH),
        ] {
            c.set_row(row, &a.row(state));
            d.set_row(row, &b.row(state));
        }
        for (row, pair) in [
            (3, pair::REAR_SUSPENSION),
            (4, pair::FRONT_SUSPENSION),
            (5, pair::REAR_TIRE),
            (6, pair::FRONT_TIRE),
        ] {
            for j in 0..7 {
                c[(row, j)] = gradient[(pair, j)];
            }
        }
        let w = &settings.weights;
        let weights = SMatrix::<f64, 7, 7>::from_diagonal(&nalgebra::SVector::<f64, 7>::from([
            w.seat_acc,
            w.body_acc,
            w.body_pitch_acc,
            w.suspension_travel,
            w.suspension_travel,
            w.tire_deflection,
            w.tire_deflection,
        ]));
        let q = c.transpose() * weights * c;
        let r =
            SMatrix::<f64, 2, 2>::identity() * settings.force_weight + d.transpose() * weights * d;
        let n = c.transpose() * weights * d;
        let to_d = |m: &[f64], rows: usize, cols: usize| DMatrix::from_column_slice(rows, cols, m);
        let (a, b, c, d) = (
            to_d(a.as_slice(), 14, 14),
            to_d(b.as_slice(), 14, 2),
            to_d(c.as_slice(), 7, 14),
            to_d(d.as_slice(), 7, 2),
        );
        let (q, r, n) = (
            to_d(q.as_slice(), 14, 14),
            to_d(r.as_slice(), 2, 2),
            to_d(n.as_slice(), 14, 2),
        );
        let solution = solve_care(&a, &b, &q, &r, &n)?;
        let closed = &a - &b * &solution.k;
        let mut poles: Vec<Complex<f64>> = closed.complex_eigenvalues().iter().copied().collect();
        // Slowest first, each conjugate pair negative frequency first: the order of a report.
        poles.sort_by(|x, y| x.norm().total_cmp(&y.norm()).then(x.im.total_cmp(&y.im)));
        if poles.iter().any(|p| p.re >= 0.0 || p.re.is_nan()) {
            return Err(Error::RiccatiNotConverged {
                iterations: solution.iterations,
                residual: solution.relative_residual,
            });
        }
        Ok(Self {
            equilibrium,
            a,
            b,
            c,
            d,
            q,
            r,
            n,
            p: solution.p,
            k: solution.k,
            poles,
            relative_residual: solution.relative_residual,
        })
    }

    /// The feedback the equations of motion apply, limited to `force_max_n` (N; infinite: none).
    pub fn feedback(&self, force_max_n: f64) -> StateFeedback {
        StateFeedback::new(
            [0, 1].map(|axle| std::array::from_fn(|s| self.k[(axle, s)])),
            std::array::from_fn(|s| self.equilibrium.coordinates[s]),
            force_max_n,
        )
    }
}
