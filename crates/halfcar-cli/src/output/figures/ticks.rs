//! Where an axis' ticks go and how they read: round steps (1, 2 or 5 times a power of ten) with
//! as many decimals as the step needs, so "30" not "30.000" and "0.0" not "-0.0"; on a log axis the
//! decades (and 2 and 5 between them when the axis spans few), never half-decades.

use halfcar_study::table::write_compact;

/// The ticks of one axis: their positions (in the chart's coordinates: log10 of the value on a
/// log axis) and how to label them.
#[derive(Clone, Debug)]
pub struct Ticks {
    /// The positions, ascending.
    pub positions: Vec<f64>,
    /// Decimals of a linear axis' labels.
    decimals: usize,
    /// Whether the positions are log10 of the values.
    log: bool,
}

impl Ticks {
    /// About four to eight round ticks between `lo` and `hi`.
    pub fn linear(lo: f64, hi: f64) -> Self {
        let span = (hi - lo).abs();
        if !(span > 0.0 && span.is_finite()) {
            return Self {
                positions: vec![lo],
                decimals: 0,
                log: false,
            };
        }
        let rough = span / 8.0;
        let decade = rough.log10().floor();
        let power = 10f64.powf(decade);
        let multiple = [1.0, 2.0, 5.0, 10.0]
            .into_iter()
            .find(|m| m * power >= rough * (1.0 - 1e-9))
            .unwrap_or(10.0);
        let step = multiple * power;
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        // log10 of the step, rounded: the decimals a label needs to tell two ticks apart.
        let exponent = (step.log10() + 1e-9).floor() as i64;
        Self {
            positions: (first..=last).map(|k| k as f64 * step).collect(),
            decimals: (-exponent).max(0) as usize,
            log: false,
        }
    }

    /// Ticks of a log axis spanning `lo`..`hi` in log10 of the values.
    pub fn log(lo: f64, hi: f64) -> Self {
        let multiples: &[f64] = if hi - lo > 2.5 {
            &[1.0]
        } else {
            &[1.0, 2.0, 5.0]
        };
        let mut positions = Vec::new();
        for decade in (lo.floor() as i64)..=(hi.ceil() as i64) {
            for m in multiples {
                let p = m.log10() + decade as f64;
                if p >= lo - 1e-9 && p <= hi + 1e-9 {
                    positions.push(p);
                }
            }
        }
        Self {
            positions,
            decimals: 0,
            log: true,
        }
    }

    /// The label of the tick at `position`.
    pub fn label(&self, position: f64) -> String {
        if self.log {
            let mut text = String::new();
            write_compact(&mut text, 10f64.powf(position), 3);
            return text;
        }
        let text = format!("{:.*}", self.decimals, position);
        match text.strip_prefix('-') {
            // A zero a rounding below 0 is still zero.
            Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_owned(),
            _ => text,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(ticks: &Ticks) -> Vec<String> {
        ticks.positions.iter().map(|&p| ticks.label(p)).collect()
    }

    #[test]
    fn linear_ticks_are_round_with_the_decimals_their_step_needs() {
        assert_eq!(
            labels(&Ticks::linear(28.5, 97.5)),
            ["30", "40", "50", "60", "70", "80", "90"]
        );
        assert_eq!(
            labels(&Ticks::linear(-0.55, 3.25)),
            ["-0.5", "0.0", "0.5", "1.0", "1.5", "2.0", "2.5", "3.0"]
        );
        assert_eq!(
            labels(&Ticks::linear(0.0012, 0.0061)),
            ["0.002", "0.003", "0.004", "0.005", "0.006"]
        );
        assert_eq!(
            labels(&Ticks::linear(-2.0e4, 1.0e5)),
            ["-20000", "0", "20000", "40000", "60000", "80000", "100000"]
        );
    }

    #[test]
    fn log_ticks_are_decades_or_one_two_five() {
        assert_eq!(labels(&Ticks::log(-1.2, 1.6)), ["0.1", "1", "10"]);
        assert_eq!(
            labels(&Ticks::log(-0.7, 1.2)),
            ["0.2", "0.5", "1", "2", "5", "10"]
        );
        assert_eq!(
            labels(&Ticks::log(-5.5, 2.0)),
            ["1e-5", "0.0001", "0.001", "0.01", "0.1", "1", "10", "100"]
        );
    }

    #[test]
    fn a_flat_axis_has_one_tick() {
        assert_eq!(Ticks::linear(2.0, 2.0).positions, [2.0]);
    }
}
