//! The state machine and the ride it integrates.

use super::*;
use halfcar_core::model::dof;
use halfcar_core::simulate_with_history;
use halfcar_study::config::yaml::parse;
use std::path::Path;

const HUMPS: &str = "speed_kmh: 30\nroad: {kind: sine_squared, height_m: 0.12, count: 2, \
                     obstacle_length_m: 10, length_m: 20}\n";

fn instance(text: &str, interface: Interface) -> Instance {
    let setup = Setup::from_node_in(parse(text).unwrap(), Path::new(""), "<string>").unwrap();
    Instance::new(setup, interface)
}

fn reference(i: &Instance, name: &str) -> u32 {
    i.variables().reference_of(name).unwrap()
}

#[test]
fn co_simulation_at_the_solver_step_reproduces_the_ride() {
    let mut fmu = instance(HUMPS, Interface::CoSimulation);
    fmu.setup_experiment(0.0).unwrap();
    fmu.enter_initialization().unwrap();
    fmu.exit_initialization().unwrap();
    let case = fmu.setup.case().clone();
    let (_, history) = simulate_with_history(&case).unwrap();
    let seat = reference(&fmu, "a_seat_m_s2");
    let body = reference(&fmu, "y_body_m");
    let mut value = [0.0; 2];
    let mut t = 0.0;
    for k in 0..history.t.len() {
        if k > 0 {
            let step = history.t[k] - history.t[k - 1];
            fmu.do_step(t, step).unwrap();
            t += step;
        }
        fmu.get_real(&[seat, body], &mut value).unwrap();
        let expected = [
            history.accelerations[k][dof::SEAT],
            history.states[k][dof::BODY],
        ];
        for (got, want) in value.iter().zip(expected) {
            assert!(
                (got - want).abs() <= 1e-12 * want.abs().max(1e-3),
                "t = {}: {got} vs {want}",
                history.t[k]
            );
        }
    }
}

#[test]
fn calls_out_of_turn_and_unknown_references_are_errors_not_crashes() {
    let mut fmu = instance(HUMPS, Interface::CoSimulation);
    assert!(fmu.do_step(0.0, 1e-3).is_err());
    assert!(fmu.exit_initialization().is_err());
    let mut value = [0.0];
    assert!(fmu
        .get_real(&[reference(&fmu, "a_seat_m_s2")], &mut value)
        .is_err());
    assert!(fmu.get_real(&[100_000], &mut value).is_err());
    assert!(fmu
        .set_real(&[reference(&fmu, "a_seat_m_s2")], &[1.0])
        .is_err());
    assert!(fmu.enter_event_mode().is_err());
    fmu.enter_initialization().unwrap();
    assert!(fmu.enter_initialization().is_err());
    fmu.exit_initialization().unwrap();
    // A fixed parameter is fixed once the ride has started; a tunable one may change.
    let battery = reference(&fmu, "vehicle.battery.position_m");
    assert!(fmu.set_real(&[battery], &[1.0]).is_err());
    let damper = reference(&fmu, "vehicle.front.suspension.damper.linear");
    fmu.set_real(&[damper], &[4000.0]).unwrap();
    let error = fmu.set_real(&[damper], &[-1.0]).unwrap_err();
    assert!(
        error.0.contains("vehicle.front.suspension.damper.linear"),
        "{error}"
    );
    assert!(fmu.do_step(5.0, 1e-4).is_err(), "a gap in time");
    assert!(fmu.do_step(0.0, -1e-4).is_err());
    fmu.do_step(0.0, 1e-4).unwrap();
    fmu.terminate().unwrap();
    assert!(fmu.do_step(1e-4, 1e-4).is_err());
    fmu.reset();
    assert_eq!(fmu.phase(), Phase::Instantiated);
}

#[test]
fn model_exchange_gives_the_derivative_with_the_inputs() {
    let mut fmu = instance("road: {kind: external}\n", Interface::ModelExchange);
    fmu.enter_initialization().unwrap();
    fmu.exit_initialization().unwrap();
    fmu.enter_continuous_time_mode().unwrap();
    let mut x = [0.0; STATES];
    fmu.get_states(&mut x).unwrap();
    let mut dx = [1.0; STATES];
    fmu.get_derivatives(&mut dx).unwrap();
    // At rest on a level road.
    assert!(dx.iter().all(|v| v.abs() < 1e-9), "{dx:?}");
    let force = reference(&fmu, "front_force_n");
    let u = reference(&fmu, "u_front_m");
    fmu.set_real(&[force, u], &[1000.0, 0.01]).unwrap();
    fmu.get_derivatives(&mut dx).unwrap();
    let built = fmu.built.clone().unwrap();
    let expected = built.car.derivative_with_corner_forces(
        0.0,
        &State::from_column_slice(&x),
        &RoadInput {
            front: 0.01,
            ..RoadInput::default()
        },
        CornerForces {
            rear_n: 0.0,
            front_n: 1000.0,
        },
    );
    assert_eq!(&dx[..], expected.as_slice());
    assert!(fmu.set_states(&x[..13]).is_err());
    assert!(fmu.do_step(0.0, 1e-3).is_err());
}

#[test]
fn a_failed_step_leaves_only_reset_and_reset_starts_afresh() {
    let mut fmu = instance(HUMPS, Interface::CoSimulation);
    fmu.enter_initialization().unwrap();
    fmu.exit_initialization().unwrap();
    // A force no car survives: the state leaves the finite numbers within the step.
    let force = reference(&fmu, "front_force_n");
    fmu.set_real(&[force], &[1e300]).unwrap();
    let error = fmu.do_step(0.0, 1e-3).unwrap_err();
    assert!(error.0.contains("failed"), "{error}");
    assert_eq!(fmu.phase(), Phase::Failed);
    let mut value = [0.0];
    assert!(fmu
        .get_real(&[reference(&fmu, "a_seat_m_s2")], &mut value)
        .is_err());
    assert!(fmu.set_real(&[force], &[0.0]).is_err());
    assert!(fmu.do_step(0.0, 1e-3).is_err());
    fmu.reset();
    fmu.enter_initialization().unwrap();
    fmu.exit_initialization().unwrap();
    fmu.do_step(0.0, 1e-3).unwrap();
    // An internal error marks it failed in the same way.
    fmu.mark_failed();
    assert!(fmu.terminate().is_err());
}
