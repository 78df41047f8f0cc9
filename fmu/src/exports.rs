//! The 44 exported FMI 2.0 functions (25 common, 10 model exchange, 9 co-simulation).
//!
//! Every export checks its pointers, the instance and the state machine, runs inside
//! `catch_unwind` and answers a status: nothing panics across the C boundary.

use std::collections::HashSet;
use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;

use crate::fmi2::fmi2Status::{fmi2Discard, fmi2Error, fmi2OK};
use crate::fmi2::*;
use crate::instance::{Instance, Interface, LOG_CATEGORIES, ModelState, Snapshot, mask};
use crate::variables::Kind;

/// Instances and FMU states handed out and not yet freed: a pointer not in these sets is
/// refused instead of dereferenced.
static INSTANCES: Mutex<Option<HashSet<usize>>> = Mutex::new(None);
static STATES: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

fn registry(
    set: &Mutex<Option<HashSet<usize>>>,
    f: impl FnOnce(&mut HashSet<usize>) -> bool,
) -> bool {
    let mut g = set.lock().unwrap_or_else(|e| e.into_inner());
    f(g.get_or_insert_with(HashSet::new))
}

fn live(c: fmi2Component) -> bool {
    !c.is_null() && registry(&INSTANCES, |s| s.contains(&(c as usize)))
}

/// A snapshot plus its serialization, computed once when the host asks for the size.
struct StateBox {
    snapshot: Snapshot,
    bytes: Option<Vec<u8>>,
}

/// Run `f` on the instance behind `c` if `function` is allowed now.
fn guard(
    c: fmi2Component,
    function: &str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> Result<fmi2Status, fmi2Status>,
) -> fmi2Status {
    if !live(c) {
        return fmi2Error;
    }
    let ptr = c as *mut Instance;
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` is a live instance created by fmi2Instantiate, used by one thread at a time.
        let inst = unsafe { &mut *ptr };
        inst.allowed(function, allowed)?;
        f(inst)
    }));
    match r {
        Ok(Ok(s)) | Ok(Err(s)) => s,
        Err(p) => {
            let why = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            // SAFETY: as above; the panic left the instance in an unknown state, so it goes to Error.
            let inst = unsafe { &mut *ptr };
            inst.state = ModelState::Error;
            inst.error(&format!("{function}: internal error: {why}"))
        }
    }
}

/// The slice behind a host array of `n` elements, refusing a null pointer with `n > 0`.
unsafe fn slice<'a, T>(
    inst: &Instance,
    p: *const T,
    n: usize,
    what: &str,
    function: &str,
) -> Result<&'a [T], fmi2Status> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(inst.error(&format!("{function}: {what} is NULL for {n} elements")));
    }
    // SAFETY: the host promises `n` elements at `p` (FMI 2.0 calling convention).
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

unsafe fn slice_mut<'a, T>(
    inst: &Instance,
    p: *mut T,
    n: usize,
    what: &str,
    function: &str,
) -> Result<&'a mut [T], fmi2Status> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(inst.error(&format!("{function}: {what} is NULL for {n} elements")));
    }
    // SAFETY: as in `slice`.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

fn text(p: fmi2String) -> Option<String> {
    // SAFETY: a non-null fmi2String is a NUL-terminated C string (FMI 2.0).
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

// ---------------------------------------------------------------------------------------------
// Common functions

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// `categories` points to `n` C strings when `n > 0`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetDebugLogging", mask::ANY, |inst| {
        let cats = unsafe { slice(inst, categories, n, "categories", "fmi2SetDebugLogging")? };
        if cats.is_empty() {
            inst.categories = [on != 0; LOG_CATEGORIES.len()];
            return Ok(fmi2OK);
        }
        for &p in cats {
            let Some(name) = text(p) else {
                return Err(inst.error("fmi2SetDebugLogging: a category is NULL"));
            };
            match LOG_CATEGORIES.iter().position(|(c, _)| *c == name) {
                Some(i) => inst.categories[i] = on != 0,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                    return Err(inst.error(&format!(
                        "fmi2SetDebugLogging: unknown category {name:?} (known: {})",
                        known.join(", ")
                    )));
                }
            }
        }
        Ok(fmi2OK)
    })
}

/// # Safety
/// The pointers follow the FMI 2.0 convention (NUL-terminated strings, a callbacks struct).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: std::ffi::c_int,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, points to the host's callbacks.
        let cb = unsafe { *functions };
        if cb.logger.is_none() {
            return std::ptr::null_mut();
        }
        let name = text(instance_name).unwrap_or_default();
        let complain = |msg: &str| {
            let tmp = Instance::new(
                name.clone(),
                Interface::ModelExchange,
                cb.logger,
                cb.componentEnvironment,
                crate::models::water_entry_force(),
                true,
            );
            tmp.error(msg);
            std::ptr::null_mut()
        };
        if instance_name.is_null() || name.is_empty() {
            return complain("fmi2Instantiate: instanceName is NULL or empty");
        }
        let Some(guid) = text(guid) else {
            return complain("fmi2Instantiate: fmuGUID is NULL");
        };
        // An int, not the enum: a host may pass any value, and a bad enum would be undefined behaviour.
        let interface = match fmu_type {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            t => {
                return complain(&format!(
                    "fmi2Instantiate: fmuType {t} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                ));
            }
        };
        let Some(model) = crate::models::from_guid(&guid) else {
            return complain(&format!(
                "fmi2Instantiate: fmuGUID {guid} does not match this binary's models (is modelDescription.xml from another build?)"
            ));
        };
        let inst = Box::new(Instance::new(
            name,
            interface,
            cb.logger,
            cb.componentEnvironment,
            model,
            logging_on != 0,
        ));
        inst.event(&format!(
            "instantiated {} for {:?}",
            inst.model.info().identifier,
            interface
        ));
        let p = Box::into_raw(inst);
        registry(&INSTANCES, |s| s.insert(p as usize));
        p as fmi2Component
    });
    r.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() && registry(&INSTANCES, |s| s.remove(&(c as usize))) {
        // SAFETY: it was live and is now out of the registry: freed exactly once.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance) }));
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    tol_defined: fmi2Boolean,
    tol: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetupExperiment", mask::SETUP, |inst| {
        if !start.is_finite() {
            return Err(inst.error(&format!(
                "fmi2SetupExperiment: startTime = {start} is not finite"
            )));
        }
        if tol_defined != 0 && !(tol.is_finite() && tol > 0.0 && tol < 1.0) {
            return Err(inst.error(&format!(
                "fmi2SetupExperiment: tolerance = {tol} is out of range: allowed (0, 1)"
            )));
        }
        if stop_defined != 0 && !(stop.is_finite() && stop >= start) {
            return Err(inst.error(&format!(
                "fmi2SetupExperiment: stopTime = {stop} is before startTime = {start}"
            )));
        }
        inst.tolerance = (tol_defined != 0).then_some(tol);
        inst.start_time = start;
        inst.time = start;
        inst.stop_time = (stop_defined != 0).then_some(stop);
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterInitializationMode", mask::SETUP, |inst| {
        inst.state = ModelState::InitializationMode;
        inst.dirty = true;
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2ExitInitializationMode", mask::EXIT_INIT, |inst| {
        let (t0, tol) = (inst.start_time, inst.tolerance);
        if let Err(e) = inst.model.initialize(&mut inst.values, t0, tol) {
            return Err(inst.error(&format!("fmi2ExitInitializationMode: {e}")));
        }
        inst.state = match inst.interface {
            Interface::ModelExchange => ModelState::EventMode,
            Interface::CoSimulation => ModelState::StepComplete,
        };
        inst.dirty = true;
        inst.refresh();
        inst.event(&format!("initialized at t = {t0}"));
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Terminate", mask::TERMINATE, |inst| {
        inst.state = ModelState::Terminated;
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Reset", mask::ANY, |inst| {
        inst.reset();
        Ok(fmi2OK)
    })
}

/// Shared body of fmi2GetReal and fmi2GetBoolean.
unsafe fn get_values<T>(
    c: fmi2Component,
    function: &str,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut T,
    conv: impl Fn(f64) -> T,
) -> fmi2Status {
    guard(c, function, mask::GET, |inst| {
        let vr = unsafe { slice(inst, vr, n, "vr", function)? };
        let out = unsafe { slice_mut(inst, out, n, "value", function)? };
        inst.refresh();
        for (o, &r) in out.iter_mut().zip(vr) {
            *o = conv(inst.get(r, kind, function)?);
        }
        Ok(fmi2OK)
    })
}

/// Shared body of fmi2SetReal and fmi2SetBoolean.
unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    function: &str,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    vals: *const T,
    conv: impl Fn(T) -> f64,
) -> fmi2Status {
    // Continuous Reals (inputs) may change in continuous-time mode, Booleans only at events.
    let allowed = if kind == Kind::Real {
        mask::SET_REAL
    } else {
        mask::SET_OTHER
    };
    guard(c, function, allowed, |inst| {
        let vr = unsafe { slice(inst, vr, n, "vr", function)? };
        let vals = unsafe { slice(inst, vals, n, "value", function)? };
        for (&r, &v) in vr.iter().zip(vals) {
            inst.set(r, conv(v), kind, function)?;
        }
        Ok(fmi2OK)
    })
}

/// # Safety
/// `vr` and `value` point to `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { get_values(c, "fmi2GetReal", Kind::Real, vr, n, value, |x| x) }
}

/// # Safety
/// `vr` and `value` point to `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        get_values(c, "fmi2GetBoolean", Kind::Boolean, vr, n, value, |x| {
            (x != 0.0) as fmi2Boolean
        })
    }
}

/// # Safety
/// `vr` and `value` point to `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe { set_values(c, "fmi2SetReal", Kind::Real, vr, n, value, |x| x) }
}

/// # Safety
/// `vr` and `value` point to `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        set_values(c, "fmi2SetBoolean", Kind::Boolean, vr, n, value, |x| {
            if x != 0 { 1.0 } else { 0.0 }
        })
    }
}

/// The models have no Integer and no String variables: any value reference is an error.
fn no_variables(
    c: fmi2Component,
    function: &str,
    allowed: u32,
    vr: *const fmi2ValueReference,
    n: usize,
    what: &str,
) -> fmi2Status {
    guard(c, function, allowed, |inst| {
        let vr = unsafe { slice(inst, vr, n, "vr", function)? };
        match vr.first() {
            None => Ok(fmi2OK),
            Some(r) => Err(inst.error(&format!(
                "{function}: value reference {r} is not a {what} variable (this model has none)"
            ))),
        }
    })
}

/// # Safety
/// `vr` points to `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    no_variables(c, "fmi2GetInteger", mask::GET, vr, n, "Integer")
}

/// # Safety
/// `vr` points to `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *const fmi2Integer,
) -> fmi2Status {
    no_variables(c, "fmi2SetInteger", mask::SET_OTHER, vr, n, "Integer")
}

/// # Safety
/// `vr` points to `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    no_variables(c, "fmi2GetString", mask::GET, vr, n, "String")
}

/// # Safety
/// `vr` points to `n` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    no_variables(c, "fmi2SetString", mask::SET_OTHER, vr, n, "String")
}

fn state_live(s: fmi2FMUstate) -> bool {
    !s.is_null() && registry(&STATES, |set| set.contains(&(s as usize)))
}

/// # Safety
/// `state` points to an fmi2FMUstate (NULL, or one from this FMU).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2GetFMUstate", mask::ANY, |inst| {
        if state.is_null() {
            return Err(inst.error("fmi2GetFMUstate: FMUstate is NULL"));
        }
        let snap = inst.snapshot();
        // SAFETY: non-null pointer to the host's handle.
        let old = unsafe { *state };
        if state_live(old) {
            // SAFETY: a live state of ours: overwrite it in place, as the standard allows.
            let b = unsafe { &mut *(old as *mut StateBox) };
            b.snapshot = snap;
            b.bytes = None;
        } else {
            let p = Box::into_raw(Box::new(StateBox {
                snapshot: snap,
                bytes: None,
            }));
            registry(&STATES, |s| s.insert(p as usize));
            unsafe { *state = p as fmi2FMUstate };
        }
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2SetFMUstate", mask::ANY, |inst| {
        if !state_live(state) {
            return Err(inst.error("fmi2SetFMUstate: not an FMU state of this FMU (NULL or freed)"));
        }
        // SAFETY: live state of ours.
        let b = unsafe { &*(state as *const StateBox) };
        if b.snapshot.values.len() != inst.values.len() {
            return Err(inst.error("fmi2SetFMUstate: the state belongs to another model"));
        }
        inst.restore(&b.snapshot);
        Ok(fmi2OK)
    })
}

/// # Safety
/// `state` points to an fmi2FMUstate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2FreeFMUstate", mask::ANY, |inst| {
        if state.is_null() {
            return Err(inst.error("fmi2FreeFMUstate: FMUstate is NULL"));
        }
        let s = unsafe { *state };
        if s.is_null() {
            return Ok(fmi2OK);
        }
        if !registry(&STATES, |set| set.remove(&(s as usize))) {
            return Err(
                inst.error("fmi2FreeFMUstate: not an FMU state of this FMU (already freed?)")
            );
        }
        drop(unsafe { Box::from_raw(s as *mut StateBox) });
        unsafe { *state = std::ptr::null_mut() };
        Ok(fmi2OK)
    })
}

fn serialized(
    inst: &Instance,
    state: fmi2FMUstate,
    function: &str,
) -> Result<&'static mut StateBox, fmi2Status> {
    if !state_live(state) {
        return Err(inst.error(&format!(
            "{function}: not an FMU state of this FMU (NULL or freed)"
        )));
    }
    // SAFETY: live state of ours.
    let b = unsafe { &mut *(state as *mut StateBox) };
    if b.bytes.is_none() {
        b.bytes = Some(Instance::serialize(
            &b.snapshot,
            inst.model.info().identifier,
        ));
    }
    Ok(b)
}

/// # Safety
/// `size` points to a size_t.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard(c, "fmi2SerializedFMUstateSize", mask::ANY, |inst| {
        if size.is_null() {
            return Err(inst.error("fmi2SerializedFMUstateSize: size is NULL"));
        }
        let b = serialized(inst, state, "fmi2SerializedFMUstateSize")?;
        unsafe { *size = b.bytes.as_ref().map_or(0, |v| v.len()) };
        Ok(fmi2OK)
    })
}

/// # Safety
/// `bytes` points to `size` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard(c, "fmi2SerializeFMUstate", mask::ANY, |inst| {
        let b = serialized(inst, state, "fmi2SerializeFMUstate")?;
        let data = b.bytes.as_deref().unwrap_or_default();
        if size < data.len() {
            return Err(inst.error(&format!(
                "fmi2SerializeFMUstate: size {size} is smaller than the state's {} bytes",
                data.len()
            )));
        }
        let out = unsafe {
            slice_mut(
                inst,
                bytes as *mut u8,
                data.len(),
                "serializedState",
                "fmi2SerializeFMUstate",
            )?
        };
        out.copy_from_slice(data);
        Ok(fmi2OK)
    })
}

/// # Safety
/// `bytes` points to `size` bytes, `state` to an fmi2FMUstate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2DeSerializeFMUstate", mask::ANY, |inst| {
        if state.is_null() {
            return Err(inst.error("fmi2DeSerializeFMUstate: FMUstate is NULL"));
        }
        let data = unsafe {
            slice(
                inst,
                bytes as *const u8,
                size,
                "serializedState",
                "fmi2DeSerializeFMUstate",
            )?
        };
        let snapshot = inst
            .deserialize(data)
            .map_err(|e| inst.error(&format!("fmi2DeSerializeFMUstate: {e}")))?;
        let old = unsafe { *state };
        if state_live(old) {
            let b = unsafe { &mut *(old as *mut StateBox) };
            b.snapshot = snapshot;
            b.bytes = None;
        } else {
            let p = Box::into_raw(Box::new(StateBox {
                snapshot,
                bytes: None,
            }));
            registry(&STATES, |s| s.insert(p as usize));
            unsafe { *state = p as fmi2FMUstate };
        }
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetDirectionalDerivative", mask::ANY, |inst| {
        Err(inst.error(
            "fmi2GetDirectionalDerivative is not supported (providesDirectionalDerivative = false)",
        ))
    })
}

// ---------------------------------------------------------------------------------------------
// Model exchange

fn me_only(inst: &Instance, function: &str) -> Result<(), fmi2Status> {
    if inst.interface != Interface::ModelExchange {
        return Err(inst.error(&format!(
            "{function} is a model-exchange function; this instance is co-simulation"
        )));
    }
    Ok(())
}

fn cs_only(inst: &Instance, function: &str) -> Result<(), fmi2Status> {
    if inst.interface != Interface::CoSimulation {
        return Err(inst.error(&format!(
            "{function} is a co-simulation function; this instance is model exchange"
        )));
    }
    Ok(())
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterEventMode", mask::ENTER_EVENT, |inst| {
        me_only(inst, "fmi2EnterEventMode")?;
        inst.state = ModelState::EventMode;
        inst.event(&format!("event at t = {}", inst.time));
        Ok(fmi2OK)
    })
}

/// # Safety
/// `info` points to an fmi2EventInfo.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    guard(c, "fmi2NewDiscreteStates", mask::EVENT, |inst| {
        me_only(inst, "fmi2NewDiscreteStates")?;
        if info.is_null() {
            return Err(inst.error("fmi2NewDiscreteStates: fmi2eventInfo is NULL"));
        }
        // The models have no discrete states: the law's changes of form are continuous.
        unsafe {
            *info = fmi2EventInfo {
                newDiscreteStatesNeeded: fmi2False,
                terminateSimulation: fmi2False,
                nominalsOfContinuousStatesChanged: fmi2False,
                valuesOfContinuousStatesChanged: fmi2False,
                nextEventTimeDefined: fmi2False,
                nextEventTime: 0.0,
            }
        };
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterContinuousTimeMode", mask::EVENT, |inst| {
        me_only(inst, "fmi2EnterContinuousTimeMode")?;
        inst.state = ModelState::ContinuousTimeMode;
        Ok(fmi2OK)
    })
}

/// # Safety
/// `enter_event_mode` and `terminate` point to fmi2Booleans.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2CompletedIntegratorStep", mask::CONTINUOUS, |inst| {
        me_only(inst, "fmi2CompletedIntegratorStep")?;
        if enter_event_mode.is_null() || terminate.is_null() {
            return Err(inst.error(
                "fmi2CompletedIntegratorStep: enterEventMode or terminateSimulation is NULL",
            ));
        }
        unsafe {
            *enter_event_mode = fmi2False;
            *terminate = fmi2False;
        }
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    guard(c, "fmi2SetTime", mask::SET_TIME, |inst| {
        me_only(inst, "fmi2SetTime")?;
        if !time.is_finite() {
            return Err(inst.error(&format!("fmi2SetTime: time = {time} is not finite")));
        }
        inst.time = time;
        inst.dirty = true;
        Ok(fmi2OK)
    })
}

fn check_len(
    inst: &Instance,
    function: &str,
    what: &str,
    got: usize,
    want: usize,
) -> Result<(), fmi2Status> {
    if got != want {
        return Err(inst.error(&format!(
            "{function}: {what} = {got}, this model has {want}"
        )));
    }
    Ok(())
}

/// # Safety
/// `x` points to `nx` reals.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(c, "fmi2SetContinuousStates", mask::CONTINUOUS, |inst| {
        me_only(inst, "fmi2SetContinuousStates")?;
        let n = inst.model.info().states.len();
        check_len(inst, "fmi2SetContinuousStates", "nx", nx, n)?;
        let x = unsafe { slice(inst, x, nx, "x", "fmi2SetContinuousStates")? };
        if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
            let name = &inst.model.info().variables[inst.model.info().states[bad]].name;
            return Err(inst.error(&format!(
                "fmi2SetContinuousStates: {name} = {} is not finite",
                x[bad]
            )));
        }
        let Instance { model, values, .. } = inst;
        for (&vr, &v) in model.info().states.iter().zip(x) {
            values[vr] = v;
        }
        inst.dirty = true;
        Ok(fmi2OK)
    })
}

/// # Safety
/// `dx` points to `nx` reals.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    dx: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(c, "fmi2GetDerivatives", mask::GET_DERIVATIVES, |inst| {
        me_only(inst, "fmi2GetDerivatives")?;
        check_len(
            inst,
            "fmi2GetDerivatives",
            "nx",
            nx,
            inst.model.info().derivatives.len(),
        )?;
        let dx = unsafe { slice_mut(inst, dx, nx, "derivatives", "fmi2GetDerivatives")? };
        inst.refresh_derivatives();
        for (o, &vr) in dx.iter_mut().zip(&inst.model.info().derivatives) {
            *o = inst.values[vr];
        }
        Ok(fmi2OK)
    })
}

/// # Safety
/// `ev` points to `ni` reals.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    ev: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    guard(c, "fmi2GetEventIndicators", mask::GET_STATES, |inst| {
        me_only(inst, "fmi2GetEventIndicators")?;
        check_len(
            inst,
            "fmi2GetEventIndicators",
            "ni",
            ni,
            inst.model.info().event_indicators,
        )?;
        let ev = unsafe { slice_mut(inst, ev, ni, "eventIndicators", "fmi2GetEventIndicators")? };
        inst.model.event_indicators(&inst.values, ev);
        Ok(fmi2OK)
    })
}

/// # Safety
/// `x` points to `nx` reals.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(c, "fmi2GetContinuousStates", mask::GET_STATES, |inst| {
        me_only(inst, "fmi2GetContinuousStates")?;
        check_len(
            inst,
            "fmi2GetContinuousStates",
            "nx",
            nx,
            inst.model.info().states.len(),
        )?;
        let x = unsafe { slice_mut(inst, x, nx, "x", "fmi2GetContinuousStates")? };
        for (o, &vr) in x.iter_mut().zip(&inst.model.info().states) {
            *o = inst.values[vr];
        }
        Ok(fmi2OK)
    })
}

/// # Safety
/// `x` points to `nx` reals.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(
        c,
        "fmi2GetNominalsOfContinuousStates",
        mask::NOMINALS,
        |inst| {
            me_only(inst, "fmi2GetNominalsOfContinuousStates")?;
            check_len(
                inst,
                "fmi2GetNominalsOfContinuousStates",
                "nx",
                nx,
                inst.model.info().states.len(),
            )?;
            let x = unsafe {
                slice_mut(
                    inst,
                    x,
                    nx,
                    "x_nominal",
                    "fmi2GetNominalsOfContinuousStates",
                )?
            };
            x.fill(1.0);
            Ok(fmi2OK)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guard(
        c,
        "fmi2SetRealInputDerivatives",
        mask::INPUT_DERIVATIVES,
        |inst| {
            Err(inst.error(
                "fmi2SetRealInputDerivatives is not supported (canInterpolateInputs = false)",
            ))
        },
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guard(
        c,
        "fmi2GetRealOutputDerivatives",
        mask::OUTPUT_DERIVATIVES,
        |inst| {
            Err(inst.error(
                "fmi2GetRealOutputDerivatives is not supported (maxOutputDerivativeOrder = 0)",
            ))
        },
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2DoStep(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2DoStep", mask::DO_STEP, |inst| {
        cs_only(inst, "fmi2DoStep")?;
        if !(h.is_finite() && h > 0.0) {
            return Err(inst.error(&format!(
                "fmi2DoStep: communicationStepSize = {h} is out of range: allowed > 0"
            )));
        }
        if !t.is_finite() || (t - inst.time).abs() > 1e-9 * inst.time.abs().max(1.0) {
            return Err(inst.error(&format!(
                "fmi2DoStep: currentCommunicationPoint = {t} but the FMU is at t = {}",
                inst.time
            )));
        }
        inst.refresh();
        let Instance { model, values, .. } = inst;
        if let Err(e) = model.do_step(values, t, h) {
            inst.state = ModelState::StepFailed;
            return Err(inst.error(&format!("fmi2DoStep from t = {t} by {h}: {e}")));
        }
        inst.time = t + h;
        inst.dirty = true;
        inst.refresh();
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2CancelStep", mask::NONE, |_| Ok(fmi2OK))
}

/// # Safety
/// `value` points to an fmi2Status.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: std::ffi::c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    guard(c, "fmi2GetStatus", mask::STATUS, |inst| {
        if value.is_null() {
            return Err(inst.error("fmi2GetStatus: value is NULL"));
        }
        if kind != fmi2StatusKind::fmi2DoStepStatus as i32 {
            return Ok(fmi2Discard);
        }
        // Steps are synchronous: a finished step is always OK here.
        unsafe { *value = fmi2OK };
        Ok(fmi2OK)
    })
}

/// # Safety
/// `value` points to an fmi2Real.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: std::ffi::c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetRealStatus", mask::STATUS, |inst| {
        if value.is_null() {
            return Err(inst.error("fmi2GetRealStatus: value is NULL"));
        }
        if kind != fmi2StatusKind::fmi2LastSuccessfulTime as i32 {
            return Ok(fmi2Discard);
        }
        unsafe { *value = inst.time };
        Ok(fmi2OK)
    })
}

/// # Safety
/// `value` points to an fmi2Integer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _kind: std::ffi::c_int,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guard(c, "fmi2GetIntegerStatus", mask::STATUS, |_| Ok(fmi2Discard))
}

/// # Safety
/// `value` points to an fmi2Boolean.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: std::ffi::c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2GetBooleanStatus", mask::STATUS, |inst| {
        if value.is_null() {
            return Err(inst.error("fmi2GetBooleanStatus: value is NULL"));
        }
        if kind != fmi2StatusKind::fmi2Terminated as i32 {
            return Ok(fmi2Discard);
        }
        unsafe { *value = fmi2False };
        Ok(fmi2OK)
    })
}

/// # Safety
/// `value` points to an fmi2String.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _kind: std::ffi::c_int,
    _value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetStringStatus", mask::STATUS, |_| Ok(fmi2Discard))
}
