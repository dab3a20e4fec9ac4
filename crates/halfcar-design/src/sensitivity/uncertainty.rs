//! The spread of an output over a Monte Carlo sample: its mean, standard deviation (divided by
//! n − 1) and percentiles (linear between the order statistics, as numpy's default: the p-th
//! percentile of n values sorted is at position p/100·(n − 1)).

/// An output's spread.
#[derive(Clone, Debug, PartialEq)]
pub struct Spread {
    /// Mean.
    pub mean: f64,
    /// Standard deviation.
    pub sd: f64,
    /// 5th percentile.
    pub p5: f64,
    /// Median.
    pub p50: f64,
    /// 95th percentile.
    pub p95: f64,
}

/// The `p`-th percentile of `sorted` (ascending, not empty).
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    let position = p / 100.0 * (sorted.len() - 1) as f64;
    let below = position.floor() as usize;
    let above = (below + 1).min(sorted.len() - 1);
    let fraction = position - below as f64;
    sorted[below] + fraction * (sorted[above] - sorted[below])
}

/// The spread of `values`; `None` when there are fewer than two.
pub fn spread(values: &[f64]) -> Option<Spread> {
    if values.len() < 2 {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let sd = (values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0)).sqrt();
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    Some(Spread {
        mean,
        sd,
        p5: percentile(&sorted, 5.0),
        p50: percentile(&sorted, 50.0),
        p95: percentile(&sorted, 95.0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_interpolate_between_order_statistics() {
        let s = spread(&[4.0, 1.0, 3.0, 2.0, 5.0]).unwrap();
        assert_eq!((s.mean, s.p50), (3.0, 3.0));
        assert!((s.sd - 2.5f64.sqrt()).abs() < 1e-15);
        // Position 0.05·4 = 0.2: 1 + 0.2·(2 − 1).
        assert!((s.p5 - 1.2).abs() < 1e-15 && (s.p95 - 4.8).abs() < 1e-15);
        assert!(spread(&[1.0]).is_none());
    }
}
