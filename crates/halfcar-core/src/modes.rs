//! Vibration modes: the model linearised at its static equilibrium (analytic Jacobian), its
//! eigenvalues as natural frequencies and damping ratios, and the coordinate each mode moves most.

use nalgebra::{Complex, SMatrix, SVector};
use serde::Serialize;

use crate::equilibrium::{self, deflection_gradient, residual_and_jacobian, Equilibrium};
use crate::model::{dof, HalfCar};
use crate::Error;

/// The state matrix of the linearised model.
pub type StateMatrix = SMatrix<f64, 14, 14>;

/// Names of the coordinates as a mode's dominant one.
pub const DOMINANT_NAMES: [&str; 7] = [
    "rear_motor",
    "front_motor",
    "rear_unsprung",
    "front_unsprung",
    "seat",
    "body_heave",
    "body_pitch",
];

/// One mode of vibration.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mode {
    /// Undamped natural frequency `|λ| / 2π`, Hz.
    pub frequency_hz: f64,
    /// Damping ratio `−Re λ / |λ|`.
    pub damping_ratio: f64,
    /// The coordinate holding most of the mode's kinetic energy (`m_i |φ_i|²`).
    pub dominant: &'static str,
}

/// `A = ∂ẋ/∂x` at the static equilibrium (no road, no unbalance): `[[0, I], [M⁻¹ J, −M⁻¹ C]]` with
/// `J` the static Jacobian of equilibrium.rs and `C = Dᵀ diag(c) D` the linear damping.
pub fn state_matrix(car: &HalfCar, eq: &Equilibrium) -> StateMatrix {
    let q = eq.coordinates;
    let (_, mut jacobian) = residual_and_jacobian(car, &q);
    let (_, cos_theta) = car.pitch_sin_cos(q[dof::PITCH]);
    let d = deflection_gradient(car, cos_theta);
    // The suspensions' stops, off at rest, stiffen small oscillations only where one is met
    // there (end_stop.rs); their force at rest is zero, so no geometric term follows.
    let [rear_stops, front_stops] = car.end_stops();
    let mut stop_stiffness = SVector::<f64, 7>::zeros();
    stop_stiffness[0] = rear_stops.stiffness_at_rest();
    stop_stiffness[1] = front_stops.stiffness_at_rest();
    if stop_stiffness.iter().any(|&k| k != 0.0) {
        jacobian -= d.transpose() * SMatrix::<f64, 7, 7>::from_diagonal(&stop_stiffness) * d;
    }
    let c = SVector::<f64, 7>::from([
        car.rear_suspension.damper.linear,
        car.front_suspension.damper.linear,
        car.rear_isolator.damper.linear,
        car.front_isolator.damper.linear,
        car.rear_tire.damper.linear,
        car.front_tire.damper.linear,
        car.seat.damper.linear,
    ]);
    let damping = d.transpose() * SMatrix::<f64, 7, 7>::from_diagonal(&c) * d;
    let masses = car.masses();
    let mut a = StateMatrix::zeros();
    for i in 0..7 {
        a[(i, 7 + i)] = 1.0;
        for j in 0..7 {
            a[(7 + i, j)] = jacobian[(i, j)] / masses[i];
            a[(7 + i, 7 + j)] = -damping[(i, j)] / masses[i];
        }
    }
    a
}

/// The eigenvector of `a` for eigenvalue `lambda`, by two steps of inverse iteration.
fn eigenvector(a: &StateMatrix, lambda: Complex<f64>) -> SVector<Complex<f64>, 14> {
    let shift = lambda * Complex::new(1.0 + 1e-9, 1e-9);
    let m = SMatrix::<Complex<f64>, 14, 14>::from_fn(|i, j| {
        Complex::new(a[(i, j)], 0.0)
            - if i == j {
                shift
            } else {
                Complex::new(0.0, 0.0)
            }
    });
    let lu = m.lu();
    let mut v = SVector::<Complex<f64>, 14>::from_element(Complex::new(1.0, 0.0));
    for _ in 0..3 {
        if let Some(next) = lu.solve(&v) {
            let norm = next.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
            v = next / Complex::new(norm.max(f64::MIN_POSITIVE), 0.0);
        }
    }
    v
}

/// The QR iterations the eigenvalues of a 14-state matrix may take: a few dozen suffice for any
/// vehicle halfcar accepts.
const MAX_QR_ITERATIONS: usize = 10_000;

/// The underdamped modes of `car` at its static equilibrium, sorted by frequency: one per complex
/// pair of eigenvalues of the linearised model (overdamped, real eigenvalues are not modes of
/// vibration and are left out).
pub fn modes(car: &HalfCar) -> Result<Vec<Mode>, Error> {
    let eq = equilibrium::solve(car)?;
    let a = state_matrix(car, &eq);
    let masses = car.masses();
    // nalgebra's plain `schur()` iterates until it converges, which a matrix out of double
    // precision's reach never does: a bounded QR iteration fails instead.
    let schur = nalgebra::Schur::try_new(a, f64::EPSILON, MAX_QR_ITERATIONS).ok_or(
        Error::ModesNotConverged {
            iterations: MAX_QR_ITERATIONS,
        },
    )?;
    let mut modes: Vec<Mode> = schur
        .complex_eigenvalues()
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|&lambda| {
            let v = eigenvector(&a, lambda);
            let energy = |i: usize| masses[i] * v[i].norm_sqr();
            let dominant = (0..7)
                .max_by(|&i, &j| energy(i).total_cmp(&energy(j)))
                .unwrap_or(0);
            Mode {
                frequency_hz: lambda.norm() / (2.0 * std::f64::consts::PI),
                damping_ratio: -lambda.re / lambda.norm(),
                dominant: DOMINANT_NAMES[dominant],
            }
        })
        .collect();
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(modes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::RoadInput;
    use crate::Case;

    #[test]
    fn the_analytic_state_matrix_equals_a_finite_difference_one() {
        let mut case = Case::default();
        case.vehicle.battery.position_m = 2.7;
        case.model.motor_unbalance = false;
        let car = case.model();
        let eq = equilibrium::solve(&car).unwrap();
        let a = state_matrix(&car, &eq);
        let x0 = eq.state();
        for j in 0..14 {
            let h = 1e-7;
            let (mut xp, mut xm) = (x0, x0);
            xp[j] += h;
            xm[j] -= h;
            let road = RoadInput::default();
            let column =
                (car.derivative(0.0, &xp, &road) - car.derivative(0.0, &xm, &road)) / (2.0 * h);
            for i in 0..14 {
                let scale = a[(i, j)].abs().max(1.0);
                assert!(
                    (column[i] - a[(i, j)]).abs() < 1e-4 * scale,
                    "({i},{j}): {} vs {}",
                    column[i],
                    a[(i, j)]
                );
            }
        }
    }

    #[test]
    fn eigenvalues_agree_with_those_of_a_finite_difference_jacobian() {
        let case = Case::default();
        let car = case.model();
        let eq = equilibrium::solve(&car).unwrap();
        let x0 = eq.state();
        let fd = StateMatrix::from_fn(|i, j| {
            let h = 1e-6;
            let (mut xp, mut xm) = (x0, x0);
            xp[j] += h;
            xm[j] -= h;
            let road = RoadInput::default();
            (car.derivative(0.0, &xp, &road)[i] - car.derivative(0.0, &xm, &road)[i]) / (2.0 * h)
        });
        let mut exact: Vec<Complex<f64>> = state_matrix(&car, &eq)
            .schur()
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
        let mut numeric: Vec<Complex<f64>> =
            fd.schur().complex_eigenvalues().iter().copied().collect();
        let key = |c: &Complex<f64>| (c.norm(), c.im);
        exact.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        numeric.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        for (e, n) in exact.iter().zip(&numeric) {
            assert!((e - n).norm() < 1e-5 * e.norm(), "{e} vs {n}");
        }
    }

    #[test]
    fn the_default_vehicle_has_seven_underdamped_modes_from_1_4_to_12_8_hertz() {
        let modes = modes(&Case::default().model()).unwrap();
        assert_eq!(modes.len(), 7, "{modes:?}");
        assert!((modes[0].frequency_hz - 1.4).abs() < 0.15, "{modes:?}");
        assert!((modes[6].frequency_hz - 12.8).abs() < 0.3, "{modes:?}");
        assert!(modes
            .iter()
            .all(|m| m.damping_ratio > 0.0 && m.damping_ratio < 1.0));
        let mut dominant: Vec<&str> = modes.iter().map(|m| m.dominant).collect();
        dominant.sort();
        dominant.dedup();
        assert!(dominant.len() >= 5, "{modes:?}");
    }
}
