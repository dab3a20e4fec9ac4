//! Road inputs (spec §6): the profile as configured, and its time signal at each axle for one speed.

mod breakpoints;
pub mod crg;
pub mod describe;
mod footprint;
mod input;
pub mod iri;
pub mod profile;
pub mod random;

pub use breakpoints::{merged_breakpoints, BREAKPOINT_MERGE};
pub use footprint::{sinc, Footprints};
pub use input::{RecentRoad, RoadAt, RoadInput};

use serde::{Deserialize, Serialize};

use std::sync::Arc;

use crate::lanes::trig;
use crate::lanes::{Lanes, Real};
pub use crate::road::crg::CrgRoad;
pub use crate::road::profile::ProfileRoad;
use crate::road::profile::Stations;
pub use crate::road::random::Iso8608Road;
use crate::road::random::{Table, TABLE_SPACING_M};
use crate::validate::{finite, join, positive, road_length};
use crate::Error;

/// A road profile, as the configuration describes it (`road.kind` selects the variant).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Road {
    /// `N` back-to-back sine-squared obstacles (speed humps or bumps), then flat road.
    SineSquared(SineSquaredRoad),
    /// A sinusoid that continues for the whole road, behind the car too.
    Sine(SineRoad),
    /// A random road of an ISO 8608 class.
    Iso8608(Iso8608Road),
    /// A measured profile from a CSV file.
    Profile(ProfileRoad),
    /// A longitudinal cut of an ASAM OpenCRG road surface.
    Crg(CrgRoad),
}

/// `u(x) = h sin²(N π x / L_o)` on `0 ≤ x < L_o`, flat after it up to `L` (spec §6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SineSquaredRoad {
    /// Label of the road in the results (`road.name`); optional.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Obstacle height `h`, m; finite.
    pub height_m: f64,
    /// Number of obstacles `N`; ≥ 1.
    pub count: u32,
    /// Length of the section with obstacles `L_o`, m; > 0.
    pub obstacle_length_m: f64,
    /// Total road length `L`, m; > 0. The simulation lasts `L / V`.
    pub length_m: f64,
}

/// `u(x) = A sin(2π x / λ)` over the whole road (spec §6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SineRoad {
    /// Label of the road in the results (`road.name`); optional.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Amplitude `A`, m; finite.
    pub amplitude_m: f64,
    /// Wavelength `λ`, m; > 0.
    pub wavelength_m: f64,
    /// Road length `L`, m; > 0. The simulation lasts `L / V`.
    pub length_m: f64,
}

impl Default for SineSquaredRoad {
    /// The thesis' speed humps (spec §6): h = 0.12 m, N = 14, L_o = 70 m, L = 140 m.
    fn default() -> Self {
        Self {
            name: None,
            height_m: 0.12,
            count: 14,
            obstacle_length_m: 70.0,
            length_m: 140.0,
        }
    }
}

impl Default for SineRoad {
    /// The thesis' sinusoid road length (60 m), with A = 0.01 m, λ = 5 m.
    fn default() -> Self {
        Self {
            name: None,
            amplitude_m: 0.01,
            wavelength_m: 5.0,
            length_m: 60.0,
        }
    }
}

impl Default for Road {
    /// The thesis' speed humps.
    fn default() -> Self {
        Road::SineSquared(SineSquaredRoad::default())
    }
}

impl Road {
    /// Checks the profile's parameters; `path` is the key of the road (`"road"`).
    pub fn validate(&self, path: &str) -> Result<(), Error> {
        match self {
            Road::SineSquared(r) => {
                finite(&join(path, "height_m"), r.height_m)?;
                if r.count == 0 {
                    return Err(Error::InvalidParameter {
                        path: join(path, "count"),
                        value: 0.0,
                        expected: "a whole number >= 1",
                    });
                }
                positive(&join(path, "obstacle_length_m"), r.obstacle_length_m)?;
                road_length(&join(path, "length_m"), r.length_m)
            }
            Road::Sine(r) => {
                finite(&join(path, "amplitude_m"), r.amplitude_m)?;
                positive(&join(path, "wavelength_m"), r.wavelength_m)?;
                road_length(&join(path, "length_m"), r.length_m)
            }
            Road::Iso8608(r) => r.validate(path),
            Road::Profile(ProfileRoad {
                file,
                stations,
                length_m,
                ..
            })
            | Road::Crg(CrgRoad {
                file,
                stations,
                length_m,
                ..
            }) => {
                if let Road::Crg(r) = self {
                    finite(&join(path, "v_m"), r.v_m)?;
                }
                if stations.positions().len() < 2 {
                    return Err(Error::InvalidProfile {
                        file: file.clone(),
                        row: 0,
                        reason: "no stations were loaded from this profile".into(),
                    });
                }
                match length_m {
                    Some(length) => road_length(&join(path, "length_m"), *length),
                    None => Ok(()),
                }
            }
        }
    }

    /// The road's label, if it has one.
    pub fn name(&self) -> Option<&str> {
        match self {
            Road::SineSquared(r) => r.name.as_deref(),
            Road::Sine(r) => r.name.as_deref(),
            Road::Iso8608(r) => r.name.as_deref(),
            Road::Profile(r) => r.name.as_deref(),
            Road::Crg(r) => r.name.as_deref(),
        }
    }

    /// The largest height the road lifts a tyre by, m (`h` or `|A|`).
    pub fn height_scale_m(&self) -> f64 {
        match self {
            Road::SineSquared(r) => r.height_m.abs(),
            Road::Sine(r) => r.amplitude_m.abs(),
            // three standard deviations of the random profile
            Road::Iso8608(r) => 3.0 * r.variance_m2().sqrt(),
            Road::Profile(ProfileRoad { stations, .. }) | Road::Crg(CrgRoad { stations, .. }) => {
                stations.height_scale_m()
            }
        }
    }

    /// The length of the road's shortest feature, m: one obstacle (`L_o / N`) or one wavelength.
    pub fn shortest_feature_m(&self) -> f64 {
        match self {
            Road::SineSquared(r) => r.obstacle_length_m / f64::from(r.count.max(1)),
            Road::Sine(r) => r.wavelength_m,
            Road::Iso8608(r) => 1.0 / r.band_max_cycles_per_m,
            // a segment is the finest feature a linear profile has
            Road::Profile(ProfileRoad { stations, .. }) | Road::Crg(CrgRoad { stations, .. }) => {
                stations.shortest_spacing_m()
            }
        }
    }

    /// Total road length `L`, m.
    pub fn length_m(&self) -> f64 {
        match self {
            Road::SineSquared(r) => r.length_m,
            Road::Sine(r) => r.length_m,
            Road::Iso8608(r) => r.length_m,
            Road::Profile(ProfileRoad {
                stations, length_m, ..
            })
            | Road::Crg(CrgRoad {
                stations, length_m, ..
            }) => length_m.unwrap_or_else(|| stations.length_m()),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Shape {
    /// `u = h sin²(Ω t / 2) = (h/2)(1 − cos Ω t)` for `0 ≤ t < t_end`.
    SineSquared {
        half_height: f64,
        omega: f64,
        t_end: f64,
    },
    /// `u = A sin(Ω t)` for every `t`; the amplitude under each tyre, `(front, rear)`, is `A`
    /// times its footprint's gain `sinc(L/λ)` (exactly `A` for a point contact).
    Sine { amplitude: (f64, f64), omega: f64 },
    /// Linear between measured stations: `u = profile(V t)`.
    Profile { stations: Arc<Stations>, speed: f64 },
    /// `u = table(V t)`, zero before the road's start.
    Table {
        table: Arc<Table>,
        speed: f64,
        fade_end_s: f64,
    },
}

/// A road driven at a fixed speed: the input of each axle as a function of time (spec §6).
///
/// `t = 0` is when the front tyre reaches the start of the road; the rear follows `τ = l / V` later.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadSignal {
    shape: Shape,
    delay_s: f64,
    duration_s: f64,
    /// `(cos Ωτ, sin Ωτ)`: the rear axle's phase lag.
    lag: (f64, f64),
    /// Each tyre's contact patch, in seconds of travel.
    footprints: Footprints,
    /// Whether the road is averaged over a patch at evaluation (a sinusoid's patches are in its
    /// amplitudes instead).
    averaged: bool,
}

impl RoadSignal {
    /// The signal of `road` driven at `speed_m_s` by a vehicle of wheelbase `wheelbase_m`, under
    /// tyres that touch it at a point.
    pub fn new(road: &Road, speed_m_s: f64, wheelbase_m: f64) -> Self {
        Self::under_patches(road, speed_m_s, wheelbase_m, Footprints::default())
    }

    /// The signal of `road` under tyres whose contact patches are `footprints` (seconds of
    /// travel; [`Footprints::of_lengths`] makes them from metres): each tyre feels the road's
    /// mean over its patch (spec §6 with a rectangular footprint).
    pub fn under_patches(
        road: &Road,
        speed_m_s: f64,
        wheelbase_m: f64,
        footprints: Footprints,
    ) -> Self {
        let shape = match road {
            Road::SineSquared(r) => Shape::SineSquared {
                half_height: 0.5 * r.height_m,
                // Ω = 2π N V / L_o (spec §6).
                omega: 2.0 * std::f64::consts::PI * f64::from(r.count) * speed_m_s
                    / r.obstacle_length_m,
                t_end: r.obstacle_length_m / speed_m_s,
            },
            Road::Sine(r) => {
                // A patch of L passes the wave with gain sinc(L/λ), L = V·T.
                let gain = |patch_s: f64| sinc(speed_m_s * patch_s / r.wavelength_m);
                Shape::Sine {
                    amplitude: (
                        r.amplitude_m * gain(footprints.front_s),
                        r.amplitude_m * gain(footprints.rear_s),
                    ),
                    omega: 2.0 * std::f64::consts::PI * speed_m_s / r.wavelength_m,
                }
            }
            Road::Profile(ProfileRoad { stations, .. }) | Road::Crg(CrgRoad { stations, .. }) => {
                Shape::Profile {
                    stations: Arc::clone(stations),
                    speed: speed_m_s,
                }
            }
            Road::Iso8608(r) => Shape::Table {
                table: Arc::new(r.tabulate(TABLE_SPACING_M)),
                speed: speed_m_s,
                fade_end_s: r.fade_in_m / speed_m_s,
            },
        };
        let delay_s = wheelbase_m / speed_m_s;
        let omega = match shape {
            Shape::SineSquared { omega, .. } | Shape::Sine { omega, .. } => omega,
            Shape::Table { .. } | Shape::Profile { .. } => 0.0,
        };
        let (sin_lag, cos_lag) = (omega * delay_s).sin_cos();
        let averaged = footprints.any() && !matches!(shape, Shape::Sine { .. });
        Self {
            shape,
            delay_s,
            duration_s: road.length_m() / speed_m_s,
            lag: (cos_lag, sin_lag),
            footprints,
            averaged,
        }
    }

    /// Simulated time `L / V`, s.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// Rear-axle delay `τ = l / V`, s.
    pub fn delay_s(&self) -> f64 {
        self.delay_s
    }

    /// Both axles' inputs at time `t`.
    ///
    /// Both profiles share one frequency, so one `sin_cos` serves both axles: the rear's phase is the
    /// front's rotated back by `Ω τ` (precomputed), `sin(a − b) = sin a cos b − cos a sin b`.
    #[inline(always)]
    pub fn at(&self, t: f64) -> RoadInput {
        if self.averaged {
            return self.averaged_at(t);
        }
        let (cos_lag, sin_lag) = self.lag;
        match &self.shape {
            &Shape::SineSquared {
                half_height,
                omega,
                t_end,
            } => {
                let t_rear = t - self.delay_s;
                let front_on = (0.0..t_end).contains(&t);
                let rear_on = (0.0..t_end).contains(&t_rear);
                if !front_on && !rear_on {
                    return RoadInput::default();
                }
                let (s, c) = trig::sin_cos(omega * t);
                let (s_rear, c_rear) = (s * cos_lag - c * sin_lag, c * cos_lag + s * sin_lag);
                // u = h sin²(Ωt/2) = (h/2)(1 − cos Ωt), u̇ = (hΩ/2) sin Ωt (spec §6).
                let on = |on: bool, s: f64, c: f64| {
                    if on {
                        (half_height * (1.0 - c), half_height * omega * s)
                    } else {
                        (0.0, 0.0)
                    }
                };
                let (front, front_rate) = on(front_on, s, c);
                let (rear, rear_rate) = on(rear_on, s_rear, c_rear);
                RoadInput {
                    front,
                    front_rate,
                    rear,
                    rear_rate,
                }
            }
            Shape::Profile { stations, speed } => self.along(t, *speed, |x| stations.at(x)),
            Shape::Table { table, speed, .. } => self.along(t, *speed, |x| table.at(x)),
            &Shape::Sine {
                amplitude: (front, rear),
                omega,
            } => {
                let (s, c) = trig::sin_cos(omega * t);
                let (s_rear, c_rear) = (s * cos_lag - c * sin_lag, c * cos_lag + s * sin_lag);
                RoadInput {
                    front: front * s,
                    front_rate: front * omega * c,
                    rear: rear * s_rear,
                    rear_rate: rear * omega * c_rear,
                }
            }
        }
    }

    /// [`RoadSignal::at`] in every lane, each lane at its own instant: bit for bit the scalar
    /// answers, a sinusoid's phases in one packed `sin_cos` for all lanes.
    #[inline(always)]
    pub fn at_lanes<const L: usize>(&self, t: Lanes<L>) -> RoadInput<Lanes<L>> {
        if self.averaged {
            return self.at_each_lane(t);
        }
        let k = Lanes::<L>::splat;
        let (cos_lag, sin_lag) = self.lag;
        let mut input = RoadInput::default().splat::<Lanes<L>>();
        match &self.shape {
            &Shape::Sine {
                amplitude: (front, rear),
                omega,
            } => {
                let (s, c) = trig::sin_cos_lanes(k(omega) * t);
                let (s_rear, c_rear) = (
                    s * k(cos_lag) - c * k(sin_lag),
                    c * k(cos_lag) + s * k(sin_lag),
                );
                input = RoadInput {
                    front: k(front) * s,
                    front_rate: k(front) * k(omega) * c,
                    rear: k(rear) * s_rear,
                    rear_rate: k(rear) * k(omega) * c_rear,
                };
            }
            &Shape::SineSquared {
                half_height,
                omega,
                t_end,
            } => {
                let on = |t: f64| (0.0..t_end).contains(&t);
                if !t.0.iter().any(|&t| on(t) || on(t - self.delay_s)) {
                    return input;
                }
                let (s, c) = trig::sin_cos_lanes(k(omega) * t);
                let (s_rear, c_rear) = (
                    s * k(cos_lag) - c * k(sin_lag),
                    c * k(cos_lag) + s * k(sin_lag),
                );
                // The scalar arithmetic of `at`, lane by lane, where each axle is on the obstacles.
                for l in 0..L {
                    if on(t.0[l]) {
                        input.front.0[l] = half_height * (1.0 - c.0[l]);
                        input.front_rate.0[l] = half_height * omega * s.0[l];
                    }
                    if on(t.0[l] - self.delay_s) {
                        input.rear.0[l] = half_height * (1.0 - c_rear.0[l]);
                        input.rear_rate.0[l] = half_height * omega * s_rear.0[l];
                    }
                }
            }
            Shape::Profile { .. } | Shape::Table { .. } => return self.at_each_lane(t),
        }
        input
    }

    /// [`RoadSignal::at`] lane by lane, for the roads given by table: one call out of the packed
    /// kernels, so that each of them does not carry a copy of every road's scalar code per lane.
    #[inline(never)]
    fn at_each_lane<const L: usize>(&self, t: Lanes<L>) -> RoadInput<Lanes<L>> {
        let mut input = RoadInput::default().splat::<Lanes<L>>();
        for l in 0..L {
            input.set_lane(l, &self.at(t.0[l]));
        }
        input
    }

    /// Both axles' inputs at `t` for a road given as height and slope against distance `x`, driven
    /// at `speed`: `u(t) = h(V t)`, `u̇(t) = V h'(V t)`, the rear `τ` later.
    #[inline(always)]
    fn along(&self, t: f64, speed: f64, at: impl Fn(f64) -> (f64, f64)) -> RoadInput {
        let (front, front_slope) = at(speed * t);
        let (rear, rear_slope) = at(speed * (t - self.delay_s));
        RoadInput {
            front,
            front_rate: speed * front_slope,
            rear,
            rear_rate: speed * rear_slope,
        }
    }

    /// Times in `(0, L/V)` where an input's derivative jumps (or, under a patch, where the
    /// patch's edges cross such a kink of the road, so that the rate's slope jumps), sorted: the
    /// integrators stop exactly there.
    pub fn breakpoints(&self) -> Vec<f64> {
        let kinks: Vec<f64> = match &self.shape {
            // Each axle meets the obstacles at 0 (+ τ) and leaves them at t_end (+ τ).
            &Shape::SineSquared { t_end, .. } => vec![0.0, t_end],
            Shape::Sine { .. } => Vec::new(),
            // Each axle reaches the road at 0 (+ τ) and ends its fade-in at F/V (+ τ).
            &Shape::Table { fade_end_s, .. } => vec![0.0, fade_end_s],
            // every station is a kink of the input, for each axle
            Shape::Profile { stations, speed } => {
                stations.positions().iter().map(|&x| x / speed).collect()
            }
        };
        let Footprints { front_s, rear_s } = self.footprints;
        let mut points = Vec::with_capacity(4 * kinks.len());
        for &k in &kinks {
            for (at, patch_s) in [(k, front_s), (k + self.delay_s, rear_s)] {
                if patch_s > 0.0 && self.averaged {
                    points.extend([at - 0.5 * patch_s, at + 0.5 * patch_s]);
                } else {
                    points.push(at);
                }
            }
        }
        merged_breakpoints(points, self.duration_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_remembered_road_answers_exactly_as_its_signal_at_any_sequence_of_instants() {
        let signal = RoadSignal::new(&Road::default(), 60.0 / 3.6, 2.7);
        let recent = RecentRoad::new(&signal);
        for &t in &[0.0, 0.0, 0.1, 0.1, 0.05, 0.2, 0.1, 0.2, 0.2, 7.9, 0.0] {
            assert_eq!(recent.at(t), signal.at(t), "t = {t}");
        }
        assert_eq!(recent.at(-0.0), signal.at(-0.0));
    }

    #[test]
    fn every_lane_of_a_lane_road_is_the_scalar_road_bit_for_bit() {
        let roads = [
            Road::default(),
            Road::Sine(SineRoad::default()),
            Road::Iso8608(Iso8608Road::default()),
        ];
        for road in &roads {
            let signal = RoadSignal::new(road, 50.0 / 3.6, 2.7);
            // Instants before, on and after the obstacles, for either axle.
            for start in [-0.3, 0.0, 0.05, 4.8, 9.0, 10.3, 40.0] {
                let t = Lanes(std::array::from_fn::<f64, 8, _>(|l| {
                    start + 0.061 * l as f64
                }));
                let lanes = signal.at_lanes(t);
                for l in 0..8 {
                    let one = signal.at(t.0[l]);
                    let got = [lanes.front, lanes.front_rate, lanes.rear, lanes.rear_rate]
                        .map(|v| v.0[l].to_bits());
                    let want =
                        [one.front, one.front_rate, one.rear, one.rear_rate].map(f64::to_bits);
                    assert_eq!(got, want, "{road:?} at t = {}", t.0[l]);
                }
            }
        }
    }

    #[test]
    fn sine_squared_rate_is_the_derivative_of_its_height() {
        let signal = RoadSignal::new(&Road::default(), 30.0 / 3.6, 2.7);
        for &t in &[0.01, 0.3, 0.77, 1.9, 5.0] {
            let h = 1e-7;
            let a = signal.at(t + h);
            let b = signal.at(t - h);
            let input = signal.at(t);
            assert!(((a.front - b.front) / (2.0 * h) - input.front_rate).abs() < 1e-6);
            assert!(((a.rear - b.rear) / (2.0 * h) - input.rear_rate).abs() < 1e-6);
        }
    }

    #[test]
    fn rear_follows_the_front_after_the_wheelbase() {
        let v = 40.0 / 3.6;
        let signal = RoadSignal::new(&Road::default(), v, 2.7);
        let tau = 2.7 / v;
        assert_eq!(signal.at(0.5 * tau).rear, 0.0);
        let t = 1.234;
        assert!((signal.at(t + tau).rear - signal.at(t).front).abs() < 1e-12);
        // the obstacle's crest is h
        let crest = (70.0 / 14.0 / 2.0) / v;
        assert!((signal.at(crest).front - 0.12).abs() < 1e-12);
    }

    #[test]
    fn breakpoints_are_the_obstacle_ends_and_the_rear_start() {
        let v = 10.0;
        let signal = RoadSignal::new(&Road::default(), v, 2.7);
        assert_eq!(signal.breakpoints(), vec![0.27, 7.0, 7.27]);
        let sine = RoadSignal::new(&Road::Sine(SineRoad::default()), v, 2.7);
        assert!(sine.breakpoints().is_empty());
    }
}
