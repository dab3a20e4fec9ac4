//! `equilibrium.csv`: the static equilibrium of every distinct vehicle of a study.

use crate::config::Study;
use crate::equilibrium::EquilibriumReport;
use crate::sub_sweep::{is_vehicle_key, SubSweep};
use crate::table::modes::vehicle_cells;
use crate::table::{Cell, Table};

/// The columns of `equilibrium.csv` after the swept keys and `status`: the quantities of
/// `halfcar equilibrium`, then how Newton's method got there.
pub const EQUILIBRIUM_COLUMNS: [&str; 13] = [
    "theta_rad",
    "y_body_m",
    "y_seat_m",
    "y_front_unsprung_m",
    "y_rear_unsprung_m",
    "y_front_motor_m",
    "y_rear_motor_m",
    "l_cg_m",
    "pitch_inertia_kg_m2",
    "body_mass_kg",
    "seat_arm_m",
    "newton_iterations",
    "residual_n",
];

/// `equilibrium.csv`: one row per distinct vehicle (the swept `vehicle.` and `model.` keys first:
/// the road, speed and solver change no equilibrium); a vehicle without one has its `status`.
pub fn equilibria(study: &Study) -> Table {
    let vehicles = SubSweep::of(study, is_vehicle_key);
    let mut columns = crate::table::axis_columns(study, vehicles.axes.iter().copied());
    columns.push("status".into());
    columns.extend(EQUILIBRIUM_COLUMNS.iter().map(|c| c.to_string()));
    let rows = (0..vehicles.len())
        .map(|r| {
            let mut row = vehicle_cells(study, &vehicles, r);
            match EquilibriumReport::of(&study.case(vehicles.case_of(study, r))) {
                Ok(report) => {
                    row.push(Cell::Text("ok".into()));
                    row.extend(
                        report
                            .rows()
                            .iter()
                            .map(|&(_, value, _)| Cell::Number(value)),
                    );
                    row.push(Cell::Integer(report.newton_iterations as i64));
                    row.push(Cell::Number(report.residual_n));
                }
                Err(e) => {
                    row.push(Cell::Text(e.status().as_str().into()));
                    row.extend(EQUILIBRIUM_COLUMNS.iter().map(|_| Cell::Empty));
                }
            }
            row
        })
        .collect();
    Table { columns, rows }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sweep_has_one_equilibrium_per_vehicle_whatever_the_speeds_and_roads() {
        let study = Study::from_yaml(
            "vehicle: {battery: {position_m: [0.5, 2.5]}}\nspeed_kmh: [30, 60, 90]\nroad: {kind: sine, wavelength_m: [2, 5]}\n",
            "<test>",
        )
        .unwrap();
        let table = equilibria(&study);
        assert_eq!(table.columns[0], "vehicle.battery.position_m");
        assert_eq!(table.columns[1], "status");
        assert_eq!(table.rows.len(), 2);
        let report = EquilibriumReport::of(&study.case(study.case_count() - 1)).unwrap();
        let at = |c: &str| table.columns.iter().position(|x| x == c).unwrap();
        assert_eq!(
            table.rows[1][at("theta_rad")],
            Cell::Number(report.theta_rad)
        );
        assert_eq!(table.rows[1][at("l_cg_m")], Cell::Number(report.l_cg_m));
        // the battery ahead moves the body's centre forward
        assert!(table.rows[1][at("l_cg_m")].as_f64() > table.rows[0][at("l_cg_m")].as_f64());
    }
}
