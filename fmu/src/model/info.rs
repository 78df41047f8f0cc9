//! The static description of a model: its variables, states, event indicators and default
//! experiment, from which the modelDescription.xml is written.

use super::variables::{Causality, Initial, Variable};

/// The start, stop, tolerance and step that fit the model's typical run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DefaultExperiment {
    pub start: f64,
    pub stop: f64,
    pub tolerance: f64,
    pub step: f64,
}

/// The static description of a model.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    /// `modelIdentifier`: the FMU's and the binary's name.
    pub identifier: &'static str,
    pub description: String,
    /// Value reference = index.
    pub variables: Vec<Variable>,
    /// Value references of the continuous states, in state-vector order.
    pub states: Vec<usize>,
    /// Value references of their derivatives, in the same order.
    pub derivatives: Vec<usize>,
    pub event_indicators: usize,
    pub experiment: DefaultExperiment,
    /// Text for documentation/index.html: what the model is, beyond its variables.
    pub documentation: String,
}

impl ModelInfo {
    pub fn index(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// Whether the model gives directional derivatives: it declares the dependencies of every
    /// output and derivative (a model implementing [`Model::tangent`](super::Model::tangent) does).
    pub fn provides_directional_derivatives(&self) -> bool {
        let unknowns = self
            .variables
            .iter()
            .enumerate()
            .filter(|(i, v)| v.causality == Causality::Output || self.derivatives.contains(i));
        unknowns.clone().next().is_some()
            && unknowns.into_iter().all(|(_, v)| v.dependencies.is_some())
    }

    /// The initial unknowns, ascending (0-based): the outputs, calculated parameters, states and
    /// derivatives whose initial is calculated (FMI 2.0 section 2.2.8, FMI 3.0 section 2.4.8).
    pub fn initial_unknowns(&self) -> Vec<usize> {
        (0..self.variables.len())
            .filter(|i| {
                let v = &self.variables[*i];
                v.initial == Some(Initial::Calculated)
                    && (v.causality == Causality::Output
                        || v.causality == Causality::CalculatedParameter
                        || self.states.contains(i)
                        || self.derivatives.contains(i))
            })
            .collect()
    }
}

/// The log categories declared in every modelDescription.xml (their statuses named fmi2; the FMI
/// 3.0 description renames them fmi3).
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    ("logEvents", "Events: initialization, state events, steps"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logAll", "Everything"),
];
