//! The FMU's variables and their value references: the one table from which the model
//! description is written and by which the binary answers `fmi2GetReal` and `fmi2SetReal`.
//!
//! Outputs come first (the columns of `history.csv`, then the tyre loads and suspension
//! travels), then the inputs, then the parameters; a variable's value reference is its place in
//! the table, counted from 0.

use halfcar_core::model::dof;
use halfcar_study::table::{HISTORY_BATTERY_COLUMN, HISTORY_ROAD_COLUMNS};

use crate::setup::{Setup, Start};

/// The FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    /// `fmi2Real`.
    Real,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    Text,
}

/// What a variable is to the importer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Computed by the FMU.
    Output,
    /// Set by the importer at any time.
    Input,
    /// Set before initialisation; a tunable one also between steps or in an event.
    Parameter {
        /// Whether it may change during the simulation.
        tunable: bool,
    },
}

/// What a variable's value is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// State `i` of the 14 (spec §1: the coordinates, then their velocities).
    State(usize),
    /// The acceleration of coordinate `i` (spec §4).
    Acceleration(usize),
    /// The road under the tyres: 0 front height, 1 rear height, 2 front rate, 3 rear rate (the
    /// order of `history.csv`). An output over a built-in road, an input over an external one.
    Road(usize),
    /// The vertical acceleration at the battery's centre of gravity.
    BatteryAcceleration,
    /// The force the road carries under the front (0: rear, 1: front) tyre, compression positive.
    TireLoad(usize),
    /// The suspension's deflection from its static one (0: rear, 1: front), extension positive.
    SuspensionTravel(usize),
    /// The force between a body corner and its unsprung mass (0: rear, 1: front), an input.
    CornerForce(usize),
    /// Parameter `i` of [`Setup::parameters`].
    Parameter(usize),
}

/// One variable of the model description.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Its name: a `history.csv` column, an input's name or a configuration key.
    pub name: String,
    /// What it means.
    pub description: String,
    /// Its FMI type.
    pub kind: Type,
    /// Output, input or parameter.
    pub causality: Causality,
    /// Its unit; empty for none.
    pub unit: String,
    /// The start value of an input or a parameter.
    pub start: Option<Start>,
    /// The value reference of the variable this one is the time derivative of (the velocities
    /// of the coordinates, the accelerations of the velocities).
    pub derivative_of: Option<u32>,
    /// What it holds.
    pub quantity: Quantity,
}

/// The names of the tyre loads and suspension travels, rear then front, after the history's.
pub const TIRE_LOADS: [&str; 2] = ["rear_tire_load_n", "front_tire_load_n"];
/// The suspension travels, rear then front.
pub const SUSPENSION_TRAVELS: [&str; 2] = ["rear_suspension_travel_m", "front_suspension_travel_m"];
/// The corner forces' inputs, rear then front.
pub const CORNER_FORCES: [&str; 2] = ["rear_force_n", "front_force_n"];

/// The variables of an FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct Variables {
    list: Vec<Variable>,
}

impl Variables {
    /// The variables of `setup`.
    pub fn of(setup: &Setup) -> Self {
        let mut list = Vec::new();
        let output = |name: &str, description: String, quantity| Variable {
            name: name.to_owned(),
            description,
            kind: Type::Real,
            causality: Causality::Output,
            unit: unit_of_column(name).to_owned(),
            start: None,
            derivative_of: None,
            quantity,
        };
        for (i, name) in dof::NAMES.iter().enumerate() {
            list.push(output(
                name,
                format!("{} (spec §1)", COORDINATE_WORDS[i]),
                Quantity::State(i),
            ));
        }
        for (i, name) in dof::VELOCITY_NAMES.iter().enumerate() {
            let mut v = output(
                name,
                format!("rate of the {}", COORDINATE_WORDS[i]),
                Quantity::State(dof::VELOCITY + i),
            );
            v.derivative_of = Some(i as u32);
            list.push(v);
        }
        for (i, name) in dof::ACCELERATION_NAMES.iter().enumerate() {
            let mut v = output(
                name,
                format!("acceleration of the {} (spec §4)", COORDINATE_WORDS[i]),
                Quantity::Acceleration(i),
            );
            v.derivative_of = Some((dof::VELOCITY + i) as u32);
            list.push(v);
        }
        if !setup.external_road {
            for (i, name) in HISTORY_ROAD_COLUMNS.iter().enumerate() {
                list.push(output(name, ROAD_WORDS[i].to_owned(), Quantity::Road(i)));
            }
        }
        list.push(output(
            HISTORY_BATTERY_COLUMN,
            "vertical acceleration at the battery's centre of gravity".into(),
            Quantity::BatteryAcceleration,
        ));
        for (axle, name) in TIRE_LOADS.iter().enumerate() {
            list.push(output(
                name,
                format!(
                    "force the road carries under the {} tyre, compression positive",
                    AXLES[axle]
                ),
                Quantity::TireLoad(axle),
            ));
        }
        for (axle, name) in SUSPENSION_TRAVELS.iter().enumerate() {
            list.push(output(
                name,
                format!(
                    "{} suspension deflection from its static one, extension positive",
                    AXLES[axle]
                ),
                Quantity::SuspensionTravel(axle),
            ));
        }
        let input = |name: &str, description: String, quantity| Variable {
            name: name.to_owned(),
            description,
            kind: Type::Real,
            causality: Causality::Input,
            unit: unit_of_column(name).to_owned(),
            start: Some(Start::Real(0.0)),
            derivative_of: None,
            quantity,
        };
        if setup.external_road {
            for (i, name) in HISTORY_ROAD_COLUMNS.iter().enumerate() {
                list.push(input(name, ROAD_WORDS[i].to_owned(), Quantity::Road(i)));
            }
        }
        for (axle, name) in CORNER_FORCES.iter().enumerate() {
            list.push(input(
                name,
                format!(
                    "force between the {} body corner and its unsprung mass, in parallel with \
                     the suspension; positive pushes them apart",
                    AXLES[axle]
                ),
                Quantity::CornerForce(axle),
            ));
        }
        for (i, p) in setup.parameters.iter().enumerate() {
            list.push(Variable {
                name: p.key.clone(),
                description: p.description.clone(),
                kind: match p.start {
                    Start::Real(_) => Type::Real,
                    Start::Boolean(_) => Type::Boolean,
                    Start::Text(_) => Type::Text,
                },
                causality: Causality::Parameter { tunable: p.tunable },
                unit: p.unit.to_owned(),
                start: Some(p.start.clone()),
                derivative_of: None,
                quantity: Quantity::Parameter(i),
            });
        }
        Variables { list }
    }

    /// Every variable, in value-reference order.
    pub fn all(&self) -> &[Variable] {
        &self.list
    }

    /// The variable of value reference `reference`.
    pub fn get(&self, reference: u32) -> Option<&Variable> {
        self.list.get(reference as usize)
    }

    /// The value reference of the variable named `name`.
    pub fn reference_of(&self, name: &str) -> Option<u32> {
        self.list
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }
}

/// The coordinates in words, in the order of spec §1.
const COORDINATE_WORDS: [&str; 7] = [
    "rear motor's height",
    "front motor's height",
    "rear unsprung mass's height",
    "front unsprung mass's height",
    "seat's height",
    "body's height at its centre of gravity",
    "body's pitch (positive raises the rear)",
];

/// The road's columns in words, in the order of `history.csv`.
const ROAD_WORDS: [&str; 4] = [
    "road height under the front tyre",
    "road height under the rear tyre",
    "rate of the road height under the front tyre",
    "rate of the road height under the rear tyre",
];

const AXLES: [&str; 2] = ["rear", "front"];

/// The unit a column's name ends with (`_m_s2` → `m/s2`, `_n` → `N`).
fn unit_of_column(name: &str) -> &'static str {
    const SUFFIXES: [(&str, &str); 7] = [
        ("_m_s2", "m/s2"),
        ("_rad_s2", "rad/s2"),
        ("_m_s", "m/s"),
        ("_rad_s", "rad/s"),
        ("_rad", "rad"),
        ("_m", "m"),
        ("_n", "N"),
    ];
    SUFFIXES
        .iter()
        .find(|(suffix, _)| name.ends_with(suffix))
        .map(|(_, unit)| *unit)
        .unwrap_or("")
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_study::config::yaml::parse;
    use halfcar_study::table::history_columns;
    use std::path::Path;

    fn variables(text: &str) -> Variables {
        let setup = Setup::from_node_in(parse(text).unwrap(), Path::new(""), "<string>").unwrap();
        Variables::of(&setup)
    }

    #[test]
    fn the_outputs_are_the_history_columns_then_the_loads_and_travels() {
        let v = variables("speed_kmh: 30\n");
        let outputs: Vec<&str> = v
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| v.name.as_str())
            .collect();
        let history = history_columns();
        assert_eq!(
            outputs[..26],
            history[1..].iter().map(String::as_str).collect::<Vec<_>>()[..]
        );
        assert_eq!(
            outputs[26..],
            [
                "rear_tire_load_n",
                "front_tire_load_n",
                "rear_suspension_travel_m",
                "front_suspension_travel_m"
            ]
        );
        let inputs: Vec<&str> = v
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(inputs, CORNER_FORCES);
        let seat = v.get(v.reference_of("a_seat_m_s2").unwrap()).unwrap();
        assert_eq!(seat.unit, "m/s2");
        assert_eq!(seat.derivative_of, v.reference_of("v_seat_m_s"));
        assert_eq!(
            v.get(v.reference_of("v_seat_m_s").unwrap())
                .unwrap()
                .derivative_of,
            v.reference_of("y_seat_m")
        );
        assert_eq!(
            v.get(v.reference_of("theta_rad").unwrap()).unwrap().unit,
            "rad"
        );
        assert_eq!(
            v.get(v.reference_of("front_force_n").unwrap())
                .unwrap()
                .unit,
            "N"
        );
    }

    #[test]
    fn an_external_road_turns_the_road_outputs_into_inputs() {
        let v = variables("road: {kind: external}\n");
        for name in HISTORY_ROAD_COLUMNS {
            let road = v.get(v.reference_of(name).unwrap()).unwrap();
            assert_eq!(road.causality, Causality::Input, "{name}");
            assert_eq!(road.start, Some(Start::Real(0.0)));
        }
        assert_eq!(
            v.get(v.reference_of("u_rear_rate_m_s").unwrap())
                .unwrap()
                .unit,
            "m/s"
        );
    }
}
