//! Sensitivity studies end to end (sampling, every sample ridden over its duty cycle on all
//! cores, the analysis): the shipped Sobol study of 10 factors, N = 1024 (12 288 samples of a
//! two-road duty cycle) from the roads' spectra, and the same factors over the thesis' humps in
//! the time domain (RK4 at 0.1 ms), N = 16 (192 samples), beside it.

use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use halfcar_core::sweep::Control;
use halfcar_design::sensitivity::{analyse, ride, samples, SensitivitySettings};
use halfcar_study::Study;

/// The humps of `configs/humps-thesis.yaml` at 30 km/h with the factors of
/// `configs/sensitivity.yaml`.
fn humps_study(shipped: &str, base_samples: usize) -> Study {
    let factors = &shipped[shipped.find("sensitivity:").expect("a sensitivity group")..];
    let factors = factors.replace("samples: 1024", &format!("samples: {base_samples}"));
    let text = format!(
        "model: {{seat_offset: signed, motor_unbalance: true}}\n\
         road: {{kind: sine_squared, height_m: 0.12, count: 14, obstacle_length_m: 70, length_m: 140}}\n\
         speed_kmh: 30\nsolver: {{method: rk4, step_s: 1.0e-4}}\nmetrics: {{iso2631: true}}\n{factors}"
    );
    Study::from_yaml(&text, "humps-sensitivity").expect("a valid study")
}

fn study_once(study: &Study, settings: &SensitivitySettings) -> usize {
    let drawn = samples(settings);
    let done = ride(
        study,
        settings,
        &drawn,
        Vec::new(),
        &Control::new(),
        &|| {},
        &|_| {},
    );
    let _ = analyse(settings, &drawn, &done.evaluated);
    done.evaluated.len()
}

fn bench_sensitivity(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/sensitivity.yaml");
    let shipped = std::fs::read_to_string(&path).expect("configs/sensitivity.yaml");
    let spectral = Study::from_file(&path).expect("a valid study");
    let spectral_settings = SensitivitySettings::of(&spectral).expect("valid settings");
    let humps = humps_study(&shipped, 16);
    let humps_settings = SensitivitySettings::of(&humps).expect("valid settings");

    let mut group = c.benchmark_group("sensitivity");
    group.sample_size(10);
    group.throughput(Throughput::Elements(spectral_settings.sample_count() as u64));
    group.bench_function("sobol_10_factors_n1024_spectral_duty_cycle", |b| {
        b.iter(|| study_once(&spectral, &spectral_settings))
    });
    group.throughput(Throughput::Elements(humps_settings.sample_count() as u64));
    group.bench_function("sobol_10_factors_n16_humps_rk4", |b| {
        b.iter(|| study_once(&humps, &humps_settings))
    });
    group.finish();
}

criterion_group!(benches, bench_sensitivity);
criterion_main!(benches);
