//! Reading and writing the variables (`fmi2GetReal`, `fmi2SetReal` and the others): outputs
//! computed from the state, inputs held, parameters checked by rebuilding the model.

use halfcar_core::road::RoadInput;

use super::snapshot::{road_entry, Snapshot};
use super::{fail, FmiError, Instance, Interface, Phase};
use crate::setup::Start;
use crate::variables::{Causality, Quantity, Type};

impl Instance {
    /// The Real values at `references` (`fmi2GetReal`).
    pub fn get_real(&mut self, references: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        self.expect(
            &[
                Phase::Initialization,
                Phase::Event,
                Phase::Running,
                Phase::Terminated,
                Phase::Instantiated,
            ],
            "fmi2GetReal",
        )?;
        if references.len() != values.len() {
            return fail("fmi2GetReal: as many values as value references are needed");
        }
        let mut snapshot = None;
        for (value, &reference) in values.iter_mut().zip(references) {
            let (quantity, kind, _) = self.variable(reference)?;
            if kind != Type::Real {
                return fail(format!(
                    "{} is not a Real (fmi2GetReal); it is a {kind:?}",
                    self.name(reference)
                ));
            }
            *value = match quantity {
                Quantity::Parameter(i) => match &self.parameters[i] {
                    Start::Real(x) => *x,
                    _ => return fail(format!("{} is not a Real", self.name(reference))),
                },
                Quantity::CornerForce(0) => self.forces.rear_n,
                Quantity::CornerForce(_) => self.forces.front_n,
                Quantity::Road(i) if self.setup.external_road => road_entry(&self.road, i),
                _ => {
                    if self.phase == Phase::Instantiated {
                        return fail(format!(
                            "{} is computed once the FMU is initialised \
                             (after fmi2EnterInitializationMode)",
                            self.name(reference)
                        ));
                    }
                    if snapshot.is_none() {
                        self.build()?;
                        let built = self.model()?;
                        let road = self.road_at(built, self.t);
                        snapshot = Some(Snapshot::of(built, self.t, &self.x, road, self.forces));
                    }
                    snapshot.as_ref().map_or(f64::NAN, |s| s.value(quantity))
                }
            };
        }
        Ok(())
    }

    /// Sets the Real values at `references` (`fmi2SetReal`).
    pub fn set_real(&mut self, references: &[u32], values: &[f64]) -> Result<(), FmiError> {
        self.expect(
            &[
                Phase::Instantiated,
                Phase::Initialization,
                Phase::Event,
                Phase::Running,
            ],
            "fmi2SetReal",
        )?;
        if references.len() != values.len() {
            return fail("fmi2SetReal: as many values as value references are needed");
        }
        for (&value, &reference) in values.iter().zip(references) {
            let (quantity, kind, causality) = self.variable(reference)?;
            if kind != Type::Real {
                return fail(format!(
                    "{} is not a Real (fmi2SetReal)",
                    self.name(reference)
                ));
            }
            if !value.is_finite() {
                return fail(format!(
                    "{} = {value} is not a finite number",
                    self.name(reference)
                ));
            }
            match (quantity, causality) {
                (Quantity::CornerForce(0), _) => self.forces.rear_n = value,
                (Quantity::CornerForce(_), _) => self.forces.front_n = value,
                (Quantity::Road(i), Causality::Input) => set_road_entry(&mut self.road, i, value),
                (Quantity::Parameter(i), Causality::Parameter { tunable }) => {
                    self.set_parameter(reference, i, tunable, Start::Real(value))?;
                }
                _ => {
                    return fail(format!(
                        "{} is an output: the FMU computes it",
                        self.name(reference)
                    ))
                }
            }
        }
        Ok(())
    }

    fn set_parameter(
        &mut self,
        reference: u32,
        index: usize,
        tunable: bool,
        value: Start,
    ) -> Result<(), FmiError> {
        let before_start = matches!(self.phase, Phase::Instantiated | Phase::Initialization);
        let may_tune = tunable
            && (self.phase == Phase::Event
                || (self.phase == Phase::Running && self.interface == Interface::CoSimulation));
        if !before_start && !may_tune {
            return fail(format!(
                "{} is a {} parameter: it is set before fmi2ExitInitializationMode{}",
                self.name(reference),
                if tunable { "tunable" } else { "fixed" },
                if tunable {
                    " or, tuned, between co-simulation steps or in event mode"
                } else {
                    ""
                }
            ));
        }
        let previous = std::mem::replace(&mut self.parameters[index], value);
        if previous == self.parameters[index] {
            return Ok(());
        }
        let built = self.built.take();
        // Check the new value at once, so that the error names the key at the call that set it.
        if let Err(e) = self.build() {
            self.parameters[index] = previous;
            self.built = built;
            return Err(e);
        }
        Ok(())
    }

    /// The Boolean values at `references` (`fmi2GetBoolean`).
    pub fn get_boolean(&self, references: &[u32], values: &mut [bool]) -> Result<(), FmiError> {
        self.expect_alive("fmi2GetBoolean")?;
        for (value, &reference) in values.iter_mut().zip(references) {
            *value = match self.variable(reference)? {
                (Quantity::Parameter(i), Type::Boolean, _) => {
                    matches!(self.parameters[i], Start::Boolean(true))
                }
                _ => {
                    return fail(format!(
                        "{} is not a Boolean (fmi2GetBoolean)",
                        self.name(reference)
                    ))
                }
            };
        }
        Ok(())
    }

    /// Sets the Boolean values at `references` (`fmi2SetBoolean`).
    pub fn set_boolean(&mut self, references: &[u32], values: &[bool]) -> Result<(), FmiError> {
        self.expect(
            &[Phase::Instantiated, Phase::Initialization],
            "fmi2SetBoolean",
        )?;
        for (&value, &reference) in values.iter().zip(references) {
            match self.variable(reference)? {
                (Quantity::Parameter(i), Type::Boolean, _) => {
                    self.set_parameter(reference, i, false, Start::Boolean(value))?
                }
                _ => {
                    return fail(format!(
                        "{} is not a Boolean (fmi2SetBoolean)",
                        self.name(reference)
                    ))
                }
            }
        }
        Ok(())
    }

    /// The String value at `reference` (`fmi2GetString`).
    pub fn get_string(&self, reference: u32) -> Result<&str, FmiError> {
        self.expect_alive("fmi2GetString")?;
        match self.variable(reference)? {
            (Quantity::Parameter(i), Type::Text, _) => match &self.parameters[i] {
                Start::Text(s) => Ok(s),
                _ => fail("not a String"),
            },
            _ => fail(format!(
                "{} is not a String (fmi2GetString)",
                self.name(reference)
            )),
        }
    }

    /// Sets the String value at `reference` (`fmi2SetString`).
    pub fn set_string(&mut self, reference: u32, value: &str) -> Result<(), FmiError> {
        self.expect(
            &[Phase::Instantiated, Phase::Initialization],
            "fmi2SetString",
        )?;
        match self.variable(reference)? {
            (Quantity::Parameter(i), Type::Text, _) => {
                self.set_parameter(reference, i, false, Start::Text(value.to_owned()))
            }
            _ => fail(format!(
                "{} is not a String (fmi2SetString)",
                self.name(reference)
            )),
        }
    }
}

fn set_road_entry(road: &mut RoadInput, i: usize, value: f64) {
    match i {
        0 => road.front = value,
        1 => road.rear = value,
        2 => road.front_rate = value,
        _ => road.rear_rate = value,
    }
}
