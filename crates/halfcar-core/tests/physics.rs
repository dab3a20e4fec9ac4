//! Physical invariants of the model and the convergence of its integrators.

use halfcar_core::equilibrium;
use halfcar_core::model::dof;
use halfcar_core::ode::{rk4, Problem};
use halfcar_core::simulate::Ride;
use halfcar_core::{
    simulate, Case, Damper, Error, HalfCar, Method, Road, RoadSignal, SineRoad, State, Stop,
};

/// The default vehicle with every damper removed, on a flat road, without unbalance.
fn conservative_case() -> Case {
    let mut case = Case::default();
    let v = &mut case.vehicle;
    let none = Damper::new(0.0, 0.0);
    v.seat.damper = none;
    for axle in [&mut v.front, &mut v.rear] {
        axle.suspension.damper = none;
        axle.tire.damper = none;
        axle.motor.isolator.damper = none;
    }
    v.battery.position_m = 2.3;
    case.model.motor_unbalance = false;
    case.road = flat_road();
    case
}

fn flat_road() -> Road {
    Road::Sine(SineRoad {
        amplitude_m: 0.0,
        ..SineRoad::default()
    })
}

/// Equilibrium plus a perturbation of every coordinate and velocity.
fn perturbed(car: &HalfCar) -> (State, State) {
    let eq = equilibrium::solve(car).unwrap().state();
    let mut x = eq;
    let dq = [0.004, -0.003, 0.002, -0.0025, 0.01, -0.008, 0.012];
    let dv = [0.05, -0.04, 0.1, 0.08, -0.2, 0.15, 0.1];
    for i in 0..7 {
        x[i] += dq[i];
        x[dof::VELOCITY + i] += dv[i];
    }
    (eq, x)
}

fn energy_history(case: &Case, x0: State, t_end: f64, h: f64) -> Vec<f64> {
    let car = case.model();
    let road = RoadSignal::new(&case.road, case.speed_m_s(), case.vehicle.wheelbase_m);
    let ride = Ride {
        car: &car,
        road: &road,
    };
    let mut energies = Vec::new();
    rk4::integrate(
        &ride,
        &Problem::new(x0, t_end),
        h,
        Stop::NEVER,
        |_, x, _| energies.push(car.energy(x)),
    )
    .unwrap();
    energies
}

#[test]
fn rk4_conserves_energy_without_dampers_to_1e_9_of_the_perturbation_over_ten_seconds() {
    let case = conservative_case();
    let car = case.model();
    let (eq, x0) = perturbed(&car);
    let h_eq = car.energy(&eq);
    let energies = energy_history(&case, x0, 10.0, 1e-4);
    let perturbation = energies[0] - h_eq;
    assert!(perturbation > 1.0, "perturbation energy {perturbation} J");
    let drift = energies
        .iter()
        .map(|e| (e - energies[0]).abs())
        .fold(0.0, f64::max);
    assert!(
        drift < 1e-9 * perturbation,
        "drift {drift:e} J of {perturbation} J"
    );
}

#[test]
fn energy_never_increases_with_dampers_on_and_no_input() {
    let mut case = Case::default();
    case.model.motor_unbalance = false;
    case.road = flat_road();
    case.vehicle.battery.position_m = 2.3;
    let car = case.model();
    let (eq, x0) = perturbed(&car);
    let energies = energy_history(&case, x0, 5.0, 1e-4);
    for (k, w) in energies.windows(2).enumerate() {
        assert!(
            w[1] <= w[0],
            "energy rose at step {k}: {} -> {}",
            w[0],
            w[1]
        );
    }
    let dissipated = energies[0] - energies[energies.len() - 1];
    assert!(dissipated > 0.99 * (energies[0] - car.energy(&eq)));
}

#[test]
fn rk4_converges_at_fourth_order() {
    let mut case = Case::default();
    case.road = Road::Sine(SineRoad {
        amplitude_m: 0.03,
        wavelength_m: 5.0,
        ..SineRoad::default()
    });
    case.speed_kmh = 50.0;
    let car = case.model();
    let road = case.road_signal();
    let ride = Ride {
        car: &car,
        road: &road,
    };
    let x0 = equilibrium::solve(&car).unwrap().state();
    let end = |h: f64| {
        rk4::integrate(&ride, &Problem::new(x0, 1.0), h, Stop::NEVER, |_, _, _| {})
            .unwrap()
            .0
    };
    let reference = end(1.0 / 64_000.0);
    let errors: Vec<f64> = [1.0 / 1000.0, 1.0 / 2000.0, 1.0 / 4000.0]
        .iter()
        .map(|&h| (end(h) - reference).amax())
        .collect();
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (order - 4.0).abs() < 0.15,
            "observed order {order} from {errors:?}"
        );
    }
}

fn humps(battery: f64, speed: f64, method: Method, rtol: f64) -> f64 {
    let mut case = Case::default();
    case.vehicle.battery.position_m = battery;
    case.speed_kmh = speed;
    case.solver.method = method;
    case.solver.rtol = rtol;
    case.solver.atol = rtol * 1e-3;
    simulate(&case).unwrap().metrics.seat_acc_rms_m_s2
}

#[test]
fn dopri5_at_rtol_1e_8_matches_rk4_at_a_tenth_of_a_millisecond_on_humps_to_1e_5() {
    for (battery, speed) in [(0.5, 60.0), (2.9, 30.0)] {
        let rk4 = humps(battery, speed, Method::Rk4, 1e-6);
        let dp = humps(battery, speed, Method::Dopri5, 1e-8);
        let rel = (dp - rk4).abs() / rk4;
        assert!(
            rel < 1e-5,
            "l_Bat {battery}, {speed} km/h: {dp} vs {rk4} ({rel:.2e})"
        );
    }
}

fn harsh_sine_case(method: Method, step_s: f64) -> Case {
    let mut case = Case::default();
    case.road = Road::Sine(SineRoad {
        amplitude_m: 0.1,
        wavelength_m: 0.2,
        ..SineRoad::default()
    });
    case.speed_kmh = 96.0;
    case.model.motor_unbalance = false;
    case.vehicle.battery.position_m = 1.5;
    case.solver.method = method;
    case.solver.step_s = step_s;
    case
}

#[test]
fn rk4_at_a_tenth_of_a_millisecond_diverges_on_the_harshest_sinusoid_and_says_so() {
    let err = simulate(&harsh_sine_case(Method::Rk4, 1e-4)).unwrap_err();
    assert!(matches!(err, Error::Diverged { .. }), "{err:?}");
    assert_eq!(err.status(), halfcar_core::Status::Diverged);
}

#[test]
fn dopri5_solves_the_harshest_sinusoid_and_agrees_with_rk4_at_a_hundredth_of_a_millisecond() {
    let dp = simulate(&harsh_sine_case(Method::Dopri5, 1e-4)).unwrap();
    let fine = simulate(&harsh_sine_case(Method::Rk4, 1e-5)).unwrap();
    let (a, b) = (dp.metrics.seat_acc_rms_m_s2, fine.metrics.seat_acc_rms_m_s2);
    assert!(a.is_finite() && a > 0.0);
    assert!((a - b).abs() / b < 1e-3, "{a} vs {b}");
}

fn sine_case(amplitude_m: f64, nonlinear: bool) -> Case {
    let mut case = Case::default();
    case.road = Road::Sine(SineRoad {
        amplitude_m,
        wavelength_m: 5.0,
        length_m: 30.0,
        ..SineRoad::default()
    });
    case.speed_kmh = 50.0;
    case.model.motor_unbalance = false;
    case.model.nonlinear = nonlinear;
    case.vehicle.battery.position_m = 2.5;
    case
}

#[test]
fn the_linear_model_responds_in_proportion_to_the_road() {
    let one = simulate(&sine_case(0.01, false))
        .unwrap()
        .metrics
        .seat_acc_rms_m_s2;
    let three = simulate(&sine_case(0.03, false))
        .unwrap()
        .metrics
        .seat_acc_rms_m_s2;
    assert!((three / one - 3.0).abs() < 1e-9, "{}", three / one);
    // the nonlinear model does not
    let one = simulate(&sine_case(0.01, true))
        .unwrap()
        .metrics
        .seat_acc_rms_m_s2;
    let three = simulate(&sine_case(0.03, true))
        .unwrap()
        .metrics
        .seat_acc_rms_m_s2;
    assert!((three / one - 3.0).abs() > 1e-4, "{}", three / one);
}

#[test]
fn without_cubic_terms_the_two_models_differ_only_by_the_small_angle_approximation() {
    let strip = |mut case: Case| {
        let v = &mut case.vehicle;
        v.seat.spring.cubic = 0.0;
        v.seat.damper.cubic = 0.0;
        for axle in [&mut v.front, &mut v.rear] {
            axle.suspension.spring.cubic = 0.0;
            axle.suspension.damper.cubic = 0.0;
            axle.tire.spring.cubic = 0.0;
            axle.tire.damper.cubic = 0.0;
            axle.motor.isolator.spring.cubic = 0.0;
            axle.motor.isolator.damper.cubic = 0.0;
        }
        case
    };
    let (outcome, history) =
        halfcar_core::simulate_with_history(&strip(sine_case(0.01, true))).unwrap();
    let exact = outcome.metrics.seat_acc_rms_m_s2;
    let linear = simulate(&sine_case(0.01, false))
        .unwrap()
        .metrics
        .seat_acc_rms_m_s2;
    // The kinematics differ by 1 − cos θ ≈ θ²/2 (and sin θ − θ ≈ θ³/6): relative differences of
    // order θ², no more, for the largest pitch θ the ride reaches.
    let theta = history
        .states
        .iter()
        .map(|x| x[dof::PITCH].abs())
        .fold(0.0, f64::max);
    let rel = (exact - linear).abs() / exact;
    assert!(
        rel < theta * theta,
        "{exact} vs {linear}: {rel:e} for θ = {theta}"
    );
    assert!(exact != linear);
}

#[test]
fn a_gentle_road_gives_identical_results_with_either_tire_contact() {
    let gentle = |contact| {
        let mut case = sine_case(0.005, true);
        case.model.tire_contact = contact;
        simulate(&case).unwrap().metrics
    };
    let bilateral = gentle(halfcar_core::TireContact::Bilateral);
    let unilateral = gentle(halfcar_core::TireContact::Unilateral);
    assert_eq!(bilateral.chassis.front_tire_lift_off_s, 0.0);
    assert_eq!(bilateral.chassis.rear_tire_lift_off_s, 0.0);
    assert_eq!(
        bilateral.seat_acc_rms_m_s2.to_bits(),
        unilateral.seat_acc_rms_m_s2.to_bits()
    );
    assert_eq!(bilateral, unilateral);
}

#[test]
fn over_the_thesis_humps_the_tyres_leave_the_road_and_a_unilateral_tyre_changes_the_ride() {
    let humps = |contact| {
        let mut case = Case::default();
        case.speed_kmh = 30.0;
        case.model.tire_contact = contact;
        simulate(&case).unwrap().metrics
    };
    let bilateral = humps(halfcar_core::TireContact::Bilateral);
    let unilateral = humps(halfcar_core::TireContact::Unilateral);
    // the bilateral tyre is in tension (it "pulls" on the road) for a good part of the ride
    assert!(
        bilateral.chassis.front_tire_lift_off_s > 0.5,
        "{:?}",
        bilateral.chassis
    );
    assert!(unilateral.chassis.front_tire_lift_off_s > 0.5);
    assert!((unilateral.seat_acc_rms_m_s2 - bilateral.seat_acc_rms_m_s2).abs() > 0.01);
}

#[test]
fn road_holding_metrics_vanish_on_a_flat_road() {
    let mut case = sine_case(0.0, true);
    case.model.motor_unbalance = false;
    let c = simulate(&case).unwrap().metrics.chassis;
    assert!(
        c.front_tire_load_rms_ratio < 1e-9 && c.rear_tire_load_rms_ratio < 1e-9,
        "{c:?}"
    );
    assert!(
        c.front_suspension_travel_max_m < 1e-12 && c.body_pitch_acc_rms_rad_s2 < 1e-9,
        "{c:?}"
    );
}
