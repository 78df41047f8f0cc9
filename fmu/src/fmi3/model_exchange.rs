//! The FMI 3.0 model-exchange functions.

use super::types::*;
use crate::instance::events::{self, number_of};
use crate::instance::exports::export;
use crate::instance::mask;

export! {
    [fmi3Instance, fmi3Status]

    fn fmi3EnterContinuousTimeMode() in mask::EVENT => |inst| {
        events::enter_continuous_time_mode(inst, FUNCTION)
    }

    /// # Safety
    /// `enter_event_mode` and `terminate` point to fmi3Booleans.
    unsafe fn fmi3CompletedIntegratorStep(
        _no_set_prior: fmi3BooleanByte,
        enter_event_mode: *mut fmi3Boolean,
        terminate: *mut fmi3Boolean,
    ) in mask::CONTINUOUS => |inst| unsafe {
        events::completed_integrator_step(inst, FUNCTION, (enter_event_mode, terminate), || false)
    }

    fn fmi3SetTime(time: fmi3Float64) in mask::SET_TIME => |inst| {
        events::set_time(inst, FUNCTION, time)
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi3SetContinuousStates(x: *const fmi3Float64, nx: usize)
    in mask::CONTINUOUS => |inst| unsafe {
        events::set_continuous_states(inst, FUNCTION, (x, nx), ("nContinuousStates", "continuousStates"))
    }

    /// # Safety
    /// `dx` points to `nx` reals.
    unsafe fn fmi3GetContinuousStateDerivatives(dx: *mut fmi3Float64, nx: usize)
    in mask::GET_DERIVATIVES => |inst| unsafe {
        events::get_derivatives(inst, FUNCTION, (dx, nx), ("nContinuousStates", "derivatives"))
    }

    /// # Safety
    /// `ev` points to `ni` reals.
    unsafe fn fmi3GetEventIndicators(ev: *mut fmi3Float64, ni: usize)
    in mask::GET_STATES => |inst| unsafe {
        events::get_event_indicators(inst, FUNCTION, (ev, ni), ("nEventIndicators", "eventIndicators"))
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi3GetContinuousStates(x: *mut fmi3Float64, nx: usize)
    in mask::GET_STATES => |inst| unsafe {
        events::get_continuous_states(inst, FUNCTION, (x, nx), ("nContinuousStates", "continuousStates"))
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi3GetNominalsOfContinuousStates(x: *mut fmi3Float64, nx: usize)
    in mask::NOMINALS => |inst| unsafe {
        events::get_nominals(inst, FUNCTION, (x, nx), ("nContinuousStates", "nominals"))
    }

    /// # Safety
    /// `n` points to a size_t.
    unsafe fn fmi3GetNumberOfEventIndicators(n: *mut usize) in mask::ANY => |inst| unsafe {
        number_of(n, "nEventIndicators", inst.model.info().event_indicators)
    }

    /// # Safety
    /// `n` points to a size_t.
    unsafe fn fmi3GetNumberOfContinuousStates(n: *mut usize) in mask::ANY => |inst| unsafe {
        number_of(n, "nContinuousStates", inst.model.info().states.len())
    }
}
