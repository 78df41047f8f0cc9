//! One FMU instance: the FMI 2.0 state machine, the value vector, logging and FMU states,
//! written once for every model.

use std::ffi::CString;

use crate::fmi2::*;
use crate::model::Model;
use crate::variables::{Causality, Kind, Variability, Variable};

/// The states of the FMI 2.0 state machine (standard, section 3.2.3 and 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ModelState {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    EventMode = 1 << 2,
    ContinuousTimeMode = 1 << 3,
    StepComplete = 1 << 4,
    StepFailed = 1 << 5,
    StepCanceled = 1 << 6,
    Terminated = 1 << 7,
    Error = 1 << 8,
    Fatal = 1 << 9,
}

impl ModelState {
    pub fn name(self) -> &'static str {
        match self {
            ModelState::Instantiated => "Instantiated",
            ModelState::InitializationMode => "InitializationMode",
            ModelState::EventMode => "EventMode",
            ModelState::ContinuousTimeMode => "ContinuousTimeMode",
            ModelState::StepComplete => "StepComplete",
            ModelState::StepFailed => "StepFailed",
            ModelState::StepCanceled => "StepCanceled",
            ModelState::Terminated => "Terminated",
            ModelState::Error => "Error",
            ModelState::Fatal => "Fatal",
        }
    }
}

/// Sets of states in which a function may be called (after the Reference FMUs' masks).
pub mod mask {
    use super::ModelState::*;
    const fn m(s: super::ModelState) -> u32 {
        s as u32
    }
    pub const ANY: u32 = m(Instantiated)
        | m(InitializationMode)
        | m(EventMode)
        | m(ContinuousTimeMode)
        | m(StepComplete)
        | m(StepFailed)
        | m(StepCanceled)
        | m(Terminated)
        | m(Error);
    pub const SETUP: u32 = m(Instantiated);
    pub const EXIT_INIT: u32 = m(InitializationMode);
    pub const TERMINATE: u32 =
        m(EventMode) | m(ContinuousTimeMode) | m(StepComplete) | m(StepFailed);
    pub const GET: u32 = m(InitializationMode)
        | m(EventMode)
        | m(ContinuousTimeMode)
        | m(StepComplete)
        | m(StepFailed)
        | m(StepCanceled)
        | m(Terminated)
        | m(Error);
    pub const SET_REAL: u32 = m(Instantiated)
        | m(InitializationMode)
        | m(EventMode)
        | m(ContinuousTimeMode)
        | m(StepComplete);
    pub const SET_DISCRETE: u32 =
        m(Instantiated) | m(InitializationMode) | m(EventMode) | m(StepComplete);
    pub const ENTER_EVENT: u32 = m(EventMode) | m(ContinuousTimeMode);
    pub const EVENT: u32 = m(EventMode);
    pub const CONTINUOUS: u32 = m(ContinuousTimeMode);
    pub const SET_TIME: u32 = m(EventMode) | m(ContinuousTimeMode);
    pub const GET_STATES: u32 =
        m(InitializationMode) | m(EventMode) | m(ContinuousTimeMode) | m(Terminated) | m(Error);
    pub const GET_DERIVATIVES: u32 =
        m(EventMode) | m(ContinuousTimeMode) | m(Terminated) | m(Error);
    pub const NOMINALS: u32 =
        m(Instantiated) | m(EventMode) | m(ContinuousTimeMode) | m(Terminated) | m(Error);
    pub const INPUT_DERIVATIVES: u32 = m(Instantiated) | m(InitializationMode) | m(StepComplete);
    pub const OUTPUT_DERIVATIVES: u32 =
        m(StepComplete) | m(StepFailed) | m(StepCanceled) | m(Terminated) | m(Error);
    pub const DO_STEP: u32 = m(StepComplete);
    pub const STATUS: u32 = m(StepComplete) | m(StepFailed) | m(Terminated);
    pub const NONE: u32 = 0;
}

/// The log categories declared in every modelDescription.xml.
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    ("logEvents", "Events: initialization, state events, steps"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logAll", "Everything"),
];

/// Model exchange or co-simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// What a snapshot (fmi2GetFMUstate) keeps.
pub struct Snapshot {
    pub state: ModelState,
    pub time: f64,
    pub values: Vec<f64>,
    pub model: Box<dyn Model>,
    pub dirty: bool,
}

pub struct Instance {
    pub name: String,
    pub interface: Interface,
    pub logger: fmi2CallbackLogger,
    pub environment: fmi2ComponentEnvironment,
    pub categories: [bool; LOG_CATEGORIES.len()],
    pub state: ModelState,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub values: Vec<f64>,
    pub model: Box<dyn Model>,
    /// The model was built fresh: fmi2Reset clones it again.
    pub pristine: Box<dyn Model>,
    /// Outputs and derivatives need re-evaluation.
    pub dirty: bool,
    /// The last evaluation computed the derivatives alone: the outputs need it still.
    pub outputs_stale: bool,
    /// Reused buffer for the event indicators and states.
    pub scratch: Vec<f64>,
    /// An FMI 3.0 instance logs through this callback (set by fmi3Instantiate*) instead.
    pub logger3: crate::fmi3::fmi3LogMessageCallback,
    /// FMI 3.0 co-simulation: the host enters event mode (fmi3InstantiateCoSimulation's
    /// `eventModeUsed`).
    pub event_mode_used: bool,
    /// Value references the model computes: outputs, calculated parameters, derivatives.
    computed: Vec<usize>,
    /// Why the last evaluation cannot be handed out (a non-finite value), until the next.
    not_finite: Option<String>,
}

// The host owns the environment pointer; an instance is used by one thread at a time (FMI 2.0,
// section 2.1.5) and the logger is thread-safe by the standard's contract.
unsafe impl Send for Instance {}

impl Instance {
    pub fn new(
        name: String,
        interface: Interface,
        logger: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        model: Box<dyn Model>,
        logging_on: bool,
    ) -> Self {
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
            name,
            interface,
            logger,
            environment,
            categories: [logging_on; LOG_CATEGORIES.len()],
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
            logger3: None,
            event_mode_used: false,
            computed,
            not_finite: None,
        }
    }

    fn enabled(&self, category: &str) -> bool {
        let i = LOG_CATEGORIES.iter().position(|(c, _)| *c == category);
        self.categories[LOG_CATEGORIES.len() - 1] || i.is_some_and(|i| self.categories[i])
    }

    /// Send a message to the host's logger through a "%s" format, so that '%' in it is safe.
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        // Warnings and errors always go out: a host that turned logging off still wants to know
        // why a call failed, or what it was asked that it did not do (a parameter not used).
        if status < fmi2Status::fmi2Warning && !self.enabled(category) {
            return;
        }
        let clean = |s: &str| CString::new(s.replace('\0', " ")).unwrap_or_default();
        if let Some(logger3) = self.logger3 {
            let (cat, msg) = (clean(category), clean(message));
            // SAFETY: the host gave this callback at fmi3Instantiate*.
            unsafe { logger3(self.environment, status.into(), cat.as_ptr(), msg.as_ptr()) };
            return;
        }
        let Some(logger) = self.logger else { return };
        let (name, cat, msg) = (clean(&self.name), clean(category), clean(message));
        let fmt = c"%s";
        // SAFETY: the host gave this logger at fmi2Instantiate; the format takes one string.
        unsafe {
            logger(
                self.environment,
                name.as_ptr(),
                status,
                cat.as_ptr(),
                fmt.as_ptr(),
                msg.as_ptr(),
            )
        };
    }

    pub fn error(&self, message: &str) -> fmi2Status {
        self.log(fmi2Status::fmi2Error, "logStatusError", message);
        fmi2Status::fmi2Error
    }

    pub fn event(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, "logEvents", message);
    }

    /// Check that `function` may be called now.
    pub fn allowed(&self, function: &str, mask: u32) -> Result<(), fmi2Status> {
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
    fn find_not_finite(&self, derivatives_only: bool) -> Option<String> {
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
    pub fn set(
        &mut self,
        vr: u32,
        value: f64,
        kind: Kind,
        function: &str,
    ) -> Result<(), fmi2Status> {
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
    fn variable(&self, vr: usize, kind: Kind, function: &str) -> Result<&Variable, fmi2Status> {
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
    pub fn get(&mut self, vr: u32, kind: Kind, function: &str) -> Result<f64, fmi2Status> {
        let vr = vr as usize;
        self.variable(vr, kind, function)?;
        Ok(self.values[vr])
    }

    /// fmi2Reset: back to Instantiated with the start values.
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

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            state: self.state,
            time: self.time,
            values: self.values.clone(),
            model: self.model.box_clone(),
            // A snapshot with stale outputs evaluates everything again when restored.
            dirty: self.dirty || self.outputs_stale,
        }
    }

    pub fn restore(&mut self, s: &Snapshot) {
        self.state = s.state;
        self.time = s.time;
        self.values.clone_from(&s.values);
        self.model = s.model.box_clone();
        self.dirty = s.dirty;
        self.outputs_stale = false;
        self.not_finite = None;
    }

    /// The snapshot as bytes (JSON; every f64 of the value vector as its bit pattern).
    pub fn serialize(s: &Snapshot, identifier: &str) -> Vec<u8> {
        let v = serde_json::json!({
            "format": "gannet-fmu-state-1",
            "model": identifier,
            "state": s.state,
            "time": s.time.to_bits(),
            "values": s.values.iter().map(|x| x.to_bits()).collect::<Vec<u64>>(),
            "dirty": s.dirty,
            "internal": s.model.save(),
        });
        serde_json::to_vec(&v).unwrap_or_default()
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot, String> {
        let v: serde_json::Value =
            serde_json::from_slice(bytes).map_err(|e| format!("not a gannet FMU state: {e}"))?;
        let id = self.model.info().identifier;
        if v["format"] != "gannet-fmu-state-1" || v["model"] != id {
            return Err(format!("the serialized state is not a state of {id}"));
        }
        let values: Vec<u64> =
            serde_json::from_value(v["values"].clone()).map_err(|e| e.to_string())?;
        if values.len() != self.values.len() {
            return Err(format!(
                "the serialized state has {} values, this model {}",
                values.len(),
                self.values.len()
            ));
        }
        let mut model = self.pristine.box_clone();
        model.restore(&v["internal"])?;
        Ok(Snapshot {
            state: serde_json::from_value(v["state"].clone()).map_err(|e| e.to_string())?,
            time: f64::from_bits(v["time"].as_u64().ok_or("time missing")?),
            values: values.into_iter().map(f64::from_bits).collect(),
            model,
            dirty: v["dirty"].as_bool().unwrap_or(true),
        })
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
