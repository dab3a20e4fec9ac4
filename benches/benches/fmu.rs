//! The FMU's co-simulation step against the native ride: 1000 steps of 0.1 ms over the thesis'
//! humps at 30 km/h, by `fmi2DoStep`'s safe Rust (one communication step per solver step) and by
//! `halfcar run`'s RK4 loop. The bound: the FMU's step costs at most twice the native one
//! (FMPy's own overhead per step, in Python, comes on top).

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use halfcar_core::equilibrium;
use halfcar_core::ode::{rk4, Problem, Stop};
use halfcar_core::road::RecentRoad;
use halfcar_core::simulate::Ride;
use halfcar_fmi::instance::{Instance, Interface};
use halfcar_fmi::Setup;
use halfcar_study::config::yaml::parse;

const CONFIG: &str = "vehicle: {battery: {position_m: 1.1}}\nspeed_kmh: 30\n\
                      solver: {method: rk4, step_s: 0.0001}\n";
const STEPS: u64 = 1000;
const STEP_S: f64 = 1e-4;

fn bench_fmu(c: &mut Criterion) {
    let setup =
        Setup::from_node_in(parse(CONFIG).unwrap(), std::path::Path::new(""), "<bench>").unwrap();
    let case = setup.case().clone();
    let car = case.model();
    let signal = case.road_signal();
    let breakpoints = signal.breakpoints();
    let rest = equilibrium::solve(&car).unwrap().state();

    let mut group = c.benchmark_group("fmu");
    group.sample_size(30);
    group.throughput(Throughput::Elements(STEPS));
    group.bench_function("native_rk4_1000_steps", |b| {
        b.iter(|| {
            let road = RecentRoad::new(&signal);
            let ride = Ride {
                car: &car,
                road: &road,
            };
            let problem = Problem::new(rest, STEPS as f64 * STEP_S).with_breakpoints(&breakpoints);
            rk4::integrate(&ride, &problem, STEP_S, Stop::NEVER, |_, _, _| {}).unwrap()
        })
    });
    group.bench_function("fmi2_do_step_1000_steps", |b| {
        // Each iteration rides the same first 0.1 s from rest; the instance is made outside the
        // timing.
        let initialised = || {
            let mut fmu = Instance::new(setup.clone(), Interface::CoSimulation);
            fmu.enter_initialization().unwrap();
            fmu.exit_initialization().unwrap();
            fmu
        };
        b.iter_batched(
            initialised,
            |mut fmu| {
                let mut t = 0.0;
                for _ in 0..STEPS {
                    fmu.do_step(t, STEP_S).unwrap();
                    t += STEP_S;
                }
                fmu
            },
            BatchSize::SmallInput,
        )
    });
    group.finish();
}

criterion_group!(benches, bench_fmu);
criterion_main!(benches);
