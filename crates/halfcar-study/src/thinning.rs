//! `output.history_every_s`: which output points of a ride a history keeps.

/// Keeps the first output point at or after each multiple of an interval (and the caller keeps
/// the ride's last point): a ride's rows thinned in time without interpolating, so that every
/// row kept is a point the integrator computed.
#[derive(Clone, Copy, Debug)]
pub struct Thinning {
    every_s: f64,
    next_s: f64,
}

impl Thinning {
    /// A row at most every `every_s` seconds; every point for 0.
    pub fn every(every_s: f64) -> Self {
        Self {
            every_s,
            next_s: 0.0,
        }
    }

    /// Whether the point at `t` is kept. A point within a millionth of the interval before its
    /// time is on time: `t` accumulates the steps and may fall a rounding short of the multiple.
    pub fn keeps(&mut self, t: f64) -> bool {
        if self.every_s <= 0.0 {
            return true;
        }
        let slack = self.every_s * 1e-6;
        if t < self.next_s - slack {
            return false;
        }
        self.next_s = (((t + slack) / self.every_s).floor() + 1.0) * self.every_s;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_point_is_kept_without_an_interval() {
        let mut thinning = Thinning::every(0.0);
        assert!((0..100).all(|i| thinning.keeps(i as f64 * 1e-4)));
    }

    #[test]
    fn a_fixed_step_is_thinned_to_the_interval_despite_rounding() {
        // t accumulated step by step, as an integrator's clock: 0.1 ms steps thinned to 1 ms.
        let mut thinning = Thinning::every(1e-3);
        let mut t = 0.0;
        let mut kept = Vec::new();
        for i in 0..=10_000 {
            if thinning.keeps(t) {
                kept.push(i);
            }
            t += 1e-4;
        }
        assert_eq!(kept, (0..=10_000).step_by(10).collect::<Vec<_>>());
    }

    #[test]
    fn uneven_steps_keep_the_first_point_of_each_interval() {
        let mut thinning = Thinning::every(0.5);
        let times = [0.0, 0.3, 0.49, 0.7, 1.2, 1.3, 2.9, 3.0];
        let kept: Vec<f64> = times.into_iter().filter(|&t| thinning.keeps(t)).collect();
        assert_eq!(kept, [0.0, 0.7, 1.2, 2.9, 3.0]);
    }
}
