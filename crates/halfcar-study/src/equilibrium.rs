//! The static equilibrium of one case as the named quantities `halfcar equilibrium` reports.

use halfcar_core::equilibrium;
use halfcar_core::model::dof;
use halfcar_core::{Case, Error as CoreError, SeatOffset};
use serde::Serialize;

/// The equilibrium of a case (spec §5): the seven coordinates, the body's properties for the
/// battery's position, and how Newton's method got there. Serialised, it is
/// `halfcar equilibrium --json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EquilibriumReport {
    /// Body pitch, rad (positive: the rear up, the nose down).
    pub theta_rad: f64,
    /// Body heave at the CG, m (positive up, from the unloaded position).
    pub y_body_m: f64,
    /// Seat, m.
    pub y_seat_m: f64,
    /// Front unsprung mass, m.
    pub y_front_unsprung_m: f64,
    /// Rear unsprung mass, m.
    pub y_rear_unsprung_m: f64,
    /// Front motor, m.
    pub y_front_motor_m: f64,
    /// Rear motor, m.
    pub y_rear_motor_m: f64,
    /// Distance of the body's CG ahead of the rear axle, m.
    pub l_cg_m: f64,
    /// Pitch inertia of the body about its CG, kg·m².
    pub pitch_inertia_kg_m2: f64,
    /// Mass of the body with the battery, kg.
    pub body_mass_kg: f64,
    /// Seat's lever arm about the CG, m.
    pub seat_arm_m: f64,
    /// How the seat's arm was taken.
    pub seat_offset: SeatOffset,
    /// Newton iterations taken.
    pub newton_iterations: usize,
    /// Largest force residual at the solution, N.
    pub residual_n: f64,
}

impl EquilibriumReport {
    /// Solves the equilibrium of `case`.
    pub fn of(case: &Case) -> Result<Self, CoreError> {
        let car = case.model();
        let eq = equilibrium::solve(&car)?;
        let q = eq.coordinates;
        let body = car.body();
        Ok(Self {
            theta_rad: q[dof::PITCH],
            y_body_m: q[dof::BODY],
            y_seat_m: q[dof::SEAT],
            y_front_unsprung_m: q[dof::FRONT_UNSPRUNG],
            y_rear_unsprung_m: q[dof::REAR_UNSPRUNG],
            y_front_motor_m: q[dof::FRONT_MOTOR],
            y_rear_motor_m: q[dof::REAR_MOTOR],
            l_cg_m: body.cg_m,
            pitch_inertia_kg_m2: body.pitch_inertia_kg_m2,
            body_mass_kg: body.mass_kg,
            seat_arm_m: car.seat_arm_m(),
            seat_offset: case.model.seat_offset,
            newton_iterations: eq.iterations,
            residual_n: eq.residual_n,
        })
    }

    /// The quantities a person reads, in order: name, value and unit.
    pub fn rows(&self) -> [(&'static str, f64, &'static str); 11] {
        [
            ("theta_rad", self.theta_rad, "rad"),
            ("y_body_m", self.y_body_m, "m"),
            ("y_seat_m", self.y_seat_m, "m"),
            ("y_front_unsprung_m", self.y_front_unsprung_m, "m"),
            ("y_rear_unsprung_m", self.y_rear_unsprung_m, "m"),
            ("y_front_motor_m", self.y_front_motor_m, "m"),
            ("y_rear_motor_m", self.y_rear_motor_m, "m"),
            ("l_cg_m", self.l_cg_m, "m"),
            ("pitch_inertia_kg_m2", self.pitch_inertia_kg_m2, "kg m^2"),
            ("body_mass_kg", self.body_mass_kg, "kg"),
            ("seat_arm_m", self.seat_arm_m, "m"),
        ]
    }
}
