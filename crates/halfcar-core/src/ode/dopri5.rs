//! Dormand–Prince 5(4) (`solver.method: dopri5`): its tableau, run by the embedded-pair
//! integrator ([`crate::ode::embedded`]).
//!
//! Coefficients: J. R. Dormand and P. J. Prince, "A family of embedded Runge–Kutta formulae",
//! J. Comput. Appl. Math. 6 (1980) 19–26 (Table 2; Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! Table II.5.2).

use crate::ode::tableau::EmbeddedPair;

/// Nodes `c_i`.
pub const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// Coupling coefficients `a_ij` (row i, lower triangle).
pub const A: [[f64; 6]; 7] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// Fifth-order weights `b_i` (equal to the last row of `A`: first same as last).
pub const B: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];

/// Embedded fourth-order weights `b̂_i`.
pub const B_HAT: [f64; 7] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

/// Error weights `e_i = b_i − b̂_i`.
pub const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Dormand–Prince 5(4): seven stages, FSAL.
#[derive(Clone, Copy, Debug)]
pub struct Dopri5;

impl EmbeddedPair<7> for Dopri5 {
    const NAME: &'static str = "dopri5";
    const C: [f64; 7] = C;
    const A: [[f64; 7]; 7] = {
        // `A` above leaves out the last column, which is zero.
        let mut a = [[0.0; 7]; 7];
        let mut i = 0;
        while i < 7 {
            let mut j = 0;
            while j < 6 {
                a[i][j] = A[i][j];
                j += 1;
            }
            i += 1;
        }
        a
    };
    const E: [f64; 7] = E;
    const ORDER: u32 = 5;
    const ERROR_ORDER: u32 = 4;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::order_conditions::{defect, order_of};

    #[test]
    fn rows_of_a_sum_to_the_nodes() {
        for i in 0..7 {
            let s: f64 = A[i].iter().sum();
            assert!((s - C[i]).abs() < 1e-15, "row {i}");
        }
    }

    #[test]
    fn the_solution_is_of_order_five_and_the_embedded_one_of_order_four() {
        assert_eq!(Dopri5::weights(), B);
        assert_eq!(order_of(&Dopri5::A, &B, 7, 1e-14), 5);
        assert_eq!(order_of(&Dopri5::A, &B_HAT, 7, 1e-14), 4);
        assert!(defect(&Dopri5::A, &B_HAT, 5) > 1e-4);
        for i in 0..7 {
            assert!((B[i] - B_HAT[i] - E[i]).abs() < 1e-16);
        }
    }
}
