//! Bump and rebound stops: a linear stop without clearance is a stiffer suspension, a ride with
//! stops and no damping keeps its energy, lanes ride stops exactly as single cases, the adaptive
//! pairs meet a stop without collapsing their steps, and the results report the stop as met.

use halfcar_core::end_stop::EndStop;
use halfcar_core::model::dof;
use halfcar_core::modes::modes;
use halfcar_core::ode::{rk4, Problem};
use halfcar_core::simulate::Ride;
use halfcar_core::sweep::run_all;
use halfcar_core::{
    equilibrium, simulate, simulate_with_history, Case, Damper, Method, Road, SineRoad,
    SineSquaredRoad, State, Stop,
};

fn stop(clearance_m: f64, stiffness_n_m: f64, exponent: f64) -> Option<EndStop> {
    Some(EndStop {
        clearance_m,
        stiffness_n_m,
        exponent,
    })
}

/// The humps at 30 km/h, 40 m of them.
fn humps() -> Case {
    let mut case = Case {
        speed_kmh: 30.0,
        road: Road::SineSquared(SineSquaredRoad {
            count: 4,
            obstacle_length_m: 20.0,
            length_m: 40.0,
            ..SineSquaredRoad::default()
        }),
        ..Case::default()
    };
    case.vehicle.battery.position_m = 2.1;
    case
}

#[test]
fn linear_stops_without_clearance_on_both_sides_are_a_stiffer_suspension() {
    let k_stop = 15_000.0;
    let mut stops = humps();
    stops.model.nonlinear = false;
    let mut stiffer = stops.clone();
    for axle in [&mut stops.vehicle.front, &mut stops.vehicle.rear] {
        axle.suspension.bump_stop = stop(0.0, k_stop, 1.0);
        axle.suspension.rebound_stop = stop(0.0, k_stop, 1.0);
    }
    for axle in [&mut stiffer.vehicle.front, &mut stiffer.vehicle.rear] {
        axle.suspension.spring.linear += k_stop;
    }
    // The modes of the linearised model: the stops' stiffness is the suspension's k more.
    let (a, b) = (
        modes(&stops.model()).unwrap(),
        modes(&stiffer.model()).unwrap(),
    );
    for (m, n) in a.iter().zip(&b) {
        assert!(
            (m.frequency_hz / n.frequency_hz - 1.0).abs() < 1e-12,
            "{} Hz against {} Hz",
            m.frequency_hz,
            n.frequency_hz
        );
        assert!((m.damping_ratio - n.damping_ratio).abs() < 1e-12);
    }
    // The ride about each equilibrium: the same accelerations and travels.
    let (a, b) = (simulate(&stops).unwrap(), simulate(&stiffer).unwrap());
    let figures = |o: &halfcar_core::Outcome| {
        let c = &o.metrics.chassis;
        [
            o.metrics.seat_acc_rms_m_s2,
            o.metrics.seat_acc_peak_m_s2,
            c.body_pitch_acc_rms_rad_s2,
            c.front_suspension_travel_rms_m,
            c.rear_suspension_travel_max_m,
            c.front_tire_load_rms_ratio,
            c.battery_acc_rms_m_s2,
        ]
    };
    for (x, y) in figures(&a).iter().zip(figures(&b)) {
        assert!((x / y - 1.0).abs() < 1e-10, "{x} against {y}");
    }
    // Both stops are met all the time (zero clearance), and bear the travel's force.
    let front = a.metrics.chassis.front_bump_stop.unwrap();
    assert!(front.contact_s > 0.0 && front.force_max_n > 0.0);
}

/// The default vehicle without a damper or unbalance, on a flat road, with progressive stops
/// close to the static position on both suspensions.
fn conservative_with_stops() -> Case {
    let mut case = Case {
        road: Road::Sine(SineRoad {
            amplitude_m: 0.0,
            ..SineRoad::default()
        }),
        ..Case::default()
    };
    case.model.motor_unbalance = false;
    let v = &mut case.vehicle;
    let none = Damper::new(0.0, 0.0);
    v.seat.damper = none;
    for axle in [&mut v.front, &mut v.rear] {
        axle.suspension.damper = none;
        axle.tire.damper = none;
        axle.motor.isolator.damper = none;
        axle.suspension.bump_stop = stop(0.004, 4.0e7, 2.0);
        axle.suspension.rebound_stop = stop(0.006, 2.0e5, 1.0);
    }
    case
}

/// The largest drift of the energy over a free ride of 5 s from a perturbed equilibrium, over the
/// energy of the perturbation; and how long the suspensions spent on a stop.
fn energy_drift(h: f64) -> (f64, f64) {
    let case = conservative_with_stops();
    let car = case.model();
    let rest = equilibrium::solve(&car).unwrap().state();
    let mut x0: State = rest;
    x0[dof::BODY] += 0.012;
    x0[dof::PITCH] -= 0.006;
    x0[dof::VELOCITY + dof::FRONT_UNSPRUNG] += 0.3;
    let road = case.road_signal();
    let ride = Ride {
        car: &car,
        road: &road,
    };
    let (mut first, mut drift, mut on_stop) = (f64::NAN, 0.0_f64, 0.0);
    rk4::integrate(&ride, &Problem::new(x0, 5.0), h, Stop::NEVER, |_, x, _| {
        let e = car.energy(x);
        if first.is_nan() {
            first = e;
        }
        drift = drift.max((e - first).abs());
        let [(rb, rr), (fb, fr)] = car.end_stop_forces(car.suspension_deflections(x));
        if rb + rr + fb + fr > 0.0 {
            on_stop += h;
        }
    })
    .unwrap();
    (drift / (first - car.energy(&rest)), on_stop)
}

#[test]
fn without_damping_a_ride_on_its_stops_keeps_its_energy() {
    let (coarse, on_stop) = energy_drift(1e-4);
    assert!(
        on_stop > 0.5,
        "the suspensions met their stops for {on_stop} s"
    );
    let (fine, _) = energy_drift(2.5e-5);
    // The stops' forces are continuous (and the bump stop's slope too): RK4 keeps the energy to
    // its own error, which falls as the step does.
    println!("energy drift over the perturbation: {coarse:e} at 0.1 ms, {fine:e} at 25 µs");
    assert!(
        coarse < 2e-5,
        "drift {coarse:e} of the perturbation at 0.1 ms"
    );
    assert!(
        fine < coarse / 8.0,
        "drift {fine:e} at 25 µs against {coarse:e}"
    );
}

#[test]
fn lanes_ride_stops_exactly_as_single_cases() {
    for method in [Method::Rk4, Method::Dopri5, Method::Vern6] {
        let cases: Vec<Case> = (0..8)
            .map(|i| {
                let mut case = humps();
                case.solver.method = method;
                case.vehicle.battery.position_m = -0.2 + 0.4 * f64::from(i);
                case.vehicle.front.suspension.bump_stop = stop(0.05, 3.0e6, 2.0);
                case.vehicle.rear.suspension.rebound_stop = stop(0.03, 2.0e5, 1.0);
                case
            })
            .collect();
        for (case, grouped) in cases.iter().zip(run_all(&cases)) {
            let grouped = grouped.unwrap();
            assert_eq!(grouped, simulate(case).unwrap(), "{method:?}");
            assert!(grouped.metrics.chassis.front_bump_stop.unwrap().contact_s > 0.0);
        }
    }
}

#[test]
fn the_adaptive_pairs_meet_a_stop_without_collapsing_their_steps() {
    for method in [Method::Dopri5, Method::Tsit5, Method::Vern6] {
        let mut free = humps();
        free.solver.method = method;
        let mut stopped = free.clone();
        for axle in [&mut stopped.vehicle.front, &mut stopped.vehicle.rear] {
            axle.suspension.bump_stop = stop(0.04, 3.0e6, 2.0);
            axle.suspension.rebound_stop = stop(0.04, 3.0e5, 1.0);
        }
        let (a, b) = (simulate(&free).unwrap(), simulate(&stopped).unwrap());
        let c = &b.metrics.chassis;
        let contact: f64 = [
            c.front_bump_stop,
            c.rear_bump_stop,
            c.front_rebound_stop,
            c.rear_rebound_stop,
        ]
        .iter()
        .map(|s| s.unwrap().contact_s)
        .sum();
        println!(
            "{method:?}: {} steps ({} rejected) without stops, {} ({} rejected) with them, {contact:.3} s on a stop",
            a.stats.steps, a.stats.rejected, b.stats.steps, b.stats.rejected
        );
        assert!(
            contact > 0.1,
            "{method:?}: the stops were met for {contact} s"
        );
        assert!(
            b.stats.steps <= 2 * a.stats.steps,
            "{method:?}: {} steps with stops against {} without",
            b.stats.steps,
            a.stats.steps
        );
    }
}

#[test]
fn a_stops_peak_force_is_its_law_at_the_largest_travel_onto_it() {
    let mut case = humps();
    let (clearance, k, n) = (0.06, 2.0e6, 2.5);
    case.vehicle.front.suspension.bump_stop = stop(clearance, k, n);
    case.vehicle.front.suspension.rebound_stop = stop(0.5, 1.0e5, 1.0);
    // The deepest compression of the front suspension at the output points of a ride.
    let deepest = |case: &Case| {
        let (outcome, history) = simulate_with_history(case).unwrap();
        let car = case.model();
        let rest = car.suspension_deflections(&outcome.equilibrium.state()).1;
        let compression = history
            .states
            .iter()
            .map(|x| rest - car.suspension_deflections(x).1)
            .fold(f64::NEG_INFINITY, f64::max);
        (outcome, compression)
    };
    let (_, free) = deepest(&humps());
    let (o, compression) = deepest(&case);
    let met = o.metrics.chassis.front_bump_stop.unwrap();
    assert!(met.contact_s > 0.0, "{met:?}");
    // The peak force at the output points is the law at the deepest compression there. The stop
    // lowers that compression below the free ride's, never below its clearance.
    assert!(
        compression > clearance && compression < free,
        "{compression} m, {free} m free"
    );
    assert!((met.force_max_n / (k * (compression - clearance).powf(n)) - 1.0).abs() < 1e-9);
    // A stop out of reach is never met; an axle without one reports none.
    let rebound = o.metrics.chassis.front_rebound_stop.unwrap();
    assert_eq!((rebound.contact_s, rebound.force_max_n), (0.0, 0.0));
    assert!(o.metrics.chassis.rear_bump_stop.is_none());
}
