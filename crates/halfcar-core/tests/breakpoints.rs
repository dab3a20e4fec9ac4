//! Roads whose kinks coincide up to rounding (issue: profile stations that divide the wheelbase, so
//! that every rear-axle breakpoint falls on a front-axle one): Dormand–Prince must ride them like
//! any other road, at the default and at tight tolerances, alone and in lock-step groups, and agree
//! with RK4 at 0.01 ms.

use std::sync::Arc;

use halfcar_core::road::profile::Stations;
use halfcar_core::sweep::run_all;
use halfcar_core::{simulate, Case, Method, ProfileRoad, Road, SineSquaredRoad};

const SPACINGS_M: [f64; 5] = [0.05, 0.1, 0.25, 0.3, 0.45];
const SPEEDS_KMH: [f64; 3] = [30.0, 50.0, 96.0];

/// The measured road of the report: a 7 m wave of 15 mm, sampled every `spacing_m`, 20 m long.
fn profile(spacing_m: f64) -> Road {
    let stations = (20.0 / spacing_m).round() as usize;
    let rows: Vec<(f64, f64)> = (0..=stations)
        .map(|i| {
            let x = i as f64 * spacing_m;
            (x, 0.015 * (2.0 * std::f64::consts::PI * x / 7.0).sin())
        })
        .collect();
    Road::Profile(ProfileRoad {
        file: format!("every-{spacing_m}-m.csv"),
        stations: Arc::new(Stations::new("generated", &rows).unwrap()),
        ..ProfileRoad::default()
    })
}

/// Humps whose obstacle section is `wheelbases` wheelbases long: the rear reaches the obstacles
/// when the front leaves them.
fn humps_of_wheelbase_length(wheelbases: u32) -> Road {
    Road::SineSquared(SineSquaredRoad {
        count: wheelbases,
        obstacle_length_m: 2.7,
        length_m: 2.7 * f64::from(wheelbases) + 10.0,
        ..SineSquaredRoad::default()
    })
}

fn case(road: &Road, speed_kmh: f64, method: Method, rtol: f64, atol: f64) -> Case {
    let mut case = Case::default();
    case.road = road.clone();
    case.speed_kmh = speed_kmh;
    case.solver.method = method;
    case.solver.rtol = rtol;
    case.solver.atol = atol;
    case.solver.step_s = 1e-5;
    case.validate().unwrap();
    case
}

fn seat_rms(case: &Case) -> f64 {
    match simulate(case) {
        Ok(outcome) => outcome.metrics.seat_acc_rms_m_s2,
        Err(e) => panic!(
            "{} at {} km/h, rtol {}: {e}",
            case.road.name().unwrap_or("road"),
            case.speed_kmh,
            case.solver.rtol
        ),
    }
}

/// Dormand–Prince at rtol 1e-6 / atol 1e-9 and at 1e-9 / 1e-12 against RK4 at 0.01 ms: within
/// 100 rtol of the RMS (the global error of a tolerance-controlled run is a small multiple of it)
/// plus h / T, how far RK4's sampled mean of a² (spec §7: every step, t = 0 included) may stand from
/// the integral Dormand–Prince carries.
fn rides_like_rk4(road: &Road, what: &str) {
    for speed in SPEEDS_KMH {
        let rk4 = case(road, speed, Method::Rk4, 1e-6, 1e-9);
        let reference = seat_rms(&rk4);
        let sampling = rk4.solver.step_s / rk4.road_signal().duration_s();
        for (rtol, atol) in [(1e-6, 1e-9), (1e-9, 1e-12)] {
            let rms = seat_rms(&case(road, speed, Method::Dopri5, rtol, atol));
            let error = (rms - reference).abs() / reference;
            assert!(
                error < 100.0 * rtol + sampling,
                "{what} at {speed} km/h, rtol {rtol}: RMS {rms} against RK4's {reference} ({error:e})"
            );
        }
    }
}

#[test]
fn profiles_whose_spacing_divides_the_wheelbase_ride_under_dormand_prince() {
    for spacing in SPACINGS_M {
        rides_like_rk4(&profile(spacing), &format!("stations every {spacing} m"));
    }
}

#[test]
fn obstacle_sections_a_whole_number_of_wheelbases_long_ride_under_dormand_prince() {
    for wheelbases in [1, 2, 5] {
        rides_like_rk4(
            &humps_of_wheelbase_length(wheelbases),
            &format!("humps over {wheelbases} wheelbases"),
        );
    }
}

#[test]
fn lock_step_groups_ride_the_same_profiles_as_single_runs() {
    for spacing in SPACINGS_M {
        let cases: Vec<Case> = [0.3, 0.7, 1.1, 1.5, 1.9, 2.3, 2.6, 0.9]
            .iter()
            .map(|&position| {
                let mut c = case(&profile(spacing), 50.0, Method::Dopri5, 1e-6, 1e-9);
                c.vehicle.battery.position_m = position;
                c
            })
            .collect();
        for (c, together) in cases.iter().zip(run_all(&cases)) {
            let together = together.unwrap_or_else(|e| panic!("every {spacing} m in lanes: {e}"));
            let alone = simulate(c).unwrap();
            assert_eq!(
                together, alone,
                "every {spacing} m, battery at {} m",
                c.vehicle.battery.position_m
            );
        }
    }
}
