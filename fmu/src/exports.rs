//! The 44 exported FMI 2.0 functions (25 common, 10 model exchange, 9 co-simulation).
//!
//! Every export checks its pointers, the instance and the state machine, runs inside
//! `catch_unwind` and answers a status: nothing panics across the C boundary.

pub mod fmi3;
mod shared;

use std::ffi::{c_char, c_int};
use std::panic::catch_unwind;

use crate::fmi2::fmi2Status::{fmi2Discard, fmi2OK, fmi2Warning};
use crate::fmi2::fmi2StatusKind::{fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2Terminated};
use crate::fmi2::*;
use crate::instance::{Instance, Interface, LOG_CATEGORIES, ModelState, mask};
use crate::variables::Kind;
use shared::*;

/// Declares exported FMI functions. It exists so that each function's name is written once, as
/// in the Reference FMUs' glue: the name is the C symbol and, as the constant `FUNCTION` in the
/// body, the name that the state-machine check and the error messages log.
///
/// `fn name(args) in MASK => |inst| { body }` takes the instance `c: fmi2Component` as its first
/// C argument and runs the body on it under `guard`, in the states of `MASK` (the body may also
/// be `unsafe { .. }`); `fn name(args) -> T { body }` is declared as written. Either may be an
/// `unsafe fn`.
macro_rules! export {
    // A body in `unsafe { .. }`: as a block.
    (@ $attrs:tt $unsafe:tt $name:ident($($arg:ident: $ty:ty),* $(,)?)
        in $mask:expr => |$inst:tt| unsafe { $($body:tt)* } $($rest:tt)*) => {
        export!(@ $attrs $unsafe $name($($arg: $ty),*) in $mask => |$inst| { unsafe { $($body)* } }
            $($rest)*);
    };
    // A body under `guard`: the instance first, then the function's own arguments.
    (@ $attrs:tt $unsafe:tt $name:ident($($arg:ident: $ty:ty),* $(,)?)
        in $mask:expr => |$inst:tt| $body:block $($rest:tt)*) => {
        export!(@ $attrs $unsafe $name(c: fmi2Component, $($arg: $ty),*) -> fmi2Status {
            guard(c, FUNCTION, $mask, |$inst| $body)
        } $($rest)*);
    };
    // The export itself, then the next function.
    (@ [$($attr:tt)*] [$($unsafe:tt)?] $name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty
        $body:block $($rest:tt)*) => {
        $($attr)*
        #[unsafe(no_mangle)]
        pub $($unsafe)? extern "C" fn $name($($arg: $ty),*) -> $ret {
            const FUNCTION: &str = stringify!($name);
            $body
        }
        export!($($rest)*);
    };
    // The next function: its doc comment, and whether it is `unsafe`.
    ($(#[$attr:meta])* unsafe fn $($rest:tt)*) => { export!(@ [$(#[$attr])*] [unsafe] $($rest)*); };
    ($(#[$attr:meta])* fn $($rest:tt)*) => { export!(@ [$(#[$attr])*] [] $($rest)*); };
    () => {};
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

#[unsafe(no_mangle)]
pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() && registry(&INSTANCES, |s| s.remove(&(c as usize))) {
        // SAFETY: it was live and is now out of the registry: freed exactly once.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance) }));
    }
}

export! {
    /// # Safety
    /// The pointers follow the FMI 2.0 convention (NUL-terminated strings, a callbacks struct).
    unsafe fn fmi2Instantiate(
        instance_name: fmi2String,
        fmu_type: c_int,
        guid: fmi2String,
        resource_location: fmi2String,
        functions: *const fmi2CallbackFunctions,
        _visible: fmi2Boolean,
        logging_on: fmi2Boolean,
    ) -> fmi2Component {
        let r = catch_unwind(|| {
            // SAFETY: a non-null `functions` points to the host's callbacks.
            let cb = unsafe { functions.as_ref() }.filter(|cb| cb.logger.is_some())?;
            let name = text(instance_name).unwrap_or_default();
            let (logger, env) = (cb.logger, cb.componentEnvironment);
            let new = |model, interface, on| {
                Instance::new(name.clone(), interface, logger, env, model, on)
            };
            let complain = |why: String| {
                let tmp = new(crate::models::water_entry_force(), Interface::ModelExchange, true);
                tmp.error(&format!("{FUNCTION}: {why}"));
                None
            };
            if name.is_empty() {
                return complain("instanceName is NULL or empty".into());
            }
            let Some(guid) = text(guid) else { return complain("fmuGUID is NULL".into()) };
            // An int, not the enum: a host may pass any value, and a bad enum would be undefined
            // behaviour.
            let interface = match fmu_type {
                0 => Interface::ModelExchange,
                1 => Interface::CoSimulation,
                t => return complain(format!(
                    "fmuType {t} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                )),
            };
            let resources = text(resource_location)
                .and_then(|l| crate::models::resource_folder(&l));
            let model = match crate::models::from_token(&guid, resources.as_deref()) {
                Ok(m) => m,
                Err(why) => return complain(format!("fmuGUID {why}")),
            };
            let inst = Box::new(new(model, interface, logging_on != 0));
            inst.event(&format!("instantiated {} for {interface:?}", inst.model.info().identifier));
            let p = Box::into_raw(inst);
            registry(&INSTANCES, |s| s.insert(p as usize));
            Some(p as fmi2Component)
        });
        r.ok().flatten().unwrap_or(std::ptr::null_mut())
    }

    /// # Safety
    /// `categories` points to `n` C strings when `n > 0`.
    unsafe fn fmi2SetDebugLogging(on: fmi2Boolean, n: usize, categories: *const fmi2String)
    in mask::ANY => |inst| {
        let cats = unsafe { slice(categories, n, "categories")? };
        if cats.is_empty() {
            inst.categories = [on != 0; LOG_CATEGORIES.len()];
        }
        for &p in cats {
            let Some(name) = text(p) else { return fail("a category is NULL") };
            let Some(i) = LOG_CATEGORIES.iter().position(|(c, _)| *c == name) else {
                let known = LOG_CATEGORIES.map(|c| c.0).join(", ");
                return fail(format!("unknown category {name:?} (known: {known})"));
            };
            inst.categories[i] = on != 0;
        }
        Ok(fmi2OK)
    }

    fn fmi2SetupExperiment(
        tol_defined: fmi2Boolean,
        tol: fmi2Real,
        start: fmi2Real,
        stop_defined: fmi2Boolean,
        stop: fmi2Real,
    ) in mask::SETUP => |inst| {
        if !start.is_finite() {
            return fail(format!("startTime = {start} is not finite"));
        }
        if tol_defined != 0 && !(tol.is_finite() && tol > 0.0 && tol < 1.0) {
            return fail(format!("tolerance = {tol} is out of range: allowed (0, 1)"));
        }
        if stop_defined != 0 && !(stop.is_finite() && stop >= start) {
            return fail(format!("stopTime = {stop} is before startTime = {start}"));
        }
        inst.tolerance = (tol_defined != 0).then_some(tol);
        inst.start_time = start;
        inst.time = start;
        inst.stop_time = (stop_defined != 0).then_some(stop);
        Ok(fmi2OK)
    }

    fn fmi2EnterInitializationMode() in mask::SETUP => |inst| {
        inst.state = ModelState::InitializationMode;
        inst.dirty = true;
        Ok(fmi2OK)
    }

    fn fmi2ExitInitializationMode() in mask::EXIT_INIT => |inst| {
        let (t0, tol) = (inst.start_time, inst.tolerance);
        let warnings = match inst.model.initialize(&mut inst.values, t0, tol) {
            Ok(w) => w,
            Err(e) => return fail(e),
        };
        inst.state = match inst.interface {
            Interface::ModelExchange => ModelState::EventMode,
            Interface::CoSimulation => ModelState::StepComplete,
        };
        inst.dirty = true;
        inst.refresh().map_err(Fail::Why)?;
        inst.event(&format!("initialized at t = {t0}"));
        for w in &warnings {
            inst.log(fmi2Warning, "logStatusWarning", &format!("{FUNCTION}: {w}"));
        }
        Ok(if warnings.is_empty() { fmi2OK } else { fmi2Warning })
    }

    fn fmi2Terminate() in mask::TERMINATE => |inst| {
        inst.state = ModelState::Terminated;
        Ok(fmi2OK)
    }

    fn fmi2Reset() in mask::ANY => |inst| {
        inst.reset();
        Ok(fmi2OK)
    }

    /// # Safety
    /// `vr` and `value` point to `n` elements.
    unsafe fn fmi2GetReal(vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Real)
    in mask::GET => |inst| unsafe { get_values(inst, FUNCTION, Kind::Real, vr, n, value, |x| x) }

    /// # Safety
    /// `vr` and `value` point to `n` elements.
    unsafe fn fmi2GetBoolean(vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Boolean)
    in mask::GET => |inst| unsafe {
        get_values(inst, FUNCTION, Kind::Boolean, vr, n, value, |x| (x != 0.0) as fmi2Boolean)
    }

    // Continuous Reals (inputs) may change in continuous-time mode, the other types only at events.

    /// # Safety
    /// `vr` and `value` point to `n` elements.
    unsafe fn fmi2SetReal(vr: *const fmi2ValueReference, n: usize, value: *const fmi2Real)
    in mask::SET_REAL => |inst| unsafe {
        set_values(inst, FUNCTION, Kind::Real, vr, n, value, |x| x)
    }

    /// # Safety
    /// `vr` and `value` point to `n` elements.
    unsafe fn fmi2SetBoolean(vr: *const fmi2ValueReference, n: usize, value: *const fmi2Boolean)
    in mask::SET_DISCRETE => |inst| unsafe {
        set_values(inst, FUNCTION, Kind::Boolean, vr, n, value, |x| if x != 0 { 1.0 } else { 0.0 })
    }

    /// # Safety
    /// `vr` points to `n` elements.
    unsafe fn fmi2GetInteger(vr: *const fmi2ValueReference, n: usize, _value: *mut fmi2Integer)
    in mask::GET => |_| unsafe { no_variables(vr, n, "Integer") }

    /// # Safety
    /// `vr` points to `n` elements.
    unsafe fn fmi2SetInteger(vr: *const fmi2ValueReference, n: usize, _value: *const fmi2Integer)
    in mask::SET_DISCRETE => |_| unsafe { no_variables(vr, n, "Integer") }

    /// # Safety
    /// `vr` points to `n` elements.
    unsafe fn fmi2GetString(vr: *const fmi2ValueReference, n: usize, _value: *mut fmi2String)
    in mask::GET => |_| unsafe { no_variables(vr, n, "String") }

    /// # Safety
    /// `vr` points to `n` elements.
    unsafe fn fmi2SetString(vr: *const fmi2ValueReference, n: usize, _value: *const fmi2String)
    in mask::SET_DISCRETE => |_| unsafe { no_variables(vr, n, "String") }

    /// # Safety
    /// `state` points to an fmi2FMUstate (NULL, or one from this FMU).
    unsafe fn fmi2GetFMUstate(state: *mut fmi2FMUstate) in mask::ANY => |inst| {
        unsafe { get_state(inst, state, "FMUstate") }
    }

    fn fmi2SetFMUstate(state: fmi2FMUstate) in mask::ANY => |inst| {
        set_state(inst, state)
    }

    /// # Safety
    /// `state` points to an fmi2FMUstate.
    unsafe fn fmi2FreeFMUstate(state: *mut fmi2FMUstate) in mask::ANY => |_| {
        unsafe { free_state(state, "FMUstate") }
    }

    /// # Safety
    /// `size` points to a size_t.
    unsafe fn fmi2SerializedFMUstateSize(state: fmi2FMUstate, size: *mut usize)
    in mask::ANY => |inst| {
        unsafe { serialized_size(inst, state, size) }
    }

    /// # Safety
    /// `bytes` points to `size` bytes.
    unsafe fn fmi2SerializeFMUstate(state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize)
    in mask::ANY => |inst| {
        unsafe { serialize_state(inst, state, bytes as *mut u8, size) }
    }

    /// # Safety
    /// `bytes` points to `size` bytes, `state` to an fmi2FMUstate.
    unsafe fn fmi2DeSerializeFMUstate(bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate)
    in mask::ANY => |inst| {
        unsafe { deserialize_state(inst, bytes as *const u8, size, state, "FMUstate") }
    }

    /// # Safety
    /// `unknown` and `dv_unknown` point to `n_unknown` elements, `known` and `dv_known` to
    /// `n_known`.
    unsafe fn fmi2GetDirectionalDerivative(
        unknown: *const fmi2ValueReference,
        n_unknown: usize,
        known: *const fmi2ValueReference,
        n_known: usize,
        dv_known: *const fmi2Real,
        dv_unknown: *mut fmi2Real,
    ) in mask::GET => |inst| {
        let (unknown, known) = unsafe { (slice(unknown, n_unknown, "vUnknown_ref")?, slice(known, n_known, "vKnown_ref")?) };
        let seed = unsafe { slice(dv_known, n_known, "dvKnown")? };
        let out = unsafe { slice_mut(dv_unknown, n_unknown, "dvUnknown")? };
        inst.directional_derivative(unknown, known, seed, out).map_err(Fail::Why)?;
        Ok(fmi2OK)
    }
}

// ---------------------------------------------------------------------------------------------
// Model exchange

export! {
    fn fmi2EnterEventMode() in mask::ENTER_EVENT => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        inst.state = ModelState::EventMode;
        inst.event(&format!("event at t = {}", inst.time));
        Ok(fmi2OK)
    }

    /// # Safety
    /// `info` points to an fmi2EventInfo.
    unsafe fn fmi2NewDiscreteStates(info: *mut fmi2EventInfo) in mask::EVENT => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        non_null(info, "fmi2eventInfo")?;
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
    }

    fn fmi2EnterContinuousTimeMode() in mask::EVENT => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        inst.state = ModelState::ContinuousTimeMode;
        Ok(fmi2OK)
    }

    /// # Safety
    /// `enter_event_mode` and `terminate` point to fmi2Booleans.
    unsafe fn fmi2CompletedIntegratorStep(
        _no_set_prior: fmi2Boolean,
        enter_event_mode: *mut fmi2Boolean,
        terminate: *mut fmi2Boolean,
    ) in mask::CONTINUOUS => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        if enter_event_mode.is_null() || terminate.is_null() {
            return fail("enterEventMode or terminateSimulation is NULL");
        }
        unsafe {
            *enter_event_mode = fmi2False;
            *terminate = fmi2False;
        }
        Ok(fmi2OK)
    }

    fn fmi2SetTime(time: fmi2Real) in mask::SET_TIME => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        if !time.is_finite() {
            return fail(format!("time = {time} is not finite"));
        }
        inst.time = time;
        inst.dirty = true;
        Ok(fmi2OK)
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi2SetContinuousStates(x: *const fmi2Real, nx: usize) in mask::CONTINUOUS => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nx", nx, inst.model.info().states.len())?;
        let x = unsafe { slice(x, nx, "x")? };
        if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
            let name = &inst.model.info().variables[inst.model.info().states[bad]].name;
            return fail(format!("{name} = {} is not finite", x[bad]));
        }
        let Instance { model, values, .. } = inst;
        for (&vr, &v) in model.info().states.iter().zip(x) {
            values[vr] = v;
        }
        inst.dirty = true;
        Ok(fmi2OK)
    }

    /// # Safety
    /// `dx` points to `nx` reals.
    unsafe fn fmi2GetDerivatives(dx: *mut fmi2Real, nx: usize) in mask::GET_DERIVATIVES => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nx", nx, inst.model.info().derivatives.len())?;
        let dx = unsafe { slice_mut(dx, nx, "derivatives")? };
        inst.refresh_derivatives().map_err(Fail::Why)?;
        for (o, &vr) in dx.iter_mut().zip(&inst.model.info().derivatives) {
            *o = inst.values[vr];
        }
        Ok(fmi2OK)
    }

    /// # Safety
    /// `ev` points to `ni` reals.
    unsafe fn fmi2GetEventIndicators(ev: *mut fmi2Real, ni: usize) in mask::GET_STATES => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("ni", ni, inst.model.info().event_indicators)?;
        let ev = unsafe { slice_mut(ev, ni, "eventIndicators")? };
        inst.model.event_indicators(&inst.values, ev);
        Ok(fmi2OK)
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi2GetContinuousStates(x: *mut fmi2Real, nx: usize) in mask::GET_STATES => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nx", nx, inst.model.info().states.len())?;
        let x = unsafe { slice_mut(x, nx, "x")? };
        for (o, &vr) in x.iter_mut().zip(&inst.model.info().states) {
            *o = inst.values[vr];
        }
        Ok(fmi2OK)
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi2GetNominalsOfContinuousStates(x: *mut fmi2Real, nx: usize)
    in mask::NOMINALS => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nx", nx, inst.model.info().states.len())?;
        unsafe { slice_mut(x, nx, "x_nominal")? }.fill(1.0);
        Ok(fmi2OK)
    }
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

export! {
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
        only_for(inst, Interface::CoSimulation, FUNCTION)?;
        if !(h.is_finite() && h > 0.0) {
            return fail(format!("communicationStepSize = {h} is out of range: allowed > 0"));
        }
        if !t.is_finite() || (t - inst.time).abs() > 1e-9 * inst.time.abs().max(1.0) {
            let now = inst.time;
            return fail(format!("currentCommunicationPoint = {t} but the FMU is at t = {now}"));
        }
        inst.refresh().map_err(Fail::Why)?;
        let Instance { model, values, .. } = inst;
        if let Err(e) = model.do_step(values, t, h) {
            inst.state = ModelState::StepFailed;
            return Err(Fail::Logged(inst.error(&format!("{FUNCTION} from t = {t} by {h}: {e}"))));
        }
        inst.time = t + h;
        inst.dirty = true;
        if let Err(e) = inst.refresh() {
            inst.state = ModelState::StepFailed;
            return fail(e);
        }
        Ok(fmi2OK)
    }

    fn fmi2CancelStep() in mask::NONE => |_| { Ok(fmi2OK) }

    /// # Safety
    /// `value` points to an fmi2Status.
    unsafe fn fmi2GetStatus(kind: c_int, value: *mut fmi2Status) in mask::STATUS => |_| unsafe {
        // Steps are synchronous: a finished step is always OK here.
        status(kind, fmi2DoStepStatus, value, fmi2OK)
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
        Ok(fmi2Discard)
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
        Ok(fmi2Discard)
    }
}
