//! One FMU instance: the value vector, the model, the evaluation on demand and the checks of
//! what the host sets and gets, written once for every model and both FMI versions.

use super::log::Logger;
use super::state::{Interface, ModelState};
use super::status::Status;
use crate::model::Model;
use crate::model::variables::{Causality, Kind, Variability, Variable};

/// One FMU instance, whichever FMI version instantiated it.
pub struct Instance {
    /// Model exchange or co-simulation.
    pub interface: Interface,
    /// The host's logger and the categories it turned on.
    pub logger: Logger,
    /// Where the state machine is.
    pub state: ModelState,
    /// The current time.
    pub time: f64,
    /// The experiment's start, stop and tolerance, as the host set them up.
    pub start_time: f64,
    /// See [`Instance::start_time`].
    pub stop_time: Option<f64>,
    /// See [`Instance::start_time`].
    pub tolerance: Option<f64>,
    /// Every variable's value, indexed by value reference (a Boolean as 0 or 1).
    pub values: Vec<f64>,
    /// The model's equations and internal state.
    pub model: Box<dyn Model>,
    /// The model was built fresh: fmi2Reset clones it again.
    pub pristine: Box<dyn Model>,
    /// Outputs and derivatives need re-evaluation.
    pub dirty: bool,
    /// The last evaluation computed the derivatives alone: the outputs need it still.
    pub outputs_stale: bool,
    /// Reused buffer for the event indicators and states.
    pub scratch: Vec<f64>,
    /// FMI 3.0 co-simulation: the host enters event mode (fmi3InstantiateCoSimulation's
    /// `eventModeUsed`).
    pub event_mode_used: bool,
    /// Value references the model computes: outputs, calculated parameters, derivatives.
    computed: Vec<usize>,
    /// Why the last evaluation cannot be handed out (a non-finite value), until the next.
    pub(super) not_finite: Option<String>,
}

// The host owns the environment pointer the logger keeps; an instance is used by one thread at
// a time (FMI 2.0, section 2.1.5, FMI 3.0 section 2.2.2) and the logger is thread-safe by the
// standard's contract.
unsafe impl Send for Instance {}

impl Instance {
    /// A new instance of `model`, in state Instantiated with the start values.
    pub fn new(interface: Interface, logger: Logger, model: Box<dyn Model>) -> Self {
        let values = start_values(model.as_ref());
        let info = model.info();
        let computed = info
            .variables
            .iter()
            .enumerate()
            .filter(|(i, v)| {
                matches!(
                    v.causality,
                    Causality::Output | Causality::CalculatedParameter
                ) || info.derivatives.contains(i)
            })
            .map(|(i, _)| i)
            .collect();
        Instance {
            interface,
            logger,
            state: ModelState::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            values,
            pristine: model.box_clone(),
            model,
            dirty: true,
            outputs_stale: false,
            scratch: vec![],
            event_mode_used: false,
            computed,
            not_finite: None,
        }
    }

    /// Send a message to the host's logger.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        self.logger.log(status, category, message);
    }

    /// Log an error; the status to answer.
    pub fn error(&self, message: &str) -> Status {
        self.logger.error(message)
    }

    /// Log an event (logEvents).
    pub fn event(&self, message: &str) {
        self.log(Status::Ok, "logEvents", message);
    }

    /// Check that `function` may be called now.
    pub fn allowed(&self, function: &str, mask: u32) -> Result<(), Status> {
        if self.state as u32 & mask == 0 {
            return Err(self.error(&format!(
                "{function} is not allowed in state {}",
                self.state.name()
            )));
        }
        Ok(())
    }

    /// Re-evaluate outputs and derivatives if anything changed; why they cannot be handed out,
    /// if one is not finite.
    pub fn refresh(&mut self) -> Result<(), String> {
        if (self.dirty || self.outputs_stale) && self.state != ModelState::Instantiated {
            self.model.evaluate(&mut self.values, self.time);
            self.dirty = false;
            self.outputs_stale = false;
            self.not_finite = self.find_not_finite(false);
        }
        self.not_finite.clone().map_or(Ok(()), Err)
    }

    /// Re-evaluate the derivatives alone if anything changed (fmi2GetDerivatives); why they
    /// cannot be handed out, if one is not finite.
    pub fn refresh_derivatives(&mut self) -> Result<(), String> {
        if self.dirty && self.state != ModelState::Instantiated {
            self.model.evaluate_derivatives(&mut self.values, self.time);
            self.dirty = false;
            self.outputs_stale = true;
            self.not_finite = self.find_not_finite(true);
        }
        self.not_finite.clone().map_or(Ok(()), Err)
    }

    /// The first computed value (or derivative, if `derivatives_only`) that is not finite, named
    /// with the inputs it came from (the states, for a model without inputs).
    pub(super) fn find_not_finite(&self, derivatives_only: bool) -> Option<String> {
        let info = self.model.info();
        let refs = if derivatives_only {
            &info.derivatives
        } else {
            &self.computed
        };
        let &bad = refs.iter().find(|&&vr| !self.values[vr].is_finite())?;
        let show = |i: usize| {
            format!(
                "{} = {}",
                info.variables[i].name,
                gannet_core::quantity::number(self.values[i])
            )
        };
        let inputs: Vec<usize> = (0..info.variables.len())
            .filter(|&i| info.variables[i].causality == Causality::Input)
            .collect();
        let (what, from) = if inputs.is_empty() {
            ("states", &info.states)
        } else {
            ("inputs", &inputs)
        };
        const SHOWN: usize = 8;
        let mut listed: Vec<String> = from.iter().take(SHOWN).map(|&i| show(i)).collect();
        if from.len() > SHOWN {
            listed.push(format!("and {} more", from.len() - SHOWN));
        }
        Some(format!(
            "{} is not finite at t = {}, from the {what} {}: too large for the model",
            show(bad),
            self.time,
            listed.join(", ")
        ))
    }

    /// Check and store one value set by the host.
    pub fn set(&mut self, vr: u32, value: f64, kind: Kind, function: &str) -> Result<(), Status> {
        let vr = vr as usize;
        let var = self.variable(vr, kind, function)?;
        let settable = match var.causality {
            Causality::Input => true,
            Causality::Parameter => matches!(
                self.state,
                ModelState::Instantiated | ModelState::InitializationMode
            ),
            _ => false,
        };
        if !settable {
            let why = match var.causality {
                Causality::Parameter if var.variability == Variability::Fixed => {
                    "a fixed parameter, settable only before fmi2ExitInitializationMode"
                }
                Causality::Output => "an output",
                _ => "calculated by the model",
            };
            return Err(self.error(&format!(
                "{function}: {} cannot be set in state {}: it is {why}",
                var.name,
                self.state.name()
            )));
        }
        if let Err(e) = var.check(value) {
            return Err(self.error(&format!("{function}: {e}")));
        }
        self.values[vr] = value;
        self.dirty = true;
        Ok(())
    }

    /// The variable behind a value reference, if it exists and has the expected type.
    fn variable(&self, vr: usize, kind: Kind, function: &str) -> Result<&Variable, Status> {
        let info = self.model.info();
        let Some(var) = info.variables.get(vr) else {
            return Err(self.error(&format!(
                "{function}: unknown value reference {vr} (this model has 0..{})",
                info.variables.len()
            )));
        };
        if var.kind != kind {
            return Err(self.error(&format!(
                "{function}: {} is a {:?} variable, not {kind:?}",
                var.name, var.kind
            )));
        }
        Ok(var)
    }

    /// Read one value for the host.
    pub fn get(&mut self, vr: u32, kind: Kind, function: &str) -> Result<f64, Status> {
        let vr = vr as usize;
        self.variable(vr, kind, function)?;
        Ok(self.values[vr])
    }

    /// fmiReset: back to Instantiated with the start values.
    pub fn reset(&mut self) {
        self.model = self.pristine.box_clone();
        self.values = start_values(self.model.as_ref());
        self.state = ModelState::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.dirty = true;
        self.not_finite = None;
    }
}

fn start_values(model: &dyn Model) -> Vec<f64> {
    model
        .info()
        .variables
        .iter()
        .map(|v| v.start.unwrap_or(0.0))
        .collect()
}
