//! The body's mass, centre of gravity and pitch inertia as the battery moves (spec §2).

use serde::Serialize;

use crate::params::Vehicle;

/// Chassis and battery lumped into one rigid body (spec §2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BodyProperties {
    /// Body mass `m_B = m_Ch + m_Bat`, kg.
    pub mass_kg: f64,
    /// Body CG from the rear axle `l_CG`, m.
    pub cg_m: f64,
    /// Body pitch inertia about its CG `I_B`, kg·m² (parallel-axis theorem).
    pub pitch_inertia_kg_m2: f64,
}

impl BodyProperties {
    /// Lumps the chassis and the battery of `vehicle` (spec §2).
    pub fn of(vehicle: &Vehicle) -> Self {
        let ch = &vehicle.chassis;
        let bat = &vehicle.battery;
        let mass = ch.mass_kg + bat.mass_kg;
        let cg = (ch.mass_kg * ch.cg_m + bat.mass_kg * bat.position_m) / mass;
        let arm_ch = cg - ch.cg_m;
        let arm_bat = bat.position_m - cg;
        let inertia = ch.pitch_inertia_kg_m2
            + ch.mass_kg * arm_ch * arm_ch
            + bat.pitch_inertia_kg_m2
            + bat.mass_kg * arm_bat * arm_bat;
        Self {
            mass_kg: mass,
            cg_m: cg,
            pitch_inertia_kg_m2: inertia,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn battery_at_half_a_metre_puts_the_cg_where_the_spec_says() {
        // spec §11: l_CG = 1.29019 m at l_Bat = 0.5 m.
        let body = BodyProperties::of(&Vehicle::default().with_battery_at(0.5));
        assert!((body.cg_m - 1.29019).abs() < 5e-6, "{}", body.cg_m);
        assert_eq!(body.mass_kg, 917.5);
    }

    #[test]
    fn pitch_inertia_is_smallest_when_the_battery_sits_at_the_chassis_cg() {
        let at = |x| BodyProperties::of(&Vehicle::default().with_battery_at(x)).pitch_inertia_kg_m2;
        assert!((at(1.5) - 2270.0).abs() < 1e-9);
        assert!(at(1.4) > at(1.5) && at(1.6) > at(1.5));
    }
}
