//! Invariants over randomly drawn, valid vehicles (proptest).

use halfcar_core::model::dof;
use halfcar_core::ode::{rk4, Problem};
use halfcar_core::simulate::Ride;
use halfcar_core::{
    equilibrium, sweep, Case, Damper, Road, RoadInput, SeatOffset, SineRoad, Spring, State, Stop,
};
use proptest::prelude::*;

/// A valid vehicle: every mass, inertia and stiffness within a factor of about two of the
/// thesis' values, the battery anywhere from behind the rear axle to ahead of the front one.
fn vehicle_case() -> impl Strategy<Value = Case> {
    (
        (0.5..2.0f64, 0.5..2.0f64, 0.5..2.0f64, 0.5..2.0f64),
        (0.5..2.0f64, 0.5..2.0f64, 0.0..2.0f64, 0.0..2.0f64),
        (-0.4..3.1f64, 0.5..2.0f64, any::<bool>()),
    )
        .prop_map(
            |(
                (mass, inertia, suspension, tire),
                (seat, isolator, cubic, damping),
                (battery, unsprung, thesis),
            )| {
                let mut case = Case::default();
                let v = &mut case.vehicle;
                v.chassis.mass_kg *= mass;
                v.chassis.pitch_inertia_kg_m2 *= inertia;
                v.battery.position_m = battery;
                v.seat.spring =
                    Spring::new(v.seat.spring.linear * seat, v.seat.spring.cubic * cubic);
                v.seat.damper = Damper::new(
                    v.seat.damper.linear * damping,
                    v.seat.damper.cubic * damping,
                );
                for axle in [&mut v.front, &mut v.rear] {
                    axle.unsprung_mass_kg *= unsprung;
                    let s = &mut axle.suspension;
                    s.spring = Spring::new(s.spring.linear * suspension, s.spring.cubic * cubic);
                    s.damper = Damper::new(s.damper.linear * damping, s.damper.cubic * damping);
                    axle.tire.spring = Spring::new(
                        axle.tire.spring.linear * tire,
                        axle.tire.spring.cubic * cubic,
                    );
                    let i = &mut axle.motor.isolator;
                    i.spring = Spring::new(i.spring.linear * isolator, i.spring.cubic * cubic);
                }
                case.model.seat_offset = if thesis {
                    SeatOffset::Thesis
                } else {
                    SeatOffset::Signed
                };
                case
            },
        )
}

fn flat(case: &mut Case) {
    case.model.motor_unbalance = false;
    case.road = Road::Sine(SineRoad {
        amplitude_m: 0.0,
        length_m: 5.0,
        ..SineRoad::default()
    });
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn the_static_residual_vanishes(case in vehicle_case()) {
        prop_assert!(case.validate().is_ok());
        let car = case.model();
        let eq = equilibrium::solve(&car).unwrap();
        let xdot = car.derivative(0.0, &eq.state(), &RoadInput::default());
        // Accelerations below a micro-g: rounding of the forces, nothing more.
        prop_assert!(xdot.amax() < 1e-8, "{}", xdot);
    }

    #[test]
    fn a_flat_road_without_unbalance_keeps_the_car_at_equilibrium(mut case in vehicle_case()) {
        flat(&mut case);
        let car = case.model();
        let road = case.road_signal();
        let eq = equilibrium::solve(&car).unwrap().state();
        let ride = Ride { car: &car, road: &road };
        let mut worst = 0.0_f64;
        let t_end = 0.5;
        rk4::integrate(&ride, &Problem::new(eq, t_end), 1e-4, Stop::NEVER, |_, x, _| worst = worst.max((x - eq).amax())).unwrap();
        // What Newton's tolerance leaves of the static forces accelerates the car by at most
        // `a_eq`; over `t_end` no state may move by more than `a_eq t_end` (velocities; positions
        // move less), twice that for margin, above the rounding of the states themselves.
        let a_eq = car.derivative(0.0, &eq, &RoadInput::default()).amax();
        let allowed = 2.0 * a_eq * t_end + 1e-12;
        prop_assert!(worst <= allowed, "drift {worst:e} > {allowed:e} (a_eq = {a_eq:e})");
    }

    #[test]
    fn energy_never_increases_with_dampers_on_and_no_input(mut case in vehicle_case(), kick in -0.5..0.5f64) {
        flat(&mut case);
        let car = case.model();
        let road = case.road_signal();
        let ride = Ride { car: &car, road: &road };
        let mut x: State = equilibrium::solve(&car).unwrap().state();
        x[dof::VELOCITY + dof::BODY] += kick;
        x[dof::VELOCITY + dof::PITCH] -= 0.5 * kick;
        x[dof::VELOCITY + dof::SEAT] += 0.3;
        let mut energies = Vec::new();
        rk4::integrate(&ride, &Problem::new(x, 0.5), 1e-4, Stop::NEVER, |_, x, _| energies.push(car.energy(x))).unwrap();
        for w in energies.windows(2) {
            prop_assert!(w[1] <= w[0] + 1e-12 * w[0].abs(), "{} -> {}", w[0], w[1]);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4))]

    #[test]
    fn results_do_not_depend_on_the_thread_count(cases in proptest::collection::vec(vehicle_case(), 6)) {
        let cases: Vec<Case> = cases
            .into_iter()
            .map(|mut c| {
                c.road = Road::Sine(SineRoad { amplitude_m: 0.02, wavelength_m: 2.0, length_m: 5.0, name: None });
                c
            })
            .collect();
        let on = |threads: usize| {
            rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(|| sweep::run_all(&cases))
        };
        let one = on(1);
        let three = on(3);
        for (a, b) in one.iter().zip(&three) {
            let (a, b) = (a.as_ref().unwrap(), b.as_ref().unwrap());
            prop_assert_eq!(a.metrics.seat_acc_rms_m_s2.to_bits(), b.metrics.seat_acc_rms_m_s2.to_bits());
            prop_assert_eq!(a.stats, b.stats);
        }
    }
}
