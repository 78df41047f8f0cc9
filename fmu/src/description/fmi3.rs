//! What the FMI 3.0 modelDescription.xml writes its own way (fmi3ModelDescription.xsd): the root
//! element with the instantiation token, the interface elements and their capability flags,
//! typed variable elements (`Float64`, `Boolean`), the variables 3.0 adds beyond the model's
//! ([`crate::model::extra`]: the independent variable `time`, one local variable per event
//! indicator), and the ModelStructure's Output, ContinuousStateDerivative, InitialUnknown and
//! EventIndicator, which (like `derivative`) name variables by value reference, not by index.

use std::fmt::Write;

use super::writer::Dialect;
use super::xml::{self, esc};
use crate::model::ModelInfo;
use crate::model::variables::{Causality, Kind};

pub use crate::model::extra::{Extra, extra, indicator_vr, time_vr};

/// The FMI 3.0 dialect of the one writer ([`super::writer`]).
pub(super) struct Fmi3;

impl Dialect for Fmi3 {
    // FMI 3.0 statuses are named fmi3*; the categories are the same.
    const STATUS_PREFIX: &'static str = "fmi3";
    // 3.0's `time` is in s.
    const EXTRA_UNITS: &'static [&'static str] = &["s"];

    /// Its `instantiationToken` is the 2.0 description's GUID: both describe the same
    /// declaration, and the binary checks it the same way.
    fn root(x: &mut String, info: &ModelInfo, token: &str) {
        let _ = writeln!(
            x,
            r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" instantiationToken="{token}" description="{}" generationTool="gannet {}" variableNamingConvention="structured">"#,
            info.identifier,
            esc(&info.description),
            env!("CARGO_PKG_VERSION"),
        );
    }

    fn interfaces(x: &mut String, info: &ModelInfo) {
        let id = info.identifier;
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
    }

    fn variables(x: &mut String, info: &ModelInfo) {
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
        extra_variables(x, info);
    }

    fn structure(x: &mut String, info: &ModelInfo) {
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
    }
}

/// The independent variable `time` and the event indicators' variables.
fn extra_variables(x: &mut String, info: &ModelInfo) {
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
