//! Controlled suspensions against what they must be: a semi-active damper held at one
//! coefficient is the passive linear damper, a semi-active damper only dissipates, the LQR's
//! gain solves its Riccati equation and stabilises the car, and a costly actuator does nothing.

use halfcar_core::control::lqr::LqrDesign;
use halfcar_core::control::{Law, Switching};
use halfcar_core::lanes::lockstep::simulate_lockstep;
use halfcar_core::metrics::ChassisMetrics;
use halfcar_core::{
    simulate, simulate_with_history, Case, Damper, Error, Iso8608Road, Method, Road, SineRoad,
};

const SEMI_ACTIVE: [Law; 5] = [
    Law::Skyhook,
    Law::Groundhook,
    Law::Hybrid,
    Law::Add,
    Law::ShAdd,
];

/// A short ride over each kind of road: the thesis' humps, a sinusoid, an ISO 8608 class C road.
fn roads() -> Vec<(&'static str, Case)> {
    let humps = Case {
        speed_kmh: 40.0,
        ..Case::default()
    };
    let sine = Case {
        road: Road::Sine(SineRoad {
            name: None,
            amplitude_m: 0.01,
            wavelength_m: 5.0,
            length_m: 60.0,
        }),
        ..Case::default()
    };
    let iso = Case {
        speed_kmh: 70.0,
        road: Road::Iso8608(Iso8608Road {
            length_m: 120.0,
            ..Iso8608Road::default()
        }),
        ..Case::default()
    };
    vec![("humps", humps), ("sine", sine), ("iso", iso)]
}

fn with_law(case: &Case, law: Law) -> Case {
    let mut controlled = case.clone();
    controlled.control.law = law;
    controlled
}

/// Every figure of the ride that a controlled damper changes, by name.
fn figures(outcome: &halfcar_core::Outcome) -> Vec<(&'static str, f64)> {
    let m = &outcome.metrics;
    let c: &ChassisMetrics = &m.chassis;
    vec![
        ("seat_acc_rms", m.seat_acc_rms_m_s2),
        ("seat_acc_peak", m.seat_acc_peak_m_s2),
        ("body_pitch_acc_rms", c.body_pitch_acc_rms_rad_s2),
        ("battery_acc_rms", c.battery_acc_rms_m_s2),
        ("front_travel_max", c.front_suspension_travel_max_m),
        ("rear_travel_rms", c.rear_suspension_travel_rms_m),
        ("front_tire_load", c.front_tire_load_rms_ratio),
        ("rear_tire_load", c.rear_tire_load_rms_ratio),
        ("front_damper_force", m.control.front_damper.force_rms_n),
        ("rear_damper_power", m.control.rear_damper.power_mean_w),
    ]
}

fn assert_same_ride(what: &str, a: &halfcar_core::Outcome, b: &halfcar_core::Outcome, tol: f64) {
    for ((name, x), (_, y)) in figures(a).into_iter().zip(figures(b)) {
        assert!(
            (x - y).abs() <= tol * x.abs().max(y.abs()),
            "{what}: {name} {x} vs {y}"
        );
    }
}

#[test]
fn a_semi_active_damper_held_at_one_coefficient_is_the_passive_linear_damper() {
    let c = 2100.0;
    for (road, base) in roads() {
        let mut passive = base.clone();
        for axle in [&mut passive.vehicle.front, &mut passive.vehicle.rear] {
            axle.suspension.damper = Damper {
                linear: c,
                cubic: 0.0,
            };
        }
        let reference = simulate(&passive).unwrap();
        for law in SEMI_ACTIVE {
            for switching in [Switching::Continuous, Switching::OnOff] {
                let mut case = with_law(&base, law);
                case.control.c_min = c;
                case.control.c_max = c;
                case.control.switching = switching;
                case.validate().unwrap();
                let controlled = simulate(&case).unwrap();
                assert_same_ride(
                    &format!("{road}, {} {switching:?}", law.as_str()),
                    &reference,
                    &controlled,
                    1e-12,
                );
            }
        }
    }
}

#[test]
fn a_semi_active_damper_only_dissipates_within_its_range() {
    for (road, base) in roads() {
        for law in SEMI_ACTIVE {
            for switching in [Switching::Continuous, Switching::OnOff] {
                let mut case = with_law(&base, law);
                case.control.switching = switching;
                let (outcome, history) = simulate_with_history(&case).unwrap();
                let (low, high) = (case.control.c_min, case.control.c_max);
                let mut soft = 0;
                let mut hard = 0;
                for (k, forces) in history.suspension.iter().enumerate() {
                    for axle in 0..2 {
                        let power = forces.damper[axle] * forces.rate[axle];
                        let coefficient = forces.coefficient[axle];
                        assert!(
                            power >= 0.0,
                            "{road}, {}: the damper gives {power} W at t = {}",
                            law.as_str(),
                            history.t[k]
                        );
                        assert!(
                            (low..=high).contains(&coefficient),
                            "{road}, {}: coefficient {coefficient}",
                            law.as_str()
                        );
                        soft += usize::from(coefficient < low + 1.0);
                        hard += usize::from(coefficient > high - 1.0);
                        assert_eq!(forces.actuator[axle], 0.0);
                    }
                }
                // A law that never switched would prove nothing.
                assert!(
                    soft > 0 && hard > 0,
                    "{road}, {}: never switched",
                    law.as_str()
                );
                let m = outcome.metrics.control;
                assert!(m.front_damper.power_mean_w > 0.0 && m.rear_damper.power_mean_w > 0.0);
                assert!(m.front_actuator.is_none() && m.rear_actuator.is_none());
            }
        }
    }
}

#[test]
fn controlled_cases_in_lanes_ride_exactly_as_alone() {
    for (road, base) in roads() {
        for law in [
            Law::Skyhook,
            Law::Add,
            Law::ShAdd,
            Law::ActiveSkyhook,
            Law::Lqr,
        ] {
            for method in [Method::Rk4, Method::Dopri5] {
                let group: Vec<Case> = [0.4, 1.0, 1.6, 2.2]
                    .iter()
                    .map(|&position_m| {
                        // Each position its own LQR design, each lane its own gain.
                        let mut case = with_law(&base, law);
                        case.control.lqr = lqr_case().control.lqr;
                        case.vehicle.battery.position_m = position_m;
                        case.solver.method = method;
                        case.control.force_max_n = Some(1500.0);
                        case
                    })
                    .collect();
                let together = simulate_lockstep(&group);
                for (case, lane) in group.iter().zip(together) {
                    let alone = simulate(case).unwrap();
                    let lane = lane.unwrap();
                    assert_eq!(
                        alone.metrics,
                        lane.metrics,
                        "{road}, {}, {method:?}",
                        law.as_str()
                    );
                }
            }
        }
    }
}

fn lqr_case() -> Case {
    let mut case = with_law(&roads()[2].1, Law::Lqr);
    case.control.lqr.weights.seat_acc = 1.0;
    case.control.lqr.weights.body_acc = 0.5;
    case.control.lqr.weights.body_pitch_acc = 0.2;
    case.control.lqr.weights.suspension_travel = 1e4;
    case.control.lqr.weights.tire_deflection = 1e5;
    case.control.lqr.force_weight = 1e-6;
    case
}

#[test]
fn the_lqr_gain_solves_its_riccati_equation_and_stabilises_the_car() {
    let case = lqr_case();
    let design = LqrDesign::of(&case.model(), &case.control.lqr).unwrap();
    // At rounding: the Newton steps near the solution are refined.
    assert!(
        design.relative_residual < 1e-13,
        "{}",
        design.relative_residual
    );
    assert!(design.poles.iter().all(|p| p.re < 0.0));
    // `P` is symmetric and, the car being observable through the weighted outputs, positive
    // definite.
    assert!((&design.p - design.p.transpose()).norm() <= 1e-12 * design.p.norm());
    assert!(design.p.clone().cholesky().is_some());
    // The seat's acceleration does not depend on the actuators; the body's does.
    assert!(design.d.row(0).iter().all(|&v| v == 0.0));
    assert!(design.d.row(1).iter().all(|&v| v > 0.0));
    // The optimal gain does better than none on its own cost: `x₀ᵀ P x₀` is below the passive
    // car's cost, the Lyapunov solution of `Aᵀ P + P A + Q = 0`.
    let passive =
        halfcar_core::control::riccati::lyapunov(&design.a, &design.q).expect("A is stable");
    for s in 0..14 {
        assert!(
            design.p[(s, s)] <= passive[(s, s)] * (1.0 + 1e-12),
            "state {s}"
        );
    }
}

#[test]
fn an_lqr_improves_the_ride_it_weighs_and_reports_what_its_actuators_cost() {
    let case = lqr_case();
    let passive = simulate(&with_law(&case, Law::Passive)).unwrap();
    let active = simulate(&case).unwrap();
    assert!(
        active.metrics.seat_acc_rms_m_s2 < 0.8 * passive.metrics.seat_acc_rms_m_s2,
        "{} vs {}",
        active.metrics.seat_acc_rms_m_s2,
        passive.metrics.seat_acc_rms_m_s2
    );
    let front = active.metrics.control.front_actuator.unwrap();
    let rear = active.metrics.control.rear_actuator.unwrap();
    for actuator in [front, rear] {
        assert!(actuator.force_max_n > 0.0 && actuator.power_mean_w > 0.0);
        assert!(actuator.power_peak_w >= actuator.power_mean_w);
    }
    // A limit the actuators meet caps their force exactly.
    let mut limited = case.clone();
    limited.control.force_max_n = Some(0.5 * front.force_max_n.min(rear.force_max_n));
    let capped = simulate(&limited).unwrap().metrics.control;
    let limit = limited.control.force_max_n.unwrap();
    assert_eq!(capped.front_actuator.unwrap().force_max_n, limit);
    assert_eq!(capped.rear_actuator.unwrap().force_max_n, limit);
}

#[test]
fn a_costly_actuator_does_nothing() {
    let case = lqr_case();
    let passive = simulate(&with_law(&case, Law::Passive)).unwrap();
    let mut previous = f64::INFINITY;
    for force_weight in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
        let mut costly = case.clone();
        costly.control.lqr.force_weight = force_weight;
        let design = LqrDesign::of(&costly.model(), &costly.control.lqr).unwrap();
        let gain = design.k.norm();
        assert!(
            gain < previous,
            "ρ = {force_weight}: |K| = {gain} ≥ {previous}"
        );
        previous = gain;
        if force_weight == 1e6 {
            assert!(gain < 1e-3, "|K| = {gain}");
            let ride = simulate(&costly).unwrap();
            assert_same_ride("ρ = 1e6", &passive, &ride, 1e-6);
        }
    }
}

#[test]
fn the_frequency_domain_refuses_a_switching_or_saturating_law_by_name() {
    let mut case = with_law(&roads()[2].1, Law::Skyhook);
    case.solver.method = Method::Spectral;
    let e = case.validate().unwrap_err();
    assert!(matches!(e, Error::NotLinear { law: "skyhook", .. }), "{e}");
    assert_eq!(e.path(), Some("control.law"));
    let mut saturating = with_law(&case, Law::ActiveSkyhook);
    saturating.control.force_max_n = Some(1000.0);
    assert!(saturating
        .validate()
        .unwrap_err()
        .to_string()
        .contains("control.force_max_n"));
    saturating.control.force_max_n = None;
    saturating.validate().unwrap();
    // A linear law rides the spectrum on its closed loop: active skyhook calms the body.
    let passive = simulate(&with_law(&saturating, Law::Passive)).unwrap();
    let sky = simulate(&saturating).unwrap();
    assert!(sky.metrics.chassis.body_pitch_acc_rms_rad_s2.is_finite());
    assert!(sky.metrics.seat_acc_rms_m_s2 < passive.metrics.seat_acc_rms_m_s2);
}
