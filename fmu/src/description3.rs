//! The FMI 3.0 modelDescription.xml, generated from the same declaration as the 2.0 one
//! ([`crate::description`]).
//!
//! What 3.0 adds to the declaration, with value references after the model's variables: the
//! independent variable `time` and one local variable per event indicator (3.0 names event
//! indicators by variable). Element order follows fmi3ModelDescription.xsd: ModelExchange,
//! CoSimulation, UnitDefinitions, LogCategories, DefaultExperiment, ModelVariables,
//! ModelStructure (Output, ContinuousStateDerivative, InitialUnknown, EventIndicator). In 3.0
//! the ModelStructure and `derivative` name variables by value reference, not by index.

use std::fmt::Write;

use crate::description::guid;
use crate::model::ModelInfo;
use crate::variables::{Causality, Kind};
use crate::xml::{self, esc};

/// The value reference of the independent variable `time`.
pub fn time_vr(info: &ModelInfo) -> usize {
    info.variables.len()
}

/// The value reference of event indicator `k` (from 0).
pub fn indicator_vr(info: &ModelInfo, k: usize) -> usize {
    info.variables.len() + 1 + k
}

/// What an FMI 3.0 value reference beyond the model's variables stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extra {
    Time,
    Indicator(usize),
}

/// The extra variable behind `vr`, if it is one.
pub fn extra(info: &ModelInfo, vr: usize) -> Option<Extra> {
    let n = info.variables.len();
    if vr == n {
        Some(Extra::Time)
    } else if vr > n && vr <= n + info.event_indicators {
        Some(Extra::Indicator(vr - n - 1))
    } else {
        None
    }
}

/// The dependencies attributes (value references, each "dependent") of a declared variable.
fn dependencies(d: Option<&Vec<usize>>) -> String {
    let Some(d) = d else { return String::new() };
    let vrs: Vec<String> = d.iter().map(|k| k.to_string()).collect();
    format!(
        r#" dependencies="{}" dependenciesKind="{}""#,
        vrs.join(" "),
        vec!["dependent"; d.len()].join(" ")
    )
}

/// modelDescription.xml for FMI 3.0. Its `instantiationToken` is the 2.0 description's GUID:
/// both describe the same declaration, and the binary checks it the same way.
pub fn model_description(info: &ModelInfo, segments: Option<usize>) -> String {
    let mut x = String::new();
    let id = info.identifier;
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{id}" instantiationToken="{}" description="{}" generationTool="gannet {}" variableNamingConvention="structured">"#,
        guid(info, segments),
        esc(&info.description),
        env!("CARGO_PKG_VERSION"),
    );
    let derivatives = info.provides_directional_derivatives();
    let flags = format!(
        r#"canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="{derivatives}" providesAdjointDerivatives="{derivatives}""#
    );
    let _ = writeln!(
        x,
        r#"  <ModelExchange modelIdentifier="{id}" {flags} needsCompletedIntegratorStep="false"/>"#
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{id}" {flags} canHandleVariableCommunicationStepSize="true" hasEventMode="true"/>"#
    );
    xml::unit_definitions(&mut x, info, &["s"]);
    // FMI 3.0 statuses are named fmi3*; the categories are the same.
    xml::log_categories(&mut x, "fmi3");
    xml::default_experiment(&mut x, info);
    let _ = writeln!(x, "  <ModelVariables>");
    for (vr, v) in info.variables.iter().enumerate() {
        let a = xml::variable_attributes(vr, v);
        match v.kind {
            Kind::Boolean => {
                let _ = writeln!(x, "    <Boolean {a}{}/>", xml::boolean_start(v));
            }
            Kind::Real => {
                let derivative = v
                    .derivative_of
                    .map_or(String::new(), |of| format!(r#" derivative="{of}""#));
                let _ = writeln!(
                    x,
                    "    <Float64 {a}{}{derivative}/>",
                    xml::real_attributes(v)
                );
            }
        }
    }
    let _ = writeln!(
        x,
        r#"    <Float64 name="time" valueReference="{}" description="simulation time" causality="independent" variability="continuous" unit="s"/>"#,
        time_vr(info)
    );
    for k in 0..info.event_indicators {
        let _ = writeln!(
            x,
            r#"    <Float64 name="event_indicator[{}]" valueReference="{}" description="event indicator {} (a continuous residual, see the documentation)" causality="local" variability="continuous" initial="calculated"/>"#,
            k + 1,
            indicator_vr(info, k),
            k + 1
        );
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    for (vr, v) in info.variables.iter().enumerate() {
        if v.causality == Causality::Output {
            let d = dependencies(v.dependencies.as_ref());
            let _ = writeln!(x, r#"    <Output valueReference="{vr}"{d}/>"#);
        }
    }
    for &vr in &info.derivatives {
        let d = dependencies(info.variables[vr].dependencies.as_ref());
        let _ = writeln!(
            x,
            r#"    <ContinuousStateDerivative valueReference="{vr}"{d}/>"#
        );
    }
    // Their dependencies at initialization (on the parameters too) are not declared.
    for vr in info.initial_unknowns() {
        let _ = writeln!(x, r#"    <InitialUnknown valueReference="{vr}"/>"#);
    }
    for k in 0..info.event_indicators {
        let _ = writeln!(
            x,
            r#"    <EventIndicator valueReference="{}"/>"#,
            indicator_vr(info, k)
        );
    }
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}
