//! Getting and setting variables, the same in both versions: Reals (FMI 3.0's Float64, with
//! the time and the event indicators it adds), Booleans, the types the models have none of,
//! and FMI 3.0's variable dependencies.

use super::handles::{Checked, Fail, fail};
use super::host::{slice, slice_mut};
use super::instance::Instance;
use super::status::Status;
use crate::model::extra::{Extra, extra};
use crate::model::variables::Kind;

/// fmiGetReal, fmiGetBoolean: the values of `vr` (of type `kind`) into the host's `out`,
/// converted by `conv`.
///
/// # Safety
/// `vr` and `out` point to `n` elements.
pub unsafe fn get_values<T>(
    inst: &mut Instance,
    function: &str,
    kind: Kind,
    (vr, out): (*const u32, *mut T),
    n: usize,
    conv: impl Fn(f64) -> T,
) -> Checked<Status> {
    let (vr, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(out, n, "value")?) };
    inst.refresh().map_err(Fail::Why)?;
    for (o, &r) in out.iter_mut().zip(vr) {
        *o = conv(inst.get(r, kind, function)?);
    }
    Ok(Status::Ok)
}

/// fmiSetReal, fmiSetBoolean: the host's values of `vr` (of type `kind`), converted by `conv`.
///
/// # Safety
/// `vr` and `vals` point to `n` elements.
pub unsafe fn set_values<T: Copy>(
    inst: &mut Instance,
    function: &str,
    kind: Kind,
    (vr, vals): (*const u32, *const T),
    n: usize,
    conv: impl Fn(T) -> f64,
) -> Checked<Status> {
    let (vr, vals) = unsafe { (slice(vr, n, "vr")?, slice(vals, n, "value")?) };
    for (&r, &v) in vr.iter().zip(vals) {
        inst.set(r, conv(v), kind, function)?;
    }
    Ok(Status::Ok)
}

/// The models have no Integer, String, Clock (or other typed) variables: any value reference
/// is an error.
///
/// # Safety
/// `vr` points to `n` elements.
pub unsafe fn no_variables(vr: *const u32, n: usize, what: &str) -> Checked<Status> {
    match unsafe { slice(vr, n, "vr")? }.first() {
        None => Ok(Status::Ok),
        Some(r) => fail(format!(
            "value reference {r} is not a {what} variable (this model has none)"
        )),
    }
}

/// fmi3GetFloat64: the values of `vr`, a model's variable, the time or an event indicator.
pub fn get_float64s(
    inst: &mut Instance,
    function: &str,
    vr: &[u32],
    out: &mut [f64],
) -> Checked<Status> {
    inst.refresh().map_err(Fail::Why)?;
    for (o, &r) in out.iter_mut().zip(vr) {
        *o = get_float64(inst, r, function)?;
    }
    Ok(Status::Ok)
}

/// One Float64 for the host: a model variable, the time or an event indicator.
fn get_float64(inst: &mut Instance, vr: u32, function: &str) -> Checked<f64> {
    match extra(inst.model.info(), vr as usize) {
        Some(Extra::Time) => Ok(inst.time),
        Some(Extra::Indicator(k)) => {
            let mut ev = std::mem::take(&mut inst.scratch);
            ev.resize(inst.model.info().event_indicators, 0.0);
            inst.model.event_indicators(&inst.values, &mut ev);
            let v = ev[k];
            inst.scratch = ev;
            Ok(v)
        }
        None => Ok(inst.get(vr, Kind::Real, function)?),
    }
}

/// fmi3SetFloat64: the host's values of `vr`; the time and the event indicators are refused.
pub fn set_float64s(
    inst: &mut Instance,
    function: &str,
    vr: &[u32],
    vals: &[f64],
) -> Checked<Status> {
    for (&r, &v) in vr.iter().zip(vals) {
        match extra(inst.model.info(), r as usize) {
            Some(Extra::Time) => {
                return fail("time is the independent variable: it is set by fmi3SetTime");
            }
            Some(Extra::Indicator(k)) => {
                return fail(format!(
                    "event_indicator[{}] cannot be set: it is calculated by the model",
                    k + 1
                ));
            }
            None => inst.set(r, v, Kind::Real, function)?,
        }
    }
    Ok(Status::Ok)
}

/// The dependencies of `vr` declared in the ModelStructure (fmi3GetVariableDependencies).
pub fn declared_dependencies(inst: &Instance, vr: u32) -> Checked<Vec<usize>> {
    let info = inst.model.info();
    let Some(v) = info.variables.get(vr as usize) else {
        return fail(format!(
            "unknown value reference {vr} (this model's variables are 0..{})",
            info.variables.len()
        ));
    };
    match &v.dependencies {
        Some(d) => Ok(d.clone()),
        None => fail(format!(
            "{} has no declared dependencies (outputs and state derivatives have)",
            v.name
        )),
    }
}
