//! The reference values of spec §11, computed independently from the same equations.

use halfcar_core::equilibrium;
use halfcar_core::{simulate, Case, SeatOffset};

fn humps_case(battery_m: f64, speed_kmh: f64, seat_offset: SeatOffset) -> Case {
    let mut case = Case::default();
    case.vehicle.battery.position_m = battery_m;
    case.speed_kmh = speed_kmh;
    case.model.seat_offset = seat_offset;
    case
}

fn round4(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

#[test]
fn equilibrium_at_half_a_metre_matches_spec_table_to_four_decimals_in_both_seat_modes() {
    // spec §11 (the thesis' Table 2.12): θ, y_B, y_MF, y_MR, y_S, y_UF, y_UR.
    let expected = [
        -0.0025, -0.1011, -0.0326, -0.0338, -0.1445, -0.0198, -0.0210,
    ];
    for mode in [SeatOffset::Signed, SeatOffset::Thesis] {
        let case = humps_case(0.5, 60.0, mode);
        let car = case.model();
        assert!((car.body().cg_m - 1.29019).abs() < 5e-6);
        let q = equilibrium::solve(&car).unwrap().coordinates;
        // spec §1 order: y_MR, y_MF, y_UR, y_UF, y_S, y_B, θ
        let got = [q[6], q[5], q[1], q[0], q[4], q[3], q[2]];
        for (g, e) in got.iter().zip(expected) {
            assert_eq!(round4(*g), e, "{mode:?}: {got:?}");
        }
    }
}

#[test]
fn humps_at_30_kmh_match_the_thesis_mode_reference_column_to_1e_3() {
    let table = [
        (-0.4, 3.0937),
        (0.0, 2.6933),
        (0.5, 1.9533),
        (0.9, 1.3201),
        (1.1, 1.1189),
        (1.3, 1.1226),
        (1.5, 1.5450),
        (1.9, 2.7335),
        (2.5, 4.0939),
        (3.1, 4.6877),
    ];
    for (battery, expected) in table {
        let rms = simulate(&humps_case(battery, 30.0, SeatOffset::Thesis))
            .unwrap()
            .metrics
            .seat_acc_rms_m_s2;
        let rel = (rms - expected).abs() / expected;
        assert!(
            rel < 1e-3,
            "l_Bat = {battery}: {rms} vs {expected} ({rel:.2e})"
        );
    }
}

#[test]
fn humps_at_30_kmh_match_the_signed_mode_reference_to_1e_3() {
    let table = [
        (0.5, 1.9533),
        (1.1, 1.1189),
        (1.3, 1.1028),
        (1.5, 1.2824),
        (1.9, 1.9213),
        (2.5, 2.8612),
        (3.1, 3.4397),
    ];
    for (battery, expected) in table {
        let rms = simulate(&humps_case(battery, 30.0, SeatOffset::Signed))
            .unwrap()
            .metrics
            .seat_acc_rms_m_s2;
        let rel = (rms - expected).abs() / expected;
        assert!(
            rel < 1e-3,
            "l_Bat = {battery}: {rms} vs {expected} ({rel:.2e})"
        );
    }
}
