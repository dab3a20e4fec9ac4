//! Cases that differ only in the battery's position, integrated together: one pass of the
//! equations advances [`LANES`] (or [`WIDE_LANES`]) cases, which share the road and every
//! parameter but the body's lever arms and pitch inertia (spec §2).
//!
//! RK4 cases share the step grid as well, so the road is evaluated once for the group.
//! Adaptive cases (Dormand–Prince, Tsitouras, Verner) keep each its own clock, step size and controller: each lane steps, rejects
//! and stops as its case alone would, and only the arithmetic of the stages is done side by side.
//!
//! Each lane performs exactly the arithmetic of the case run alone ([`crate::lanes`]), so the
//! outcomes are bit for bit those of [`simulate`](crate::simulate::simulate). An RK4 group in which any case fails is run
//! again case by case, so that each case fails alone and with its own error; an adaptive lane
//! fails alone by construction.

use nalgebra::SVector;

use crate::control::{Controller, StateFeedback};
use crate::equilibrium::{self, Equilibrium};
use crate::lanes::recording::{ClockedRecorders, GridRecorders};
use crate::lanes::{Lanes, Real};
use crate::metrics::rms_from_integral;
use crate::model::{Arms, HalfCar, State};
use crate::ode::embedded_lanes::{self, Block, LaneObserver, LaneSystem};
use crate::ode::rk4;
use crate::ode::tableau::EmbeddedPair;
use crate::ode::{OdeSystem, Problem, Stop};
use crate::road::{RecentRoad, RoadAt, RoadSignal};
use crate::simulate::{simulate_until, Case, CaseRecorder, Method, Outcome, SEAT_ACCELERATION};
use crate::stepping::{with_pair, WithPair};
use crate::Error;

/// Cases per group: groups of eight where a run of neighbours allows, then of four.
pub const LANES: usize = 4;
/// The larger group.
pub const WIDE_LANES: usize = crate::lanes::MAX_LANES;

/// Whether `b` can be integrated together with `a`: both stepped in time without the ISO 2631
/// states or the battery's fatigue spectrum, and equal in everything but the battery's position (the solver included).
pub fn can_run_together(a: &Case, b: &Case) -> bool {
    if a.metrics.iso2631 || a.metrics.battery_fds.is_some() || a.solver.method == Method::Spectral {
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

/// The half-car of every lane, each lane at its own instant, with `∫ ÿ_S² dt` as a 15th state:
/// [`simulate`](crate::simulate::simulate)'s Dormand–Prince ride in lanes.
struct ClockedRide<'a, const L: usize> {
    car: &'a HalfCar,
    arms: Arms<Lanes<L>>,
    /// The road, asked for every lane's own instant at once.
    road: &'a RoadSignal,
}

impl<const L: usize> LaneSystem<L, 15> for ClockedRide<'_, L> {
    #[inline(always)]
    fn rhs(&self, t: Lanes<L>, y: &Block<L, 15>) -> Block<L, 15> {
        let road = self.road.at_lanes(t);
        // Without unbalance the forces are zero at every instant: no need to ask lane by lane.
        let unbalance = if self.car.has_unbalance() {
            t.map2(|t| self.car.unbalance_forces(t))
        } else {
            (Lanes::splat(0.0), Lanes::splat(0.0))
        };
        let x: &[Lanes<L>; 14] = y[..14].try_into().expect("fourteen states");
        let dx = self.car.derivative_at(&self.arms, unbalance, x, &road);
        let a = dx[SEAT_ACCELERATION];
        let mut out = [a * a; 15];
        out[..14].copy_from_slice(&dx);
        out
    }
}

/// Simulates a group of [`LANES`] or [`WIDE_LANES`] cases that [`can_run_together`] with the
/// first; returns exactly what [`simulate`](crate::simulate::simulate) returns for each. Any other slice is simulated case by
/// case.
pub fn simulate_lockstep(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
    simulate_lockstep_until(cases, Stop::NEVER)
}

/// As [`simulate_lockstep`], every lane ending with [`Error::Stopped`] soon after `stop` is
/// requested.
pub fn simulate_lockstep_until(cases: &[Case], stop: Stop<'_>) -> Vec<Result<Outcome, Error>> {
    // A case whose RK4 step does not suit its ride fails alone, with its own error.
    let together = cases
        .iter()
        .all(|c| can_run_together(&cases[0], c) && c.check_rk4_step().is_ok());
    if !together {
        return one_by_one(cases, stop);
    }
    match (cases.len(), cases[0].solver.method) {
        (LANES, Method::Rk4) => dispatch::<Rk4Group<LANES, { 14 * LANES }>>(cases, stop),
        (WIDE_LANES, Method::Rk4) => {
            dispatch::<Rk4Group<WIDE_LANES, { 14 * WIDE_LANES }>>(cases, stop)
        }
        (LANES | WIDE_LANES, method) => {
            with_pair(method, Clocked { cases, stop }).unwrap_or_else(|| one_by_one(cases, stop))
        }
        _ => one_by_one(cases, stop),
    }
}

/// A group of [`LANES`] or [`WIDE_LANES`] adaptive cases, run by the pair their method names.
struct Clocked<'a, 'b> {
    cases: &'a [Case],
    stop: Stop<'b>,
}

impl WithPair for Clocked<'_, '_> {
    type Output = Vec<Result<Outcome, Error>>;
    fn with<const S: usize, P: EmbeddedPair<S>>(self) -> Self::Output {
        if self.cases.len() == WIDE_LANES {
            dispatch::<ClockedGroup<WIDE_LANES, S, P>>(self.cases, self.stop)
        } else {
            dispatch::<ClockedGroup<LANES, S, P>>(self.cases, self.stop)
        }
    }
}

/// Each case on its own.
fn one_by_one(cases: &[Case], stop: Stop<'_>) -> Vec<Result<Outcome, Error>> {
    cases
        .iter()
        .map(|c| simulate_until(c, stop, |_| {}))
        .collect()
}

/// A group's whole simulation (integrator, derivative and observers), written to be inlined into
/// each of the builds [`dispatch`] chooses from.
trait GroupKernel {
    fn run(cases: &[Case], stop: Stop<'_>) -> Vec<Result<Outcome, Error>>;
}

/// Runs kernel `K` compiled for AVX2 where the CPU has it: a group's lanes then fill whole 256-bit
/// registers instead of spilling pairs of 128-bit ones. The arithmetic is the same IEEE operations
/// in the same order (Rust never fuses a multiply and an add on its own), so the outcomes are bit
/// for bit those of the portable build.
fn dispatch<K: GroupKernel>(cases: &[Case], stop: Stop<'_>) -> Vec<Result<Outcome, Error>> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        #[allow(unsafe_code)]
        // SAFETY: calling an AVX2 function is sound on a CPU that has just reported AVX2.
        return unsafe { run_avx2::<K>(cases, stop) };
    }
    K::run(cases, stop)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_avx2<K: GroupKernel>(cases: &[Case], stop: Stop<'_>) -> Vec<Result<Outcome, Error>> {
    K::run(cases, stop)
}

/// What every lane of a group starts from.
struct Group<const L: usize> {
    /// Each lane's own model, for its recorder.
    cars: [HalfCar; L],
    /// The model the lanes step with: the first lane's, with every lane's LQR design side by side.
    shared: HalfCar,
    equilibria: [Equilibrium; L],
    rests: [State; L],
    arms: Arms<Lanes<L>>,
}

impl<const L: usize> Group<L> {
    /// The lanes' models and equilibria; `None` when an equilibrium fails (the group then runs
    /// case by case, so that the case reports its own error).
    fn new(cases: &[Case]) -> Option<Self> {
        let mut controlled = Vec::with_capacity(L);
        for case in cases {
            controlled.push(case.controlled_model().ok()?);
        }
        let cars: [HalfCar; L] = controlled.try_into().ok()?;
        let mut equilibria = Vec::with_capacity(L);
        for car in &cars {
            equilibria.push(equilibrium::solve(car).ok()?);
        }
        let equilibria: [Equilibrium; L] = equilibria.try_into().ok()?;
        let rests: [State; L] = std::array::from_fn(|l| equilibria[l].state());
        let shared = if matches!(cars[0].controller(), Controller::Lqr(_)) {
            let controllers: [&Controller; L] = std::array::from_fn(|l| cars[l].controller());
            let feedback = StateFeedback::lanes_of(&controllers)?;
            cars[0]
                .clone()
                .with_controller(Controller::Lqr(Box::new(feedback)))
        } else {
            cars[0].clone()
        };
        let arm = |f: fn(&Arms<f64>) -> f64| Lanes(std::array::from_fn(|l| f(&cars[l].arms())));
        let arms = Arms {
            rear: arm(|a| a.rear),
            front: arm(|a| a.front),
            seat: arm(|a| a.seat),
            inv_inertia: arm(|a| a.inv_inertia),
            battery: arm(|a| a.battery),
            rear_rest: arm(|a| a.rear_rest),
            front_rest: arm(|a| a.front_rest),
        };
        Some(Self {
            cars,
            shared,
            equilibria,
            rests,
            arms,
        })
    }
}

/// RK4 groups: one grid, one road evaluation per stage for all lanes.
struct Rk4Group<const L: usize, const N: usize>;

impl<const L: usize, const N: usize> GroupKernel for Rk4Group<L, N> {
    #[inline(always)]
    fn run(cases: &[Case], stop: Stop<'_>) -> Vec<Result<Outcome, Error>> {
        debug_assert_eq!(N, 14 * L);
        let one_by_one = || one_by_one(cases, stop);
        let Some(Group {
            cars,
            shared,
            equilibria,
            rests,
            arms,
        }) = Group::<L>::new(cases)
        else {
            return one_by_one();
        };
        let signal = cases[0].road_signal();
        let road = RecentRoad::new(&signal);
        let system = LockstepRide::<L> {
            car: &shared,
            arms,
            road: &road,
        };
        let y0 = SVector::<f64, N>::from_fn(|i, _| rests[i % L][i / L]);
        let mut grid = GridRecorders::<L, N> {
            car: &shared,
            arms: &system.arms,
            road: &road,
            recorders: std::array::from_fn(|l| CaseRecorder::new(&cars[l], &rests[l])),
        };
        let breakpoints = signal.breakpoints();
        let problem = Problem::new(y0, signal.duration_s()).with_breakpoints(&breakpoints);
        let integrated =
            rk4::integrate_observed(&system, &problem, cases[0].solver.step_s, stop, &mut grid);
        let recorders = grid.recorders;
        match integrated {
            Ok((_, stats)) => (0..L)
                .map(|l| Ok(recorders[l].outcome(&cars[l], equilibria[l], None, None, stats)))
                .collect(),
            // A stop ends every lane; any other failure is some lane's own, found one by one.
            Err(e @ Error::Stopped { .. }) => vec![Err(e); L],
            Err(_) => one_by_one(),
        }
    }
}

/// Adaptive groups of pair `P`: a clock per lane ([`embedded_lanes::integrate`]).
struct ClockedGroup<const L: usize, const S: usize, P>(std::marker::PhantomData<P>);

impl<const L: usize, const S: usize, P: EmbeddedPair<S>> GroupKernel for ClockedGroup<L, S, P> {
    #[inline(always)]
    fn run(cases: &[Case], stop: Stop<'_>) -> Vec<Result<Outcome, Error>> {
        let Some(Group {
            cars,
            shared,
            equilibria,
            rests,
            arms,
        }) = Group::<L>::new(cases)
        else {
            return one_by_one(cases, stop);
        };
        let signal = cases[0].road_signal();
        let system = ClockedRide::<L> {
            car: &shared,
            arms,
            road: &signal,
        };
        let y0: Block<L, 15> = std::array::from_fn(|s| {
            Lanes(std::array::from_fn(
                |l| if s < 14 { rests[l][s] } else { 0.0 },
            ))
        });
        let mut clocked = ClockedRecorders::<L> {
            car: &shared,
            arms: &system.arms,
            road: &signal,
            recorders: std::array::from_fn(|l| CaseRecorder::new(&cars[l], &rests[l])),
        };
        let solver = &cases[0].solver;
        let options = solver.adaptive_options();
        let duration = signal.duration_s();
        let breakpoints = signal.breakpoints();
        let problem = Problem::new(y0, duration).with_breakpoints(&breakpoints);
        let integrated = embedded_lanes::integrate::<L, 15, S, P, _>(
            &system,
            &problem,
            &options,
            stop,
            // Through a closure, which the optimiser keeps out of line: the recorders are not
            // compiled into every pair's loop (see `lanes::recording`).
            &mut |seen: &[bool; L], t, y: &Block<L, 15>, dy: &Block<L, 15>| {
                clocked.observe(seen, t, y, dy)
            },
        );
        let recorders = clocked.recorders;
        let mut l = 0;
        integrated
            .map(|result| {
                let outcome = result.map(|(y, stats)| {
                    let rms = rms_from_integral(y[14], duration);
                    recorders[l].outcome(&cars[l], equilibria[l], Some(rms), None, stats)
                });
                l += 1;
                outcome
            })
            .into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{Road, SineRoad};
    use crate::simulate::simulate;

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
    fn an_lqr_group_steps_with_every_lanes_own_design() {
        let mut cases = wide_group(0.02, WIDE_LANES);
        for c in &mut cases {
            c.control.law = crate::control::Law::Lqr;
            c.control.lqr.weights.seat_acc = 1.0;
        }
        let group = Group::<WIDE_LANES>::new(&cases).expect("the lanes' designs");
        let Controller::Lqr(shared) = group.shared.controller() else {
            panic!("the lanes ride an LQR");
        };
        let own = |l: usize| StateFeedback::lanes_of(&[group.cars[l].controller()]).unwrap();
        assert_eq!(
            **shared,
            StateFeedback::lanes_of(&group.cars.each_ref().map(|c| c.controller())).unwrap()
        );
        assert!(own(0).gain != own(WIDE_LANES - 1).gain);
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
                LANES => Rk4Group::<LANES, { 14 * LANES }>::run(&cases, Stop::NEVER),
                _ => Rk4Group::<WIDE_LANES, { 14 * WIDE_LANES }>::run(&cases, Stop::NEVER),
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
        assert!(can_run_together(&cases[0], &cases[3]));
        let mut faster = cases[1].clone();
        faster.speed_kmh += 1.0;
        assert!(!can_run_together(&cases[0], &faster));
        let mut adaptive = cases[0].clone();
        adaptive.solver.method = Method::Dopri5;
        assert!(!can_run_together(&cases[0], &adaptive));
        assert!(can_run_together(&adaptive, &adaptive.clone()));
        let mut comfort = cases[0].clone();
        comfort.metrics.iso2631 = true;
        assert!(!can_run_together(&comfort, &comfort.clone()));
        let mut heavier = cases[1].clone();
        heavier.vehicle.battery.mass_kg += 1.0;
        assert!(!can_run_together(&cases[0], &heavier));
    }

    fn adaptive(mut cases: Vec<Case>, method: Method) -> Vec<Case> {
        for c in &mut cases {
            c.solver.method = method;
        }
        cases
    }

    /// The portable build of an adaptive group of `L` lanes.
    struct Portable<'a, const L: usize>(&'a [Case]);

    impl<const L: usize> WithPair for Portable<'_, L> {
        type Output = Vec<Result<Outcome, Error>>;
        fn with<const S: usize, P: EmbeddedPair<S>>(self) -> Self::Output {
            ClockedGroup::<L, S, P>::run(self.0, Stop::NEVER)
        }
    }

    fn portable<const L: usize>(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
        with_pair(cases[0].solver.method, Portable::<L>(cases)).expect("an adaptive method")
    }

    /// Both builds of an adaptive group against the cases run alone.
    fn assert_clocked_group_is_exact(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
        let portable = match cases.len() {
            LANES => portable::<LANES>(cases),
            _ => portable::<WIDE_LANES>(cases),
        };
        let dispatched = simulate_lockstep(cases);
        for ((case, p), d) in cases.iter().zip(&portable).zip(&dispatched) {
            let alone = simulate(case);
            assert_eq!(p, &alone);
            assert_eq!(d, &alone);
        }
        portable
    }

    #[test]
    fn an_adaptive_group_gives_each_case_exactly_its_single_run() {
        // The unbalance at each lane's instants and the humps' breakpoints at its own steps.
        for method in Method::ADAPTIVE {
            let mut humps = adaptive(vec![Case::default(); WIDE_LANES], method);
            for (l, c) in humps.iter_mut().enumerate() {
                c.vehicle.battery.position_m = -0.4 + 0.45 * l as f64;
                c.speed_kmh = 40.0;
            }
            for cases in [adaptive(group(0.03), method), humps] {
                let outcomes = assert_clocked_group_is_exact(&cases);
                // The lanes did take different steps: they were not run in lock-step.
                let steps: Vec<u64> = outcomes
                    .iter()
                    .map(|o| o.as_ref().unwrap().stats.steps)
                    .collect();
                assert!(steps.iter().any(|&s| s != steps[0]), "{steps:?}");
            }
        }
    }

    #[test]
    fn an_adaptive_lane_that_fails_fails_alone() {
        for method in Method::ADAPTIVE {
            a_lane_that_fails_fails_alone(method);
        }
    }

    fn a_lane_that_fails_fails_alone(method: Method) {
        let cases = adaptive(wide_group(0.05, WIDE_LANES), method);
        let mut steps: Vec<u64> = cases
            .iter()
            .map(|c| simulate(c).unwrap().stats.steps)
            .collect();
        steps.sort_unstable();
        // A budget that some lanes need more than and others do not.
        let budget = steps[WIDE_LANES / 2];
        assert!(
            steps[0] < budget && budget < steps[WIDE_LANES - 1],
            "{steps:?}"
        );
        let mut limited = cases.clone();
        for c in &mut limited {
            c.solver.max_steps = budget;
        }
        let outcomes = assert_clocked_group_is_exact(&limited);
        assert!(outcomes
            .iter()
            .any(|o| matches!(o, Err(Error::MaxSteps { .. }))));
        assert!(outcomes.iter().any(Result::is_ok));
    }
}
