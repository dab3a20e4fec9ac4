//! Which cases may share an adaptive lane group though their roads differ
//! (`lockstep::can_share_a_group`): sinusoids of one length at one speed, stepped by an embedded
//! pair, and nothing else — and a slice that may not is simulated case by case, each its own.

use halfcar_core::lockstep::{can_run_together, can_share_a_group, simulate_lockstep};
use halfcar_core::road::{Road, SineRoad};
use halfcar_core::simulate::simulate;
use halfcar_core::{Case, Method};

/// Four cases over four sinusoids at 50 km/h, as a refinement packs them.
fn mixed_sines(method: Method) -> Vec<Case> {
    let roads = [(0.01, 0.2), (0.1, 30.0), (0.05, 1.0), (0.02, 5.0)];
    roads
        .iter()
        .enumerate()
        .map(|(l, &(amplitude_m, wavelength_m))| {
            let mut case = Case::default();
            case.speed_kmh = 50.0;
            case.solver.method = method;
            case.road = Road::Sine(SineRoad {
                name: None,
                amplitude_m,
                wavelength_m,
                length_m: 2.0,
            });
            case.vehicle.battery.position_m = 0.3 + 0.6 * l as f64;
            case
        })
        .collect()
}

#[test]
fn only_adaptive_sinusoids_of_one_length_and_speed_share_a_group() {
    let cases = mixed_sines(Method::Dopri5);
    assert!(cases.iter().all(|c| can_share_a_group(&cases[0], c)));
    assert!(!can_run_together(&cases[0], &cases[1]));
    let mut faster = cases[1].clone();
    faster.speed_kmh += 1.0;
    assert!(!can_share_a_group(&cases[0], &faster));
    let mut longer = cases[1].clone();
    if let Road::Sine(road) = &mut longer.road {
        road.length_m += 1.0;
    }
    assert!(!can_share_a_group(&cases[0], &longer));
    let mut humps = cases[1].clone();
    humps.road = Road::default();
    assert!(!can_share_a_group(&cases[0], &humps));
    let mut heavier = cases[1].clone();
    heavier.vehicle.battery.mass_kg += 1.0;
    assert!(!can_share_a_group(&cases[0], &heavier));
    let rk4 = mixed_sines(Method::Rk4);
    assert!(!can_share_a_group(&rk4[0], &rk4[1]));
}

#[test]
fn cases_that_may_not_share_a_group_are_simulated_each_its_own() {
    // RK4 over different sinusoids, and an adaptive slice with a faster case among them.
    let rk4 = mixed_sines(Method::Rk4);
    let mut mixed_speeds = mixed_sines(Method::Tsit5);
    mixed_speeds[2].speed_kmh = 60.0;
    for cases in [rk4, mixed_speeds] {
        for (case, outcome) in cases.iter().zip(simulate_lockstep(&cases)) {
            assert_eq!(outcome, simulate(case));
        }
    }
}
