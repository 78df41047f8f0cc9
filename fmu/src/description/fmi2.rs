//! What the FMI 2.0 modelDescription.xml writes its own way (fmi2ModelDescription.xsd): the root
//! element with the GUID and the event-indicator count, the interface elements and their
//! capability flags, `ScalarVariable` elements named by index, and the ModelStructure's
//! Outputs, Derivatives and InitialUnknowns, which name variables by index (from 1).

use std::fmt::Write;

use super::writer::Dialect;
use super::xml::{self, esc};
use crate::model::ModelInfo;
use crate::model::variables::{Causality, Kind};

/// The FMI 2.0 dialect of the one writer ([`super::writer`]).
pub(super) struct Fmi2;

impl Dialect for Fmi2 {
    const STATUS_PREFIX: &'static str = "fmi2";
    const EXTRA_UNITS: &'static [&'static str] = &[];

    fn root(x: &mut String, info: &ModelInfo, token: &str) {
        let _ = writeln!(
            x,
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{token}" description="{}" generationTool="gannet {}" variableNamingConvention="structured" numberOfEventIndicators="{}">"#,
            info.identifier,
            esc(&info.description),
            env!("CARGO_PKG_VERSION"),
            info.event_indicators
        );
    }

    fn interfaces(x: &mut String, info: &ModelInfo) {
        let id = info.identifier;
        let flags = format!(
            r#"canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="{}""#,
            info.provides_directional_derivatives()
        );
        let _ = writeln!(
            x,
            r#"  <ModelExchange modelIdentifier="{id}" completedIntegratorStepNotNeeded="true" {flags}/>"#
        );
        let _ = writeln!(
            x,
            r#"  <CoSimulation modelIdentifier="{id}" canHandleVariableCommunicationStepSize="true" {flags}/>"#
        );
    }

    fn variables(x: &mut String, info: &ModelInfo) {
        for (vr, v) in info.variables.iter().enumerate() {
            let _ = writeln!(x, "    <!-- index {} -->", vr + 1);
            let a = xml::variable_attributes(vr, v);
            let (element, t) = match v.kind {
                Kind::Boolean => ("Boolean", xml::boolean_start(v)),
                Kind::Real => {
                    let derivative = v
                        .derivative_of
                        .map_or(String::new(), |of| format!(r#" derivative="{}""#, of + 1));
                    ("Real", derivative + &xml::real_attributes(v))
                }
            };
            let _ = writeln!(
                x,
                "    <ScalarVariable {a}>\n      <{element}{t}/>\n    </ScalarVariable>"
            );
        }
    }

    fn structure(x: &mut String, info: &ModelInfo) {
        let outputs: Vec<usize> = info
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| i + 1)
            .collect();
        unknowns(x, info, "Outputs", &outputs, true);
        let ders: Vec<usize> = info.derivatives.iter().map(|d| d + 1).collect();
        unknowns(x, info, "Derivatives", &ders, true);
        let initial: Vec<usize> = info.initial_unknowns().iter().map(|i| i + 1).collect();
        // Their dependencies are not declared: at initialization they depend on the parameters too.
        unknowns(x, info, "InitialUnknowns", &initial, false);
    }
}

/// One list of the ModelStructure, `name`, of the unknowns of indices `idx` (from 1), with an
/// output's or a derivative's dependencies (indices of states and inputs) when `deps` and
/// declared: each "dependent", the general kind (FMI 2.0, section 3.2.2).
fn unknowns(x: &mut String, info: &ModelInfo, name: &str, idx: &[usize], deps: bool) {
    if idx.is_empty() {
        return;
    }
    let _ = writeln!(x, "    <{name}>");
    for i in idx {
        let mut a = String::new();
        if let Some(d) = info.variables[i - 1].dependencies.as_ref().filter(|_| deps) {
            let ids: Vec<String> = d.iter().map(|k| (k + 1).to_string()).collect();
            let kinds = vec!["dependent"; d.len()].join(" ");
            let _ = write!(
                a,
                r#" dependencies="{}" dependenciesKind="{kinds}""#,
                ids.join(" ")
            );
        }
        let _ = writeln!(x, r#"      <Unknown index="{i}"{a}/>"#);
    }
    let _ = writeln!(x, "    </{name}>");
}
