//! The samples of a sensitivity study, as points of the unit hypercube (one coordinate per
//! factor), in the layouts SALib's analyses read unchanged:
//!
//! - Sobol (Saltelli 2002, 2010): base point `i` of a `2D`-dimensional Owen-scrambled Sobol'
//!   sequence splits into `A_i` (its first `D` coordinates) and `B_i` (its last `D`); the rows for
//!   it are `A_i`, `AB_1 … AB_D` (`A_i` with coordinate `j` taken from `B_i`), with the second
//!   order `BA_1 … BA_D` (`B_i` with coordinate `j` from `A_i`), then `B_i`.
//! - Morris (1991): `r` trajectories of `D+1` points on a `p`-level grid, each moving one factor
//!   at a time by `Δ = p / (2(p−1))`, the factors in a random order and each up or down at random.
//! - Monte Carlo: the first `N` points of a `D`-dimensional scrambled Sobol' sequence (a
//!   quasi-Monte Carlo sample: its means converge faster than independent draws').

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::sensitivity::law::LOWEST_UNIT;

/// Coordinate `dimension` of point `index` of the Owen-scrambled Sobol' sequence `seed`, as the
/// centre of its 2⁻²⁴ cell (never 0 or 1).
pub fn sobol_point(index: usize, dimension: usize, seed: u32) -> f64 {
    // sobol_burley gives k·2⁻²⁴ exactly; the centre of the cell is k·2⁻²⁴ + 2⁻²⁵.
    f64::from(sobol_burley::sample(index as u32, dimension as u32, seed)) + LOWEST_UNIT
}

/// Saltelli's rows for `n` base points of `d` factors (see the module's layout).
pub fn saltelli(d: usize, n: usize, second_order: bool, seed: u32) -> Vec<Vec<f64>> {
    let per_base = if second_order { 2 * d + 2 } else { d + 2 };
    let mut rows = Vec::with_capacity(n * per_base);
    for i in 0..n {
        let a: Vec<f64> = (0..d).map(|j| sobol_point(i, j, seed)).collect();
        let b: Vec<f64> = (0..d).map(|j| sobol_point(i, d + j, seed)).collect();
        rows.push(a.clone());
        for j in 0..d {
            let mut ab = a.clone();
            ab[j] = b[j];
            rows.push(ab);
        }
        if second_order {
            for j in 0..d {
                let mut ba = b.clone();
                ba[j] = a[j];
                rows.push(ba);
            }
        }
        rows.push(b);
    }
    rows
}

/// The step of a Morris grid of `levels` levels, `p / (2(p−1))`.
pub fn morris_step(levels: usize) -> f64 {
    levels as f64 / (2.0 * (levels as f64 - 1.0))
}

/// `trajectories` Morris trajectories of `d` factors on a grid of `levels` levels: `D+1` rows each.
pub fn morris(d: usize, levels: usize, trajectories: usize, seed: u32) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(u64::from(seed));
    let delta = morris_step(levels);
    let spacing = 1.0 / (levels as f64 - 1.0);
    // The base values x with x + Δ still on the grid: the lower half of the levels.
    let bases = levels / 2;
    let mut rows = Vec::with_capacity(trajectories * (d + 1));
    let mut order: Vec<usize> = (0..d).collect();
    for _ in 0..trajectories {
        let base: Vec<f64> = (0..d)
            .map(|_| rng.random_range(0..bases) as f64 * spacing)
            .collect();
        let up: Vec<bool> = (0..d).map(|_| rng.random_bool(0.5)).collect();
        order.shuffle(&mut rng);
        let mut x: Vec<f64> = base
            .iter()
            .zip(&up)
            .map(|(&b, &u)| if u { b } else { b + delta })
            .collect();
        rows.push(x.clone());
        for &j in &order {
            x[j] = if up[j] { base[j] + delta } else { base[j] };
            rows.push(x.clone());
        }
    }
    rows
}

/// `n` quasi-Monte Carlo points of `d` factors.
pub fn monte_carlo(d: usize, n: usize, seed: u32) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| (0..d).map(|j| sobol_point(i, j, seed)).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saltelli_rows_share_their_coordinates_as_the_layout_says() {
        let (d, n) = (3, 8);
        let rows = saltelli(d, n, true, 7);
        assert_eq!(rows.len(), n * (2 * d + 2));
        for base in rows.chunks(2 * d + 2) {
            let (a, b) = (&base[0], &base[2 * d + 1]);
            for j in 0..d {
                for k in 0..d {
                    assert_eq!(base[1 + j][k], if k == j { b[k] } else { a[k] });
                    assert_eq!(base[1 + d + j][k], if k == j { a[k] } else { b[k] });
                }
            }
        }
        // Each coordinate of the N base points is stratified: one point in each 1/N interval.
        for j in 0..2 * d {
            let mut cells: Vec<usize> = (0..n)
                .map(|i| (sobol_point(i, j, 7) * n as f64) as usize)
                .collect();
            cells.sort_unstable();
            assert_eq!(cells, (0..n).collect::<Vec<_>>());
        }
    }

    #[test]
    fn morris_moves_one_factor_by_one_step_per_row() {
        let (d, levels) = (4, 6);
        let delta = morris_step(levels);
        let rows = morris(d, levels, 10, 3);
        assert_eq!(rows.len(), 10 * (d + 1));
        for trajectory in rows.chunks(d + 1) {
            let mut moved = vec![false; d];
            for pair in trajectory.windows(2) {
                let changed: Vec<usize> = (0..d).filter(|&k| pair[0][k] != pair[1][k]).collect();
                assert_eq!(changed.len(), 1);
                let k = changed[0];
                assert!(((pair[1][k] - pair[0][k]).abs() - delta).abs() < 1e-15);
                assert!(!moved[k]);
                moved[k] = true;
            }
            for x in trajectory.iter().flatten() {
                let level = x * (levels as f64 - 1.0);
                assert!((level - level.round()).abs() < 1e-12 && (0.0..=1.0).contains(x));
            }
        }
    }
}
