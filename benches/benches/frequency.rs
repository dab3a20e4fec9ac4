//! The frequency domain: one frequency response, one random-road case from its spectrum, and the
//! 1980-case random-road study (`configs/iso-roads.yaml`) by the spectral method.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use halfcar_core::frequency::{frequency_response, FrfInput, FrfSettings};
use halfcar_core::{simulate, sweep, Case, Iso8608Road, Method, Road};

fn random_road_case(class: &str, position_m: f64, speed_kmh: f64) -> Case {
    let mut case = Case {
        speed_kmh,
        road: Road::Iso8608(Iso8608Road {
            class: class.into(),
            length_m: 1000.0,
            ..Iso8608Road::default()
        }),
        ..Case::default()
    };
    case.vehicle.battery.position_m = position_m;
    case.solver.method = Method::Spectral;
    case.metrics.iso2631 = true;
    case
}

fn bench_frequency(c: &mut Criterion) {
    let mut group = c.benchmark_group("frequency");
    group.sample_size(20);
    let frequencies = FrfSettings::default().frequencies();
    let case = Case::default();
    group.bench_function("frf_400_points", |b| {
        b.iter(|| frequency_response(&case, FrfInput::Wheelbase, &frequencies).unwrap())
    });
    let spectral = random_road_case("C", 1.1, 60.0);
    group.bench_function("spectral_case_class_c_60kmh", |b| {
        b.iter(|| simulate(&spectral).unwrap())
    });
    group.finish();

    // The random-road study: 36 positions × 11 speeds × 5 classes.
    let mut cases = Vec::new();
    for i in 0..36 {
        for class in ["A", "B", "C", "D", "E"] {
            for s in 0..11 {
                let position_m = -0.4 + 0.1 * f64::from(i);
                cases.push(random_road_case(
                    class,
                    position_m,
                    20.0 + 10.0 * f64::from(s),
                ));
            }
        }
    }
    let mut group = c.benchmark_group("study");
    group.sample_size(10);
    group.throughput(Throughput::Elements(cases.len() as u64));
    group.bench_function("iso_roads_spectral_1980_cases", |b| {
        b.iter(|| sweep::run_all(&cases))
    });
    group.finish();
}

criterion_group!(benches, bench_frequency);
criterion_main!(benches);
