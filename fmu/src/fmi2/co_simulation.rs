//! The 9 FMI 2.0 co-simulation functions.

use std::ffi::c_int;

use super::types::fmi2StatusKind::{fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2Terminated};
use super::types::*;
use crate::instance::exports::export;
use crate::instance::host::non_null;
use crate::instance::{Checked, Status, mask, step, unsupported};

/// The body of fmi2GetStatus, fmi2GetRealStatus and fmi2GetBooleanStatus: `answer` for the one
/// `kind` each knows, Discard for the others.
///
/// # Safety
/// A non-null `value` points to a `T`.
unsafe fn status<T>(
    kind: c_int,
    known: fmi2StatusKind,
    value: *mut T,
    answer: T,
) -> Checked<Status> {
    non_null(value, "value")?;
    if kind != known as c_int {
        return Ok(Status::Discard);
    }
    unsafe { *value = answer };
    Ok(Status::Ok)
}

export! {
    [fmi2Component, fmi2Status]

    fn fmi2SetRealInputDerivatives(
        _vr: *const fmi2ValueReference,
        _n: usize,
        _order: *const fmi2Integer,
        _value: *const fmi2Real,
    ) in mask::INPUT_DERIVATIVES => |inst| {
        unsupported(inst, FUNCTION, "canInterpolateInputs = false")
    }

    fn fmi2GetRealOutputDerivatives(
        _vr: *const fmi2ValueReference,
        _n: usize,
        _order: *const fmi2Integer,
        _value: *mut fmi2Real,
    ) in mask::OUTPUT_DERIVATIVES => |inst| {
        unsupported(inst, FUNCTION, "maxOutputDerivativeOrder = 0")
    }

    fn fmi2DoStep(t: fmi2Real, h: fmi2Real, _no_set_prior: fmi2Boolean) in mask::DO_STEP => |inst| {
        step::do_step(inst, FUNCTION, t, h)
    }

    fn fmi2CancelStep() in mask::NONE => |_| { Ok(Status::Ok) }

    /// # Safety
    /// `value` points to an fmi2Status.
    unsafe fn fmi2GetStatus(kind: c_int, value: *mut fmi2Status) in mask::STATUS => |_| unsafe {
        // Steps are synchronous: a finished step is always OK here.
        status(kind, fmi2DoStepStatus, value, fmi2Status::fmi2OK)
    }

    /// # Safety
    /// `value` points to an fmi2Real.
    unsafe fn fmi2GetRealStatus(kind: c_int, value: *mut fmi2Real)
    in mask::STATUS => |inst| unsafe {
        status(kind, fmi2LastSuccessfulTime, value, inst.time)
    }

    /// # Safety
    /// `value` points to an fmi2Integer.
    unsafe fn fmi2GetIntegerStatus(_kind: c_int, _value: *mut fmi2Integer) in mask::STATUS => |_| {
        Ok(Status::Discard)
    }

    /// # Safety
    /// `value` points to an fmi2Boolean.
    unsafe fn fmi2GetBooleanStatus(kind: c_int, value: *mut fmi2Boolean)
    in mask::STATUS => |_| unsafe {
        status(kind, fmi2Terminated, value, fmi2False)
    }

    /// # Safety
    /// `value` points to an fmi2String.
    unsafe fn fmi2GetStringStatus(_kind: c_int, _value: *mut fmi2String) in mask::STATUS => |_| {
        Ok(Status::Discard)
    }
}
