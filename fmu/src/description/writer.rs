//! The one modelDescription.xml writer: the skeleton both FMI versions share, in the element
//! order of both XSDs (the interfaces, UnitDefinitions, LogCategories, DefaultExperiment,
//! ModelVariables, ModelStructure), with what each version writes its own way behind
//! [`Dialect`].

use std::fmt::Write;

use super::xml;
use crate::model::ModelInfo;

/// What one FMI version writes its own way.
pub(super) trait Dialect {
    /// How the version names its statuses in the log categories' descriptions.
    const STATUS_PREFIX: &'static str;
    /// Units the version's own variables use beyond the model's.
    const EXTRA_UNITS: &'static [&'static str];
    /// The `<fmiModelDescription ...>` line, with `token` (the GUID) in place.
    fn root(x: &mut String, info: &ModelInfo, token: &str);
    /// `<ModelExchange/>` and `<CoSimulation/>`.
    fn interfaces(x: &mut String, info: &ModelInfo);
    /// The elements inside `<ModelVariables>`.
    fn variables(x: &mut String, info: &ModelInfo);
    /// The elements inside `<ModelStructure>`.
    fn structure(x: &mut String, info: &ModelInfo);
}

/// The description of `info` in dialect `D`, with `token` in place.
pub(super) fn render<D: Dialect>(info: &ModelInfo, token: &str) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    D::root(&mut x, info, token);
    D::interfaces(&mut x, info);
    xml::unit_definitions(&mut x, info, D::EXTRA_UNITS);
    xml::log_categories(&mut x, D::STATUS_PREFIX);
    xml::default_experiment(&mut x, info);
    let _ = writeln!(x, "  <ModelVariables>");
    D::variables(&mut x, info);
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    D::structure(&mut x, info);
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}
