//! The hot loop, piece by piece: one derivative, one RK4 step, one Dormand–Prince step.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use halfcar_core::ode::dopri5::Dopri5;
use halfcar_core::ode::{embedded, rk4};
use halfcar_core::simulate::Ride;
use halfcar_core::{equilibrium, Case, OdeSystem};

fn bench_hot_loop(c: &mut Criterion) {
    let case = Case::default();
    let car = case.model();
    let road = case.road_signal();
    let ride = Ride {
        car: &car,
        road: &road,
    };
    let mut x = equilibrium::solve(&car).unwrap().state();
    x[12] += 0.1; // a moving state, so no branch is trivially zero
    let t = 0.37;
    let k1 = ride.rhs(t, &x);

    c.bench_function("derivative", |b| {
        b.iter(|| ride.rhs(black_box(t), black_box(&x)))
    });
    c.bench_function("rk4_step", |b| {
        b.iter(|| rk4::step(&ride, black_box(t), black_box(&x), black_box(&k1), 1e-4))
    });
    c.bench_function("dopri5_step", |b| {
        b.iter(|| {
            embedded::step::<14, 7, Dopri5, _>(
                &ride,
                black_box(t),
                black_box(&x),
                black_box(&k1),
                1e-3,
                t + 1e-3,
            )
        })
    });
}

criterion_group!(benches, bench_hot_loop);
criterion_main!(benches);
