//! Tyres that touch the road over a patch: each tyre feels the profile's mean over its footprint,
//! `ū(x) = (1/L) ∫ h(ξ) dξ` over `[x − L/2, x + L/2]`, and its rate
//! `dū/dt = V (h(x + L/2) − h(x − L/2)) / L`. Every road kind has the integral exactly: closed
//! form for the sine-squared obstacles and the sinusoid (whose gain is `sinc(L/λ)`), the exact
//! integral of the piecewise-linear profiles and CRG cuts and of the ISO roads' Hermite table.

use crate::road::{RoadInput, RoadSignal, Shape};

/// Each tyre's contact patch as seconds of travel, `T = L / V` (0: a point contact).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Footprints {
    /// The front tyre's patch, s.
    pub front_s: f64,
    /// The rear tyre's patch, s.
    pub rear_s: f64,
}

impl Footprints {
    /// The patches of lengths `front_m` and `rear_m` driven at `speed_m_s`.
    pub fn of_lengths(front_m: f64, rear_m: f64, speed_m_s: f64) -> Self {
        Self {
            front_s: front_m / speed_m_s,
            rear_s: rear_m / speed_m_s,
        }
    }

    /// Whether either tyre has a patch.
    pub fn any(&self) -> bool {
        self.front_s > 0.0 || self.rear_s > 0.0
    }
}

/// The normalised sinc, `sin(πx) / (πx)`, 1 at 0: the gain of a rectangular patch of length `L`
/// on a wave of length `λ` is `sinc(L/λ)`.
pub fn sinc(x: f64) -> f64 {
    // sin a / a keeps every digit however small a is (sin a rounds to a); only 0/0 needs care.
    if x == 0.0 {
        return 1.0;
    }
    let a = std::f64::consts::PI * x;
    a.sin() / a
}

/// `y − sin y` without the cancellation of its two terms for small `y`: the series
/// `y³/3! − y⁵/5! + y⁷/7! − …` below 1 (its terms fall by at least 20× each), the difference above.
fn y_minus_sin(y: f64) -> f64 {
    if y.abs() >= 1.0 {
        return y - y.sin();
    }
    let (y2, mut term, mut sum) = (y * y, y * y * y / 6.0, 0.0_f64);
    let mut k = 3.0;
    while term.abs() > 1e-18 * sum.abs() || sum == 0.0 && term != 0.0 {
        sum += term;
        term *= -y2 / ((k + 1.0) * (k + 2.0));
        k += 2.0;
    }
    sum
}

impl RoadSignal {
    /// Both axles' inputs at `t`, each the road's mean over its tyre's patch (a point contact
    /// where the patch is 0); the rear's patch is centred `τ` behind the front's.
    #[inline(never)]
    pub(super) fn averaged_at(&self, t: f64) -> RoadInput {
        let Footprints { front_s, rear_s } = self.footprints;
        let (front, front_rate) = self.under_patch(t, front_s);
        let (rear, rear_rate) = self.under_patch(t - self.delay_s, rear_s);
        RoadInput {
            front,
            front_rate,
            rear,
            rear_rate,
        }
    }

    /// The input of a tyre whose patch of `patch_s` seconds is centred at the front axle's time
    /// `t`: the mean over `[t − T/2, t + T/2]` and its rate `(u(t + T/2) − u(t − T/2)) / T`.
    fn under_patch(&self, t: f64, patch_s: f64) -> (f64, f64) {
        if patch_s == 0.0 {
            return self.point(t);
        }
        let (a, b) = (t - 0.5 * patch_s, t + 0.5 * patch_s);
        let mean = match &self.shape {
            &Shape::SineSquared {
                half_height,
                omega,
                t_end,
            } => {
                // ∫ (h/2)(1 − cos Ωs) ds over the part [lo, hi] of the window on the obstacles.
                // With w = hi − lo, m its centre and y = Ωw/2 the integral is
                // (h/2)[w · 2 sin²(Ωm/2) + cos(Ωm) · (2/Ω)(y − sin y)]: each term without the
                // cancellation of w − (sin Ωhi − sin Ωlo)/Ω where the window barely meets them.
                let (low, high) = (a.max(0.0), b.min(t_end));
                if low < high {
                    let (w, m) = (high - low, 0.5 * (high + low));
                    let half_sin = (0.5 * omega * m).sin();
                    let integral = w * 2.0 * half_sin * half_sin
                        + (omega * m).cos() * 2.0 / omega * y_minus_sin(0.5 * omega * w);
                    half_height * integral / patch_s
                } else {
                    0.0
                }
            }
            // A sinusoid's patches are in its amplitudes; `averaged` is false for it.
            &Shape::Sine {
                amplitude: (front, _),
                omega,
            } => front * (omega * t).sin(),
            Shape::Profile { stations, speed } => stations.mean(speed * a, speed * b),
            Shape::Table { table, speed, .. } => table.mean(speed * a, speed * b),
        };
        let rate = (self.point(b).0 - self.point(a).0) / patch_s;
        (mean, rate)
    }

    /// A point contact's height and rate at the front axle's time `t`.
    fn point(&self, t: f64) -> (f64, f64) {
        match &self.shape {
            &Shape::SineSquared {
                half_height,
                omega,
                t_end,
            } => {
                if (0.0..t_end).contains(&t) {
                    let (s, c) = (omega * t).sin_cos();
                    (half_height * (1.0 - c), half_height * omega * s)
                } else {
                    (0.0, 0.0)
                }
            }
            &Shape::Sine {
                amplitude: (front, _),
                omega,
            } => {
                let (s, c) = (omega * t).sin_cos();
                (front * s, front * omega * c)
            }
            Shape::Profile { stations, speed } => {
                let (h, slope) = stations.at(speed * t);
                (h, speed * slope)
            }
            Shape::Table { table, speed, .. } => {
                let (h, slope) = table.at(speed * t);
                (h, speed * slope)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{Road, SineRoad, SineSquaredRoad};

    /// The mean of `f` over `[a, b]` by composite Gauss–Legendre (3 points on each of `n` cells).
    fn numeric_mean(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let r = 0.6f64.sqrt();
        let h = (b - a) / n as f64;
        (0..n)
            .map(|i| {
                let m = a + (i as f64 + 0.5) * h;
                0.5 * h * (5.0 * f(m - 0.5 * h * r) + 8.0 * f(m) + 5.0 * f(m + 0.5 * h * r)) / 9.0
            })
            .sum::<f64>()
            / (b - a)
    }

    #[test]
    fn sinc_is_one_at_zero_and_zero_at_every_whole_wavelength() {
        assert_eq!(sinc(0.0), 1.0);
        assert!((sinc(1e-6) - 1.0).abs() < 1e-11);
        for k in 1..5 {
            assert!(sinc(f64::from(k)).abs() < 1e-15);
        }
        assert!((sinc(0.5) - 2.0 / std::f64::consts::PI).abs() < 1e-15);
        // Near 0, the series 1 − (πx)²/6 + (πx)⁴/120.
        for x in [1e-3, 1e-6, 1e-9, -1e-5] {
            let a2 = (std::f64::consts::PI * x).powi(2);
            assert!((sinc(x) - (1.0 - a2 / 6.0 + a2 * a2 / 120.0)).abs() < 1e-16);
        }
    }

    #[test]
    fn y_minus_sin_keeps_its_digits_where_the_terms_cancel() {
        // Small y: against the series' first four terms (the fifth is below 1e-17 of them).
        for y in [1e-8, 1e-4, 0.01] {
            let y2: f64 = y * y;
            let series = y * y2 / 6.0 * (1.0 - y2 / 20.0 * (1.0 - y2 / 42.0 * (1.0 - y2 / 72.0)));
            let got = y_minus_sin(y);
            assert!(
                (got / series - 1.0).abs() < 1e-15,
                "{y}: {got} against {series}"
            );
        }
        // Larger y: the plain difference, which loses at most a few digits there.
        for y in [0.3, 0.99] {
            assert!((y_minus_sin(y) - (y - f64::sin(y))).abs() < 1e-16);
        }
        for y in [1.0, 2.5, -3.0] {
            assert_eq!(y_minus_sin(y), y - f64::sin(y));
        }
        assert_eq!(y_minus_sin(0.0), 0.0);
    }

    #[test]
    fn a_patch_on_the_obstacles_feels_their_mean_and_its_rate() {
        let v = 30.0 / 3.6;
        let road = Road::SineSquared(SineSquaredRoad::default());
        let point = RoadSignal::new(&road, v, 2.7);
        let footprints = Footprints::of_lengths(0.15, 0.2, v);
        let patch = RoadSignal::under_patches(&road, v, 2.7, footprints);
        let height = |t: f64, axle: usize| {
            let input = point.at(t);
            [input.front, input.rear][axle]
        };
        // Before the obstacles, straddling their start and end, on them, and after.
        for t in [
            -0.5,
            -0.005,
            0.004,
            0.3,
            1.234,
            8.4,
            8.4 + 0.3,
            8.41,
            8.7,
            20.0,
        ] {
            let got = patch.at(t);
            for (axle, patch_s, mean, rate) in [
                (0, footprints.front_s, got.front, got.front_rate),
                (1, footprints.rear_s, got.rear, got.rear_rate),
            ] {
                let (a, b) = (t - 0.5 * patch_s, t + 0.5 * patch_s);
                // Cut where the axle meets and leaves the obstacles: smooth in between.
                let start = [0.0, point.delay_s()][axle];
                let mut cuts = vec![a];
                cuts.extend([start, start + 8.4].into_iter().filter(|&c| c > a && c < b));
                cuts.push(b);
                let want = cuts
                    .windows(2)
                    .map(|w| numeric_mean(|s| height(s, axle), w[0], w[1], 16) * (w[1] - w[0]))
                    .sum::<f64>()
                    / (b - a);
                let scale = want.abs().max(1e-3);
                assert!(
                    (mean - want).abs() < 1e-12 * scale,
                    "t = {t}, axle {axle}: {mean} against {want}"
                );
                let want_rate = (height(b, axle) - height(a, axle)) / patch_s;
                assert!((rate - want_rate).abs() < 1e-12, "t = {t}");
            }
        }
    }

    #[test]
    fn a_patch_on_a_sinusoid_passes_it_with_the_gain_sinc_of_patch_over_wavelength() {
        let v = 20.0;
        let road = Road::Sine(SineRoad {
            wavelength_m: 0.2,
            ..SineRoad::default()
        });
        let point = RoadSignal::new(&road, v, 2.7);
        let patch = RoadSignal::under_patches(&road, v, 2.7, Footprints::of_lengths(0.15, 0.0, v));
        let gain = sinc(0.15 / 0.2);
        assert!((gain - 0.3001).abs() < 1e-4, "the issue's 0.30: {gain}");
        for t in [0.0, 0.013, 0.5] {
            let (p, q) = (point.at(t), patch.at(t));
            assert!((q.front - gain * p.front).abs() < 1e-15);
            assert!((q.front_rate - gain * p.front_rate).abs() < 1e-13);
            // The rear's patch is a point: its input is the point contact's, bit for bit.
            assert_eq!(q.rear.to_bits(), p.rear.to_bits());
            // Against the mean by quadrature of the point contact's front height.
            let h = 0.15 / v;
            let want = numeric_mean(|s| point.at(s).front, t - 0.5 * h, t + 0.5 * h, 64);
            assert!((q.front - want).abs() < 1e-14);
        }
    }

    #[test]
    fn a_patch_on_a_measured_profile_feels_its_mean_to_1e_12() {
        use crate::road::profile::Stations;
        use crate::road::ProfileRoad;
        use std::sync::Arc;
        // Uneven stations, some closer than the patch, some farther apart.
        let rows: Vec<(f64, f64)> = (0..400)
            .map(|i| {
                let x = 0.037 * f64::from(i) + 0.02 * (0.7 * f64::from(i)).sin();
                (x, 0.01 * (1.3 * x).sin() + 0.004 * (17.0 * x).cos())
            })
            .collect();
        let stations = Arc::new(Stations::new("p.csv", &rows).unwrap());
        let road = Road::Profile(ProfileRoad {
            stations: Arc::clone(&stations),
            ..ProfileRoad::default()
        });
        let v = 12.0;
        let patch = RoadSignal::under_patches(&road, v, 2.7, Footprints::of_lengths(0.15, 0.15, v));
        let positions = stations.positions();
        // The integral cut at every station inside the window: Gauss is exact on each piece.
        let exact_mean = |a: f64, b: f64| {
            let mut cuts = vec![a];
            cuts.extend(positions.iter().copied().filter(|&x| x > a && x < b));
            cuts.push(b);
            cuts.windows(2)
                .map(|w| numeric_mean(|x| stations.at(x).0, w[0], w[1], 1) * (w[1] - w[0]))
                .sum::<f64>()
                / (b - a)
        };
        for t in [0.0, 0.003, 0.1, 0.4567, 1.0, 1.2, 1.24] {
            let x = v * t;
            let got = patch.at(t).front;
            let want = exact_mean(x - 0.075, x + 0.075);
            assert!((got - want).abs() < 1e-12, "x = {x}: {got} against {want}");
        }
    }

    #[test]
    fn a_patch_moves_each_kink_of_the_road_to_where_its_edges_cross_it() {
        let v = 10.0;
        let road = Road::SineSquared(SineSquaredRoad::default());
        let patch = RoadSignal::under_patches(&road, v, 2.7, Footprints::of_lengths(0.2, 0.1, v));
        let (tf, tr) = (0.02, 0.01);
        let mut want = vec![
            tf / 2.0,
            0.27 - tr / 2.0,
            0.27 + tr / 2.0,
            7.0 - tf / 2.0,
            7.0 + tf / 2.0,
            7.27 - tr / 2.0,
            7.27 + tr / 2.0,
        ];
        want.sort_by(f64::total_cmp);
        let got = patch.breakpoints();
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-12, "{got:?}");
        }
    }
}
