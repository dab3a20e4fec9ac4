//! The seat's acceleration RMS with the battery 1.1 m ahead of the rear axle, at 50 km/h.

use halfcar_core::{simulate, Case};

fn main() -> Result<(), halfcar_core::Error> {
    let mut case = Case::default();
    case.vehicle.battery.position_m = 1.1;
    case.speed_kmh = 50.0;
    let outcome = simulate(&case)?;
    println!("{:.4} m/s²", outcome.metrics.seat_acc_rms_m_s2);
    Ok(())
}
