//! modelDescription.xml and documentation/index.html, generated from a model's declaration.
//!
//! Written by hand: `fmi-schema` 0.8 writes FMI 2.0 XML out of the XSD's element order and
//! drops unit/min/max (SPEC 8), and the format is small. Element order follows
//! fmi2ModelDescription.xsd: ModelExchange, CoSimulation, UnitDefinitions, LogCategories,
//! DefaultExperiment, ModelVariables, ModelStructure.

use std::fmt::Write;

use sha2::{Digest, Sha256};

use crate::instance::LOG_CATEGORIES;
use crate::model::ModelInfo;
use gannet_core::quantity::Range;

use crate::variables::{Causality, Initial, Kind, UNITS, Variability};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number as XML text that reads back to the same f64.
fn num(v: f64) -> String {
    format!("{v:?}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// The description with `guid` in place.
fn render(info: &ModelInfo, guid: &str) -> String {
    let mut x = String::new();
    let id = info.identifier;
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="{guid}" description="{}" generationTool="gannet {}" variableNamingConvention="structured" numberOfEventIndicators="{}">"#,
        esc(&info.description),
        env!("CARGO_PKG_VERSION"),
        info.event_indicators
    );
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
    let _ = writeln!(x, "  <UnitDefinitions>");
    let used: Vec<&str> = info.variables.iter().filter_map(|v| v.unit).collect();
    for u in UNITS.iter().filter(|u| used.contains(&u.name)) {
        let mut base = String::new();
        for (name, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if e != 0 {
                let _ = write!(base, r#" {name}="{e}""#);
            }
        }
        if u.factor != 1.0 {
            let _ = write!(base, r#" factor="{}""#, num(u.factor));
        }
        let _ = writeln!(
            x,
            r#"    <Unit name="{}"><BaseUnit{base}/></Unit>"#,
            esc(u.name)
        );
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
    let _ = writeln!(x, "  <LogCategories>");
    for (name, d) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            esc(d)
        );
    }
    let _ = writeln!(x, "  </LogCategories>");
    let e = info.experiment;
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        num(e.start),
        num(e.stop),
        num(e.tolerance),
        num(e.step)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    for (vr, v) in info.variables.iter().enumerate() {
        let _ = writeln!(x, "    <!-- index {} -->", vr + 1);
        let mut a = format!(r#"name="{}" valueReference="{vr}""#, esc(&v.name));
        if !v.description.is_empty() {
            let _ = write!(a, r#" description="{}""#, esc(&v.description));
        }
        let _ = write!(a, r#" causality="{}""#, causality(v.causality));
        let _ = write!(
            a,
            r#" variability="{}""#,
            if v.variability == Variability::Fixed {
                "fixed"
            } else {
                "continuous"
            }
        );
        if v.initial == Some(Initial::Calculated) {
            let _ = write!(a, r#" initial="calculated""#);
        }
        let mut t = String::new();
        match v.kind {
            Kind::Boolean => {
                if let Some(s) = v.start {
                    let _ = write!(t, r#" start="{}""#, if s != 0.0 { "true" } else { "false" });
                }
                let _ = writeln!(
                    x,
                    "    <ScalarVariable {a}>\n      <Boolean{t}/>\n    </ScalarVariable>"
                );
            }
            Kind::Real => {
                if let Some(of) = v.derivative_of {
                    let _ = write!(t, r#" derivative="{}""#, of + 1);
                }
                if let Some(u) = v.unit {
                    let _ = write!(t, r#" unit="{}""#, esc(u));
                }
                // FMI's min and max are inclusive: an open end is declared as the nearest
                // value the binary accepts.
                let (min, max) = v.min_max();
                if let Some(m) = min {
                    let _ = write!(t, r#" min="{}""#, num(m));
                }
                if let Some(m) = max {
                    let _ = write!(t, r#" max="{}""#, num(m));
                }
                if let Some(s) = v.start {
                    let _ = write!(t, r#" start="{}""#, num(s));
                }
                let _ = writeln!(
                    x,
                    "    <ScalarVariable {a}>\n      <Real{t}/>\n    </ScalarVariable>"
                );
            }
        }
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let outputs: Vec<usize> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    // An output's or a derivative's dependencies (indices of states and inputs), when declared:
    // each "dependent", the general kind (FMI 2.0, section 3.2.2).
    let list = |name: &str, idx: &[usize], deps: bool, x: &mut String| {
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
    };
    list("Outputs", &outputs, true, &mut x);
    let ders: Vec<usize> = info.derivatives.iter().map(|d| d + 1).collect();
    list("Derivatives", &ders, true, &mut x);
    // SPEC 8: outputs, states and derivatives whose initial is calculated, ascending.
    let mut initial: Vec<usize> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(i, v)| {
            v.initial == Some(Initial::Calculated)
                && (v.causality == Causality::Output
                    || info.states.contains(i)
                    || info.derivatives.contains(i))
        })
        .map(|(i, _)| i + 1)
        .collect();
    initial.sort_unstable();
    // Their dependencies are not declared: at initialization they depend on the parameters too.
    list("InitialUnknowns", &initial, false, &mut x);
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

/// The GUID: the model's identifier, its segment count when it has one, and a hash of the
/// whole description (same FMU, same GUID; any change, a new one). The binary recomputes it at
/// fmi2Instantiate to check that description and binary belong together.
pub fn guid(info: &ModelInfo, segments: Option<usize>) -> String {
    let digest = Sha256::digest(render(info, "").as_bytes());
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    let n = segments.map_or(String::new(), |n| format!("-N{n}"));
    format!("{{gannet-{}{n}-{hex}}}", info.identifier)
}

/// modelDescription.xml.
pub fn model_description(info: &ModelInfo, segments: Option<usize>) -> String {
    render(info, &guid(info, segments))
}

/// documentation/index.html: the model, its variables, units and ranges.
pub fn documentation(info: &ModelInfo, segments: Option<usize>) -> String {
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title>",
        info.identifier
    );
    let _ = writeln!(
        h,
        "<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}td,th{{border-bottom:1px solid #ccc;padding:2px 8px;text-align:left}}</style></head><body>"
    );
    let _ = writeln!(
        h,
        "<h1>{}</h1>\n<p>{}</p>\n{}",
        info.identifier,
        esc(&info.description),
        info.documentation
    );
    let _ = writeln!(
        h,
        "<p>GUID <code>{}</code>. FMI 2.0 model exchange and co-simulation; FMU state get/set and serialization supported.</p>",
        guid(info, segments)
    );
    let e = info.experiment;
    let _ = writeln!(
        h,
        "<p>Default experiment: {} s to {} s, tolerance {}, step {} s.</p>",
        e.start, e.stop, e.tolerance, e.step
    );
    let _ = writeln!(
        h,
        "<h2>Variables</h2>\n<table><tr><th>name</th><th>causality</th><th>unit</th><th>range</th><th>start</th><th>description</th></tr>"
    );
    for v in &info.variables {
        let range = if v.range == Range::FINITE || v.kind == Kind::Boolean {
            String::new()
        } else {
            v.range.interval()
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            causality(v.causality),
            v.unit.unwrap_or(""),
            range,
            v.start.map_or(String::new(), |s| s.to_string()),
            esc(&v.description)
        );
    }
    let _ = writeln!(h, "</table></body></html>");
    h
}
