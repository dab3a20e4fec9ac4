//! The static equilibrium of one case as a Python object with a read-only attribute per quantity.

use halfcar_study::equilibrium::EquilibriumReport;
use pyo3::prelude::*;

/// The static equilibrium of a case: the names and units of `halfcar equilibrium --json`.
#[pyclass(frozen, get_all, module = "halfcar._halfcar")]
pub struct Equilibrium {
    /// Body pitch, rad.
    pub theta_rad: f64,
    /// Body heave at the CG, m.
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
    /// Pitch inertia of the body, kg·m².
    pub pitch_inertia_kg_m2: f64,
    /// Mass of the body with the battery, kg.
    pub body_mass_kg: f64,
    /// Seat's lever arm about the CG, m.
    pub seat_arm_m: f64,
    /// How the seat's arm was taken (`signed` or `thesis`).
    pub seat_offset: String,
    /// Newton iterations taken.
    pub newton_iterations: usize,
    /// Largest force residual at the solution, N.
    pub residual_n: f64,
}

impl From<EquilibriumReport> for Equilibrium {
    fn from(r: EquilibriumReport) -> Self {
        Self {
            theta_rad: r.theta_rad,
            y_body_m: r.y_body_m,
            y_seat_m: r.y_seat_m,
            y_front_unsprung_m: r.y_front_unsprung_m,
            y_rear_unsprung_m: r.y_rear_unsprung_m,
            y_front_motor_m: r.y_front_motor_m,
            y_rear_motor_m: r.y_rear_motor_m,
            l_cg_m: r.l_cg_m,
            pitch_inertia_kg_m2: r.pitch_inertia_kg_m2,
            body_mass_kg: r.body_mass_kg,
            seat_arm_m: r.seat_arm_m,
            seat_offset: r.seat_offset.as_str().to_owned(),
            newton_iterations: r.newton_iterations,
            residual_n: r.residual_n,
        }
    }
}

#[pymethods]
impl Equilibrium {
    /// `(name, value)` of every quantity, in the order of `halfcar equilibrium --json`.
    fn items<'py>(&self, py: Python<'py>) -> PyResult<Vec<(&'static str, Bound<'py, PyAny>)>> {
        let number = |x: f64| x.into_pyobject(py).map(|v| v.into_any());
        Ok(vec![
            ("theta_rad", number(self.theta_rad)?),
            ("y_body_m", number(self.y_body_m)?),
            ("y_seat_m", number(self.y_seat_m)?),
            ("y_front_unsprung_m", number(self.y_front_unsprung_m)?),
            ("y_rear_unsprung_m", number(self.y_rear_unsprung_m)?),
            ("y_front_motor_m", number(self.y_front_motor_m)?),
            ("y_rear_motor_m", number(self.y_rear_motor_m)?),
            ("l_cg_m", number(self.l_cg_m)?),
            ("pitch_inertia_kg_m2", number(self.pitch_inertia_kg_m2)?),
            ("body_mass_kg", number(self.body_mass_kg)?),
            ("seat_arm_m", number(self.seat_arm_m)?),
            (
                "seat_offset",
                self.seat_offset.as_str().into_pyobject(py)?.into_any(),
            ),
            (
                "newton_iterations",
                self.newton_iterations.into_pyobject(py)?.into_any(),
            ),
            ("residual_n", number(self.residual_n)?),
        ])
    }
}
