//! What the FMI 2.0 and FMI 3.0 modelDescription.xml write alike: escaping and numbers, the
//! unit definitions, the log categories, the default experiment, and the attributes every
//! variable and every real variable carries.

use std::fmt::Write;

use crate::model::units::UNITS;
use crate::model::variables::{Causality, Initial, Variability, Variable};
use crate::model::{LOG_CATEGORIES, ModelInfo};

/// `s` as XML attribute text.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number as XML text that reads back to the same f64.
pub fn num(v: f64) -> String {
    format!("{v:?}")
}

/// The causality's name (the same words in 2.0 and 3.0).
pub fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// `<UnitDefinitions>`: every unit of [`UNITS`] that a variable of `info` uses, or that is in
/// `also` (3.0's `time` is in s).
pub fn unit_definitions(x: &mut String, info: &ModelInfo, also: &[&str]) {
    let _ = writeln!(x, "  <UnitDefinitions>");
    let mut used: Vec<&str> = info.variables.iter().filter_map(|v| v.unit).collect();
    used.extend_from_slice(also);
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
}

/// `<LogCategories>`: [`LOG_CATEGORIES`], their statuses named with `status` (`fmi2`, `fmi3`).
pub fn log_categories(x: &mut String, status: &str) {
    let _ = writeln!(x, "  <LogCategories>");
    for (name, d) in LOG_CATEGORIES {
        let d = d.replace("fmi2", status);
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            esc(&d)
        );
    }
    let _ = writeln!(x, "  </LogCategories>");
}

/// `<DefaultExperiment>`.
pub fn default_experiment(x: &mut String, info: &ModelInfo) {
    let e = info.experiment;
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        num(e.start),
        num(e.stop),
        num(e.tolerance),
        num(e.step)
    );
}

/// The attributes every variable declares: name, value reference, description, causality,
/// variability and initial.
pub fn variable_attributes(vr: usize, v: &Variable) -> String {
    let mut a = format!(r#"name="{}" valueReference="{vr}""#, esc(&v.name));
    if !v.description.is_empty() {
        let _ = write!(a, r#" description="{}""#, esc(&v.description));
    }
    let _ = write!(a, r#" causality="{}""#, causality(v.causality));
    let variability = if v.variability == Variability::Fixed {
        "fixed"
    } else {
        "continuous"
    };
    let _ = write!(a, r#" variability="{variability}""#);
    if v.initial == Some(Initial::Calculated) {
        let _ = write!(a, r#" initial="calculated""#);
    }
    a
}

/// A Boolean's start attribute, if it has a start value.
pub fn boolean_start(v: &Variable) -> String {
    v.start
        .map_or(String::new(), |s| format!(r#" start="{}""#, s != 0.0))
}

/// A real variable's unit, min, max and start attributes. FMI's min and max are inclusive: an
/// open end is declared as the nearest value the binary accepts.
pub fn real_attributes(v: &Variable) -> String {
    let mut t = String::new();
    if let Some(u) = v.unit {
        let _ = write!(t, r#" unit="{}""#, esc(u));
    }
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
    t
}
