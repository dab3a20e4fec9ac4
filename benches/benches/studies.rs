//! Whole cases of each study, and sweep throughput.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use halfcar_core::control::lqr::LqrDesign;
use halfcar_core::control::{Law, Switching};
use halfcar_core::lanes::lockstep::{simulate_lockstep, LANES};
use halfcar_core::{simulate, sweep, Case, Method, Road, SineRoad};

fn humps_case() -> Case {
    let mut case = Case::default();
    case.speed_kmh = 60.0;
    case.vehicle.battery.position_m = 1.1;
    case
}

fn sine_case(method: Method, amplitude_m: f64, wavelength_m: f64, speed_kmh: f64) -> Case {
    let mut case = Case::default();
    case.road = Road::Sine(SineRoad {
        amplitude_m,
        wavelength_m,
        ..SineRoad::default()
    });
    case.speed_kmh = speed_kmh;
    case.model.motor_unbalance = false;
    case.solver.method = method;
    case
}

fn bench_cases(c: &mut Criterion) {
    let mut group = c.benchmark_group("case");
    group.sample_size(10);
    group.bench_function("humps_rk4_60kmh", |b| {
        b.iter(|| simulate(&humps_case()).unwrap())
    });
    group.bench_function("sine_rk4_A0.02_l5_50kmh", |b| {
        b.iter(|| simulate(&sine_case(Method::Rk4, 0.02, 5.0, 50.0)).unwrap())
    });
    group.bench_function("sine_dopri5_A0.02_l5_50kmh", |b| {
        b.iter(|| simulate(&sine_case(Method::Dopri5, 0.02, 5.0, 50.0)).unwrap())
    });
    group.bench_function("sine_dopri5_harshest", |b| {
        b.iter(|| simulate(&sine_case(Method::Dopri5, 0.1, 0.2, 96.0)).unwrap())
    });
    // The same case at LANES battery positions, by each method: one after the other, then
    // together (RK4 in lock-step, Dormand–Prince with a clock per lane).
    for (method, name) in [(Method::Rk4, "rk4"), (Method::Dopri5, "dopri5")] {
        let positions: Vec<Case> = (0..LANES)
            .map(|l| {
                let mut case = sine_case(method, 0.02, 5.0, 50.0);
                case.vehicle.battery.position_m = 0.3 + 0.6 * l as f64;
                case
            })
            .collect();
        group.bench_function(format!("sine_{name}_positions_one_by_one"), |b| {
            b.iter(|| positions.iter().map(simulate).collect::<Vec<_>>())
        });
        group.bench_function(format!("sine_{name}_positions_together"), |b| {
            b.iter(|| simulate_lockstep(&positions))
        });
    }
    group.finish();

    // A controlled suspension in the lanes against the passive car, LANES battery positions of
    // the same sinusoid together (the LQR's designs, one per position, included).
    let mut group = c.benchmark_group("control");
    group.sample_size(10);
    for (law, switching) in [
        (Law::Passive, Switching::Continuous),
        (Law::Skyhook, Switching::Continuous),
        (Law::Skyhook, Switching::OnOff),
        (Law::ShAdd, Switching::OnOff),
        (Law::ActiveSkyhook, Switching::Continuous),
        (Law::Lqr, Switching::Continuous),
    ] {
        let positions: Vec<Case> = (0..LANES)
            .map(|l| {
                let mut case = sine_case(Method::Rk4, 0.02, 5.0, 50.0);
                case.vehicle.battery.position_m = 0.3 + 0.6 * l as f64;
                case.control.law = law;
                case.control.switching = switching;
                case.control.lqr.weights.seat_acc = 1.0;
                case.control.lqr.weights.suspension_travel = 1e4;
                case
            })
            .collect();
        group.bench_function(
            match (law, switching) {
                (Law::Skyhook, Switching::OnOff) => {
                    "sine_rk4_positions_together_skyhook_on_off".to_string()
                }
                _ => format!("sine_rk4_positions_together_{}", law.as_str()),
            },
            |b| b.iter(|| simulate_lockstep(&positions)),
        );
    }
    // One LQR design alone (equilibrium, linearisation, Riccati equation and closed-loop poles):
    // what each LQR case adds before it rides.
    let mut lqr = sine_case(Method::Rk4, 0.02, 5.0, 50.0);
    lqr.control.law = Law::Lqr;
    lqr.control.lqr.weights.seat_acc = 1.0;
    lqr.control.lqr.weights.suspension_travel = 1e4;
    let car = lqr.model();
    group.bench_function("lqr_design", |b| {
        b.iter(|| LqrDesign::of(&car, &lqr.control.lqr).unwrap())
    });
    group.finish();

    // One (A, λ, V) scenario of the sinusoid study: its 36 battery positions.
    let cases: Vec<Case> = (0..36)
        .map(|i| {
            let mut case = sine_case(Method::Dopri5, 0.03, 1.0, 50.0);
            case.vehicle.battery.position_m = -0.4 + 0.1 * i as f64;
            case
        })
        .collect();
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    group.throughput(Throughput::Elements(cases.len() as u64));
    group.bench_function("sine_dopri5_36_positions", |b| {
        b.iter(|| sweep::run_all(&cases))
    });
    let rk4_cases: Vec<Case> = cases
        .iter()
        .map(|c| {
            let mut c = c.clone();
            c.solver.method = Method::Rk4;
            c
        })
        .collect();
    group.bench_function("sine_rk4_36_positions", |b| {
        b.iter(|| sweep::run_all(&rk4_cases))
    });
    group.finish();
}

criterion_group!(benches, bench_cases);
criterion_main!(benches);
