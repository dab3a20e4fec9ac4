//! The three embedded pairs behind `solver.method: dopri5 | tsit5 | vern6`: each one's observed
//! order of convergence, each one's accuracy and work on a hard published orbit, and each one
//! against RK4 at a hundredth of a millisecond on the half-car.

use halfcar_core::ode::dopri5::Dopri5;
use halfcar_core::ode::embedded::{self, AdaptiveOptions};
use halfcar_core::ode::tsit5::Tsit5;
use halfcar_core::ode::vern6::Vern6;
use halfcar_core::ode::{EmbeddedPair, Problem};
use halfcar_core::road::{Road, SineRoad};
use halfcar_core::stepping::{traits, with_pair, WithPair};
use halfcar_core::{simulate, Case, Method, OdeSystem, Stats, Stop};
use nalgebra::SVector;

/// A forced, damped Duffing oscillator, `x'' + 0.2 x' + x + x³ = 2 cos 2t` — the half-car's kind of
/// nonlinearity, smooth, and non-autonomous so that every elementary differential appears.
struct Duffing;

impl OdeSystem<2> for Duffing {
    fn rhs(&self, t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(
            y[1],
            2.0 * (2.0 * t).cos() - 0.2 * y[1] - y[0] - y[0].powi(3),
        )
    }
}

/// The state at t = 10 after `n` fixed steps of pair `P`.
fn fixed_steps<const S: usize, P: EmbeddedPair<S>>(n: usize) -> SVector<f64, 2> {
    let h = 10.0 / n as f64;
    let mut y = SVector::<f64, 2>::new(1.0, 0.0);
    let mut k1 = Duffing.rhs(0.0, &y);
    for i in 0..n {
        let t = i as f64 * h;
        let trial = embedded::step::<2, S, P, _>(&Duffing, t, &y, &k1, h, t + h);
        y = trial.y;
        k1 = trial.derivative;
    }
    y
}

/// The order observed between `n` and `2n` fixed steps over [0, 10], the errors taken against
/// 10240 steps.
fn observed_order<const S: usize, P: EmbeddedPair<S>>(n: usize) -> f64 {
    let reference = fixed_steps::<S, P>(10240);
    let error = |n: usize| (fixed_steps::<S, P>(n) - reference).amax();
    (error(n) / error(2 * n)).log2()
}

/// The order each pair is observed to converge at, from `n` fixed steps.
struct ObservedOrder(usize);

impl WithPair for ObservedOrder {
    type Output = f64;
    fn with<const S: usize, P: EmbeddedPair<S>>(self) -> f64 {
        observed_order::<S, P>(self.0)
    }
}

#[test]
fn each_pair_converges_at_the_order_its_method_declares() {
    // Each pair where its error lies between 1e-7 and 1e-10: past the larger steps' higher-order
    // terms, short of the rounding that accumulates over thousands of steps.
    for (method, n) in [
        (Method::Dopri5, 640),
        (Method::Tsit5, 320),
        (Method::Vern6, 160),
    ] {
        let declared = f64::from(traits(method).unwrap().order);
        let observed = with_pair(method, ObservedOrder(n)).unwrap();
        let name = method.as_str();
        if method == Method::Vern6 {
            // Verner chose the pair for sixth-order error constants so small that the
            // seventh-order terms still lead at these steps: at least six, short of eight.
            assert!(
                (declared - 0.3..declared + 1.5).contains(&observed),
                "{name}: observed order {observed}, declared {declared}"
            );
        } else {
            assert!(
                (observed - declared).abs() < 0.3,
                "{name}: observed order {observed}, declared {declared}"
            );
        }
    }
}

/// The Arenstorf orbit (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.0): periodic, so after one
/// period the exact solution is back at its start.
struct Arenstorf;

const MU: f64 = 0.012277471;
/// 17.0652165601579625588917206249 (Hairer, Nørsett & Wanner), as the nearest double.
const PERIOD: f64 = 17.065_216_560_157_964;

impl OdeSystem<4> for Arenstorf {
    fn rhs(&self, _t: f64, y: &SVector<f64, 4>) -> SVector<f64, 4> {
        let mu_p = 1.0 - MU;
        let d1 = ((y[0] + MU).powi(2) + y[1] * y[1]).powf(1.5);
        let d2 = ((y[0] - mu_p).powi(2) + y[1] * y[1]).powf(1.5);
        SVector::<f64, 4>::from([
            y[2],
            y[3],
            y[0] + 2.0 * y[3] - mu_p * (y[0] + MU) / d1 - MU * (y[0] - mu_p) / d2,
            y[1] - 2.0 * y[2] - mu_p * y[1] / d1 - MU * y[1] / d2,
        ])
    }
}

fn orbit<const S: usize, P: EmbeddedPair<S>>(tol: f64) -> (f64, Stats) {
    let y0 = SVector::<f64, 4>::from([0.994, 0.0, 0.0, -2.001_585_106_379_082_5]);
    let options = AdaptiveOptions {
        rtol: tol,
        atol: tol,
        max_steps: 1_000_000,
        initial_step: None,
    };
    let problem = Problem::new(y0, PERIOD);
    let (y, stats) = embedded::integrate::<4, S, P, _>(
        &Arenstorf,
        &problem,
        &options,
        Stop::NEVER,
        |_, _, _| {},
    )
    .unwrap();
    ((y - y0).amax(), stats)
}

#[test]
fn each_pair_closes_the_arenstorf_orbit_and_the_higher_order_with_fewer_derivatives() {
    let tol = 1e-10;
    let runs = [
        ("dopri5", orbit::<7, Dopri5>(tol)),
        ("tsit5", orbit::<7, Tsit5>(tol)),
        ("vern6", orbit::<9, Vern6>(tol)),
    ];
    for (name, (error, stats)) in &runs {
        // The orbit is notoriously sensitive near the moon: the error at its end is a few
        // thousand times the tolerance for a well-controlled integration.
        assert!(*error < 1e-5, "{name}: {error:e} after {stats:?}");
    }
    let evals = |i: usize| runs[i].1 .1.rhs_evals;
    assert!(
        evals(2) < evals(0),
        "vern6 {} vs dopri5 {}",
        evals(2),
        evals(0)
    );
}

fn harsh_sine(method: Method) -> Case {
    let mut case = Case::default();
    case.road = Road::Sine(SineRoad {
        amplitude_m: 0.1,
        wavelength_m: 0.2,
        ..SineRoad::default()
    });
    case.speed_kmh = 96.0;
    case.vehicle.battery.position_m = 1.5;
    case.solver.method = method;
    case.solver.step_s = 1e-5;
    case.solver.rtol = 1e-9;
    case.solver.atol = 1e-12;
    case
}

fn humps(method: Method) -> Case {
    let mut case = Case::default();
    case.vehicle.battery.position_m = 0.5;
    case.speed_kmh = 60.0;
    case.solver.method = method;
    case.solver.step_s = 1e-5;
    case.solver.rtol = 1e-9;
    case.solver.atol = 1e-12;
    case
}

#[test]
fn each_pair_agrees_with_rk4_at_a_hundredth_of_a_millisecond() {
    for case in [humps, harsh_sine] {
        let reference = simulate(&case(Method::Rk4)).unwrap().metrics;
        let runs: Vec<_> = Method::ADAPTIVE
            .iter()
            .map(|&method| (method, simulate(&case(method)).unwrap().metrics))
            .collect();
        for (method, m) in &runs {
            let name = method.as_str();
            // The seat RMS: the adaptive pairs integrate its square, RK4 averages its samples
            // (spec §7), which differ by some 1e-6 at 0.01 ms; the pairs agree to 1e-9 among
            // themselves.
            let (got, want) = (m.seat_acc_rms_m_s2, reference.seat_acc_rms_m_s2);
            let rel = (got - want).abs() / want;
            assert!(
                rel < 2e-6,
                "{name}: seat RMS {got} vs RK4 {want} ({rel:.1e})"
            );
            let first = runs[0].1.seat_acc_rms_m_s2;
            assert!(
                (got - first).abs() / first < 1e-9,
                "{name}: {got} vs dopri5 {first}"
            );
            // The pitch RMS is averaged over each method's own output points: the longer a
            // pair's steps, the coarser that sampling (5e-5 for Verner's, whose steps are longest).
            let (got, want) = (
                m.chassis.body_pitch_acc_rms_rad_s2,
                reference.chassis.body_pitch_acc_rms_rad_s2,
            );
            let rel = (got - want).abs() / want;
            assert!(
                rel < 5e-5,
                "{name}: pitch RMS {got} vs RK4 {want} ({rel:.1e})"
            );
        }
    }
}
