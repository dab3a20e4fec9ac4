//! The International Roughness Index against the golden car's closed-form steady state, and the
//! ISO 8608 class of generated roads recovered from their fitted spectrum.

use std::f64::consts::PI;

use halfcar_core::road::describe::describe;
use halfcar_core::road::iri::{iri_m_km, BASE_M, C, K1, K2, MU, SPEED_M_S};
use halfcar_core::{Iso8608Road, Road};
use nalgebra::Complex;

/// The golden car's suspension rate per road slope at `omega` (rad/s): `(X_s − X_u) / Y`, the
/// same for slopes as for heights (the model is linear).
fn suspension_gain(omega: f64) -> f64 {
    let jw = Complex::new(0.0, omega);
    let coupling = jw * C + K2;
    let a11 = jw * jw + coupling;
    let a22 = jw * jw * MU + coupling + K1;
    // [a11 −coupling; −coupling a22] (X_s, X_u) = (0, K1 Y)
    let det = a11 * a22 - coupling * coupling;
    let xs = coupling * K1 / det;
    let xu = a11 * K1 / det;
    (xs - xu).norm()
}

#[test]
fn the_iri_of_a_long_sinusoid_is_the_golden_cars_steady_state_within_two_percent() {
    let amplitude = 0.001;
    let dx = 0.05;
    for wavelength in [1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0] {
        let n = (2000.0 / dx) as usize;
        let heights: Vec<f64> = (0..=n)
            .map(|i| amplitude * (2.0 * PI * i as f64 * dx / wavelength).sin())
            .collect();
        let omega = 2.0 * PI * SPEED_M_S / wavelength;
        // The base's difference quotient of A sin(2πx/λ) has amplitude 2A |sin(πb/λ)| / b; the
        // mean of |sin| is 2/π.
        let slope = 2.0 * amplitude * (PI * BASE_M / wavelength).sin().abs() / BASE_M;
        let expected = 1000.0 * 2.0 / PI * suspension_gain(omega) * slope;
        let iri = iri_m_km(&heights, dx);
        println!("λ = {wavelength} m: {iri:.5} m/km, closed form {expected:.5}");
        assert!(
            (iri / expected - 1.0).abs() < 0.02,
            "λ = {wavelength} m: {iri:.4} m/km against {expected:.4}"
        );
    }
}

#[test]
fn a_level_or_evenly_sloping_road_has_no_roughness() {
    let flat = vec![0.02; 4000];
    assert_eq!(iri_m_km(&flat, 0.05), 0.0);
    // A 2 % grade: the model starts on it, so nothing moves.
    let grade: Vec<f64> = (0..4000).map(|i| 0.02 * 0.05 * i as f64).collect();
    assert!(iri_m_km(&grade, 0.05) < 1e-9);
}

#[test]
fn the_iri_does_not_depend_on_the_sampling_within_a_percent() {
    // A road of three waves: sampled every 5 cm and every 10 cm it is the same road.
    let height = |x: f64| {
        0.003 * (2.0 * PI * x / 1.7).sin()
            + 0.005 * (2.0 * PI * x / 4.3).sin()
            + 0.008 * (2.0 * PI * x / 13.0).cos()
    };
    let sample = |dx: f64| -> Vec<f64> {
        (0..=(1000.0 / dx) as usize)
            .map(|i| height(i as f64 * dx))
            .collect()
    };
    let (fine, coarse) = (
        iri_m_km(&sample(0.05), 0.05),
        iri_m_km(&sample(0.125), 0.125),
    );
    assert!(
        (fine / coarse - 1.0).abs() < 0.01,
        "{fine} against {coarse}"
    );
}

#[test]
fn the_class_of_generated_iso_8608_roads_is_recovered_from_their_fitted_spectrum() {
    // Each class's Gd(n0) is its geometric mean, a factor of two inside either bound, so the
    // fit must land within a factor of two: on the default 200 m road, for three seeds each.
    for class in ["A", "B", "C", "D", "E"] {
        for seed in 1..=3 {
            let road = Iso8608Road {
                class: class.into(),
                seed,
                ..Iso8608Road::default()
            };
            let want = road.gd_n0().unwrap();
            let d = describe(&Road::Iso8608(road));
            assert_eq!(d.iso8608_class, class, "seed {seed}: {d:?}");
            let ratio = d.psd_gd0_m3 / want;
            assert!(
                (0.7..1.4).contains(&ratio),
                "class {class}, seed {seed}: Gd0 ratio {ratio}"
            );
            assert_eq!(d.length_m, 200.0);
        }
    }
}
