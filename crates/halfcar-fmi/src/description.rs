//! `modelDescription.xml` (FMI 2.0, §2.2): the interfaces the FMU offers, its units, its
//! default experiment, its variables and its model structure, all from [`Variables`].

use std::collections::BTreeSet;
use std::fmt::Write as _;

use halfcar_study::fingerprint::Fnv1a;

use crate::setup::{Setup, Start};
use crate::variables::{Causality, Type, Variables};

/// The name of the FMU's binary and its C functions' prefix-free identifier: the binary is
/// `binaries/linux64/halfcar.so`.
pub const MODEL_IDENTIFIER: &str = "halfcar";

/// Which FMI interfaces an FMU offers (`--kind`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmuKind {
    /// Co-simulation: the FMU integrates itself between communication points.
    CoSimulation,
    /// Model exchange: the importer's solver integrates the FMU's states.
    ModelExchange,
    /// Both, from one binary.
    Both,
}

impl FmuKind {
    /// The names `--kind` takes.
    pub const NAMES: [&str; 3] = ["co-simulation", "model-exchange", "both"];

    /// The kind named `name`, one of [`FmuKind::NAMES`].
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "co-simulation" => Some(FmuKind::CoSimulation),
            "model-exchange" => Some(FmuKind::ModelExchange),
            "both" => Some(FmuKind::Both),
            _ => None,
        }
    }

    fn co_simulation(self) -> bool {
        self != FmuKind::ModelExchange
    }

    fn model_exchange(self) -> bool {
        self != FmuKind::CoSimulation
    }
}

/// The GUID that ties a model description to the configuration its binary loads: a hash of the
/// configured case and of every variable, so that the binary refuses a description written for
/// another configuration.
pub fn guid(setup: &Setup, variables: &Variables) -> String {
    let mut text = serde_json::to_string(setup.case()).unwrap_or_default();
    for v in variables.all() {
        let _ = write!(
            text,
            "\n{}|{:?}|{:?}|{:?}",
            v.name, v.kind, v.causality, v.start
        );
    }
    let half = |salt: &str| {
        let mut hash = Fnv1a::default();
        hash.bytes(salt.as_bytes());
        hash.bytes(text.as_bytes());
        hash.finish()
    };
    let (a, b) = (half("halfcar-fmu-a"), half("halfcar-fmu-b"));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// The model description of `setup` offering the interfaces of `kind`.
pub fn model_description(setup: &Setup, kind: FmuKind) -> String {
    let variables = Variables::of(setup);
    let case = setup.case();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"halfcar\" guid=\"{}\" \
         description=\"{}\" generationTool=\"halfcar {}\" variableNamingConvention=\"structured\" \
         numberOfEventIndicators=\"0\">",
        guid(setup, &variables),
        escape(
            "The 7-DOF nonlinear half-car of an electric vehicle with in-wheel motors: body heave \
             and pitch, both unsprung masses, both motors on their isolators and the seat."
        ),
        env!("CARGO_PKG_VERSION"),
    );
    let common = format!(
        "modelIdentifier=\"{MODEL_IDENTIFIER}\" needsExecutionTool=\"false\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" \
         canGetAndSetFMUstate=\"false\" canSerializeFMUstate=\"false\" \
         providesDirectionalDerivative=\"false\""
    );
    if kind.model_exchange() {
        let _ = writeln!(
            x,
            "  <ModelExchange {common} completedIntegratorStepNotNeeded=\"true\"/>"
        );
    }
    if kind.co_simulation() {
        let _ = writeln!(
            x,
            "  <CoSimulation {common} canHandleVariableCommunicationStepSize=\"true\" \
             canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" \
             canRunAsynchronuously=\"false\"/>"
        );
    }
    let units: BTreeSet<&str> = variables
        .all()
        .iter()
        .map(|v| v.unit.as_str())
        .filter(|u| !u.is_empty())
        .collect();
    x.push_str("  <UnitDefinitions>\n");
    for unit in &units {
        let _ = writeln!(x, "    <Unit name=\"{}\"/>", escape(unit));
    }
    x.push_str("  </UnitDefinitions>\n");
    x.push_str("  <LogCategories>\n");
    x.push_str("    <Category name=\"logStatusError\" description=\"errors\"/>\n");
    x.push_str("    <Category name=\"logAll\" description=\"every message\"/>\n");
    x.push_str("  </LogCategories>\n");
    if setup.external_road {
        let _ = writeln!(
            x,
            "  <DefaultExperiment startTime=\"0\" stepSize=\"{}\"/>",
            case.solver.step_s
        );
    } else {
        let _ = writeln!(
            x,
            "  <DefaultExperiment startTime=\"0\" stopTime=\"{}\" stepSize=\"{}\"/>",
            case.road_signal().duration_s(),
            case.solver.step_s
        );
    }
    x.push_str("  <ModelVariables>\n");
    for (reference, v) in variables.all().iter().enumerate() {
        let (causality, variability) = match v.causality {
            Causality::Output => ("output", "continuous"),
            Causality::Input => ("input", "continuous"),
            Causality::Parameter { tunable: true } => ("parameter", "tunable"),
            Causality::Parameter { tunable: false } => ("parameter", "fixed"),
        };
        // A switch or a name is never continuous (FMI 2.0, §2.2.7).
        let variability = match v.kind {
            Type::Real => variability,
            Type::Boolean | Type::Text => "fixed",
        };
        let _ = writeln!(
            x,
            "    <!-- {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{reference}\" \
             description=\"{}\" causality=\"{causality}\" variability=\"{variability}\">",
            reference + 1,
            escape(&v.name),
            escape(&v.description),
        );
        let mut attributes = String::new();
        if let Some(of) = v.derivative_of {
            let _ = write!(attributes, " derivative=\"{}\"", of + 1);
        }
        if !v.unit.is_empty() {
            let _ = write!(attributes, " unit=\"{}\"", escape(&v.unit));
        }
        match &v.start {
            Some(Start::Real(s)) => {
                let _ = write!(attributes, " start=\"{s:?}\"");
            }
            Some(Start::Boolean(b)) => {
                let _ = write!(attributes, " start=\"{b}\"");
            }
            Some(Start::Text(s)) => {
                let _ = write!(attributes, " start=\"{}\"", escape(s));
            }
            None => {}
        }
        let element = match v.kind {
            Type::Real => "Real",
            Type::Boolean => "Boolean",
            Type::Text => "String",
        };
        let _ = writeln!(x, "      <{element}{attributes}/>\n    </ScalarVariable>");
    }
    x.push_str("  </ModelVariables>\n");
    x.push_str("  <ModelStructure>\n");
    let outputs: Vec<usize> = variables
        .all()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    let unknowns = |x: &mut String, group: &str, indices: &[usize]| {
        let _ = writeln!(x, "    <{group}>");
        for i in indices {
            let _ = writeln!(x, "      <Unknown index=\"{i}\"/>");
        }
        let _ = writeln!(x, "    </{group}>");
    };
    unknowns(&mut x, "Outputs", &outputs);
    // The state derivatives in the order of the 14 states: the velocities, then the
    // accelerations.
    let derivatives: Vec<usize> = variables
        .all()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.derivative_of.is_some())
        .map(|(i, _)| i + 1)
        .collect();
    unknowns(&mut x, "Derivatives", &derivatives);
    // Every output (the states and derivatives among them) is calculated at initialisation.
    unknowns(&mut x, "InitialUnknowns", &outputs);
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}

/// `text` with the five characters XML reserves escaped.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_study::config::yaml::parse;
    use std::path::Path;

    fn setup(text: &str) -> Setup {
        Setup::from_node_in(parse(text).unwrap(), Path::new(""), "<string>").unwrap()
    }

    #[test]
    fn the_guid_follows_the_configuration() {
        let a = setup("speed_kmh: 30\n");
        let b = setup("speed_kmh: 40\n");
        let (va, vb) = (Variables::of(&a), Variables::of(&b));
        assert_eq!(guid(&a, &va), guid(&setup("speed_kmh: 30\n"), &va));
        assert_ne!(guid(&a, &va), guid(&b, &vb));
        assert_eq!(guid(&a, &va).len(), 38);
    }

    #[test]
    fn the_description_offers_the_kinds_asked_for_and_lists_every_variable() {
        let s = setup("speed_kmh: 30\n");
        let both = model_description(&s, FmuKind::Both);
        assert!(both.contains("<ModelExchange ") && both.contains("<CoSimulation "));
        let cs = model_description(&s, FmuKind::CoSimulation);
        assert!(!cs.contains("<ModelExchange ") && cs.contains("<CoSimulation "));
        let n = Variables::of(&s).all().len();
        assert_eq!(both.matches("<ScalarVariable ").count(), n);
        assert!(both.contains("name=\"vehicle.seat.damper.linear\""));
        assert!(both.contains("<Unit name=\"N·s/m\"/>"));
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
