//! Measured road profiles: heights at stations along the road, interpolated linearly, so that the
//! velocity input `u̇ = V du/dx` is exactly the slope of each segment.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::Error;

/// A measured road, given as `(x, height)` stations in a CSV file (`x_m,height_m`).
///
/// The road starts at the first station: `x` is measured from it and heights relative to it, so
/// the car leaves its static equilibrium on level ground; before the start (where the rear axle is
/// at first) the road is flat at that level.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ProfileRoad {
    /// Label of the road in the results (`road.name`); optional.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The CSV file, as configured (a relative path is taken from the configuration's folder).
    pub file: String,
    /// How much of the road to drive, m; `None`: all of it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// The stations, relative to the first: filled by the loader from `file`.
    #[serde(skip)]
    pub stations: Arc<Stations>,
}

impl Default for ProfileRoad {
    fn default() -> Self {
        Self {
            name: None,
            file: String::new(),
            length_m: None,
            stations: Arc::new(Stations::default()),
        }
    }
}

/// Validated stations: `x` strictly increasing from 0, heights relative to the first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stations {
    x: Vec<f64>,
    height: Vec<f64>,
}

impl Stations {
    /// Validates raw `(x, height)` rows (`rows[i]` is data row `i + 1` of the file): at least two,
    /// every value finite, `x` strictly increasing.
    pub fn new(file: &str, rows: &[(f64, f64)]) -> Result<Self, Error> {
        let bad = |row: usize, reason: String| Error::InvalidProfile {
            file: file.to_owned(),
            row,
            reason,
        };
        if rows.len() < 2 {
            return Err(bad(
                rows.len(),
                "a profile needs at least two stations".into(),
            ));
        }
        for (i, &(x, h)) in rows.iter().enumerate() {
            if !x.is_finite() || !h.is_finite() {
                return Err(bad(
                    i + 1,
                    format!("x_m = {x}, height_m = {h}: both must be finite numbers"),
                ));
            }
            if i > 0 {
                let previous = rows[i - 1].0;
                if x == previous {
                    return Err(bad(
                        i + 1,
                        format!("x_m = {x} repeats the station before it; give each station once"),
                    ));
                }
                if x < previous {
                    return Err(bad(
                        i + 1,
                        format!("x_m = {x} comes after {previous}: stations must be sorted by increasing x_m"),
                    ));
                }
            }
        }
        let (x0, h0) = rows[0];
        Ok(Self {
            x: rows.iter().map(|r| r.0 - x0).collect(),
            height: rows.iter().map(|r| r.1 - h0).collect(),
        })
    }

    /// Length from the first station to the last, m.
    pub fn length_m(&self) -> f64 {
        self.x.last().copied().unwrap_or(0.0)
    }

    /// The station positions, m from the first.
    pub fn positions(&self) -> &[f64] {
        &self.x
    }

    /// The heights at the stations, m (relative to the first).
    pub fn heights(&self) -> &[f64] {
        &self.height
    }

    /// The shortest distance between two stations, m.
    pub fn shortest_spacing_m(&self) -> f64 {
        self.x
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    }

    /// The largest height change from the first station, m.
    pub fn height_scale_m(&self) -> f64 {
        self.height.iter().fold(0.0, |m, h| m.max(h.abs()))
    }

    /// Height (m) and slope at `x` (m from the first station): linear between stations, flat
    /// before the first and after the last.
    #[inline]
    pub fn at(&self, x: f64) -> (f64, f64) {
        let n = self.x.len();
        if n < 2 || x <= 0.0 {
            return (0.0, 0.0);
        }
        if x >= self.x[n - 1] {
            return (self.height[n - 1], 0.0);
        }
        // the segment [x_k, x_{k+1}) holding x
        let k = self.x.partition_point(|&xi| xi <= x) - 1;
        let slope = (self.height[k + 1] - self.height[k]) / (self.x[k + 1] - self.x[k]);
        (self.height[k] + slope * (x - self.x[k]), slope)
    }

    /// The mean height over `[a, b]` (m from the first station, `a < b`): the exact integral of
    /// the linear interpolation that [`Stations::at`] rides, flat outside the stations, over
    /// `b − a`. Each segment inside the window adds its trapezoid, so no running sum along the
    /// road (whose rounding grows with its length) enters.
    pub fn mean(&self, a: f64, b: f64) -> f64 {
        let n = self.x.len();
        if n < 2 {
            return 0.0;
        }
        let last = self.x[n - 1];
        let mut integral = 0.0;
        // Beyond the last station the road stays at its last height; before the first, at 0.
        if b > last {
            integral += self.height[n - 1] * (b - a.max(last));
        }
        let (low, high) = (a.max(0.0), b.min(last));
        if low < high {
            // the segment [x_k, x_{k+1}) holding `low`; `low ≥ x_0 = 0` makes the index ≥ 1
            let mut k = self.x.partition_point(|&xi| xi <= low) - 1;
            let mut from = low;
            while from < high {
                let to = self.x[k + 1].min(high);
                let slope = (self.height[k + 1] - self.height[k]) / (self.x[k + 1] - self.x[k]);
                let at = |x: f64| self.height[k] + slope * (x - self.x[k]);
                integral += 0.5 * (at(from) + at(to)) * (to - from);
                from = to;
                k += 1;
            }
        }
        integral / (b - a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unsorted_duplicated_non_finite_and_too_short_profiles_are_rejected_by_row() {
        let rows = |r: &[(f64, f64)]| Stations::new("p.csv", r);
        let row_of = |e: Error| match e {
            Error::InvalidProfile { row, .. } => row,
            other => panic!("{other:?}"),
        };
        assert_eq!(
            row_of(rows(&[(0.0, 0.0), (1.0, 0.1), (0.5, 0.0)]).unwrap_err()),
            3
        );
        assert_eq!(
            row_of(rows(&[(0.0, 0.0), (1.0, 0.1), (1.0, 0.0)]).unwrap_err()),
            3
        );
        assert_eq!(row_of(rows(&[(0.0, 0.0), (f64::NAN, 0.1)]).unwrap_err()), 2);
        assert_eq!(row_of(rows(&[(0.0, 0.0)]).unwrap_err()), 1);
    }

    #[test]
    fn interpolation_is_linear_with_the_segment_slope_relative_to_the_first_station() {
        let s = Stations::new("p.csv", &[(10.0, 1.0), (11.0, 1.1), (13.0, 0.9)]).unwrap();
        assert_eq!(s.length_m(), 3.0);
        let (h, slope) = s.at(0.5);
        assert!((h - 0.05).abs() < 1e-15 && (slope - 0.1).abs() < 1e-12);
        let (h, slope) = s.at(2.0);
        assert!((h - 0.0).abs() < 1e-12 && (slope + 0.1).abs() < 1e-12);
        assert_eq!(s.at(-1.0), (0.0, 0.0));
        assert_eq!(s.at(5.0).1, 0.0);
    }

    #[test]
    fn the_mean_over_a_window_is_the_integral_of_the_interpolation_over_its_length() {
        let s = Stations::new("p.csv", &[(0.0, 0.0), (1.0, 0.2), (1.5, -0.1), (3.0, 0.3)]).unwrap();
        // Within one segment the mean is the height at the window's centre.
        assert!((s.mean(0.2, 0.6) - s.at(0.4).0).abs() < 1e-15);
        // Across three segments: the trapezoids by hand.
        let want =
            (0.5 * (0.1 + 0.2) * 0.5 + 0.5 * (0.2 - 0.1) * 0.5 + 0.5 * (-0.1 + s.at(2.0).0) * 0.5)
                / 1.5;
        assert!((s.mean(0.5, 2.0) - want).abs() < 1e-15);
        // Before the first station the road is flat at 0, after the last at its last height.
        assert!((s.mean(-1.0, 1.0) - 0.5 * 0.1).abs() < 1e-15);
        assert!((s.mean(3.0, 4.0) - 0.3).abs() < 1e-15);
        assert!((s.mean(2.5, 3.5) - (0.5 * (s.at(2.5).0 + 0.3) * 0.5 + 0.3 * 0.5)).abs() < 1e-15);
    }
}
