//! What a model implements: its declaration and its equations. Everything else (the FMI state
//! machine, the exports, logging, FMU states) is written once in `instance` and `exports`.

use crate::variables::Variable;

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
    /// output and derivative (a model implementing [`Model::tangent`] does).
    pub fn provides_directional_derivatives(&self) -> bool {
        let unknowns = self.variables.iter().enumerate().filter(|(i, v)| {
            v.causality == crate::variables::Causality::Output || self.derivatives.contains(i)
        });
        unknowns.clone().next().is_some()
            && unknowns.into_iter().all(|(_, v)| v.dependencies.is_some())
    }

    /// The initial unknowns, ascending (0-based): the outputs, calculated parameters, states and
    /// derivatives whose initial is calculated (FMI 2.0 section 2.2.8, FMI 3.0 section 2.4.8).
    pub fn initial_unknowns(&self) -> Vec<usize> {
        use crate::variables::{Causality, Initial};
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

/// The core's error in the model's own names: a field the core names by its quantity (and
/// element) is named by the variable declared from that quantity, `projectile.masses[0]`
/// becoming `m[1]`.
pub fn core_error(info: &ModelInfo, e: &gannet_core::Error) -> String {
    match e {
        gannet_core::Error::Invalid(p) => {
            let own = p.quantity.and_then(|q| {
                info.variables
                    .iter()
                    .find(|v| v.is(q, p.index))
                    .map(|v| v.name.as_str())
            });
            format!(
                "{} = {} is out of range: allowed {}",
                own.unwrap_or(&p.field),
                p.value,
                p.allowed
            )
        }
        other => other.to_string(),
    }
}

/// The warnings for the parameters `refs` that were set away from their start values although
/// a switch makes the model ignore them (`why`: which switch, and what the model takes instead).
/// A value equal to `used(vr)`, what the model takes instead, is no surprise and not warned of.
pub fn ignored(
    info: &ModelInfo,
    values: &[f64],
    refs: impl IntoIterator<Item = usize>,
    used: impl Fn(usize) -> Option<f64>,
    why: &str,
) -> Vec<String> {
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    refs.into_iter()
        .filter(|&vr| {
            let v = values[vr];
            info.variables[vr].start.is_some_and(|s| !same(v, s))
                && used(vr).is_none_or(|u| !same(v, u))
        })
        .map(|vr| {
            format!(
                "{} = {} is not used: {why}",
                info.variables[vr].name,
                gannet_core::quantity::number(values[vr])
            )
        })
        .collect()
}

/// A model's equations, on the value vector `values` (indexed by value reference).
///
/// The layer calls [`Model::initialize`] at `fmi2ExitInitializationMode` (parameters are fixed
/// from then on), [`Model::evaluate`] whenever an output or an event indicator is read after
/// something changed, [`Model::evaluate_derivatives`] when only the derivatives are, and
/// [`Model::do_step`] for co-simulation. A value the equations leave non-finite is never handed
/// out: the layer answers fmi2Error, naming it and the inputs (or states) it came from.
pub trait Model: Send + Sync {
    fn info(&self) -> &ModelInfo;

    /// Check the parameters and build what the equations need; set the calculated states.
    /// The error names the variable and its allowed range; the warnings (logged, and answered
    /// with fmi2Warning) name parameters that were set but are not used.
    fn initialize(
        &mut self,
        values: &mut [f64],
        t0: f64,
        tolerance: Option<f64>,
    ) -> Result<Vec<String>, String>;

    /// Compute outputs and derivatives from parameters, inputs and states at time `t`.
    fn evaluate(&mut self, values: &mut [f64], t: f64);

    /// Compute the derivatives alone (a host integrating the states asks for them far more
    /// often than for the outputs); by default everything.
    fn evaluate_derivatives(&mut self, values: &mut [f64], t: f64) {
        self.evaluate(values, t)
    }

    /// Event indicators: continuous residuals, never a bare sign.
    fn event_indicators(&mut self, values: &[f64], out: &mut [f64]);

    /// Advance the states from `t` by `h` (co-simulation); the outputs are evaluated after.
    fn do_step(&mut self, values: &mut [f64], t: f64, h: f64) -> Result<(), String>;

    /// A copy, for fmi2GetFMUstate.
    fn box_clone(&self) -> Box<dyn Model>;

    /// The internal state (beyond the value vector) as JSON, for fmi2SerializeFMUstate.
    fn save(&self) -> serde_json::Value;

    /// Restore what [`Model::save`] wrote.
    fn restore(&mut self, s: &serde_json::Value) -> Result<(), String>;

    /// Directional derivatives, exact: with `seed` the changes of the knowns (indexed by value
    /// reference, zero but for states and inputs), write into `out` (same indexing) the
    /// first-order change of every output and derivative, at the current `values` (after
    /// [`Model::initialize`]). By default not provided.
    fn tangent(
        &mut self,
        values: &[f64],
        t: f64,
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let _ = (values, t, seed, out);
        Err(format!(
            "{} does not provide directional derivatives",
            self.info().identifier
        ))
    }
}
