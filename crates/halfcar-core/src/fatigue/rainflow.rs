//! Rainflow cycle counting after ASTM E1049-85 (2011) §5.4.4, one sample at a time: the
//! reversals of the signal are found as it arrives, and each range closes as soon as the
//! standard's three-point rule allows, so a ride of millions of samples needs only the
//! unclosed ranges (a few dozen for a ride's response).

/// A rainflow counter fed sample by sample; each counted range is handed to a sink as
/// `(range, count)`, `count` 1 for a full cycle and ½ for a half cycle.
#[derive(Clone, Debug, Default)]
pub struct Rainflow {
    /// The reversals not yet closed into a cycle; the first is the signal's start while it
    /// stands.
    stack: Vec<f64>,
    /// The latest sample that differed from the one before it.
    latest: Option<f64>,
    /// The sign of the latest change (0 before the second distinct sample).
    rising: f64,
}

impl Rainflow {
    /// A counter that has seen nothing.
    pub fn new() -> Self {
        Self::default()
    }

    /// Feeds the next sample. A reversal is a sample at which the signal turns; the first
    /// sample is one (the standard's starting point), and a run of equal samples counts once.
    pub fn push(&mut self, x: f64, sink: &mut impl FnMut(f64, f64)) {
        let Some(latest) = self.latest else {
            self.latest = Some(x);
            self.reversal(x, sink);
            return;
        };
        if x == latest {
            return;
        }
        let change = x - latest;
        if self.rising * change < 0.0 {
            self.reversal(latest, sink);
        }
        self.rising = change.signum();
        self.latest = Some(x);
    }

    /// Ends the signal: its last sample is a reversal, and every range left is a half cycle
    /// (§5.4.4 step 5).
    pub fn finish(&mut self, sink: &mut impl FnMut(f64, f64)) {
        if let (Some(latest), true) = (self.latest, self.rising != 0.0) {
            self.reversal(latest, sink);
        }
        for pair in self.stack.windows(2) {
            sink((pair[1] - pair[0]).abs(), 0.5);
        }
        *self = Self::default();
    }

    /// §5.4.4 steps 1–4 on a new reversal `x`: with `X` the range just formed and `Y` the one
    /// before, while `X ≥ Y` either `Y` holds the start (a half cycle; the start is dropped) or
    /// it is a full cycle (its two points are dropped).
    fn reversal(&mut self, x: f64, sink: &mut impl FnMut(f64, f64)) {
        self.stack.push(x);
        while let [.., a, b, c] = self.stack[..] {
            let (range_x, range_y) = ((c - b).abs(), (b - a).abs());
            if range_x < range_y {
                break;
            }
            if self.stack.len() == 3 {
                sink(range_y, 0.5);
                self.stack.remove(0);
            } else {
                sink(range_y, 1.0);
                let n = self.stack.len();
                self.stack.truncate(n - 3);
                self.stack.push(c);
            }
        }
    }
}

/// The rainflow count of a whole series: each distinct range with its number of cycles, in
/// increasing range.
pub fn count_cycles(series: &[f64]) -> Vec<(f64, f64)> {
    let mut cycles: Vec<(f64, f64)> = Vec::new();
    let mut sink = |range: f64, count: f64| cycles.push((range, count));
    let mut counter = Rainflow::new();
    for &x in series {
        counter.push(x, &mut sink);
    }
    counter.finish(&mut sink);
    cycles.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged: Vec<(f64, f64)> = Vec::with_capacity(cycles.len());
    for (range, count) in cycles {
        match merged.last_mut() {
            Some(last) if last.0 == range => last.1 += count,
            _ => merged.push((range, count)),
        }
    }
    merged
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ASTM E1049-85 (2011), §5.4.4, Fig. 6 (rainflow counting): the load history
    /// −2, 1, −3, 5, −1, 3, −4, 4, −2 gives ranges 3 (½), 4 (1½), 6 (½), 8 (1) and 9 (½).
    #[test]
    fn the_standards_worked_example_is_reproduced_exactly() {
        let history = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        assert_eq!(
            count_cycles(&history),
            vec![(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)]
        );
    }

    #[test]
    fn samples_between_reversals_and_repeated_samples_change_nothing() {
        let sparse = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        let mut dense = Vec::new();
        for pair in sparse.windows(2) {
            for k in 0..10 {
                dense.push(pair[0] + (pair[1] - pair[0]) * f64::from(k) / 10.0);
                if k == 3 {
                    dense.push(*dense.last().unwrap());
                }
            }
        }
        dense.push(-2.0);
        assert_eq!(count_cycles(&dense), count_cycles(&sparse));
    }

    #[test]
    fn a_constant_or_a_single_sample_has_no_cycles_and_a_ramp_one_half_cycle() {
        assert!(count_cycles(&[]).is_empty());
        assert!(count_cycles(&[1.0]).is_empty());
        assert!(count_cycles(&[1.0, 1.0, 1.0]).is_empty());
        assert_eq!(count_cycles(&[0.0, 1.0, 2.0]), vec![(2.0, 0.5)]);
    }
}
