//! What a group records at each output point: every lane's deflections, tyre forces, suspension
//! forces and battery acceleration computed side by side, then handed to each lane's own
//! [`CaseRecorder`] exactly as its case alone hands them — at every grid point of an RK4 group,
//! after each trial for the lanes an adaptive group has just moved on.
//!
//! Observers of their own types rather than closures: the RK4 group's is compiled into the group
//! kernel's AVX2 (this work was a fifth of a passive group's time, left out of line without it).
//! The adaptive groups call theirs through a closure on purpose: forced into the loop of every
//! embedded pair it would be compiled once per pair, lane width and kernel, for a smaller share
//! of the work (an adaptive group records only its accepted steps).

use nalgebra::SVector;

use crate::lanes::Lanes;
use crate::model::{dof, Arms, HalfCar};
use crate::ode::embedded_lanes::{Block, LaneObserver};
use crate::ode::Observer;
use crate::road::{RecentRoad, RoadAt, RoadSignal};
use crate::simulate::{CaseRecorder, SEAT_ACCELERATION};

/// The `L` lanes' recorders of an RK4 group of `N = 14 L` states (state `s` of lane `l` at
/// `s * L + l`).
pub(super) struct GridRecorders<'a, 'r, const L: usize, const N: usize> {
    pub car: &'a HalfCar,
    pub arms: &'a Arms<Lanes<L>>,
    pub road: &'a RecentRoad<'r>,
    pub recorders: [CaseRecorder; L],
}

impl<const L: usize, const N: usize> Observer<N> for GridRecorders<'_, '_, L, N> {
    #[inline(always)]
    fn observe(&mut self, t: f64, y: &SVector<f64, N>, dy: &SVector<f64, N>) {
        let (car, arms) = (self.car, self.arms);
        let lanes_of = |v: &SVector<f64, N>, s: usize| {
            let mut lanes = [0.0; L];
            lanes.copy_from_slice(&v.as_slice()[s * L..(s + 1) * L]);
            Lanes(lanes)
        };
        let mut x = [Lanes([0.0; L]); 14];
        for (s, lanes) in x.iter_mut().enumerate() {
            *lanes = lanes_of(y, s);
        }
        let input = self.road.at(t).splat();
        let (travel, tires) = car.suspension_and_tires_of(arms, &x, &input);
        let forces = car.suspension_forces_of(arms, &x, &input);
        let seat = dof::VELOCITY + dof::SEAT;
        let pitch = dof::VELOCITY + dof::PITCH;
        // Every lane's battery acceleration at once, as each case alone computes it.
        let battery = car.point_acceleration_at(
            arms.battery,
            car.pitch_sin_cos_of(x[dof::PITCH]),
            x[pitch],
            lanes_of(dy, dof::VELOCITY + dof::BODY),
            lanes_of(dy, pitch),
        );
        for (l, recorder) in self.recorders.iter_mut().enumerate() {
            recorder.add_point(
                t,
                dy[seat * L + l],
                dy[pitch * L + l],
                battery.0[l],
                [travel[0].0[l], travel[1].0[l]],
                [tires[0].0[l], tires[1].0[l]],
                &forces.lane(l),
            );
        }
    }
}

/// The `L` lanes' recorders of an adaptive group, each lane over the road at its own instant.
pub(super) struct ClockedRecorders<'a, const L: usize> {
    pub car: &'a HalfCar,
    pub arms: &'a Arms<Lanes<L>>,
    pub road: &'a RoadSignal,
    pub recorders: [CaseRecorder; L],
}

impl<const L: usize> LaneObserver<L, 15> for ClockedRecorders<'_, L> {
    #[inline(always)]
    fn observe(&mut self, seen: &[bool; L], t: Lanes<L>, y: &Block<L, 15>, dy: &Block<L, 15>) {
        let (car, arms) = (self.car, self.arms);
        // For a seen lane, exactly what its case alone records; the others' are ignored.
        let x: &[Lanes<L>; 14] = y[..14].try_into().expect("fourteen states");
        let input = self.road.at_lanes(t);
        let (travel, tires) = car.suspension_and_tires_of(arms, x, &input);
        let forces = car.suspension_forces_of(arms, x, &input);
        let pitch = dof::VELOCITY + dof::PITCH;
        let battery = car.point_acceleration_at(
            arms.battery,
            car.pitch_sin_cos_of(x[dof::PITCH]),
            x[pitch],
            dy[dof::VELOCITY + dof::BODY],
            dy[pitch],
        );
        for (l, recorder) in self.recorders.iter_mut().enumerate() {
            if !seen[l] {
                continue;
            }
            recorder.add_point(
                t.0[l],
                dy[SEAT_ACCELERATION].0[l],
                dy[pitch].0[l],
                battery.0[l],
                [travel[0].0[l], travel[1].0[l]],
                [tires[0].0[l], tires[1].0[l]],
                &forces.lane(l),
            );
        }
    }
}
