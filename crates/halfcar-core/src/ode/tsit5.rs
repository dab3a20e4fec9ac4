//! Tsitouras 5(4) (`solver.method: tsit5`): seven stages, FSAL, run by the embedded-pair integrator
//! ([`crate::ode::embedded`]).
//!
//! Coefficients: Ch. Tsitouras, "Runge–Kutta pairs of order 5(4) satisfying only the first column
//! simplifying assumption", Comput. Math. Appl. 62 (2011) 770–775, Table 1, to the sixteen
//! significant digits printed there. Its nodes and couplings are chosen for a small fifth-order
//! error constant rather than for the simplifying assumptions Dormand–Prince satisfies, so that
//! at the same tolerance it takes fewer steps on smooth problems.

// The coefficients are quoted to the digits the paper gives them.
#![allow(clippy::excessive_precision)]

use crate::ode::tableau::EmbeddedPair;

/// Tsitouras 5(4).
#[derive(Clone, Copy, Debug)]
pub struct Tsit5;

impl EmbeddedPair<7> for Tsit5 {
    const NAME: &'static str = "tsit5";
    const C: [f64; 7] = [0.0, 0.161, 0.327, 0.9, 0.9800255409045097, 1.0, 1.0];
    const A: [[f64; 7]; 7] = [
        [0.0; 7],
        [0.161, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            -0.008480655492356989,
            0.335480655492357,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            2.8971530571054935,
            -6.359448489975075,
            4.3622954328695815,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            5.325864828439257,
            -11.748883564062828,
            7.4955393428898365,
            -0.09249506636175525,
            0.0,
            0.0,
            0.0,
        ],
        [
            5.86145544294642,
            -12.92096931784711,
            8.159367898576159,
            -0.071584973281401,
            -0.028269050394068383,
            0.0,
            0.0,
        ],
        [
            0.09646076681806523,
            0.01,
            0.4798896504144996,
            1.379008574103742,
            -3.290069515436081,
            2.324710524099774,
            0.0,
        ],
    ];
    /// The paper's `b_i − b̂_i`.
    const E: [f64; 7] = [
        0.001780011052226,
        0.000816434459657,
        -0.007880878010262,
        0.144711007173263,
        -0.582357165452555,
        0.458082105929187,
        -1.0 / 66.0,
    ];
    const ORDER: u32 = 5;
    const ERROR_ORDER: u32 = 4;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::order_conditions::{defect, order_of};

    /// The paper prints sixteen digits of couplings up to 12.9 in size, so its conditions hold to
    /// about 1e-14 (the sixth-order ones, which the pair does not meet, miss by 2e-4).
    const PRINTED: f64 = 1e-13;

    #[test]
    fn rows_of_a_sum_to_the_nodes() {
        for i in 0..7 {
            let s: f64 = Tsit5::A[i].iter().sum();
            assert!((s - Tsit5::C[i]).abs() < PRINTED, "row {i}: {s}");
        }
    }

    #[test]
    fn the_solution_is_of_order_five_and_the_embedded_one_of_order_four() {
        let b = Tsit5::weights();
        assert_eq!(order_of(&Tsit5::A, &b, 7, PRINTED), 5);
        let b_hat: [f64; 7] = std::array::from_fn(|i| b[i] - Tsit5::E[i]);
        assert_eq!(order_of(&Tsit5::A, &b_hat, 7, PRINTED), 4);
        // The fourth-order solution misses its fifth-order conditions by far more than rounding.
        assert!(defect(&Tsit5::A, &b_hat, 5) > 1e-4);
    }
}
