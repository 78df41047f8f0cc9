//! The exported FMI 3.0 functions: every function of the standard (common, model exchange,
//! co-simulation, scheduled execution), from the same shared library as the FMI 2.0 ones and on
//! the same instance state machine, models and checks (`exports/shared.rs`). Those the models do
//! not need (clocks, configuration mode, scheduled execution, the other variable types) answer
//! fmi3Error with a logged reason.
//!
//! FMI 3.0's states map onto the glue's: Step Mode is `StepComplete`, Step Discarded
//! `StepFailed`. Beyond the model's variables, the value reference
//! [`time_vr`](crate::description3::time_vr) is the independent variable and the next ones the
//! event indicators (see [`crate::description3`]).
#![allow(clippy::too_many_arguments)]

use std::ffi::c_char;
use std::panic::catch_unwind;

use super::shared::*;
use crate::description3::{Extra, extra};
use crate::fmi2::fmi2Status;
use crate::fmi2::fmi2Status::{fmi2OK, fmi2Warning};
use crate::fmi3::*;
use crate::instance::{Instance, Interface, LOG_CATEGORIES, ModelState, mask};
use crate::variables::Kind;

/// As [`super`]'s `export!`, for FMI 3.0: `fn name(args) in MASK => |inst| { body }` takes the
/// instance `c: fmi3Instance` first, runs the body under `guard` in the states of `MASK` and
/// answers an fmi3Status; `fn name(args) -> T { body }` is declared as written. The name is the C
/// symbol and the constant `FUNCTION` that the logs name.
macro_rules! export3 {
    (@ $attrs:tt $unsafe:tt $name:ident($($arg:ident: $ty:ty),* $(,)?)
        in $mask:expr => |$inst:tt| unsafe { $($body:tt)* } $($rest:tt)*) => {
        export3!(@ $attrs $unsafe $name($($arg: $ty),*) in $mask => |$inst| { unsafe { $($body)* } }
            $($rest)*);
    };
    (@ $attrs:tt $unsafe:tt $name:ident($($arg:ident: $ty:ty),* $(,)?)
        in $mask:expr => |$inst:tt| $body:block $($rest:tt)*) => {
        export3!(@ $attrs $unsafe $name(c: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            guard(c, FUNCTION, $mask, |$inst| $body).into()
        } $($rest)*);
    };
    (@ [$($attr:tt)*] [$($unsafe:tt)?] $name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty
        $body:block $($rest:tt)*) => {
        $($attr)*
        #[unsafe(no_mangle)]
        pub $($unsafe)? extern "C" fn $name($($arg: $ty),*) -> $ret {
            const FUNCTION: &str = stringify!($name);
            $body
        }
        export3!($($rest)*);
    };
    ($(#[$attr:meta])* unsafe fn $($rest:tt)*) => { export3!(@ [$(#[$attr])*] [unsafe] $($rest)*); };
    ($(#[$attr:meta])* fn $($rest:tt)*) => { export3!(@ [$(#[$attr])*] [] $($rest)*); };
    () => {};
}

const STEP_MODE: u32 = ModelState::StepComplete as u32;
/// fmi3EnterEventMode: from continuous-time mode (model exchange) or step mode (co-simulation
/// with event mode).
const ENTER_EVENT: u32 = mask::ENTER_EVENT | STEP_MODE;

/// Writes `v` through an optional out-pointer of the host.
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: a non-null out-pointer of the host (FMI 3.0).
        unsafe { *p = v };
    }
}

/// fmi3InstantiateModelExchange and fmi3InstantiateCoSimulation: the instance, or NULL with a
/// logged reason.
fn instantiate(
    function: &str,
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    interface: Interface,
    logging_on: bool,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    event_mode_used: bool,
) -> fmi3Instance {
    let r = catch_unwind(|| {
        let name = text(name).unwrap_or_default();
        let new = |model, interface, on| {
            let mut i = Instance::new(name.clone(), interface, None, env, model, on);
            i.logger3 = log;
            i
        };
        let complain = |why: String| {
            let tmp = new(crate::models::water_entry_force(), interface, true);
            tmp.error(&format!("{function}: {why}"));
            None
        };
        if name.is_empty() {
            return complain("instanceName is NULL or empty".into());
        }
        let Some(token) = text(token) else {
            return complain("instantiationToken is NULL".into());
        };
        let resources = text(resource_path).and_then(|l| crate::models::resource_folder(&l));
        let model = match crate::models::from_token(&token, resources.as_deref()) {
            Ok(m) => m,
            Err(why) => return complain(format!("instantiationToken {why}")),
        };
        let mut inst = Box::new(new(model, interface, logging_on));
        inst.event_mode_used = event_mode_used;
        inst.event(&format!(
            "instantiated {} for {interface:?} (FMI 3.0)",
            inst.model.info().identifier
        ));
        let p = Box::into_raw(inst);
        registry(&INSTANCES, |s| s.insert(p as usize));
        Some(p as fmi3Instance)
    });
    r.ok().flatten().unwrap_or(std::ptr::null_mut())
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

fn set_float64(inst: &mut Instance, vr: u32, v: f64, function: &str) -> Checked<()> {
    match extra(inst.model.info(), vr as usize) {
        Some(Extra::Time) => fail("time is the independent variable: it is set by fmi3SetTime"),
        Some(Extra::Indicator(k)) => fail(format!(
            "event_indicator[{}] cannot be set: it is calculated by the model",
            k + 1
        )),
        None => Ok(inst.set(vr, v, Kind::Real, function)?),
    }
}

/// Refuses an array length that is not the count it must equal (the variables are scalars).
fn counts((what, got): (&str, usize), (of, want): (&str, usize)) -> Checked<()> {
    if got != want {
        return fail(format!(
            "{what} = {got}, but {of} = {want} (every variable is a scalar)"
        ));
    }
    Ok(())
}

/// The dependencies of `vr` declared in the ModelStructure.
fn declared_dependencies(inst: &Instance, vr: u32) -> Checked<Vec<usize>> {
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

// ---------------------------------------------------------------------------------------------
// Common functions

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    super::fmi2FreeInstance(c);
}

export3! {
    /// # Safety
    /// The strings are NUL-terminated or NULL (FMI 3.0).
    unsafe fn fmi3InstantiateModelExchange(
        instance_name: fmi3String,
        token: fmi3String,
        resource_path: fmi3String,
        _visible: fmi3BooleanByte,
        logging_on: fmi3BooleanByte,
        environment: fmi3InstanceEnvironment,
        log: fmi3LogMessageCallback,
    ) -> fmi3Instance {
        instantiate(FUNCTION, instance_name, token, resource_path, Interface::ModelExchange, logging_on != 0,
            environment, log, false)
    }

    /// # Safety
    /// The strings are NUL-terminated or NULL (FMI 3.0).
    unsafe fn fmi3InstantiateCoSimulation(
        instance_name: fmi3String,
        token: fmi3String,
        resource_path: fmi3String,
        _visible: fmi3BooleanByte,
        logging_on: fmi3BooleanByte,
        event_mode_used: fmi3BooleanByte,
        _early_return_allowed: fmi3BooleanByte,
        _required_intermediate: *const fmi3ValueReference,
        _n_required_intermediate: usize,
        environment: fmi3InstanceEnvironment,
        log: fmi3LogMessageCallback,
        _intermediate_update: fmi3IntermediateUpdateCallback,
    ) -> fmi3Instance {
        instantiate(FUNCTION, instance_name, token, resource_path, Interface::CoSimulation, logging_on != 0,
            environment, log, event_mode_used != 0)
    }

    /// Scheduled execution is not offered: NULL, with the reason logged.
    ///
    /// # Safety
    /// The strings are NUL-terminated or NULL (FMI 3.0).
    unsafe fn fmi3InstantiateScheduledExecution(
        instance_name: fmi3String,
        _token: fmi3String,
        _resource_path: fmi3String,
        _visible: fmi3BooleanByte,
        _logging_on: fmi3BooleanByte,
        environment: fmi3InstanceEnvironment,
        log: fmi3LogMessageCallback,
        _clock_update: fmi3ClockUpdateCallback,
        _lock: fmi3LockPreemptionCallback,
        _unlock: fmi3UnlockPreemptionCallback,
    ) -> fmi3Instance {
        let _ = catch_unwind(|| {
            let name = text(instance_name).unwrap_or_default();
            let mut tmp = Instance::new(name, Interface::CoSimulation, None, environment,
                crate::models::water_entry_force(), true);
            tmp.logger3 = log;
            tmp.error(&format!("{FUNCTION}: scheduled execution is not supported (the models \
                offer model exchange and co-simulation)"));
        });
        std::ptr::null_mut()
    }

    /// # Safety
    /// `categories` points to `n` C strings when `n > 0`.
    unsafe fn fmi3SetDebugLogging(on: fmi3BooleanByte, n: usize, categories: *const fmi3String)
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

    fn fmi3EnterInitializationMode(
        tol_defined: fmi3BooleanByte,
        tol: fmi3Float64,
        start: fmi3Float64,
        stop_defined: fmi3BooleanByte,
        stop: fmi3Float64,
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
        inst.state = ModelState::InitializationMode;
        inst.dirty = true;
        Ok(fmi2OK)
    }

    fn fmi3ExitInitializationMode() in mask::EXIT_INIT => |inst| {
        let (t0, tol) = (inst.start_time, inst.tolerance);
        let warnings = match inst.model.initialize(&mut inst.values, t0, tol) {
            Ok(w) => w,
            Err(e) => return fail(e.to_string()),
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
            inst.log(fmi2Warning, "logStatusWarning", &format!("{FUNCTION}: {w}"));
        }
        Ok(if warnings.is_empty() { fmi2OK } else { fmi2Warning })
    }

    fn fmi3EnterEventMode() in ENTER_EVENT => |inst| {
        match inst.interface {
            Interface::ModelExchange if inst.state == ModelState::StepComplete => {
                return fail("not allowed in step mode");
            }
            Interface::CoSimulation if !inst.event_mode_used => {
                return fail("this co-simulation instance was instantiated with eventModeUsed = false");
            }
            Interface::CoSimulation if inst.state != ModelState::StepComplete => {
                return fail(format!("not allowed in state {}", inst.state.name()));
            }
            _ => {}
        }
        inst.state = ModelState::EventMode;
        inst.event(&format!("event at t = {}", inst.time));
        Ok(fmi2OK)
    }

    fn fmi3Terminate() in mask::TERMINATE => |inst| {
        inst.state = ModelState::Terminated;
        Ok(fmi2OK)
    }

    fn fmi3Reset() in mask::ANY => |inst| {
        inst.reset();
        Ok(fmi2OK)
    }

    /// # Safety
    /// `vr` points to `nvr` elements, `values` to `n_values`.
    unsafe fn fmi3GetFloat64(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float64,
        n_values: usize) in mask::GET => |inst| unsafe {
        check_len("nValues", n_values, nvr)?;
        let (vr, out) = (slice(vr, nvr, "valueReferences")?, slice_mut(values, nvr, "values")?);
        inst.refresh().map_err(Fail::Why)?;
        for (o, &r) in out.iter_mut().zip(vr) {
            *o = get_float64(inst, r, FUNCTION)?;
        }
        Ok(fmi2OK)
    }

    /// # Safety
    /// `vr` points to `nvr` elements, `values` to `n_values`.
    unsafe fn fmi3SetFloat64(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float64,
        n_values: usize) in mask::SET_REAL => |inst| unsafe {
        check_len("nValues", n_values, nvr)?;
        let (vr, vals) = (slice(vr, nvr, "valueReferences")?, slice(values, nvr, "values")?);
        for (&r, &v) in vr.iter().zip(vals) {
            set_float64(inst, r, v, FUNCTION)?;
        }
        Ok(fmi2OK)
    }

    /// # Safety
    /// `vr` points to `nvr` elements, `values` to `n_values`.
    unsafe fn fmi3GetBoolean(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Boolean,
        n_values: usize) in mask::GET => |inst| unsafe {
        check_len("nValues", n_values, nvr)?;
        get_values(inst, FUNCTION, Kind::Boolean, vr, nvr, values, |x| x != 0.0)
    }

    /// # Safety
    /// `vr` points to `nvr` elements, `values` to `n_values`.
    unsafe fn fmi3SetBoolean(vr: *const fmi3ValueReference, nvr: usize,
        values: *const fmi3BooleanByte, n_values: usize) in mask::SET_DISCRETE => |inst| unsafe {
        check_len("nValues", n_values, nvr)?;
        set_values(inst, FUNCTION, Kind::Boolean, vr, nvr, values, |x| if x != 0 { 1.0 } else { 0.0 })
    }
}

/// The getters and setters of the types the models have no variable of: fmi3OK for no value
/// reference, else fmi3Error naming the first.
macro_rules! no_variables_of {
    ($($get:ident $set:ident $ty:ty, $what:literal;)*) => {
        export3! {
            $(
                /// # Safety
                /// `vr` points to `nvr` elements.
                unsafe fn $get(vr: *const fmi3ValueReference, nvr: usize, _values: *mut $ty,
                    _n_values: usize) in mask::GET => |_| unsafe { no_variables(vr, nvr, $what) }

                /// # Safety
                /// `vr` points to `nvr` elements.
                unsafe fn $set(vr: *const fmi3ValueReference, nvr: usize, _values: *const $ty,
                    _n_values: usize) in mask::SET_REAL => |_| unsafe {
                    no_variables(vr, nvr, $what)
                }
            )*
        }
    };
}

no_variables_of! {
    fmi3GetFloat32 fmi3SetFloat32 fmi3Float32, "Float32";
    fmi3GetInt8 fmi3SetInt8 fmi3Int8, "Int8";
    fmi3GetUInt8 fmi3SetUInt8 fmi3UInt8, "UInt8";
    fmi3GetInt16 fmi3SetInt16 fmi3Int16, "Int16";
    fmi3GetUInt16 fmi3SetUInt16 fmi3UInt16, "UInt16";
    fmi3GetInt32 fmi3SetInt32 fmi3Int32, "Int32";
    fmi3GetUInt32 fmi3SetUInt32 fmi3UInt32, "UInt32";
    fmi3GetInt64 fmi3SetInt64 fmi3Int64, "Int64";
    fmi3GetUInt64 fmi3SetUInt64 fmi3UInt64, "UInt64";
    fmi3GetString fmi3SetString fmi3String, "String";
}

export3! {
    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetBinary(vr: *const fmi3ValueReference, nvr: usize, _sizes: *mut usize,
        _values: *mut fmi3Binary, _n_values: usize) in mask::GET => |_| unsafe {
        no_variables(vr, nvr, "Binary")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetBinary(vr: *const fmi3ValueReference, nvr: usize, _sizes: *const usize,
        _values: *const fmi3Binary, _n_values: usize) in mask::SET_REAL => |_| unsafe {
        no_variables(vr, nvr, "Binary")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetClock(vr: *const fmi3ValueReference, nvr: usize, _values: *mut fmi3Clock)
    in mask::GET => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetClock(vr: *const fmi3ValueReference, nvr: usize, _values: *const fmi3Clock)
    in mask::SET_REAL => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `n` points to a size_t.
    unsafe fn fmi3GetNumberOfVariableDependencies(dependent: fmi3ValueReference, n: *mut usize)
    in mask::ANY => |inst| {
        non_null(n, "nDependencies")?;
        let d = declared_dependencies(inst, dependent)?;
        unsafe { *n = d.len() };
        Ok(fmi2OK)
    }

    /// # Safety
    /// The four arrays point to `n` elements.
    unsafe fn fmi3GetVariableDependencies(
        dependent: fmi3ValueReference,
        element_of_dependent: *mut usize,
        independents: *mut fmi3ValueReference,
        element_of_independents: *mut usize,
        kinds: *mut fmi3DependencyKind,
        n: usize,
    ) in mask::ANY => |inst| unsafe {
        let d = declared_dependencies(inst, dependent)?;
        check_len("nDependencies", n, d.len())?;
        let e = slice_mut(element_of_dependent, n, "elementIndicesOfDependent")?;
        let i = slice_mut(independents, n, "independents")?;
        let ei = slice_mut(element_of_independents, n, "elementIndicesOfIndependents")?;
        let k = slice_mut(kinds, n, "dependencyKinds")?;
        for (j, &vr) in d.iter().enumerate() {
            // Scalars: element index 0; every dependency declared "dependent".
            (e[j], i[j], ei[j], k[j]) = (0, vr as u32, 0, fmi3DependencyKind::fmi3Dependent);
        }
        Ok(fmi2OK)
    }

    /// # Safety
    /// `state` points to an fmi3FMUState (NULL, or one from this FMU).
    unsafe fn fmi3GetFMUState(state: *mut fmi3FMUState) in mask::ANY => |inst| {
        unsafe { get_state(inst, state, "FMUState") }
    }

    fn fmi3SetFMUState(state: fmi3FMUState) in mask::ANY => |inst| {
        set_state(inst, state)
    }

    /// # Safety
    /// `state` points to an fmi3FMUState.
    unsafe fn fmi3FreeFMUState(state: *mut fmi3FMUState) in mask::ANY => |_| {
        unsafe { free_state(state, "FMUState") }
    }

    /// # Safety
    /// `size` points to a size_t.
    unsafe fn fmi3SerializedFMUStateSize(state: fmi3FMUState, size: *mut usize)
    in mask::ANY => |inst| {
        unsafe { serialized_size(inst, state, size) }
    }

    /// # Safety
    /// `bytes` points to `size` bytes.
    unsafe fn fmi3SerializeFMUState(state: fmi3FMUState, bytes: *mut fmi3Byte, size: usize)
    in mask::ANY => |inst| {
        unsafe { serialize_state(inst, state, bytes, size) }
    }

    /// # Safety
    /// `bytes` points to `size` bytes, `state` to an fmi3FMUState.
    unsafe fn fmi3DeserializeFMUState(bytes: *const fmi3Byte, size: usize,
        state: *mut fmi3FMUState) in mask::ANY => |inst| {
        unsafe { deserialize_state(inst, bytes, size, state, "FMUState") }
    }

    /// # Safety
    /// `unknowns` and `sensitivity` point to `n_unknowns` elements, `knowns` and `seed` to
    /// `n_knowns`.
    unsafe fn fmi3GetDirectionalDerivative(
        unknowns: *const fmi3ValueReference,
        n_unknowns: usize,
        knowns: *const fmi3ValueReference,
        n_knowns: usize,
        seed: *const fmi3Float64,
        n_seed: usize,
        sensitivity: *mut fmi3Float64,
        n_sensitivity: usize,
    ) in mask::GET => |inst| unsafe {
        counts(("nSeed", n_seed), ("nKnowns", n_knowns))?;
        counts(("nSensitivity", n_sensitivity), ("nUnknowns", n_unknowns))?;
        let (u, k) = (slice(unknowns, n_unknowns, "unknowns")?, slice(knowns, n_knowns, "knowns")?);
        let seed = slice(seed, n_seed, "seed")?;
        let out = slice_mut(sensitivity, n_sensitivity, "sensitivity")?;
        inst.directional_derivative(u, k, seed, out).map_err(Fail::Why)?;
        Ok(fmi2OK)
    }

    /// # Safety
    /// `unknowns` and `seed` point to `n_unknowns` elements, `knowns` and `sensitivity` to
    /// `n_knowns`.
    unsafe fn fmi3GetAdjointDerivative(
        unknowns: *const fmi3ValueReference,
        n_unknowns: usize,
        knowns: *const fmi3ValueReference,
        n_knowns: usize,
        seed: *const fmi3Float64,
        n_seed: usize,
        sensitivity: *mut fmi3Float64,
        n_sensitivity: usize,
    ) in mask::GET => |inst| unsafe {
        counts(("nSeed", n_seed), ("nUnknowns", n_unknowns))?;
        counts(("nSensitivity", n_sensitivity), ("nKnowns", n_knowns))?;
        let (u, k) = (slice(unknowns, n_unknowns, "unknowns")?, slice(knowns, n_knowns, "knowns")?);
        let seed = slice(seed, n_seed, "seed")?;
        let out = slice_mut(sensitivity, n_sensitivity, "sensitivity")?;
        inst.adjoint_derivative(u, k, seed, out).map_err(Fail::Why)?;
        Ok(fmi2OK)
    }

    fn fmi3EnterConfigurationMode() in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "the models have no structural or tunable parameters")
    }

    fn fmi3ExitConfigurationMode() in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "the models have no structural or tunable parameters")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize,
        _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier)
    in mask::ANY => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize,
        _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64,
        _qualifiers: *mut fmi3IntervalQualifier) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize,
        _shifts: *mut fmi3Float64) in mask::ANY => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: usize,
        _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize,
        _intervals: *const fmi3Float64) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize,
        _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize,
        _shifts: *const fmi3Float64) in mask::ANY => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: usize,
        _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    fn fmi3EvaluateDiscreteStates() in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "providesEvaluateDiscreteStates = false")
    }

    /// The models have no discrete states: nothing to update, nothing to wait for.
    ///
    /// # Safety
    /// Each pointer is NULL or points to its type.
    unsafe fn fmi3UpdateDiscreteStates(
        need_update: *mut fmi3Boolean,
        terminate: *mut fmi3Boolean,
        nominals_changed: *mut fmi3Boolean,
        values_changed: *mut fmi3Boolean,
        next_time_defined: *mut fmi3Boolean,
        next_time: *mut fmi3Float64,
    ) in mask::EVENT => |_| unsafe {
        put(need_update, false);
        put(terminate, false);
        put(nominals_changed, false);
        put(values_changed, false);
        put(next_time_defined, false);
        put(next_time, 0.0);
        Ok(fmi2OK)
    }
}

// ---------------------------------------------------------------------------------------------
// Model exchange

export3! {
    fn fmi3EnterContinuousTimeMode() in mask::EVENT => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        inst.state = ModelState::ContinuousTimeMode;
        Ok(fmi2OK)
    }

    /// # Safety
    /// `enter_event_mode` and `terminate` point to fmi3Booleans.
    unsafe fn fmi3CompletedIntegratorStep(
        _no_set_prior: fmi3BooleanByte,
        enter_event_mode: *mut fmi3Boolean,
        terminate: *mut fmi3Boolean,
    ) in mask::CONTINUOUS => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        if enter_event_mode.is_null() || terminate.is_null() {
            return fail("enterEventMode or terminateSimulation is NULL");
        }
        unsafe {
            *enter_event_mode = false;
            *terminate = false;
        }
        Ok(fmi2OK)
    }

    fn fmi3SetTime(time: fmi3Float64) in mask::SET_TIME => |inst| {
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
    unsafe fn fmi3SetContinuousStates(x: *const fmi3Float64, nx: usize)
    in mask::CONTINUOUS => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nContinuousStates", nx, inst.model.info().states.len())?;
        let x = unsafe { slice(x, nx, "continuousStates")? };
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
    unsafe fn fmi3GetContinuousStateDerivatives(dx: *mut fmi3Float64, nx: usize)
    in mask::GET_DERIVATIVES => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nContinuousStates", nx, inst.model.info().derivatives.len())?;
        let dx = unsafe { slice_mut(dx, nx, "derivatives")? };
        inst.refresh_derivatives().map_err(Fail::Why)?;
        for (o, &vr) in dx.iter_mut().zip(&inst.model.info().derivatives) {
            *o = inst.values[vr];
        }
        Ok(fmi2OK)
    }

    /// # Safety
    /// `ev` points to `ni` reals.
    unsafe fn fmi3GetEventIndicators(ev: *mut fmi3Float64, ni: usize)
    in mask::GET_STATES => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nEventIndicators", ni, inst.model.info().event_indicators)?;
        let ev = unsafe { slice_mut(ev, ni, "eventIndicators")? };
        inst.model.event_indicators(&inst.values, ev);
        Ok(fmi2OK)
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi3GetContinuousStates(x: *mut fmi3Float64, nx: usize)
    in mask::GET_STATES => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nContinuousStates", nx, inst.model.info().states.len())?;
        let x = unsafe { slice_mut(x, nx, "continuousStates")? };
        for (o, &vr) in x.iter_mut().zip(&inst.model.info().states) {
            *o = inst.values[vr];
        }
        Ok(fmi2OK)
    }

    /// # Safety
    /// `x` points to `nx` reals.
    unsafe fn fmi3GetNominalsOfContinuousStates(x: *mut fmi3Float64, nx: usize)
    in mask::NOMINALS => |inst| {
        only_for(inst, Interface::ModelExchange, FUNCTION)?;
        check_len("nContinuousStates", nx, inst.model.info().states.len())?;
        unsafe { slice_mut(x, nx, "nominals")? }.fill(1.0);
        Ok(fmi2OK)
    }

    /// # Safety
    /// `n` points to a size_t.
    unsafe fn fmi3GetNumberOfEventIndicators(n: *mut usize) in mask::ANY => |inst| {
        non_null(n, "nEventIndicators")?;
        unsafe { *n = inst.model.info().event_indicators };
        Ok(fmi2OK)
    }

    /// # Safety
    /// `n` points to a size_t.
    unsafe fn fmi3GetNumberOfContinuousStates(n: *mut usize) in mask::ANY => |inst| {
        non_null(n, "nContinuousStates")?;
        unsafe { *n = inst.model.info().states.len() };
        Ok(fmi2OK)
    }
}

// ---------------------------------------------------------------------------------------------
// Co-simulation and scheduled execution

export3! {
    fn fmi3EnterStepMode() in mask::EVENT => |inst| {
        only_for(inst, Interface::CoSimulation, FUNCTION)?;
        inst.state = ModelState::StepComplete;
        Ok(fmi2OK)
    }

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
        if !(h.is_finite() && h > 0.0) {
            return fail(format!("communicationStepSize = {h} is out of range: allowed > 0"));
        }
        if !t.is_finite() || (t - inst.time).abs() > 1e-9 * inst.time.abs().max(1.0) {
            let now = inst.time;
            return fail(format!("currentCommunicationPoint = {t} but the FMU is at t = {now}"));
        }
        inst.refresh().map_err(Fail::Why)?;
        let Instance { model, values, .. } = inst;
        let stepped = model.do_step(values, t, h);
        unsafe {
            *event_handling_needed = false;
            *terminate = false;
            *early_return = false;
            *last_successful_time = inst.time;
        }
        if let Err(e) = stepped {
            inst.state = ModelState::StepFailed;
            let s: fmi2Status = inst.error(&format!("{FUNCTION} from t = {t} by {h}: {e}"));
            return Err(Fail::Logged(s));
        }
        inst.time = t + h;
        inst.dirty = true;
        if let Err(e) = inst.refresh() {
            inst.state = ModelState::StepFailed;
            return fail(e);
        }
        unsafe { *last_successful_time = inst.time };
        Ok(fmi2OK)
    }

    fn fmi3ActivateModelPartition(_clock: fmi3ValueReference, _time: fmi3Float64)
    in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "scheduled execution is not offered")
    }
}
