//! The body's pitch sine and cosine, by polynomials for the small angles a car body sees.

use crate::lanes::Real;

/// `(sin θ, cos θ)`, by their Taylor polynomials for the small pitch angles a car body sees
/// (|θ| ≤ 0.2 rad: the truncation, below 10⁻¹⁸, is far under an ulp) and by the library beyond.
#[inline(always)]
pub fn small_angle_sin_cos(theta: f64) -> (f64, f64) {
    if theta.abs() > SMALL_ANGLE {
        return theta.sin_cos();
    }
    small_angle_polynomials(theta)
}

/// The largest |θ| [`small_angle_sin_cos`] takes by its polynomials, rad.
const SMALL_ANGLE: f64 = 0.2;

/// [`small_angle_sin_cos`] in every lane: the polynomials when every lane's angle is small (the
/// rule), the lane-by-lane function otherwise.
#[inline(always)]
pub(crate) fn small_angle_sin_cos_of<T: Real>(theta: T) -> (T, T) {
    if theta.all_within(SMALL_ANGLE) {
        small_angle_polynomials(theta)
    } else {
        theta.map2(small_angle_sin_cos)
    }
}

#[inline(always)]
fn small_angle_polynomials<T: Real>(theta: T) -> (T, T) {
    let c = T::splat;
    let x2 = theta * theta;
    // sin θ = θ (1 − θ²/3! + θ⁴/5! − … − θ¹⁰/11!), cos θ = 1 − θ²/2! + … + θ¹²/12!
    let sin = theta
        * (c(1.0)
            + x2 * (c(-1.0 / 6.0)
                + x2 * (c(1.0 / 120.0)
                    + x2 * (c(-1.0 / 5040.0)
                        + x2 * (c(1.0 / 362_880.0) + x2 * c(-1.0 / 39_916_800.0))))));
    let cos = c(1.0)
        + x2 * (c(-0.5)
            + x2 * (c(1.0 / 24.0)
                + x2 * (c(-1.0 / 720.0)
                    + x2 * (c(1.0 / 40_320.0)
                        + x2 * (c(-1.0 / 3_628_800.0) + x2 * c(1.0 / 479_001_600.0))))));
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_angle_sin_cos_agrees_with_the_library_to_an_ulp() {
        for k in -2000..=2000 {
            let theta = k as f64 * 1e-4 + 1.234e-7;
            let (s, c) = small_angle_sin_cos(theta);
            let (s_ref, c_ref) = theta.sin_cos();
            assert!(
                (s - s_ref).abs() <= 2.0 * f64::EPSILON * s_ref.abs(),
                "sin {theta}"
            );
            assert!((c - c_ref).abs() <= 2.0 * f64::EPSILON, "cos {theta}");
        }
        assert_eq!(small_angle_sin_cos(0.7), 0.7f64.sin_cos());
    }
}
