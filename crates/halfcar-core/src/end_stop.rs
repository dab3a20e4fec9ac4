//! Bump and rebound stops: progressive springs that the suspension meets at the ends of its
//! travel. A stop is off until the suspension's travel from its static deflection `δ₀` passes
//! the stop's clearance `c`; beyond, it pushes back with `k (|δ − δ₀| − c)ⁿ`.

use serde::{Deserialize, Serialize};

use crate::lanes::Real;
use crate::validate::{join, positive, within};
use crate::Error;

/// The largest exponent of a stop's force law: a polyurethane bump stop's force rises with the
/// square to the cube of its compression; beyond the fourth power a stop is a wall.
pub const EXPONENT_RANGE: (f64, f64) = (1.0, 4.0);

/// A stop as configured: `vehicle.<axle>.suspension.bump_stop` (meets the suspension in
/// compression) or `rebound_stop` (in extension).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EndStop {
    /// Free travel from the static position before the stop is met, m; 0 … 1.
    pub clearance_m: f64,
    /// `k` of the stop's force `k (|travel| − clearance)ⁿ`, N/mⁿ (N/m for exponent 1); > 0.
    pub stiffness_n_m: f64,
    /// `n`, 1 … 4 (1: a linear stop).
    #[serde(default = "linear")]
    pub exponent: f64,
}

fn linear() -> f64 {
    1.0
}

impl EndStop {
    /// Checks the stop's keys; `path` is its key (`vehicle.front.suspension.bump_stop`).
    pub fn validate(&self, path: &str) -> Result<(), Error> {
        within(
            &join(path, "clearance_m"),
            self.clearance_m,
            0.0,
            1.0,
            "a stop is met within a metre of the static position",
        )?;
        positive(&join(path, "stiffness_n_m"), self.stiffness_n_m)?;
        let (low, high) = EXPONENT_RANGE;
        within(
            &join(path, "exponent"),
            self.exponent,
            low,
            high,
            "a stop's force rises with its travel to a power from 1 (linear) to 4",
        )
    }
}

/// A stop placed on the suspension: where it is met, as an absolute deflection, and its law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedStop {
    /// The deflection at which the stop is met, m: `δ₀ − c` for a bump stop, `δ₀ + c` for a
    /// rebound stop.
    pub onset_m: f64,
    /// The stop as configured.
    pub stop: EndStop,
}

impl PlacedStop {
    /// `penetration^n`, exactly `penetration` for a linear stop and its square for `n = 2`.
    #[inline(always)]
    fn power(&self, penetration: f64) -> f64 {
        let n = self.stop.exponent;
        if n == 1.0 {
            penetration
        } else if n == 2.0 {
            penetration * penetration
        } else {
            penetration.powf(n)
        }
    }

    /// The stop's force magnitude at `penetration ≥ 0` past its onset, N.
    #[inline(always)]
    fn force_at(&self, penetration: f64) -> f64 {
        self.stop.stiffness_n_m * self.power(penetration)
    }

    /// The energy it stores at `penetration ≥ 0`, `k pⁿ⁺¹ / (n + 1)`, J.
    fn energy_at(&self, penetration: f64) -> f64 {
        self.force_at(penetration) * penetration / (self.stop.exponent + 1.0)
    }
}

/// One suspension's stops, placed about its static deflection.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxleStops {
    /// Met in compression (deflection below its onset).
    pub bump: Option<PlacedStop>,
    /// Met in extension (deflection above its onset).
    pub rebound: Option<PlacedStop>,
}

impl AxleStops {
    /// `bump` and `rebound` placed about the static deflection `static_m`.
    pub fn placed(bump: Option<EndStop>, rebound: Option<EndStop>, static_m: f64) -> Self {
        Self {
            bump: bump.map(|stop| PlacedStop {
                onset_m: static_m - stop.clearance_m,
                stop,
            }),
            rebound: rebound.map(|stop| PlacedStop {
                onset_m: static_m + stop.clearance_m,
                stop,
            }),
        }
    }

    /// Whether the suspension has either stop.
    pub fn any(&self) -> bool {
        self.bump.is_some() || self.rebound.is_some()
    }

    /// How far past each stop's onset the suspension is at deflection `delta` (bump, rebound),
    /// m; 0 where it is clear of it.
    #[inline(always)]
    fn penetrations(&self, delta: f64) -> (f64, f64) {
        (
            self.bump.map_or(0.0, |s| (s.onset_m - delta).max(0.0)),
            self.rebound.map_or(0.0, |s| (delta - s.onset_m).max(0.0)),
        )
    }

    /// The force magnitudes of the bump and the rebound stop at deflection `delta`, N.
    #[inline(always)]
    pub fn forces(&self, delta: f64) -> (f64, f64) {
        let (bump, rebound) = self.penetrations(delta);
        (
            self.bump.map_or(0.0, |s| s.force_at(bump)),
            self.rebound.map_or(0.0, |s| s.force_at(rebound)),
        )
    }

    /// The stops' force on the suspension at deflection `delta`, in the springs' sign (spec §3:
    /// positive in extension): a bump stop adds compression, a rebound stop tension, N.
    #[inline(always)]
    pub fn force(&self, delta: f64) -> f64 {
        let (bump, rebound) = self.forces(delta);
        rebound - bump
    }

    /// [`AxleStops::force`] in every lane.
    #[inline(always)]
    pub fn force_of<T: Real>(&self, delta: T) -> T {
        delta.map2(|d| (self.force(d), 0.0)).0
    }

    /// The energy the stops store at deflection `delta`, J.
    pub fn energy(&self, delta: f64) -> f64 {
        let (bump, rebound) = self.penetrations(delta);
        self.bump.map_or(0.0, |s| s.energy_at(bump))
            + self.rebound.map_or(0.0, |s| s.energy_at(rebound))
    }

    /// The stops' stiffness for small oscillations about the static deflection: a linear stop
    /// without clearance stiffens its side of the travel by `k`, and a harmonic motion of small
    /// amplitude feels the mean of the two sides' stiffness (the describing function of a
    /// bilinear spring), so each such stop adds `k/2`; a stop with clearance, or a progressive
    /// one, adds nothing there.
    pub fn stiffness_at_rest(&self) -> f64 {
        [self.bump, self.rebound]
            .iter()
            .flatten()
            .filter(|s| s.stop.clearance_m == 0.0 && s.stop.exponent == 1.0)
            .map(|s| 0.5 * s.stop.stiffness_n_m)
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stop(clearance_m: f64, stiffness_n_m: f64, exponent: f64) -> EndStop {
        EndStop {
            clearance_m,
            stiffness_n_m,
            exponent,
        }
    }

    #[test]
    fn a_stop_is_off_within_its_clearance_and_progressive_beyond() {
        let stops = AxleStops::placed(
            Some(stop(0.05, 2.0e6, 2.0)),
            Some(stop(0.08, 1.0e5, 1.0)),
            -0.1,
        );
        // Static at −0.1 m: the bump stop is met at −0.15 m, the rebound stop at −0.02 m.
        for delta in [-0.1499, -0.12, -0.1, -0.05, -0.0201] {
            assert_eq!(stops.force(delta), 0.0, "{delta}");
        }
        let (bump, _) = stops.forces(-0.17);
        assert!((bump - 2.0e6 * 0.02 * 0.02).abs() < 1e-9);
        assert!((stops.force(-0.17) + 800.0).abs() < 1e-9, "compression");
        assert!((stops.force(0.0) - 1.0e5 * 0.02).abs() < 1e-9, "tension");
        let cubic = AxleStops::placed(Some(stop(0.0, 1.0, 3.0)), None, 0.0);
        assert!((cubic.forces(-0.5).0 - 0.125).abs() < 1e-15);
    }

    #[test]
    fn the_energy_is_the_integral_of_the_force() {
        let stops = AxleStops::placed(
            Some(stop(0.02, 3.0e6, 2.5)),
            Some(stop(0.01, 4.0e5, 1.0)),
            -0.05,
        );
        // Simpson's rule between `a` and `b` (the force is smooth in between).
        let simpson = |a: f64, b: f64| {
            let n = 2000;
            let h = (b - a) / n as f64;
            (0..n)
                .map(|i| {
                    let x = a + i as f64 * h;
                    h * (stops.force(x) + 4.0 * stops.force(x + 0.5 * h) + stops.force(x + h)) / 6.0
                })
                .sum::<f64>()
        };
        for delta in [-0.11, -0.08, -0.06, -0.03, 0.02] {
            // The force is in the springs' sign, so the energy is ∫ f dδ from the static point;
            // the stops are met at −0.07 and −0.04 m, where the integral is cut.
            let mut cuts = vec![-0.05];
            cuts.extend(
                [-0.07, -0.04]
                    .into_iter()
                    .filter(|&c| (c - -0.05) * (c - delta) < 0.0),
            );
            cuts.push(delta);
            let integral: f64 = cuts.windows(2).map(|w| simpson(w[0], w[1])).sum();
            let energy = stops.energy(delta);
            assert!(
                (integral - energy).abs() <= 1e-9 * energy.max(1e-9),
                "{delta}: {integral} against {energy}"
            );
        }
    }

    #[test]
    fn only_a_linear_stop_without_clearance_stiffens_small_oscillations() {
        let both = AxleStops::placed(
            Some(stop(0.0, 1.0e4, 1.0)),
            Some(stop(0.0, 1.0e4, 1.0)),
            -0.1,
        );
        assert_eq!(both.stiffness_at_rest(), 1.0e4);
        // Both sides stiffened alike: the stops are exactly a linear spring of k about δ₀.
        for delta in [-0.3, -0.1, 0.05] {
            assert!((both.force(delta) - 1.0e4 * (delta + 0.1)).abs() < 1e-9);
        }
        let clear = AxleStops::placed(Some(stop(0.01, 1.0e4, 1.0)), None, -0.1);
        assert_eq!(clear.stiffness_at_rest(), 0.0);
        let progressive = AxleStops::placed(Some(stop(0.0, 1.0e4, 2.0)), None, -0.1);
        assert_eq!(progressive.stiffness_at_rest(), 0.0);
    }

    #[test]
    fn every_lane_is_the_scalar_force() {
        use crate::lanes::Lanes;
        let stops = AxleStops::placed(
            Some(stop(0.02, 3.0e6, 2.5)),
            Some(stop(0.01, 4.0e5, 1.0)),
            -0.05,
        );
        let deltas = Lanes([-0.2, -0.071, -0.05, 0.0]);
        let lanes = stops.force_of(deltas);
        for l in 0..4 {
            assert_eq!(lanes.0[l].to_bits(), stops.force(deltas.0[l]).to_bits());
        }
    }
}
