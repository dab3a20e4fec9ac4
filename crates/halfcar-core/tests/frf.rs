//! The frequency response of the linearised model against the steady state of time-domain runs
//! over 1 mm sinusoids: amplitude and phase at twenty frequencies from 0.5 to 50 Hz, for every
//! ride output, on the nonlinear model (within 1 %) and on the linear one (within 0.05 %, the
//! integration and the fit alone).

use std::f64::consts::PI;

use halfcar_core::comfort::weight_samples;
use halfcar_core::control::Law;
use halfcar_core::frequency::{frequency_response, FrfInput, Linearised, Track, FRF_OUTPUTS};
use halfcar_core::model::dof;
use halfcar_core::{simulate_with_history, Case, Road, SineRoad};
use nalgebra::Complex;

const AMPLITUDE_M: f64 = 0.001;
const SPEED_KMH: f64 = 30.0;
const STEP_S: f64 = 1e-4;

fn sine_case(f_hz: f64, nonlinear: bool, duration_s: f64) -> Case {
    let mut case = Case {
        speed_kmh: SPEED_KMH,
        ..Case::default()
    };
    let v = case.speed_m_s();
    case.road = Road::Sine(SineRoad {
        name: None,
        amplitude_m: AMPLITUDE_M,
        wavelength_m: v / f_hz,
        length_m: v * duration_s,
    });
    case.model.motor_unbalance = false;
    case.model.nonlinear = nonlinear;
    case.solver.step_s = STEP_S;
    case
}

/// The slowest decay rate `min(−Re λ)` of the linearised model, 1/s.
fn slowest_decay(case: &Case) -> f64 {
    let model = Linearised::of(&case.controlled_model().unwrap()).unwrap();
    model
        .a
        .complex_eigenvalues()
        .iter()
        .map(|l| -l.re)
        .fold(f64::INFINITY, f64::min)
}

/// The complex amplitude `H` of `signal ≈ Im(H A e^{jωt})` by least squares over the samples from
/// `start`: the fit of `a sin ωt + b cos ωt` over whole periods gives `H = (a + j b) / A`.
fn fitted_gain(t: &[f64], signal: &[f64], f_hz: f64, start: usize) -> Complex<f64> {
    let omega = 2.0 * PI * f_hz;
    let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&ti, &y) in t[start..].iter().zip(&signal[start..]) {
        let (s, c) = (omega * ti).sin_cos();
        ss += s * s;
        sc += s * c;
        cc += c * c;
        ys += y * s;
        yc += y * c;
    }
    let det = ss * cc - sc * sc;
    let a = (ys * cc - yc * sc) / det;
    let b = (yc * ss - ys * sc) / det;
    Complex::new(a, b) / AMPLITUDE_M
}

/// The largest relative difference, over every output, between the time-domain steady state and
/// the frequency response at `f_hz`.
fn worst_difference(f_hz: f64, nonlinear: bool) -> (f64, &'static str) {
    worst_difference_under(f_hz, nonlinear, (0.0, 0.0))
}

/// [`worst_difference`] under tyres with contact patches of `(front, rear)` metres.
fn worst_difference_under(
    f_hz: f64,
    nonlinear: bool,
    footprints_m: (f64, f64),
) -> (f64, &'static str) {
    worst_difference_of(f_hz, nonlinear, &|case| {
        case.vehicle.front.tire.footprint_m = footprints_m.0;
        case.vehicle.rear.tire.footprint_m = footprints_m.1;
    })
}

/// [`worst_difference`] of the case that `adjust` makes of the sinusoid's.
fn worst_difference_of(
    f_hz: f64,
    nonlinear: bool,
    adjust: &dyn Fn(&mut Case),
) -> (f64, &'static str) {
    let on_patches = |mut case: Case| {
        adjust(&mut case);
        case
    };
    let probe = on_patches(sine_case(f_hz, nonlinear, 1.0));
    // Fifteen time constants of the slowest mode: its transient is below 1e-6 of itself.
    let settle_s = (15.0 / slowest_decay(&probe)).max(4.0);
    let periods = (2.0 * f_hz).ceil().max(2.0);
    let window_s = periods / f_hz;
    let case = on_patches(sine_case(f_hz, nonlinear, settle_s + window_s));
    let (outcome, history) = simulate_with_history(&case).unwrap();
    let car = case.controlled_model().unwrap();
    let static_state = outcome.equilibrium.state();
    let (static_suspension, static_tires) =
        car.suspension_and_tires(&static_state, &halfcar_core::RoadInput::default());
    let column = |f: &dyn Fn(usize) -> f64| (0..history.t.len()).map(f).collect::<Vec<f64>>();
    let seat = column(&|i| history.accelerations[i][dof::SEAT]);
    let seat_wk = weight_samples(&seat, 1.0 / STEP_S);
    let travel_and_load = |i: usize| car.suspension_and_tires(&history.states[i], &history.road[i]);
    let signals: [Vec<f64>; 8] = [
        seat,
        seat_wk,
        column(&|i| history.accelerations[i][dof::BODY]),
        column(&|i| history.accelerations[i][dof::PITCH]),
        column(&|i| travel_and_load(i).0[1] - static_suspension[1]),
        column(&|i| travel_and_load(i).0[0] - static_suspension[0]),
        column(&|i| -(travel_and_load(i).1[1] - static_tires[1])),
        column(&|i| -(travel_and_load(i).1[0] - static_tires[0])),
    ];
    let start = history
        .t
        .iter()
        .position(|&t| t >= settle_s - 1e-9)
        .unwrap();
    let expected = frequency_response(&case, FrfInput::Wheelbase, &[f_hz]).unwrap()[0];
    let mut worst = (0.0, "");
    for (k, signal) in signals.iter().enumerate() {
        let measured = fitted_gain(&history.t, signal, f_hz, start);
        let difference = (measured - expected[k]).norm() / expected[k].norm();
        if difference > worst.0 {
            worst = (difference, FRF_OUTPUTS[k].0);
        }
    }
    worst
}

fn twenty_frequencies() -> Vec<f64> {
    halfcar_core::frequency::log_spaced(0.5, 50.0, 20)
}

#[test]
fn the_frequency_response_is_the_nonlinear_models_steady_state_within_one_percent() {
    for f in twenty_frequencies() {
        let (difference, output) = worst_difference(f, true);
        assert!(
            difference < 0.01,
            "{f:.3} Hz: {output} differs by {:.3} %",
            100.0 * difference
        );
    }
}

#[test]
fn the_frequency_response_is_the_linear_models_steady_state() {
    for f in twenty_frequencies() {
        let (difference, output) = worst_difference(f, false);
        assert!(
            difference < 5e-4,
            "{f:.3} Hz: {output} differs by {:.4} %",
            100.0 * difference
        );
    }
}

#[test]
fn under_contact_patches_the_frequency_response_is_the_linear_models_steady_state() {
    // Patches of 15 cm in front and 25 cm behind: each tyre's input is the road's mean over its
    // patch in the time domain and `sinc(f L / V)` times the road in the frequency domain.
    for f in twenty_frequencies() {
        let (difference, output) = worst_difference_under(f, false, (0.15, 0.25));
        assert!(
            difference < 5e-4,
            "{f:.3} Hz: {output} differs by {:.4} %",
            100.0 * difference
        );
    }
}

#[test]
fn the_closed_loop_frequency_response_of_a_linear_law_is_its_steady_state() {
    // The linear model, so that the only thing between the two is the control: its closed loop
    // in the frequency domain and its feedback in the time domain.
    let skyhook = |case: &mut Case| {
        case.control.law = Law::ActiveSkyhook;
        case.control.c_sky = 3000.0;
    };
    let lqr = |case: &mut Case| {
        case.control.law = Law::Lqr;
        let w = &mut case.control.lqr.weights;
        w.seat_acc = 1.0;
        w.body_pitch_acc = 0.3;
        w.suspension_travel = 1e4;
        w.tire_deflection = 1e5;
    };
    for (law, adjust) in [
        ("active_skyhook", &skyhook as &dyn Fn(&mut Case)),
        ("lqr", &lqr),
    ] {
        for f in [1.0, 3.0, 10.0] {
            let (difference, output) = worst_difference_of(f, false, adjust);
            eprintln!("{law}, {f} Hz: worst {output}, {:.5} %", 100.0 * difference);
            assert!(
                difference < 5e-3,
                "{law}, {f} Hz: {output} differs by {:.4} %",
                100.0 * difference
            );
        }
    }
}

/// The steady amplitude of the seat's acceleration on a sinusoid of wavelength `wavelength_m`
/// under patches of `footprint_m` on both tyres.
fn steady_seat_gain(wavelength_m: f64, footprint_m: f64) -> f64 {
    let v = SPEED_KMH / 3.6;
    let f_hz = v / wavelength_m;
    let probe = sine_case(f_hz, false, 1.0);
    let settle_s = (15.0 / slowest_decay(&probe)).max(4.0);
    let window_s = (2.0 * f_hz).ceil().max(2.0) / f_hz;
    let mut case = sine_case(f_hz, false, settle_s + window_s);
    case.vehicle.front.tire.footprint_m = footprint_m;
    case.vehicle.rear.tire.footprint_m = footprint_m;
    let (_, history) = simulate_with_history(&case).unwrap();
    let seat: Vec<f64> = history.accelerations.iter().map(|a| a[dof::SEAT]).collect();
    let start = history
        .t
        .iter()
        .position(|&t| t >= settle_s - 1e-9)
        .unwrap();
    fitted_gain(&history.t, &seat, f_hz, start).norm()
}

#[test]
fn a_patch_scales_the_steady_seat_response_by_sinc_of_patch_over_wavelength() {
    let footprint_m = 0.15;
    for wavelength_m in halfcar_core::frequency::log_spaced(0.2, 20.0, 9) {
        let ratio =
            steady_seat_gain(wavelength_m, footprint_m) / steady_seat_gain(wavelength_m, 0.0);
        let want = halfcar_core::road::sinc(footprint_m / wavelength_m).abs();
        assert!(
            (ratio / want - 1.0).abs() < 0.005,
            "λ = {wavelength_m:.3} m: the patch passes {ratio:.5}, sinc(L/λ) is {want:.5}"
        );
    }
}

#[test]
fn a_single_axle_input_needs_no_speed_and_the_wheelbase_input_is_their_delayed_sum() {
    let mut case = Case::default();
    case.model.motor_unbalance = false;
    let frequencies = twenty_frequencies();
    let both = frequency_response(&case, FrfInput::Wheelbase, &frequencies).unwrap();
    let front = frequency_response(&case, FrfInput::Front, &frequencies).unwrap();
    let rear = frequency_response(&case, FrfInput::Rear, &frequencies).unwrap();
    let delay_s = case.vehicle.wheelbase_m / case.speed_m_s();
    for (i, f) in frequencies.iter().enumerate() {
        let lag = Complex::from_polar(1.0, -2.0 * PI * f * delay_s);
        for k in 0..FRF_OUTPUTS.len() {
            let sum = front[i][k] + rear[i][k] * lag;
            assert!((sum - both[i][k]).norm() <= 1e-9 * both[i][k].norm().max(1e-12));
        }
    }
    case.speed_kmh = 90.0;
    assert_eq!(
        frequency_response(&case, FrfInput::Front, &frequencies).unwrap(),
        front
    );
}

#[test]
fn at_low_frequency_the_car_follows_the_road() {
    // Far below every mode the car rides the road rigidly: each mass rises with it, the springs
    // do not deflect, the accelerations vanish like ω².
    let case = Case::default();
    let g = &frequency_response(&case, FrfInput::Front, &[1e-4]).unwrap()[0];
    let travel = g[4].norm();
    assert!(g[0].norm() < 1e-5 && travel < 1e-6, "{g:?}");
}

#[test]
fn the_hessenberg_response_is_the_factorised_one() {
    let mut case = Case::default();
    case.vehicle.battery.position_m = 2.1;
    let model = Linearised::of(&case.model()).unwrap();
    for f in halfcar_core::frequency::log_spaced(0.05, 200.0, 60) {
        let omega = 2.0 * PI * f;
        let track = Track {
            delay_s: 0.3,
            ..Track::default()
        };
        let u = FrfInput::Wheelbase.amplitude(omega, &track);
        let exact = model.state_response(omega, &u).unwrap();
        let fast = model.response(omega, &u).unwrap();
        let scale = exact.iter().map(|c| c.norm()).fold(0.0, f64::max);
        for i in 0..14 {
            assert!(
                (exact[i] - fast[i]).norm() <= 1e-11 * scale,
                "{f} Hz, state {i}: {} against {}",
                fast[i],
                exact[i]
            );
        }
    }
}
