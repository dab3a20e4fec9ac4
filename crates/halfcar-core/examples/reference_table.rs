//! Prints the spec §11 humps column at 30 km/h in both seat modes, with each value's deviation from
//! the reference: `cargo run --release -p halfcar-core --example reference_table`.

use halfcar_core::{simulate, Case, SeatOffset};

fn main() {
    let thesis = [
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
    let signed = [
        (1.3, 1.1028),
        (1.5, 1.2824),
        (1.9, 1.9213),
        (2.5, 2.8612),
        (3.1, 3.4397),
    ];
    for (mode, table) in [
        (SeatOffset::Thesis, &thesis[..]),
        (SeatOffset::Signed, &signed[..]),
    ] {
        println!("seat_offset = {}", mode.as_str());
        for &(battery, reference) in table {
            let mut case = Case::default();
            case.vehicle.battery.position_m = battery;
            case.speed_kmh = 30.0;
            case.model.seat_offset = mode;
            let rms = simulate(&case)
                .expect("case runs")
                .metrics
                .seat_acc_rms_m_s2;
            println!(
                "  l_Bat {battery:5.2} m  rms {rms:.6}  reference {reference:.4}  rel {:+.2e}",
                (rms - reference) / reference
            );
        }
    }
}
