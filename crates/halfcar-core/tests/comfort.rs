//! ISO 2631-1 metrics of a simulated ride: the Wk filter integrated alongside the vehicle.

use halfcar_core::comfort::{metrics_of_weighted, weight_samples};
use halfcar_core::model::dof;
use halfcar_core::{simulate, simulate_with_history, Case, Method};

fn humps(method: Method, iso2631: bool) -> Case {
    let mut case = Case::default();
    case.speed_kmh = 40.0;
    case.vehicle.battery.position_m = 1.1;
    case.solver.method = method;
    case.metrics.iso2631 = iso2631;
    case
}

#[test]
fn the_filter_states_leave_the_rk4_ride_bit_for_bit_unchanged() {
    let plain = simulate(&humps(Method::Rk4, false)).unwrap();
    let weighted = simulate(&humps(Method::Rk4, true)).unwrap();
    assert_eq!(
        plain.metrics.seat_acc_rms_m_s2.to_bits(),
        weighted.metrics.seat_acc_rms_m_s2.to_bits()
    );
    assert!(plain.metrics.comfort.is_none());
    let c = weighted.metrics.comfort.unwrap();
    // Wk attenuates below 1 Hz and above 12 Hz; this ride lies mostly below 8 Hz.
    assert!(c.wk_rms_m_s2 > 0.0 && c.wk_rms_m_s2 < weighted.metrics.seat_acc_rms_m_s2);
    assert!(c.mtvv_m_s2 >= c.wk_rms_m_s2);
    assert!(c.crest_factor > 1.0);
}

#[test]
fn integrated_weighting_agrees_with_weighting_the_recorded_history() {
    let (outcome, history) = simulate_with_history(&humps(Method::Rk4, true)).unwrap();
    let seat: Vec<f64> = history.accelerations.iter().map(|a| a[dof::SEAT]).collect();
    let offline = metrics_of_weighted(&weight_samples(&seat, 1e4), 1e4);
    let online = outcome.metrics.comfort.unwrap();
    let close = |a: f64, b: f64| (a - b).abs() / b < 1e-3;
    assert!(
        close(online.wk_rms_m_s2, offline.wk_rms_m_s2),
        "{online:?} vs {offline:?}"
    );
    assert!(
        close(online.vdv_m_s1_75, offline.vdv_m_s1_75),
        "{online:?} vs {offline:?}"
    );
    assert!(
        close(online.mtvv_m_s2, offline.mtvv_m_s2),
        "{online:?} vs {offline:?}"
    );
    assert!(
        close(online.crest_factor, offline.crest_factor),
        "{online:?} vs {offline:?}"
    );
}

#[test]
fn dopri5_and_rk4_give_the_same_weighted_metrics() {
    let rk4 = simulate(&humps(Method::Rk4, true))
        .unwrap()
        .metrics
        .comfort
        .unwrap();
    let dp = simulate(&humps(Method::Dopri5, true))
        .unwrap()
        .metrics
        .comfort
        .unwrap();
    let close = |a: f64, b: f64| (a - b).abs() / b < 1e-3;
    assert!(close(dp.wk_rms_m_s2, rk4.wk_rms_m_s2), "{dp:?} vs {rk4:?}");
    assert!(close(dp.vdv_m_s1_75, rk4.vdv_m_s1_75), "{dp:?} vs {rk4:?}");
    assert!(close(dp.mtvv_m_s2, rk4.mtvv_m_s2), "{dp:?} vs {rk4:?}");
}
