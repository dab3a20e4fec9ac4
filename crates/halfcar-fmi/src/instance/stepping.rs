//! Time: co-simulation's `fmi2DoStep`, which integrates with the configured method, and model
//! exchange's states, derivatives and modes for the importer's solver.

use halfcar_core::driven::DrivenRide;
use halfcar_core::model::dof;
use halfcar_core::ode::Stop;

use super::{fail, FmiError, Instance, Interface, Phase, STATES};

impl Instance {
    /// `fmi2DoStep`: integrates from `current` to `current + step` with the configured method,
    /// the inputs held.
    pub fn do_step(&mut self, current: f64, step: f64) -> Result<(), FmiError> {
        self.expect(&[Phase::Running], "fmi2DoStep")?;
        if self.interface != Interface::CoSimulation {
            return fail("fmi2DoStep needs an instance for co-simulation");
        }
        if !(step > 0.0 && step.is_finite()) {
            return fail(format!(
                "communicationStepSize = {step} must be a positive time, s"
            ));
        }
        if !current.is_finite() || (current - self.t).abs() > 1e-9 * self.t.abs().max(1.0) {
            return fail(format!(
                "currentCommunicationPoint = {current} s is not where the FMU stands ({} s): \
                 steps follow each other without a gap",
                self.t
            ));
        }
        let result = self.advance(current, current + step);
        self.failing(result)
    }

    fn advance(&mut self, t0: f64, t1: f64) -> Result<(), FmiError> {
        self.build()?;
        let built = self.model()?;
        let ride = if self.setup.external_road {
            DrivenRide::held(&built.car, self.road, self.forces)
        } else {
            DrivenRide::over(&built.car, &built.signal, self.forces)
        };
        let (x, _) = ride
            .advance(
                &built.case.solver,
                t0,
                &self.x,
                t1,
                &built.breakpoints,
                Stop::NEVER,
            )
            .map_err(|e| FmiError(format!("the step from {t0} s to {t1} s failed: {e}")))?;
        self.x = x;
        self.t = t1;
        Ok(())
    }

    /// `fmi2EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> Result<(), FmiError> {
        self.expect_model_exchange("fmi2EnterEventMode")?;
        self.expect(&[Phase::Running, Phase::Event], "fmi2EnterEventMode")?;
        self.phase = Phase::Event;
        Ok(())
    }

    /// `fmi2NewDiscreteStates`: the half-car has none, so an event changes nothing.
    pub fn new_discrete_states(&mut self) -> Result<(), FmiError> {
        self.expect_model_exchange("fmi2NewDiscreteStates")?;
        self.expect(&[Phase::Event], "fmi2NewDiscreteStates")
    }

    /// `fmi2EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> Result<(), FmiError> {
        self.expect_model_exchange("fmi2EnterContinuousTimeMode")?;
        self.expect(&[Phase::Event], "fmi2EnterContinuousTimeMode")?;
        self.phase = Phase::Running;
        Ok(())
    }

    fn expect_model_exchange(&self, call: &str) -> Result<(), FmiError> {
        if self.interface != Interface::ModelExchange {
            return fail(format!("{call} needs an instance for model exchange"));
        }
        Ok(())
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, t: f64) -> Result<(), FmiError> {
        self.expect_model_exchange("fmi2SetTime")?;
        self.expect(&[Phase::Event, Phase::Running], "fmi2SetTime")?;
        if !t.is_finite() {
            return fail(format!("time = {t} must be finite, s"));
        }
        self.t = t;
        Ok(())
    }

    /// `fmi2SetContinuousStates`.
    pub fn set_states(&mut self, x: &[f64]) -> Result<(), FmiError> {
        self.expect_model_exchange("fmi2SetContinuousStates")?;
        self.expect(&[Phase::Event, Phase::Running], "fmi2SetContinuousStates")?;
        self.expect_states(x.len())?;
        if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
            return fail(format!(
                "state {} ({}) = {} is not a finite number",
                bad,
                state_name(bad),
                x[bad]
            ));
        }
        self.x.as_mut_slice().copy_from_slice(x);
        Ok(())
    }

    fn expect_states(&self, n: usize) -> Result<(), FmiError> {
        if n != STATES {
            return fail(format!(
                "the half-car has {STATES} continuous states, not {n}"
            ));
        }
        Ok(())
    }

    /// `fmi2GetContinuousStates`.
    pub fn get_states(&self, x: &mut [f64]) -> Result<(), FmiError> {
        self.expect_model_exchange("fmi2GetContinuousStates")?;
        self.expect(
            &[
                Phase::Initialization,
                Phase::Event,
                Phase::Running,
                Phase::Terminated,
            ],
            "fmi2GetContinuousStates",
        )?;
        self.expect_states(x.len())?;
        x.copy_from_slice(self.x.as_slice());
        Ok(())
    }

    /// `fmi2GetNominalsOfContinuousStates`: centimetres and centiradians.
    pub fn get_nominals(&self, x: &mut [f64]) -> Result<(), FmiError> {
        self.expect_model_exchange("fmi2GetNominalsOfContinuousStates")?;
        self.expect_states(x.len())?;
        x.fill(1.0);
        Ok(())
    }

    /// `fmi2GetDerivatives`: `ẋ = f(t, x, u)` with the inputs as last set.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), FmiError> {
        self.expect_model_exchange("fmi2GetDerivatives")?;
        self.expect(
            &[
                Phase::Initialization,
                Phase::Event,
                Phase::Running,
                Phase::Terminated,
            ],
            "fmi2GetDerivatives",
        )?;
        self.expect_states(dx.len())?;
        self.build()?;
        let built = self.model()?;
        let road = self.road_at(built, self.t);
        let derivative =
            built
                .car
                .derivative_with_corner_forces(self.t, &self.x, &road, self.forces);
        dx.copy_from_slice(derivative.as_slice());
        Ok(())
    }
}

/// The name of state `i`.
fn state_name(i: usize) -> &'static str {
    if i < dof::VELOCITY {
        dof::NAMES[i]
    } else {
        dof::VELOCITY_NAMES[(i - dof::VELOCITY).min(6)]
    }
}
