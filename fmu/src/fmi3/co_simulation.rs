//! The FMI 3.0 co-simulation and scheduled-execution functions.

use super::types::*;
use crate::instance::events::only_for;
use crate::instance::exports::export;
use crate::instance::host::non_null;
use crate::instance::{Interface, Status, mask, step, unsupported};

export! {
    [fmi3Instance, fmi3Status]

    fn fmi3EnterStepMode() in mask::EVENT => |inst| { step::enter_step_mode(inst, FUNCTION) }

    fn fmi3GetOutputDerivatives(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _orders: *const fmi3Int32,
        _values: *mut fmi3Float64,
        _n_values: usize,
    ) in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "maxOutputDerivativeOrder = 0")
    }

    /// # Safety
    /// The four out-pointers point to their types.
    unsafe fn fmi3DoStep(
        t: fmi3Float64,
        h: fmi3Float64,
        _no_set_prior: fmi3BooleanByte,
        event_handling_needed: *mut fmi3Boolean,
        terminate: *mut fmi3Boolean,
        early_return: *mut fmi3Boolean,
        last_successful_time: *mut fmi3Float64,
    ) in mask::DO_STEP => |inst| {
        only_for(inst, Interface::CoSimulation, FUNCTION)?;
        for (p, what) in [
            (event_handling_needed, "eventHandlingNeeded"),
            (terminate, "terminateSimulation"),
            (early_return, "earlyReturn"),
        ] {
            non_null(p, what)?;
        }
        non_null(last_successful_time, "lastSuccessfulTime")?;
        step::check_step(inst, FUNCTION, t, h)?;
        // Steps are synchronous and end at their communication point: no event, no stop.
        unsafe {
            *event_handling_needed = false;
            *terminate = false;
            *early_return = false;
            *last_successful_time = inst.time;
        }
        step::advance(inst, FUNCTION, t, h)?;
        unsafe { *last_successful_time = inst.time };
        Ok(Status::Ok)
    }

    fn fmi3ActivateModelPartition(_clock: fmi3ValueReference, _time: fmi3Float64)
    in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "scheduled execution is not offered")
    }
}
