//! An instance's life, the same in both versions: instantiation (the model a GUID or token
//! names), debug logging, the experiment's set-up, initialization, termination and reset.

use std::ffi::c_void;
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::handles::{Checked, Fail, fail, register};
use super::instance::Instance;
use super::log::{Logger, Sink};
use super::state::{Interface, ModelState};
use super::status::Status;
use crate::models::{from_token, resource_folder};

/// What a host asks to instantiate, read from its C arguments by the shell.
pub struct Instantiation<'a> {
    /// The instantiating function's name, for the log.
    pub function: &'a str,
    /// `instanceName`.
    pub name: String,
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0), and the argument's name.
    pub token: (&'a str, Option<String>),
    /// The interface, or why the host's choice is none.
    pub interface: Result<Interface, String>,
    /// The resource location, as the host gave it.
    pub resources: Option<String>,
    /// `loggingOn`.
    pub logging_on: bool,
    /// FMI 3.0 co-simulation's `eventModeUsed`.
    pub event_mode_used: bool,
    /// What the instantiation log adds after the interface (the version, if not 2.0).
    pub note: &'a str,
    /// The host's logger.
    pub sink: Option<Sink>,
}

/// Instantiate what `request` reads from the host (`None`: nothing to instantiate, nothing to
/// log): the new instance's handle, or NULL with the reason logged.
pub fn instantiate<'a>(request: impl FnOnce() -> Option<Instantiation<'a>>) -> *mut c_void {
    let r = catch_unwind(AssertUnwindSafe(|| create(request()?)));
    r.ok().flatten().unwrap_or(std::ptr::null_mut())
}

fn create(r: Instantiation) -> Option<*mut c_void> {
    let logger = Logger::new(r.sink, r.logging_on);
    let complain = |why: String| {
        logger.error(&format!("{}: {why}", r.function));
        None
    };
    if r.name.is_empty() {
        return complain("instanceName is NULL or empty".into());
    }
    let (token_name, token) = r.token;
    let Some(token) = token else {
        return complain(format!("{token_name} is NULL"));
    };
    let interface = match r.interface {
        Ok(i) => i,
        Err(why) => return complain(why),
    };
    let resources = r.resources.and_then(|l| resource_folder(&l));
    let model = match from_token(&token, resources.as_deref()) {
        Ok(m) => m,
        Err(why) => return complain(format!("{token_name} {why}")),
    };
    let mut inst = Box::new(Instance::new(interface, logger, model));
    inst.event_mode_used = r.event_mode_used;
    inst.event(&format!(
        "instantiated {} for {interface:?}{}",
        inst.model.info().identifier,
        r.note
    ));
    Some(register(inst))
}

/// fmiSetDebugLogging: the categories `names` (all, if none) on or off.
pub fn set_debug_logging(
    inst: &mut Instance,
    on: bool,
    names: &[Option<String>],
) -> Checked<Status> {
    inst.logger.set_categories(on, names).map_err(Fail::Why)?;
    Ok(Status::Ok)
}

/// fmi2SetupExperiment, and the first half of fmi3EnterInitializationMode: the tolerance, start
/// and stop the host gives, checked.
pub fn setup_experiment(
    inst: &mut Instance,
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
) -> Checked<Status> {
    if !start.is_finite() {
        return fail(format!("startTime = {start} is not finite"));
    }
    if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0 && *t < 1.0)) {
        return fail(format!("tolerance = {tol} is out of range: allowed (0, 1)"));
    }
    if let Some(stop) = stop.filter(|s| !(s.is_finite() && *s >= start)) {
        return fail(format!("stopTime = {stop} is before startTime = {start}"));
    }
    inst.tolerance = tolerance;
    inst.start_time = start;
    inst.time = start;
    inst.stop_time = stop;
    Ok(Status::Ok)
}

/// fmiEnterInitializationMode.
pub fn enter_initialization_mode(inst: &mut Instance) -> Checked<Status> {
    inst.state = ModelState::InitializationMode;
    inst.dirty = true;
    Ok(Status::Ok)
}

/// fmiExitInitializationMode: the model checks its parameters and computes its calculated
/// states; Warning if it ignores some it was given.
pub fn exit_initialization_mode(inst: &mut Instance, function: &str) -> Checked<Status> {
    let (t0, tol) = (inst.start_time, inst.tolerance);
    let warnings = match inst.model.initialize(&mut inst.values, t0, tol) {
        Ok(w) => w,
        Err(e) => return fail(e),
    };
    inst.state = match inst.interface {
        Interface::ModelExchange => ModelState::EventMode,
        Interface::CoSimulation if inst.event_mode_used => ModelState::EventMode,
        Interface::CoSimulation => ModelState::StepComplete,
    };
    inst.dirty = true;
    inst.refresh().map_err(Fail::Why)?;
    inst.event(&format!("initialized at t = {t0}"));
    for w in &warnings {
        inst.log(
            Status::Warning,
            "logStatusWarning",
            &format!("{function}: {w}"),
        );
    }
    Ok(if warnings.is_empty() {
        Status::Ok
    } else {
        Status::Warning
    })
}

/// fmiTerminate.
pub fn terminate(inst: &mut Instance) -> Checked<Status> {
    inst.state = ModelState::Terminated;
    Ok(Status::Ok)
}

/// fmiReset.
pub fn reset(inst: &mut Instance) -> Checked<Status> {
    inst.reset();
    Ok(Status::Ok)
}
