//! Cases that differ only in the battery's position, integrated together by RK4: one pass of the
//! equations advances [`LANES`] cases, which share the road, the step grid and every parameter but
//! the body's lever arms and pitch inertia (spec §2).
//!
//! Each lane performs exactly the arithmetic of the case run alone ([`crate::lanes`]), so the
//! outcomes are bit for bit those of [`simulate`]; a group in which any case fails (an
//! equilibrium that does not converge, a divergence) is run again case by case, so that each case
//! fails alone and with its own error.

use nalgebra::SVector;

use crate::equilibrium;
use crate::lanes::Lanes;
use crate::model::{dof, Arms, HalfCar, State};
use crate::ode::OdeSystem;
use crate::rk4;
use crate::road::{RecentRoad, RoadAt};
use crate::simulate::{simulate, Case, CaseRecorder, Method, Outcome};
use crate::Error;

/// Cases per group: groups of eight where a run of neighbours allows, then of four.
pub const LANES: usize = 4;
/// The larger group.
pub const WIDE_LANES: usize = 8;

/// Whether `b` can be integrated in lock-step with `a`: both by RK4 without the ISO 2631 states,
/// and equal in everything but the battery's position.
pub fn can_share_steps(a: &Case, b: &Case) -> bool {
    if a.solver.method != Method::Rk4 || a.metrics.iso2631 {
        return false;
    }
    let mut b = b.clone();
    b.vehicle.battery.position_m = a.vehicle.battery.position_m;
    &b == a
}

/// The half-car of every lane over one road: `L` lanes, `N = 14 L` states, state `s` of lane `l`
/// at `s * L + l`.
struct LockstepRide<'a, 'r, const L: usize> {
    car: &'a HalfCar,
    arms: Arms<Lanes<L>>,
    road: &'a RecentRoad<'r>,
}

/// The group's states as the equations take them: `x[s]` holds state `s` of every lane.
#[inline(always)]
fn unpack<const L: usize, const N: usize>(y: &SVector<f64, N>) -> [Lanes<L>; 14] {
    let mut x = [Lanes([0.0; L]); 14];
    for (s, lanes) in x.iter_mut().enumerate() {
        lanes.0.copy_from_slice(&y.as_slice()[s * L..(s + 1) * L]);
    }
    x
}

impl<const L: usize, const N: usize> OdeSystem<N> for LockstepRide<'_, '_, L> {
    #[inline(always)]
    fn rhs(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N> {
        let dx = self
            .car
            .derivative_of(&self.arms, t, &unpack::<L, N>(y), &self.road.at(t));
        let mut out = SVector::<f64, N>::zeros();
        for (s, lanes) in dx.iter().enumerate() {
            out.as_mut_slice()[s * L..(s + 1) * L].copy_from_slice(&lanes.0);
        }
        out
    }
}

/// Simulates a group of [`LANES`] or [`WIDE_LANES`] cases that [`can_share_steps`] with the
/// first; returns exactly what [`simulate`] returns for each. Any other slice is simulated case by
/// case.
pub fn simulate_lockstep(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
    let shared = cases.iter().all(|c| can_share_steps(&cases[0], c));
    match cases.len() {
        LANES if shared => simulate_group::<LANES, { 14 * LANES }>(cases),
        WIDE_LANES if shared => simulate_group::<WIDE_LANES, { 14 * WIDE_LANES }>(cases),
        _ => cases.iter().map(simulate).collect(),
    }
}

/// [`simulate_group_portable`] compiled for AVX2 where the CPU has it: a group's lanes then fill
/// whole 256-bit registers instead of spilling pairs of 128-bit ones. The arithmetic is the same
/// IEEE operations in the same order (Rust never fuses a multiply and an add on its own), so the
/// outcomes are bit for bit those of the portable build.
fn simulate_group<const L: usize, const N: usize>(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        #[allow(unsafe_code)]
        // SAFETY: calling an AVX2 function is sound on a CPU that has just reported AVX2.
        return unsafe { simulate_group_avx2::<L, N>(cases) };
    }
    simulate_group_portable::<L, N>(cases)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn simulate_group_avx2<const L: usize, const N: usize>(
    cases: &[Case],
) -> Vec<Result<Outcome, Error>> {
    simulate_group_portable::<L, N>(cases)
}

/// The group's simulation, inlined whole (integrator, derivative and observers) into whichever
/// of the two builds above calls it.
#[inline(always)]
fn simulate_group_portable<const L: usize, const N: usize>(
    cases: &[Case],
) -> Vec<Result<Outcome, Error>> {
    debug_assert_eq!(N, 14 * L);
    let one_by_one = || cases.iter().map(simulate).collect();
    let cars: [HalfCar; L] = std::array::from_fn(|l| cases[l].model());
    let mut equilibria = Vec::with_capacity(L);
    for car in &cars {
        match equilibrium::solve(car) {
            Ok(eq) => equilibria.push(eq),
            Err(_) => return one_by_one(),
        }
    }
    let rests: [State; L] = std::array::from_fn(|l| equilibria[l].state());
    let arm = |f: fn(&Arms<f64>) -> f64| Lanes(std::array::from_fn(|l| f(&cars[l].arms())));
    let arms = Arms {
        rear: arm(|a| a.rear),
        front: arm(|a| a.front),
        seat: arm(|a| a.seat),
        inv_inertia: arm(|a| a.inv_inertia),
    };
    let signal = cases[0].road_signal();
    let road = RecentRoad::new(&signal);
    let system = LockstepRide::<L> {
        car: &cars[0],
        arms,
        road: &road,
    };
    let y0 = SVector::<f64, N>::from_fn(|i, _| rests[i % L][i / L]);
    let mut recorders: [CaseRecorder; L] =
        std::array::from_fn(|l| CaseRecorder::new(&cars[l], &rests[l]));
    let seat = dof::VELOCITY + dof::SEAT;
    let pitch = dof::VELOCITY + dof::PITCH;
    let integrated = rk4::integrate(
        &system,
        y0,
        signal.duration_s(),
        cases[0].solver.step_s,
        &signal.breakpoints(),
        |t, y, dy| {
            let (travel, tires) =
                cars[0].suspension_and_tires_of(&arms, &unpack::<L, N>(y), &road.at(t));
            for (l, recorder) in recorders.iter_mut().enumerate() {
                recorder.add_point(
                    t,
                    dy[seat * L + l],
                    dy[pitch * L + l],
                    [travel[0].0[l], travel[1].0[l]],
                    [tires[0].0[l], tires[1].0[l]],
                );
            }
        },
    );
    match integrated {
        Ok((_, stats)) => (0..L)
            .map(|l| Ok(recorders[l].outcome(&cars[l], equilibria[l], None, None, stats)))
            .collect(),
        Err(_) => one_by_one(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{Road, SineRoad};

    fn group(amplitude_m: f64) -> Vec<Case> {
        wide_group(amplitude_m, LANES)
    }

    fn wide_group(amplitude_m: f64, lanes: usize) -> Vec<Case> {
        (0..lanes)
            .map(|l| {
                let mut case = Case::default();
                case.model.motor_unbalance = true;
                case.speed_kmh = 50.0;
                case.road = Road::Sine(SineRoad {
                    name: None,
                    amplitude_m,
                    wavelength_m: 1.0,
                    length_m: 5.0,
                });
                case.vehicle.battery.position_m = -0.4 + 3.5 * l as f64 / lanes as f64;
                case
            })
            .collect()
    }

    #[test]
    fn a_group_gives_each_case_exactly_its_single_run() {
        for cases in [group(0.02), wide_group(0.03, WIDE_LANES), {
            let mut humps = vec![Case::default(); LANES];
            for (l, c) in humps.iter_mut().enumerate() {
                c.vehicle.battery.position_m = 0.3 * l as f64;
                c.speed_kmh = 90.0;
            }
            humps
        }] {
            let together = simulate_lockstep(&cases);
            for (case, outcome) in cases.iter().zip(together) {
                assert_eq!(outcome.unwrap(), simulate(case).unwrap());
            }
            // The portable build too, whichever one this CPU dispatches to.
            let portable = match cases.len() {
                LANES => simulate_group_portable::<LANES, { 14 * LANES }>(&cases),
                _ => simulate_group_portable::<WIDE_LANES, { 14 * WIDE_LANES }>(&cases),
            };
            for (case, outcome) in cases.iter().zip(portable) {
                assert_eq!(outcome.unwrap(), simulate(case).unwrap());
            }
        }
    }

    #[test]
    fn a_diverging_case_fails_alone_with_its_own_error() {
        let mut cases = group(0.02);
        // The harshest sinusoid (spec §10): RK4 at 0.1 ms diverges there.
        for c in &mut cases {
            c.speed_kmh = 96.0;
            c.road = Road::Sine(SineRoad {
                name: None,
                amplitude_m: 0.1,
                wavelength_m: 0.2,
                length_m: 5.0,
            });
        }
        let together = simulate_lockstep(&cases);
        for (case, outcome) in cases.iter().zip(together) {
            assert!(
                matches!(outcome, Err(Error::Diverged { .. })),
                "{outcome:?}"
            );
            assert_eq!(outcome, simulate(case));
        }
    }

    #[test]
    fn only_cases_equal_but_for_the_battery_share_steps() {
        let cases = group(0.02);
        assert!(can_share_steps(&cases[0], &cases[3]));
        let mut faster = cases[1].clone();
        faster.speed_kmh += 1.0;
        assert!(!can_share_steps(&cases[0], &faster));
        let mut adaptive = cases[0].clone();
        adaptive.solver.method = Method::Dopri5;
        assert!(!can_share_steps(&adaptive, &adaptive.clone()));
        let mut heavier = cases[1].clone();
        heavier.vehicle.battery.mass_kg += 1.0;
        assert!(!can_share_steps(&cases[0], &heavier));
    }
}
