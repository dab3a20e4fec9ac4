//! Sinusoids of different amplitudes and wavelengths at one speed, one per lane: what lets an
//! adaptive lane group ([`crate::lockstep`]) carry the cases of several scenarios at once — the
//! refinements of a sinusoid study's optima ride four or eight scenarios to a group instead of one.

use super::{RoadInput, RoadSignal, Shape};
use crate::lanes::{trig, Lanes};

/// The road of a lane group: one signal for every lane, or each lane's own sinusoid. One type for
/// both, so that the group kernel is compiled once: the choice costs a branch per derivative.
#[derive(Clone, Debug, PartialEq)]
pub enum LaneRoad<const L: usize> {
    /// Every lane over the same road.
    Shared(RoadSignal),
    /// Each lane over its own sinusoid.
    Sines(SineLanes<L>),
}

impl<const L: usize> LaneRoad<L> {
    /// The road of `signals` (one per lane): shared where they are equal, else each lane's own
    /// sinusoid; `None` where they differ and are not all sinusoids of one duration and speed.
    pub fn new(signals: &[RoadSignal]) -> Option<Self> {
        let first = signals.first()?;
        if signals.iter().all(|s| s == first) {
            return Some(Self::Shared(first.clone()));
        }
        SineLanes::new(signals).map(Self::Sines)
    }

    /// Both axles' inputs of every lane, lane `l` at `t[l]`.
    #[inline(always)]
    pub fn at_lanes(&self, t: Lanes<L>) -> RoadInput<Lanes<L>> {
        match self {
            Self::Shared(signal) => signal.at_lanes(t),
            Self::Sines(sines) => sines.at_lanes(t),
        }
    }
}

/// The sinusoids of `L` signals (spec §6, `u = A sin Ω t`), each lane its own amplitude `A`,
/// frequency `Ω = 2π V / λ` and rear-axle lag `Ω τ`: lane `l` answers exactly what its own
/// [`RoadSignal::at`] answers, in one packed `sin_cos` for all lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SineLanes<const L: usize> {
    amplitude: Lanes<L>,
    omega: Lanes<L>,
    /// `(cos Ωτ, sin Ωτ)` of each lane.
    lag: (Lanes<L>, Lanes<L>),
}

impl<const L: usize> SineLanes<L> {
    /// The lanes of `signals` (`L` of them), or `None` unless every one is a sinusoid and all
    /// last equally long with the same rear-axle delay (one clock's end and one speed for all).
    pub fn new(signals: &[RoadSignal]) -> Option<Self> {
        if signals.len() != L {
            return None;
        }
        let first = &signals[0];
        let mut lanes = Self {
            amplitude: Lanes([0.0; L]),
            omega: Lanes([0.0; L]),
            lag: (Lanes([0.0; L]), Lanes([0.0; L])),
        };
        for (l, signal) in signals.iter().enumerate() {
            let Shape::Sine { amplitude, omega } = signal.shape else {
                return None;
            };
            if signal.duration_s != first.duration_s || signal.delay_s != first.delay_s {
                return None;
            }
            lanes.amplitude.0[l] = amplitude;
            lanes.omega.0[l] = omega;
            lanes.lag.0 .0[l] = signal.lag.0;
            lanes.lag.1 .0[l] = signal.lag.1;
        }
        Some(lanes)
    }
}

impl<const L: usize> SineLanes<L> {
    /// Both axles' inputs of every lane, lane `l` over its own sinusoid at `t[l]`.
    #[inline(always)]
    pub fn at_lanes(&self, t: Lanes<L>) -> RoadInput<Lanes<L>> {
        input(self.amplitude, self.omega, self.lag, t)
    }
}

/// The sinusoid's inputs at `t`, lane by lane: the scalar arithmetic of [`RoadSignal::at`] in the
/// same order (the rear's phase is the front's rotated back by `Ω τ`,
/// `sin(a − b) = sin a cos b − cos a sin b`), so that each lane is bit for bit its own signal.
#[inline(always)]
pub(super) fn input<const L: usize>(
    amplitude: Lanes<L>,
    omega: Lanes<L>,
    (cos_lag, sin_lag): (Lanes<L>, Lanes<L>),
    t: Lanes<L>,
) -> RoadInput<Lanes<L>> {
    let (s, c) = trig::sin_cos_lanes(omega * t);
    let (s_rear, c_rear) = (s * cos_lag - c * sin_lag, c * cos_lag + s * sin_lag);
    RoadInput {
        front: amplitude * s,
        front_rate: amplitude * omega * c,
        rear: amplitude * s_rear,
        rear_rate: amplitude * omega * c_rear,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{Road, SineRoad};

    fn signal(amplitude_m: f64, wavelength_m: f64, speed_m_s: f64) -> RoadSignal {
        let road = Road::Sine(SineRoad {
            name: None,
            amplitude_m,
            wavelength_m,
            length_m: 60.0,
        });
        RoadSignal::new(&road, speed_m_s, 2.7)
    }

    #[test]
    fn each_lane_is_its_own_sinusoid_bit_for_bit() {
        let signals = [
            signal(0.01, 0.2, 13.9),
            signal(0.1, 30.0, 13.9),
            signal(0.05, 1.0, 13.9),
            signal(0.02, 5.0, 13.9),
        ];
        let lanes = SineLanes::<4>::new(&signals).expect("four sinusoids at one speed");
        for step in 0..500 {
            let t = Lanes(std::array::from_fn(|l| {
                1e-3 * step as f64 + 0.37 * l as f64
            }));
            let together = lanes.at_lanes(t);
            for (l, signal) in signals.iter().enumerate() {
                let alone = signal.at(t.0[l]);
                assert_eq!(together.front.0[l].to_bits(), alone.front.to_bits());
                assert_eq!(
                    together.front_rate.0[l].to_bits(),
                    alone.front_rate.to_bits()
                );
                assert_eq!(together.rear.0[l].to_bits(), alone.rear.to_bits());
                assert_eq!(together.rear_rate.0[l].to_bits(), alone.rear_rate.to_bits());
            }
        }
    }

    #[test]
    fn only_sinusoids_of_one_length_and_speed_share_lanes() {
        let one = signal(0.01, 0.2, 13.9);
        assert!(SineLanes::<2>::new(&[one.clone(), signal(0.1, 30.0, 13.9)]).is_some());
        assert!(SineLanes::<2>::new(&[one.clone(), signal(0.01, 0.2, 26.7)]).is_none());
        let humps = RoadSignal::new(&Road::default(), 13.9, 2.7);
        assert!(SineLanes::<2>::new(&[one.clone(), humps.clone()]).is_none());
        assert!(SineLanes::<2>::new(std::slice::from_ref(&one)).is_none());
        assert!(matches!(
            LaneRoad::<2>::new(&[one.clone(), one.clone()]),
            Some(LaneRoad::Shared(_))
        ));
        assert!(matches!(
            LaneRoad::<2>::new(&[one.clone(), signal(0.1, 30.0, 13.9)]),
            Some(LaneRoad::Sines(_))
        ));
        assert!(LaneRoad::<2>::new(&[one, humps]).is_none());
    }
}
