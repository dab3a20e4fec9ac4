//! One case from parameters to metrics: equilibrium, integration, and the seat-acceleration RMS.

use std::sync::Arc;

use nalgebra::SVector;

use crate::body::BodyProperties;
use crate::comfort::{self, ComfortMetrics, RunningRms, WkFilter};
use crate::control::{SuspensionForces, WorkRecorder};
use crate::equilibrium::{self, Equilibrium};
use crate::fatigue::{FatigueSpectrum, TimeDomainFatigue};
use crate::frequency::spectral::{spectral_fatigue, spectral_metrics, spectral_rms};
use crate::frequency::Linearised;
use crate::metrics::{rms_from_integral, ChassisRecorder, Metrics, SampledRms};
use crate::model::{dof, HalfCar, State};
use crate::ode::{OdeSystem, Problem, Stats, Stop};
use crate::road::{RecentRoad, RoadAt, RoadInput, RoadSignal};
use crate::stepping::integrate;
use crate::Error;

pub use crate::case::{Case, Method, MetricOptions, Solver, MAX_SPEED_KMH};

/// Index of the seat acceleration `ÿ_S` in the state derivative.
pub const SEAT_ACCELERATION: usize = dof::VELOCITY + dof::SEAT;

/// The half-car driven over a road: the 14-state system both integrators solve. The road is a
/// [`RoadSignal`], or a [`RecentRoad`] that spares the repeated instants.
#[derive(Debug)]
pub struct Ride<'a, R = RoadSignal> {
    /// The model.
    pub car: &'a HalfCar,
    /// The road input.
    pub road: &'a R,
}

impl<R> Clone for Ride<'_, R> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<R> Copy for Ride<'_, R> {}

impl<R: RoadAt> OdeSystem<14> for Ride<'_, R> {
    #[inline(always)]
    fn rhs(&self, t: f64, y: &State) -> State {
        self.car.derivative(t, y, &self.road.at(t))
    }
}

/// [`Ride`] with a 15th state carrying `∫ ÿ_S² dt`, so that an adaptive method delivers the RMS to its
/// own tolerance without resampling (spec §7).
#[derive(Clone, Copy, Debug)]
struct RideWithQuadrature<'a, R>(Ride<'a, R>);

impl<R: RoadAt> OdeSystem<15> for RideWithQuadrature<'_, R> {
    #[inline(always)]
    fn rhs(&self, t: f64, y: &SVector<f64, 15>) -> SVector<f64, 15> {
        let dx = self.0.rhs(t, &head(y));
        let a = dx[SEAT_ACCELERATION];
        let mut out = SVector::<f64, 15>::zeros();
        out.as_mut_slice()[..14].copy_from_slice(dx.as_slice());
        out[14] = a * a;
        out
    }
}

/// The 14 vehicle states at the head of an augmented vector (a plain copy: nalgebra's view
/// conversion goes through an iterator, which costs more than the derivative's arithmetic).
#[inline(always)]
fn head<const N: usize>(y: &SVector<f64, N>) -> State {
    let mut x = State::zeros();
    x.as_mut_slice().copy_from_slice(&y.as_slice()[..14]);
    x
}

/// An augmented initial state: `x` followed by zeros.
fn augmented<const N: usize>(x: &State) -> SVector<f64, N> {
    let mut y = SVector::<f64, N>::zeros();
    y.as_mut_slice()[..14].copy_from_slice(x.as_slice());
    y
}

/// Layout of [`RideWithComfort`]'s 25 states after the vehicle's 14.
mod comfort_state {
    /// First of the eight Wk filter states.
    pub const FILTER: usize = 14;
    /// `∫ ÿ_S² dt`.
    pub const SQUARE: usize = 22;
    /// `∫ a_w² dt`.
    pub const WEIGHTED_SQUARE: usize = 23;
    /// `∫ a_w⁴ dt`.
    pub const WEIGHTED_FOURTH: usize = 24;
}

/// [`Ride`] with the ISO 2631-1 Wk filter driven by the seat acceleration, and the quadratures of
/// `ÿ_S²`, `a_w²` and `a_w⁴`: 25 states.
#[derive(Clone, Copy, Debug)]
struct RideWithComfort<'a, R> {
    ride: Ride<'a, R>,
    filter: WkFilter,
}

impl<R> RideWithComfort<'_, R> {
    fn filter_states(y: &SVector<f64, 25>) -> [f64; comfort::STATES] {
        let mut z = [0.0; comfort::STATES];
        z.copy_from_slice(&y.as_slice()[comfort_state::FILTER..comfort_state::SQUARE]);
        z
    }
}

impl<R: RoadAt> OdeSystem<25> for RideWithComfort<'_, R> {
    #[inline(always)]
    fn rhs(&self, t: f64, y: &SVector<f64, 25>) -> SVector<f64, 25> {
        let dx = self.ride.rhs(t, &head(y));
        let a = dx[SEAT_ACCELERATION];
        let (dz, a_w) = self.filter.derivative(&Self::filter_states(y), a);
        let mut out = SVector::<f64, 25>::zeros();
        out.as_mut_slice()[..14].copy_from_slice(dx.as_slice());
        out.as_mut_slice()[comfort_state::FILTER..comfort_state::SQUARE].copy_from_slice(&dz);
        out[comfort_state::SQUARE] = a * a;
        out[comfort_state::WEIGHTED_SQUARE] = a_w * a_w;
        out[comfort_state::WEIGHTED_FOURTH] = a_w * a_w * a_w * a_w;
        out
    }
}

/// What one simulated case produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Ride-comfort metrics.
    pub metrics: Metrics,
    /// The lumped body of this case.
    pub body: BodyProperties,
    /// The seat's lever arm `d_S` about the body CG, as the seat-offset mode takes it, m (spec §9).
    pub seat_arm_m: f64,
    /// The static equilibrium it started from.
    pub equilibrium: Equilibrium,
    /// Integrator statistics.
    pub stats: Stats,
    /// The battery's fatigue damage and extreme response spectra, when asked for
    /// (`metrics.battery_fds`).
    pub fatigue: Option<Arc<FatigueSpectrum>>,
}

/// One output point of a simulation: what a history records.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<'a> {
    /// Time, s.
    pub t: f64,
    /// The 14 states.
    pub state: &'a State,
    /// Their derivative; the accelerations are its last seven entries.
    pub derivative: &'a State,
    /// The vertical acceleration at the battery's centre of gravity, m/s².
    pub battery_acceleration: f64,
    /// The road signal, for [`Sample::road`].
    pub signal: &'a RoadSignal,
    /// The suspensions' damper and actuator forces under the case's control law.
    pub suspension: &'a SuspensionForces,
}

impl Sample<'_> {
    /// The road under both tyres at this sample (computed on request: most observers never ask).
    pub fn road(&self) -> RoadInput {
        self.signal.at(self.t)
    }
}

/// Simulates `case` from its static equilibrium over the whole road and returns its metrics.
/// The case should have passed [`Case::validate`].
pub fn simulate(case: &Case) -> Result<Outcome, Error> {
    simulate_until(case, Stop::NEVER, |_| {})
}

/// As [`simulate`], calling `observe` at every output point (each RK4 grid point, or each accepted
/// Dormand–Prince step), `t = 0` included.
pub fn simulate_observed(case: &Case, observe: impl FnMut(&Sample)) -> Result<Outcome, Error> {
    simulate_until(case, Stop::NEVER, observe)
}

/// As [`simulate_observed`], ending with [`Error::Stopped`] soon after `stop` is requested.
pub fn simulate_until(
    case: &Case,
    stop: Stop<'_>,
    mut observe: impl FnMut(&Sample),
) -> Result<Outcome, Error> {
    if case.solver.method == Method::Spectral {
        // No time history: nothing to observe.
        return spectral_outcome(case);
    }
    case.check_rk4_step()?;
    let car = case.controlled_model()?;
    let signal = case.road_signal();
    let road = RecentRoad::new(&signal);
    let equilibrium = equilibrium::solve(&car)?;
    let ride = Ride {
        car: &car,
        road: &road,
    };
    let duration = signal.duration_s();
    let breakpoints = signal.breakpoints();
    let eq_state = equilibrium.state();
    let mut recorder = CaseRecorder::new(&car, &eq_state);
    let mut fatigue = case
        .metrics
        .battery_fds
        .as_ref()
        .map(TimeDomainFatigue::new);
    let mut on_point = |t: f64, x: &State, dx: &State| {
        let input = road.at(t);
        let suspension = car.suspension_forces(x, &input);
        recorder.add(&car, t, x, dx, &input, &suspension);
        let battery_acceleration = car.battery_acceleration(x, dx);
        if let Some(fatigue) = fatigue.as_mut() {
            fatigue.add(t, battery_acceleration);
        }
        observe(&Sample {
            t,
            state: x,
            derivative: dx,
            battery_acceleration,
            signal: &signal,
            suspension: &suspension,
        });
    };
    let mut comfort_metrics = None;
    let (seat_rms, stats) = if case.metrics.iso2631 {
        let filter = WkFilter::new();
        let system = RideWithComfort { ride, filter };
        let mut running = RunningRms::default();
        let mut peak = 0.0_f64;
        let (y, stats) = integrate(
            &case.solver,
            &system,
            &Problem::new(augmented::<25>(&equilibrium.state()), duration)
                .with_breakpoints(&breakpoints),
            stop,
            |t, y, dy| {
                let dx = head(dy);
                let a_w = filter.output(
                    &RideWithComfort::<RecentRoad>::filter_states(y),
                    dx[SEAT_ACCELERATION],
                );
                peak = peak.max(a_w.abs());
                running.push(t, y[comfort_state::WEIGHTED_SQUARE]);
                on_point(t, &head(y), &dx);
            },
        )?;
        let wk_rms = rms_from_integral(y[comfort_state::WEIGHTED_SQUARE], duration);
        comfort_metrics = Some(ComfortMetrics {
            wk_rms_m_s2: wk_rms,
            vdv_m_s1_75: y[comfort_state::WEIGHTED_FOURTH].max(0.0).powf(0.25),
            mtvv_m_s2: running.mtvv(),
            crest_factor: if wk_rms > 0.0 { peak / wk_rms } else { 0.0 },
        });
        let seat_rms = match case.solver.method {
            Method::Rk4 | Method::Spectral => None,
            Method::Dopri5 | Method::Tsit5 | Method::Vern6 => {
                Some(rms_from_integral(y[comfort_state::SQUARE], duration))
            }
        };
        (seat_rms, stats)
    } else {
        match case.solver.method {
            // The thesis' RMS: every RK4 sample counts once (spec §7).
            Method::Rk4 | Method::Spectral => {
                let (_, stats) = integrate(
                    &case.solver,
                    &ride,
                    &Problem::new(equilibrium.state(), duration).with_breakpoints(&breakpoints),
                    stop,
                    |t, x, dx| on_point(t, x, dx),
                )?;
                (None, stats)
            }
            Method::Dopri5 | Method::Tsit5 | Method::Vern6 => {
                let (y, stats) = integrate(
                    &case.solver,
                    &RideWithQuadrature(ride),
                    &Problem::new(augmented::<15>(&equilibrium.state()), duration)
                        .with_breakpoints(&breakpoints),
                    stop,
                    |t, y, dy| on_point(t, &head(y), &head(dy)),
                )?;
                (Some(rms_from_integral(y[14], duration)), stats)
            }
        }
    };
    let mut outcome = recorder.outcome(&car, equilibrium, seat_rms, comfort_metrics, stats);
    outcome.fatigue = fatigue.map(|f| Arc::new(f.finish()));
    Ok(outcome)
}

/// `case` by the spectral method ([`crate::frequency::spectral`]): its RMS metrics from the road's
/// spectrum; the frequencies evaluated count as right-hand-side evaluations, the quadrature's
/// intervals as steps.
fn spectral_outcome(case: &Case) -> Result<Outcome, Error> {
    let car = case.controlled_model()?;
    let model = Linearised::of(&car)?;
    let spectral = spectral_rms(case, &model)?;
    let fatigue = match &case.metrics.battery_fds {
        Some(options) => Some(Arc::new(spectral_fatigue(case, &model, options)?)),
        None => None,
    };
    Ok(Outcome {
        fatigue,
        metrics: spectral_metrics(case, &model, &spectral),
        body: *car.body(),
        seat_arm_m: car.seat_arm_m(),
        equilibrium: model.equilibrium,
        stats: Stats {
            steps: spectral.intervals as u64,
            accepted: spectral.intervals as u64,
            rejected: 0,
            rhs_evals: spectral.evaluations as u64,
        },
    })
}

/// What is recorded of one case at each output point: the seat acceleration's samples (the
/// thesis' RMS, spec §7, and the peak) and the chassis figures.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CaseRecorder {
    seat: SampledRms,
    chassis: ChassisRecorder,
    work: WorkRecorder,
}

impl CaseRecorder {
    /// A recorder for `car` starting from its static equilibrium `rest`.
    pub(crate) fn new(car: &HalfCar, rest: &State) -> Self {
        let (static_rear, static_front) = car.suspension_deflections(rest);
        let (load_rear, load_front) = car.tire_forces(rest, &RoadInput::default());
        Self {
            seat: SampledRms::default(),
            chassis: ChassisRecorder::new([static_rear, static_front], [load_rear, load_front])
                .with_end_stops(car.end_stops()),
            work: WorkRecorder::new(car.controller().is_active()),
        }
    }

    /// Records the output point `(t, x, ẋ)` over road input `road`, its suspensions' forces
    /// `suspension`.
    #[inline(always)]
    pub(crate) fn add(
        &mut self,
        car: &HalfCar,
        t: f64,
        x: &State,
        dx: &State,
        road: &RoadInput,
        suspension: &SuspensionForces,
    ) {
        let (travel, tires) = car.suspension_and_tires(x, road);
        self.add_point(
            t,
            dx[SEAT_ACCELERATION],
            dx[dof::VELOCITY + dof::PITCH],
            car.battery_acceleration(x, dx),
            travel,
            tires,
            suspension,
        );
    }

    /// Records an output point from its seat, pitch and battery accelerations, suspension
    /// deflections and tyre forces ([`HalfCar::suspension_and_tires`]) and its suspensions'
    /// forces ([`HalfCar::suspension_forces`]).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn add_point(
        &mut self,
        t: f64,
        seat_acceleration: f64,
        pitch_acceleration: f64,
        battery_acceleration: f64,
        travel: [f64; 2],
        tires: [f64; 2],
        forces: &SuspensionForces,
    ) {
        self.seat.add(seat_acceleration);
        self.work.add(t, forces);
        self.chassis
            .add(t, pitch_acceleration, battery_acceleration, travel, tires);
    }

    /// The case's outcome: its seat RMS is `seat_rms` when the integration carried it as a
    /// quadrature, the sampled one otherwise.
    pub(crate) fn outcome(
        &self,
        car: &HalfCar,
        equilibrium: Equilibrium,
        seat_rms: Option<f64>,
        comfort: Option<ComfortMetrics>,
        stats: Stats,
    ) -> Outcome {
        Outcome {
            metrics: Metrics {
                seat_acc_rms_m_s2: seat_rms.unwrap_or_else(|| self.seat.rms()),
                seat_acc_peak_m_s2: self.seat.peak(),
                comfort,
                chassis: self.chassis.finish(),
                control: self.work.finish(),
            },
            body: *car.body(),
            seat_arm_m: car.seat_arm_m(),
            equilibrium,
            stats,
            fatigue: None,
        }
    }
}

/// The time history of a simulation, one row per output point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct History {
    /// Times, s.
    pub t: Vec<f64>,
    /// States at those times.
    pub states: Vec<State>,
    /// Accelerations of the seven coordinates (spec §1 order), m/s² and rad/s².
    pub accelerations: Vec<SVector<f64, 7>>,
    /// Road inputs.
    pub road: Vec<RoadInput>,
    /// The suspensions' damper and actuator forces.
    pub suspension: Vec<SuspensionForces>,
}

/// As [`simulate`], also recording the whole time history.
pub fn simulate_with_history(case: &Case) -> Result<(Outcome, History), Error> {
    simulate_with_history_until(case, Stop::NEVER)
}

/// As [`simulate_with_history`], ending with [`Error::Stopped`] soon after `stop` is requested.
pub fn simulate_with_history_until(
    case: &Case,
    stop: Stop<'_>,
) -> Result<(Outcome, History), Error> {
    let mut history = History::default();
    let outcome = simulate_until(case, stop, |s| {
        history.t.push(s.t);
        history.states.push(*s.state);
        history
            .accelerations
            .push(s.derivative.fixed_rows::<7>(dof::VELOCITY).into_owned());
        history.road.push(s.road());
        history.suspension.push(*s.suspension);
    })?;
    Ok((outcome, history))
}
