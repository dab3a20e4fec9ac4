//! Verner's efficient 6(5) pair (`solver.method: vern6`): nine stages, FSAL, run by the
//! embedded-pair integrator ([`crate::ode::embedded`]).
//!
//! Coefficients: J. H. Verner, "Numerically optimal Runge–Kutta pairs with interpolants", Numer.
//! Algorithms 53 (2010) 383–396, the "most efficient" 9-stage 6(5) pair whose rational
//! coefficients Verner publishes with the paper; each is written here as the double nearest to
//! the exact fraction. A sixth-order solution for eight new derivatives a step, against six for
//! a fifth-order one by Dormand–Prince: it pays once a tolerance is tight enough for the higher
//! order to lengthen the steps by more than 8/6.

// The coefficients are the doubles nearest the exact fractions, printed to the round-trip digits.
#![allow(clippy::excessive_precision)]

use crate::ode::tableau::EmbeddedPair;

/// Verner's efficient 6(5).
#[derive(Clone, Copy, Debug)]
pub struct Vern6;

impl EmbeddedPair<9> for Vern6 {
    const NAME: &'static str = "vern6";
    // 0, 3/50, 1439/15000, 1439/10000, 4973/10000, 389/400, 1999/2000, 1, 1.
    const C: [f64; 9] = [
        0.0,
        0.06,
        0.09593333333333333,
        0.1439,
        0.4973,
        0.9725,
        0.9995,
        1.0,
        1.0,
    ];
    const A: [[f64; 9]; 9] = [
        [0.0; 9],
        [0.06, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        // 519479/27000000, 2070721/27000000.
        [
            0.019239962962962962,
            0.07669337037037037,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        // 1439/40000, 0, 4317/40000.
        [0.035975, 0.0, 0.107925, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            1.3186834152331484,
            0.0,
            -5.042058063628562,
            4.220674648395414,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            -41.872591664327516,
            0.0,
            159.4325621631375,
            -122.11921356501003,
            5.531743066200054,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            -54.430156935316504,
            0.0,
            207.06725136501848,
            -158.61081378459,
            6.991816585950242,
            -0.018597231062203234,
            0.0,
            0.0,
            0.0,
        ],
        [
            -54.66374178728198,
            0.0,
            207.95280625538936,
            -159.2889574744995,
            7.018743740796944,
            -0.018338785905045722,
            -0.0005119484997882099,
            0.0,
            0.0,
        ],
        // The sixth-order weights b: 382735282417/11129397249634, 0, 0,
        // 5535620703125000/21434089949505429, 13867056347656250/32943296570459319,
        // 626271188750/142160006043, −51160788125000/289890548217, 163193540017/946795234, 0.
        [
            0.03438957868357036,
            0.0,
            0.0,
            0.2582624555633503,
            0.4209371189673537,
            4.40539646966931,
            -176.48311902429865,
            172.36413340141507,
            0.0,
        ],
    ];
    /// `b_i − b̂_i`, computed from the exact fractions before rounding.
    const E: [f64; 9] = [
        -0.008623404282200852,
        0.0,
        0.0,
        0.019434029953152708,
        -0.028450072588037983,
        2.109711061065291,
        -103.45854289996399,
        101.39980461914911,
        -0.03333333333333333,
    ];
    const ORDER: u32 = 6;
    const ERROR_ORDER: u32 = 5;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::order_conditions::{defect, order_of};

    /// The weights reach ±176 and the couplings ±207, so a condition's sum cancels products of
    /// some 10⁴: the doubles' rounding leaves defects up to 3e-11 (the seventh-order conditions,
    /// which the pair does not meet, miss by 1e-6).
    const ROUNDED: f64 = 1e-10;

    #[test]
    fn rows_of_a_sum_to_the_nodes() {
        for i in 0..9 {
            let s: f64 = Vern6::A[i].iter().sum();
            assert!((s - Vern6::C[i]).abs() < ROUNDED, "row {i}: {s}");
        }
    }

    #[test]
    fn the_solution_is_of_order_six_and_the_embedded_one_of_order_five() {
        let b = Vern6::weights();
        assert_eq!(order_of(&Vern6::A, &b, 7, ROUNDED), 6);
        let b_hat: [f64; 9] = std::array::from_fn(|i| b[i] - Vern6::E[i]);
        assert_eq!(order_of(&Vern6::A, &b_hat, 7, ROUNDED), 5);
        assert!(defect(&Vern6::A, &b_hat, 6) > 1e-5);
    }
}
