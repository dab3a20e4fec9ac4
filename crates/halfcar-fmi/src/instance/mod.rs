//! One instance of the FMU, in safe Rust: the FMI 2.0 state machine (§2.1.5 for model
//! exchange, §4.2.4 for co-simulation), its parameters and inputs, and the half-car it
//! integrates or hands to the importer's solver. Every call out of turn, every unknown value
//! reference and every failure of the model is an [`FmiError`] with a message for the log.

use halfcar_core::model::{CornerForces, HalfCar, State};
use halfcar_core::road::{RoadInput, RoadSignal};
use halfcar_core::{equilibrium, Case};

use crate::setup::{Setup, Start};
use crate::variables::{Causality, Quantity, Type, Variables};

mod snapshot;
mod stepping;
#[cfg(test)]
mod tests;
mod values;

/// Why a call failed, for the importer's log.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct FmiError(pub String);

fn fail<T>(message: impl Into<String>) -> Result<T, FmiError> {
    Err(FmiError(message.into()))
}

/// Which interface an instance was instantiated for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// Model exchange.
    ModelExchange,
    /// Co-simulation.
    CoSimulation,
}

/// Where an instance is in its life (FMI 2.0, Figures 6 and 9).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initialization,
    /// Model exchange's event mode.
    Event,
    /// Model exchange's continuous-time mode, or co-simulation's step mode.
    Running,
    /// After `fmi2Terminate`.
    Terminated,
    /// After a call failed in a way that leaves the state unknown: only freeing or resetting
    /// is left.
    Failed,
}

impl Phase {
    fn words(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated (before fmi2EnterInitializationMode)",
            Phase::Initialization => "in initialization mode",
            Phase::Event => "in event mode",
            Phase::Running => "stepping (continuous-time or step mode)",
            Phase::Terminated => "terminated",
            Phase::Failed => "failed (only fmi2Reset or fmi2FreeInstance remain)",
        }
    }
}

/// The model of the current parameters.
#[derive(Clone, Debug)]
struct Built {
    case: Case,
    car: HalfCar,
    signal: RoadSignal,
    breakpoints: Vec<f64>,
    /// The static equilibrium's state, where a ride starts.
    rest: State,
    /// The suspensions' static deflections `(rear, front)`, from which travel is measured.
    rest_deflections: (f64, f64),
}

impl Built {
    fn of(case: Case) -> Result<Self, FmiError> {
        let car = case
            .controlled_model()
            .map_err(|e| FmiError(format!("no controlled model: {e}")))?;
        let equilibrium = equilibrium::solve(&car)
            .map_err(|e| FmiError(format!("no static equilibrium: {e}")))?;
        let rest = equilibrium.state();
        let signal = case.road_signal();
        Ok(Built {
            breakpoints: signal.breakpoints(),
            rest_deflections: car.suspension_deflections(&rest),
            car,
            signal,
            rest,
            case,
        })
    }
}

/// One FMU instance.
#[derive(Debug)]
pub struct Instance {
    setup: Setup,
    variables: Variables,
    interface: Interface,
    phase: Phase,
    /// The parameters' current values, in the order of [`Setup::parameters`].
    parameters: Vec<Start>,
    /// The model of `parameters`, once built; `None` while a change waits to be built.
    built: Option<Built>,
    start_time: f64,
    t: f64,
    x: State,
    forces: CornerForces,
    /// The road input of an external road (unused over a built-in one).
    road: RoadInput,
}

/// The number of continuous states of model exchange.
pub const STATES: usize = 14;

impl Instance {
    /// An instance of `setup` for `interface`, its parameters at their start values.
    pub fn new(setup: Setup, interface: Interface) -> Self {
        let variables = Variables::of(&setup);
        let parameters = setup.parameters.iter().map(|p| p.start.clone()).collect();
        Instance {
            setup,
            variables,
            interface,
            phase: Phase::Instantiated,
            parameters,
            built: None,
            start_time: 0.0,
            t: 0.0,
            x: State::zeros(),
            forces: CornerForces::default(),
            road: RoadInput::default(),
        }
    }

    /// The variable table.
    pub fn variables(&self) -> &Variables {
        &self.variables
    }

    /// Where the instance is.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The interface it was instantiated for.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// The current time, s.
    pub fn time(&self) -> f64 {
        self.t
    }

    fn expect(&self, allowed: &[Phase], call: &str) -> Result<(), FmiError> {
        if allowed.contains(&self.phase) {
            return Ok(());
        }
        fail(format!(
            "{call} is not allowed now: the instance is {}",
            self.phase.words()
        ))
    }

    /// Marks the instance failed: only `fmi2Reset` and `fmi2FreeInstance` remain (after an
    /// internal error that may have left it half changed).
    pub fn mark_failed(&mut self) {
        self.phase = Phase::Failed;
    }

    /// Marks the instance failed when `result` is an error from the model.
    fn failing<T>(&mut self, result: Result<T, FmiError>) -> Result<T, FmiError> {
        if result.is_err() {
            self.phase = Phase::Failed;
        }
        result
    }

    /// Builds the model of the current parameters when a change is pending.
    fn build(&mut self) -> Result<(), FmiError> {
        if self.built.is_none() {
            let case = self
                .setup
                .case_with(&self.parameters)
                .map_err(|e| FmiError(e.to_string()))?;
            self.built = Some(Built::of(case)?);
        }
        Ok(())
    }

    /// The model of the current parameters, once [`Instance::build`] has built it.
    fn model(&self) -> Result<&Built, FmiError> {
        self.built
            .as_ref()
            .ok_or_else(|| FmiError("the model could not be built".into()))
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), FmiError> {
        self.expect(&[Phase::Instantiated], "fmi2SetupExperiment")?;
        if !start_time.is_finite() {
            return fail(format!("startTime = {start_time} must be a finite time, s"));
        }
        self.start_time = start_time;
        self.t = start_time;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`: builds the model and puts the car at rest.
    pub fn enter_initialization(&mut self) -> Result<(), FmiError> {
        self.expect(&[Phase::Instantiated], "fmi2EnterInitializationMode")?;
        self.build()?;
        self.x = self.model()?.rest;
        self.t = self.start_time;
        self.phase = Phase::Initialization;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: the car at rest under the final parameters.
    pub fn exit_initialization(&mut self) -> Result<(), FmiError> {
        self.expect(&[Phase::Initialization], "fmi2ExitInitializationMode")?;
        self.build()?;
        self.x = self.model()?.rest;
        self.phase = match self.interface {
            Interface::ModelExchange => Phase::Event,
            Interface::CoSimulation => Phase::Running,
        };
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), FmiError> {
        self.expect(
            &[Phase::Event, Phase::Running, Phase::Initialization],
            "fmi2Terminate",
        )?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the start values, as just instantiated.
    pub fn reset(&mut self) {
        let setup = self.setup.clone();
        *self = Instance::new(setup, self.interface);
    }

    fn variable(&self, reference: u32) -> Result<(Quantity, Type, Causality), FmiError> {
        match self.variables.get(reference) {
            Some(v) => Ok((v.quantity, v.kind, v.causality)),
            None => fail(format!(
                "value reference {reference} is not a variable of this FMU (it has {}: 0 … {})",
                self.variables.all().len(),
                self.variables.all().len().saturating_sub(1)
            )),
        }
    }

    fn name(&self, reference: u32) -> &str {
        self.variables
            .get(reference)
            .map(|v| v.name.as_str())
            .unwrap_or("?")
    }

    /// The road under both tyres at `t`: the inputs' over an external road.
    fn road_at(&self, built: &Built, t: f64) -> RoadInput {
        if self.setup.external_road {
            self.road
        } else {
            built.signal.at(t)
        }
    }

    fn expect_alive(&self, call: &str) -> Result<(), FmiError> {
        if self.phase == Phase::Failed {
            return fail(format!("{call}: the instance is {}", self.phase.words()));
        }
        Ok(())
    }
}
