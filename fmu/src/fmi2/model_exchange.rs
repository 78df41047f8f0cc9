//! The 10 FMI 2.0 model-exchange functions.

use super::types::*;
use crate::instance::events::{self, NO_DISCRETE_STATES, only_for};
use crate::instance::exports::export;
use crate::instance::host::non_null;
use crate::instance::{Interface, Status, mask};

/// An FMI 2.0 Boolean.
fn boolean(b: bool) -> fmi2Boolean {
    if b { fmi2True } else { fmi2False }
}

export! {
    [fmi2Component, fmi2Status]

    fn fmi2EnterEventMode() in mask::ENTER_EVENT => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        events::enter_event_mode(inst)
    }

    /// # Safety
    /// `info` points to an fmi2EventInfo.
    unsafe fn fmi2NewDiscreteStates(info: *mut fmi2EventInfo) in mask::EVENT => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        non_null(info, "fmi2eventInfo")?;
        let d = NO_DISCRETE_STATES;
        unsafe {
            *info = fmi2EventInfo {
                newDiscreteStatesNeeded: boolean(d.new_discrete_states_needed),
                terminateSimulation: boolean(d.terminate_simulation),
                nominalsOfContinuousStatesChanged: boolean(d.nominals_changed),
                valuesOfContinuousStatesChanged: boolean(d.values_changed),
                nextEventTimeDefined: boolean(d.next_event_time.is_some()),
                nextEventTime: d.next_event_time.unwrap_or(0.0),
            }
        };
        Ok(Status::Ok)
    }

    fn fmi2EnterContinuousTimeMode() in mask::EVENT => |inst| {
        events::enter_continuous_time_mode(inst, FUNCTION)
    }

    /// # Safety
    /// `enter_event_mode` and `terminate` point to fmi2Booleans.
    unsafe fn fmi2CompletedIntegratorStep(
        _no_set_prior: fmi2Boolean,
        enter_event_mode: *mut fmi2Boolean,
        terminate: *mut fmi2Boolean,
    ) in mask::CONTINUOUS => |inst| unsafe {
        events::completed_integrator_step(inst, FUNCTION, (enter_event_mode, terminate), || fmi2False)
    }

    fn fmi2SetTime(time: fmi2Real) in mask::SET_TIME => |inst| {
        events::set_time(inst, FUNCTION, time)
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi2SetContinuousStates(x: *const fmi2Real, nx: usize) in mask::CONTINUOUS => |inst| unsafe {
        events::set_continuous_states(inst, FUNCTION, (x, nx), ("nx", "x"))
    }

    /// # Safety
    /// `dx` points to `nx` reals.
    unsafe fn fmi2GetDerivatives(dx: *mut fmi2Real, nx: usize) in mask::GET_DERIVATIVES => |inst| unsafe {
        events::get_derivatives(inst, FUNCTION, (dx, nx), ("nx", "derivatives"))
    }

    /// # Safety
    /// `ev` points to `ni` reals.
    unsafe fn fmi2GetEventIndicators(ev: *mut fmi2Real, ni: usize) in mask::GET_STATES => |inst| unsafe {
        events::get_event_indicators(inst, FUNCTION, (ev, ni), ("ni", "eventIndicators"))
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi2GetContinuousStates(x: *mut fmi2Real, nx: usize) in mask::GET_STATES => |inst| unsafe {
        events::get_continuous_states(inst, FUNCTION, (x, nx), ("nx", "x"))
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi2GetNominalsOfContinuousStates(x: *mut fmi2Real, nx: usize)
    in mask::NOMINALS => |inst| unsafe {
        events::get_nominals(inst, FUNCTION, (x, nx), ("nx", "x_nominal"))
    }
}
