//! The static equilibrium of one case as the named quantities `halfcar equilibrium` reports.

use halfcar_core::equilibrium;
use halfcar_core::model::dof;
use halfcar_core::{Case, Error as CoreError};
use serde_json::{json, Value};

/// The equilibrium of `case` with the keys of `halfcar equilibrium --json` (spec §5).
pub fn equilibrium_report(case: &Case) -> Result<Value, CoreError> {
    let car = case.model();
    let eq = equilibrium::solve(&car)?;
    let q = eq.coordinates;
    Ok(json!({
        "theta_rad": q[dof::PITCH],
        "y_body_m": q[dof::BODY],
        "y_seat_m": q[dof::SEAT],
        "y_front_unsprung_m": q[dof::FRONT_UNSPRUNG],
        "y_rear_unsprung_m": q[dof::REAR_UNSPRUNG],
        "y_front_motor_m": q[dof::FRONT_MOTOR],
        "y_rear_motor_m": q[dof::REAR_MOTOR],
        "l_cg_m": car.body().cg_m,
        "pitch_inertia_kg_m2": car.body().pitch_inertia_kg_m2,
        "body_mass_kg": car.body().mass_kg,
        "seat_arm_m": car.seat_arm_m(),
        "seat_offset": case.model.seat_offset.as_str(),
        "newton_iterations": eq.iterations,
        "residual_n": eq.residual_n,
    }))
}

/// The order and units in which the human-readable report lists the quantities.
pub const REPORT_ROWS: [(&str, &str); 11] = [
    ("theta_rad", "rad"),
    ("y_body_m", "m"),
    ("y_seat_m", "m"),
    ("y_front_unsprung_m", "m"),
    ("y_rear_unsprung_m", "m"),
    ("y_front_motor_m", "m"),
    ("y_rear_motor_m", "m"),
    ("l_cg_m", "m"),
    ("pitch_inertia_kg_m2", "kg m^2"),
    ("body_mass_kg", "kg"),
    ("seat_arm_m", "m"),
];
