//! The 25 common FMI 2.0 functions: instantiation, logging, set-up and initialization, getting
//! and setting variables, FMU states and directional derivatives.

use std::ffi::{c_char, c_int};

use super::types::*;
use crate::instance::exports::export;
use crate::instance::fmu_state::{
    deserialize_state, free_state, get_state, serialize_state, serialized_size, set_state,
};
use crate::instance::handles::free_instance;
use crate::instance::host::{slice, slice_mut, text, texts};
use crate::instance::lifecycle::{self, Instantiation};
use crate::instance::values::{get_values, no_variables, set_values};
use crate::instance::{Fail, Interface, Sink, Status, c_text, mask};
use crate::model::variables::Kind;

/// The host's variadic logger as the core's sink, always with the format "%s" so that a '%' in
/// a message is safe.
fn sink(logger: fmi2CallbackLoggerFn, env: fmi2ComponentEnvironment, name: String) -> Sink {
    Box::new(move |status, category, message| {
        let (name, cat, msg) = (c_text(&name), c_text(category), c_text(message));
        // SAFETY: the host gave this logger at fmi2Instantiate; the format takes one string.
        unsafe {
            logger(
                env,
                name.as_ptr(),
                status.into(),
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    })
}

/// fmuType, an int and not the enum: a host may pass any value, and a bad enum would be
/// undefined behaviour.
fn interface(fmu_type: c_int) -> Result<Interface, String> {
    match fmu_type {
        0 => Ok(Interface::ModelExchange),
        1 => Ok(Interface::CoSimulation),
        t => Err(format!(
            "fmuType {t} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
        )),
    }
}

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
    free_instance(c)
}

export! {
    [fmi2Component, fmi2Status]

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
        lifecycle::instantiate(|| {
            // SAFETY: a non-null `functions` points to the host's callbacks.
            let cb = unsafe { functions.as_ref() }.filter(|cb| cb.logger.is_some())?;
            let name = text(instance_name).unwrap_or_default();
            let logger = cb.logger.map(|l| sink(l, cb.componentEnvironment, name.clone()));
            Some(Instantiation {
                function: FUNCTION,
                name,
                token: ("fmuGUID", text(guid)),
                interface: interface(fmu_type),
                resources: text(resource_location),
                logging_on: logging_on != 0,
                event_mode_used: false,
                note: "",
                sink: logger,
            })
        })
    }

    /// # Safety
    /// `categories` points to `n` C strings when `n > 0`.
    unsafe fn fmi2SetDebugLogging(on: fmi2Boolean, n: usize, categories: *const fmi2String)
    in mask::ANY => |inst| unsafe {
        lifecycle::set_debug_logging(inst, on != 0, &texts(categories, n, "categories")?)
    }

    fn fmi2SetupExperiment(
        tol_defined: fmi2Boolean,
        tol: fmi2Real,
        start: fmi2Real,
        stop_defined: fmi2Boolean,
        stop: fmi2Real,
    ) in mask::SETUP => |inst| {
        let (tol, stop) = ((tol_defined != 0).then_some(tol), (stop_defined != 0).then_some(stop));
        lifecycle::setup_experiment(inst, tol, start, stop)
    }

    fn fmi2EnterInitializationMode() in mask::SETUP => |inst| {
        lifecycle::enter_initialization_mode(inst)
    }

    fn fmi2ExitInitializationMode() in mask::EXIT_INIT => |inst| {
        lifecycle::exit_initialization_mode(inst, FUNCTION)
    }

    fn fmi2Terminate() in mask::TERMINATE => |inst| { lifecycle::terminate(inst) }

    fn fmi2Reset() in mask::ANY => |inst| { lifecycle::reset(inst) }

    /// # Safety
    /// `vr` and `value` point to `n` elements.
    unsafe fn fmi2GetReal(vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Real)
    in mask::GET => |inst| unsafe { get_values(inst, FUNCTION, Kind::Real, (vr, value), n, |x| x) }

    /// # Safety
    /// `vr` and `value` point to `n` elements.
    unsafe fn fmi2GetBoolean(vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Boolean)
    in mask::GET => |inst| unsafe {
        get_values(inst, FUNCTION, Kind::Boolean, (vr, value), n, |x| (x != 0.0) as fmi2Boolean)
    }

    // Continuous Reals (inputs) may change in continuous-time mode, the other types only at events.

    /// # Safety
    /// `vr` and `value` point to `n` elements.
    unsafe fn fmi2SetReal(vr: *const fmi2ValueReference, n: usize, value: *const fmi2Real)
    in mask::SET_REAL => |inst| unsafe {
        set_values(inst, FUNCTION, Kind::Real, (vr, value), n, |x| x)
    }

    /// # Safety
    /// `vr` and `value` point to `n` elements.
    unsafe fn fmi2SetBoolean(vr: *const fmi2ValueReference, n: usize, value: *const fmi2Boolean)
    in mask::SET_DISCRETE => |inst| unsafe {
        set_values(inst, FUNCTION, Kind::Boolean, (vr, value), n, |x| if x != 0 { 1.0 } else { 0.0 })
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
    unsafe fn fmi2GetFMUstate(state: *mut fmi2FMUstate) in mask::ANY => |inst| unsafe {
        get_state(inst, state, "FMUstate")
    }

    fn fmi2SetFMUstate(state: fmi2FMUstate) in mask::ANY => |inst| { set_state(inst, state) }

    /// # Safety
    /// `state` points to an fmi2FMUstate.
    unsafe fn fmi2FreeFMUstate(state: *mut fmi2FMUstate) in mask::ANY => |_| unsafe {
        free_state(state, "FMUstate")
    }

    /// # Safety
    /// `size` points to a size_t.
    unsafe fn fmi2SerializedFMUstateSize(state: fmi2FMUstate, size: *mut usize)
    in mask::ANY => |inst| unsafe { serialized_size(inst, state, size) }

    /// # Safety
    /// `bytes` points to `size` bytes.
    unsafe fn fmi2SerializeFMUstate(state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize)
    in mask::ANY => |inst| unsafe { serialize_state(inst, state, bytes as *mut u8, size) }

    /// # Safety
    /// `bytes` points to `size` bytes, `state` to an fmi2FMUstate.
    unsafe fn fmi2DeSerializeFMUstate(bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate)
    in mask::ANY => |inst| unsafe {
        deserialize_state(inst, bytes as *const u8, size, state, "FMUstate")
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
    ) in mask::GET => |inst| unsafe {
        let (unknown, known) = (slice(unknown, n_unknown, "vUnknown_ref")?, slice(known, n_known, "vKnown_ref")?);
        let seed = slice(dv_known, n_known, "dvKnown")?;
        let out = slice_mut(dv_unknown, n_unknown, "dvUnknown")?;
        inst.directional_derivative(unknown, known, seed, out).map_err(Fail::Why)?;
        Ok(Status::Ok)
    }
}
