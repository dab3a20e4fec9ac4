//! The International Roughness Index (ASTM E1926): the average rectified suspension rate of the
//! "golden car" quarter model driven at 80 km/h over the profile, in m/km.
//!
//! The golden car, per unit sprung mass: tyre `k1 = 653 s⁻²`, suspension `k2 = 63.3 s⁻²`, damper
//! `c = 6.0 s⁻¹`, unsprung mass ratio `μ = 0.15`:
//! `ẍ_s = −k2 (x_s − x_u) − c (ẋ_s − ẋ_u)`,
//! `μ ẍ_u = k2 (x_s − x_u) + c (ẋ_s − ẋ_u) − k1 (x_u − y)`.
//! As the standard does, the model runs on slopes (the equations are linear, so differentiating
//! along the road maps heights to slopes): the input is the profile's slope averaged over a
//! 250 mm base, held over each sample interval, the state is advanced exactly by `e^{A Δt}`, and
//! it starts from the slope of the first 11 m (0.5 s at 80 km/h). The IRI is the mean of
//! `|x_s′ − x_u′|` over the samples, times 1000.

use nalgebra::{SMatrix, SVector};

/// The golden car's tyre stiffness per sprung mass, 1/s².
pub const K1: f64 = 653.0;
/// Its suspension stiffness per sprung mass, 1/s².
pub const K2: f64 = 63.3;
/// Its damping per sprung mass, 1/s.
pub const C: f64 = 6.0;
/// Its unsprung over sprung mass.
pub const MU: f64 = 0.15;
/// The simulated speed, m/s (80 km/h).
pub const SPEED_M_S: f64 = 80.0 / 3.6;
/// The moving-average base of the profile's slope, m.
pub const BASE_M: f64 = 0.25;
/// The length whose mean slope starts the model, m.
pub const START_M: f64 = 11.0;

/// The golden car's state matrix in `(x_s, ẋ_s, x_u, ẋ_u)` and its input column.
fn golden_car() -> (SMatrix<f64, 4, 4>, SVector<f64, 4>) {
    let a = SMatrix::<f64, 4, 4>::from_row_slice(&[
        0.0,
        1.0,
        0.0,
        0.0,
        -K2,
        -C,
        K2,
        C,
        0.0,
        0.0,
        0.0,
        1.0,
        K2 / MU,
        C / MU,
        -(K1 + K2) / MU,
        -C / MU,
    ]);
    let b = SVector::<f64, 4>::new(0.0, 0.0, 0.0, K1 / MU);
    (a, b)
}

/// The IRI (m/km) of the profile `heights` sampled every `dx` metres (at least two samples).
/// `dx` should be at most 0.25 m, as E1926 asks.
pub fn iri_m_km(heights: &[f64], dx: f64) -> f64 {
    if heights.len() < 2 || dx <= 0.0 {
        return 0.0;
    }
    // The slope averaged over the base: the difference quotient across it.
    let k = ((BASE_M / dx).round() as usize).max(1);
    let slopes: Vec<f64> = (0..heights.len().saturating_sub(k))
        .map(|i| (heights[i + k] - heights[i]) / (k as f64 * dx))
        .collect();
    if slopes.is_empty() {
        return 0.0;
    }
    let (a, b) = golden_car();
    let dt = dx / SPEED_M_S;
    let transition = (a * dt).exp();
    // Input held over the interval: ∫₀^Δt e^{Aτ} dτ B = A⁻¹ (e^{AΔt} − I) B.
    let held = a
        .try_inverse()
        .map(|inverse| inverse * (transition - SMatrix::<f64, 4, 4>::identity()) * b)
        .unwrap_or_else(|| b * dt);
    let start = ((START_M / dx).round() as usize).min(heights.len() - 1);
    let initial = if start > 0 {
        (heights[start] - heights[0]) / (start as f64 * dx)
    } else {
        slopes[0]
    };
    let mut z = SVector::<f64, 4>::new(initial, 0.0, initial, 0.0);
    let mut sum = 0.0;
    for &slope in &slopes {
        z = transition * z + held * slope;
        sum += (z[0] - z[2]).abs();
    }
    1000.0 * sum / slopes.len() as f64
}
