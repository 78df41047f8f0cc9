//! What a model implements: its equations on the value vector. Everything else (the FMI state
//! machine, the exports, logging, FMU states) is written once in [`crate::instance`].

use super::info::ModelInfo;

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
