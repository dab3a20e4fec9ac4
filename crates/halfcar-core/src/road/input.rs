//! What the model reads of a road at an instant: both axles' heights and rates ([`RoadInput`]),
//! from anything that can give them ([`RoadAt`]), remembered for the stages that ask twice.

use crate::lanes::{Lanes, Real};
use crate::road::RoadSignal;

/// Anything that gives both axles' road input at a time: a [`RoadSignal`], or a [`RecentRoad`]
/// in front of one.
pub trait RoadAt {
    /// Both axles' inputs at time `t`.
    fn at(&self, t: f64) -> RoadInput;
}

impl RoadAt for RoadSignal {
    #[inline(always)]
    fn at(&self, t: f64) -> RoadInput {
        RoadSignal::at(self, t)
    }
}

/// A [`RoadSignal`] that remembers its last answer. RK4's two middle stages ask for the same
/// instant, and so do its last stage, the next step's first stage and the observer at a grid
/// point (Dormand–Prince's last stage, by FSAL, and its observer likewise): one evaluation of the
/// road serves them all, and its sines are a large part of a derivative's cost. The answer is the
/// signal's own, bit for bit.
#[derive(Debug)]
pub struct RecentRoad<'a> {
    signal: &'a RoadSignal,
    last: std::cell::Cell<(f64, RoadInput)>,
}

impl<'a> RecentRoad<'a> {
    /// Remembers the answers of `signal`.
    pub fn new(signal: &'a RoadSignal) -> Self {
        Self {
            signal,
            last: std::cell::Cell::new((f64::NAN, RoadInput::default())),
        }
    }
}

impl RoadAt for RecentRoad<'_> {
    #[inline(always)]
    fn at(&self, t: f64) -> RoadInput {
        let (last_t, last) = self.last.get();
        // The same bits: -0.0 is not 0.0 here, so the answer is the signal's exactly.
        if last_t.to_bits() == t.to_bits() {
            return last;
        }
        let input = self.signal.at(t);
        self.last.set((t, input));
        input
    }
}

/// Road height and its rate under both tyres at one instant (in [`Lanes`], one instant per lane).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RoadInput<T = f64> {
    /// `u_F`, m.
    pub front: T,
    /// `u̇_F`, m/s.
    pub front_rate: T,
    /// `u_R`, m.
    pub rear: T,
    /// `u̇_R`, m/s.
    pub rear_rate: T,
}

impl RoadInput {
    /// The same input in every lane.
    #[inline(always)]
    pub fn splat<T: Real>(&self) -> RoadInput<T> {
        RoadInput {
            front: T::splat(self.front),
            front_rate: T::splat(self.front_rate),
            rear: T::splat(self.rear),
            rear_rate: T::splat(self.rear_rate),
        }
    }
}

impl<const L: usize> RoadInput<Lanes<L>> {
    /// Lane `l`'s input set to `input`.
    #[inline(always)]
    pub fn set_lane(&mut self, l: usize, input: &RoadInput) {
        self.front.0[l] = input.front;
        self.front_rate.0[l] = input.front_rate;
        self.rear.0[l] = input.rear;
        self.rear_rate.0[l] = input.rear_rate;
    }
}
