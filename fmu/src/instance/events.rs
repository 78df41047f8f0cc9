//! Model exchange, the same in both versions: event and continuous-time modes, time, the
//! continuous states, their derivatives and nominals, and the event indicators. The arrays'
//! names in the logs are each version's own: the shell passes them, as (count, array).

use super::handles::{Checked, Fail, fail};
use super::host::{check_len, non_null, slice, slice_mut};
use super::instance::Instance;
use super::state::{Interface, ModelState};
use super::status::Status;

/// The names of a host array in a version's words: its count's and its own.
pub type Names<'a> = (&'a str, &'a str);

/// Refuses a model-exchange function on a co-simulation instance and the other way round.
pub fn only_for(inst: &Instance, interface: Interface, function: &str) -> Checked<()> {
    let (this, other) = match interface {
        Interface::ModelExchange => ("model-exchange", "co-simulation"),
        Interface::CoSimulation => ("co-simulation", "model exchange"),
    };
    if inst.interface != interface {
        let why = format!("{function} is a {this} function; this instance is {other}");
        return Err(Fail::Logged(inst.error(&why)));
    }
    Ok(())
}

/// fmiEnterEventMode.
pub fn enter_event_mode(inst: &mut Instance) -> Checked<Status> {
    inst.state = ModelState::EventMode;
    inst.event(&format!("event at t = {}", inst.time));
    Ok(Status::Ok)
}

/// FMI 3.0's rule for fmi3EnterEventMode, which co-simulation has too: from continuous-time mode
/// (model exchange), or from step mode of an instance that asked for event mode.
pub fn check_event_mode_entry(inst: &Instance) -> Checked<()> {
    match inst.interface {
        Interface::ModelExchange if inst.state == ModelState::StepComplete => {
            fail("not allowed in step mode")
        }
        Interface::CoSimulation if !inst.event_mode_used => {
            fail("this co-simulation instance was instantiated with eventModeUsed = false")
        }
        Interface::CoSimulation if inst.state != ModelState::StepComplete => {
            fail(format!("not allowed in state {}", inst.state.name()))
        }
        _ => Ok(()),
    }
}

/// What fmi2NewDiscreteStates and fmi3UpdateDiscreteStates answer. The models have no
/// discrete states (the law's changes of form are continuous): nothing to update, nothing to
/// wait for.
pub const NO_DISCRETE_STATES: DiscreteStates = DiscreteStates {
    new_discrete_states_needed: false,
    terminate_simulation: false,
    nominals_changed: false,
    values_changed: false,
    next_event_time: None,
};

/// The answer of an event iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteStates {
    /// Another iteration is needed.
    pub new_discrete_states_needed: bool,
    /// The model asks to stop.
    pub terminate_simulation: bool,
    /// The continuous states' nominals changed.
    pub nominals_changed: bool,
    /// The continuous states' values changed.
    pub values_changed: bool,
    /// The next time event, if one is due.
    pub next_event_time: Option<f64>,
}

/// fmiEnterContinuousTimeMode.
pub fn enter_continuous_time_mode(inst: &mut Instance, function: &str) -> Checked<Status> {
    only_for(inst, Interface::ModelExchange, function)?;
    inst.state = ModelState::ContinuousTimeMode;
    Ok(Status::Ok)
}

/// fmiCompletedIntegratorStep: no event, no stop, written through the host's pointers.
///
/// # Safety
/// Non-null pointers point to their type.
pub unsafe fn completed_integrator_step<T>(
    inst: &Instance,
    function: &str,
    (enter_event_mode, terminate): (*mut T, *mut T),
    no: impl Fn() -> T,
) -> Checked<Status> {
    only_for(inst, Interface::ModelExchange, function)?;
    if enter_event_mode.is_null() || terminate.is_null() {
        return fail("enterEventMode or terminateSimulation is NULL");
    }
    unsafe {
        *enter_event_mode = no();
        *terminate = no();
    }
    Ok(Status::Ok)
}

/// fmiSetTime.
pub fn set_time(inst: &mut Instance, function: &str, time: f64) -> Checked<Status> {
    only_for(inst, Interface::ModelExchange, function)?;
    if !time.is_finite() {
        return fail(format!("time = {time} is not finite"));
    }
    inst.time = time;
    inst.dirty = true;
    Ok(Status::Ok)
}

/// fmiSetContinuousStates: the host's `nx` states, each finite.
///
/// # Safety
/// A non-null `x` points to `nx` reals.
pub unsafe fn set_continuous_states(
    inst: &mut Instance,
    function: &str,
    (x, nx): (*const f64, usize),
    (count, name): Names,
) -> Checked<Status> {
    only_for(inst, Interface::ModelExchange, function)?;
    check_len(count, nx, inst.model.info().states.len())?;
    let x = unsafe { slice(x, nx, name)? };
    if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
        let name = &inst.model.info().variables[inst.model.info().states[bad]].name;
        return fail(format!("{name} = {} is not finite", x[bad]));
    }
    let Instance { model, values, .. } = inst;
    for (&vr, &v) in model.info().states.iter().zip(x) {
        values[vr] = v;
    }
    inst.dirty = true;
    Ok(Status::Ok)
}

/// The host's array of `n` reals that a model-exchange getter writes, checked to hold `want`.
///
/// # Safety
/// A non-null `p` points to `n` reals.
unsafe fn host_reals<'a>(
    inst: &Instance,
    function: &str,
    (p, n): (*mut f64, usize),
    (count, name): Names,
    want: usize,
) -> Checked<&'a mut [f64]> {
    only_for(inst, Interface::ModelExchange, function)?;
    check_len(count, n, want)?;
    unsafe { slice_mut(p, n, name) }
}

/// fmiGetDerivatives (2.0), fmi3GetContinuousStateDerivatives: evaluated alone when only they
/// are asked for.
///
/// # Safety
/// A non-null `dx` points to `nx` reals.
pub unsafe fn get_derivatives(
    inst: &mut Instance,
    function: &str,
    dx: (*mut f64, usize),
    names: Names,
) -> Checked<Status> {
    let want = inst.model.info().derivatives.len();
    let dx = unsafe { host_reals(inst, function, dx, names, want)? };
    inst.refresh_derivatives().map_err(Fail::Why)?;
    read_values(&inst.values, &inst.model.info().derivatives, dx);
    Ok(Status::Ok)
}

/// fmiGetEventIndicators.
///
/// # Safety
/// A non-null `ev` points to `ni` reals.
pub unsafe fn get_event_indicators(
    inst: &mut Instance,
    function: &str,
    ev: (*mut f64, usize),
    names: Names,
) -> Checked<Status> {
    let want = inst.model.info().event_indicators;
    let ev = unsafe { host_reals(inst, function, ev, names, want)? };
    inst.model.event_indicators(&inst.values, ev);
    Ok(Status::Ok)
}

/// fmiGetContinuousStates.
///
/// # Safety
/// A non-null `x` points to `nx` reals.
pub unsafe fn get_continuous_states(
    inst: &mut Instance,
    function: &str,
    x: (*mut f64, usize),
    names: Names,
) -> Checked<Status> {
    let want = inst.model.info().states.len();
    let x = unsafe { host_reals(inst, function, x, names, want)? };
    read_values(&inst.values, &inst.model.info().states, x);
    Ok(Status::Ok)
}

/// `out[i]` = the value of `vrs[i]`: the model's states or derivatives in the host's order.
fn read_values(values: &[f64], vrs: &[usize], out: &mut [f64]) {
    for (o, &vr) in out.iter_mut().zip(vrs) {
        *o = values[vr];
    }
}

/// fmiGetNominalsOfContinuousStates: every nominal is 1.
///
/// # Safety
/// A non-null `x` points to `nx` reals.
pub unsafe fn get_nominals(
    inst: &mut Instance,
    function: &str,
    x: (*mut f64, usize),
    names: Names,
) -> Checked<Status> {
    let want = inst.model.info().states.len();
    unsafe { host_reals(inst, function, x, names, want)? }.fill(1.0);
    Ok(Status::Ok)
}

/// fmi3GetNumberOf*: a count of this model, written through the host's pointer.
///
/// # Safety
/// A non-null `n` points to a size_t.
pub unsafe fn number_of(n: *mut usize, what: &str, count: usize) -> Checked<Status> {
    non_null(n, what)?;
    unsafe { *n = count };
    Ok(Status::Ok)
}
