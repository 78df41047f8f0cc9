//! The common FMI 3.0 functions: instantiation, logging, initialization, event mode, FMU states,
//! directional and adjoint derivatives, and the modes the models do not need.
#![allow(clippy::too_many_arguments)]

use std::ffi::c_char;
use std::panic::catch_unwind;

use super::types::*;
use crate::instance::events::{self, NO_DISCRETE_STATES};
use crate::instance::exports::export;
use crate::instance::fmu_state::{
    deserialize_state, free_state, get_state, serialize_state, serialized_size, set_state,
};
use crate::instance::handles::free_instance;
use crate::instance::host::{counts, put, slice, slice_mut, text, texts};
use crate::instance::lifecycle::{self, Instantiation};
use crate::instance::{Checked, Fail, Interface, Logger, Sink, Status, c_text, mask, unsupported};

/// The host's log callback as the core's sink (not variadic in FMI 3.0, so a '%' in a message
/// is safe).
fn sink(log: fmi3LogMessageCallback, env: fmi3InstanceEnvironment) -> Option<Sink> {
    let log = log?;
    Some(Box::new(move |status, category, message| {
        let (cat, msg) = (c_text(category), c_text(message));
        // SAFETY: the host gave this callback at fmi3Instantiate*.
        unsafe { log(env, status.into(), cat.as_ptr(), msg.as_ptr()) };
    }))
}

/// fmi3InstantiateModelExchange and fmi3InstantiateCoSimulation: what the host asks for.
fn request<'a>(
    function: &'a str,
    (name, token, resource_path): (fmi3String, fmi3String, fmi3String),
    interface: Interface,
    (logging_on, event_mode_used): (bool, bool),
    (env, log): (fmi3InstanceEnvironment, fmi3LogMessageCallback),
) -> Instantiation<'a> {
    Instantiation {
        function,
        name: text(name).unwrap_or_default(),
        token: ("instantiationToken", text(token)),
        interface: Ok(interface),
        resources: text(resource_path),
        logging_on,
        event_mode_used,
        note: " (FMI 3.0)",
        sink: sink(log, env),
    }
}

/// Which derivative the host asks for.
enum Direction {
    /// Directional: the seed has the knowns' length, the sensitivity the unknowns'.
    Tangent,
    /// Adjoint: the seed has the unknowns' length, the sensitivity the knowns'.
    Adjoint,
}

/// A host array: pointer and length.
type Array<T> = (*const T, usize);

/// fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative: the lengths checked against the
/// direction, then the core's derivative.
///
/// # Safety
/// Each non-null pointer points to its length of elements.
unsafe fn derivative(
    inst: &mut crate::instance::Instance,
    direction: Direction,
    ((unknowns, n_unknowns), (knowns, n_knowns), (seed, n_seed)): (
        Array<fmi3ValueReference>,
        Array<fmi3ValueReference>,
        Array<fmi3Float64>,
    ),
    (sensitivity, n_sensitivity): (*mut fmi3Float64, usize),
) -> Checked<Status> {
    let (seed_of, sensitivity_of) = match direction {
        Direction::Tangent => (("nKnowns", n_knowns), ("nUnknowns", n_unknowns)),
        Direction::Adjoint => (("nUnknowns", n_unknowns), ("nKnowns", n_knowns)),
    };
    counts(("nSeed", n_seed), seed_of)?;
    counts(("nSensitivity", n_sensitivity), sensitivity_of)?;
    let (u, k) = unsafe {
        (
            slice(unknowns, n_unknowns, "unknowns")?,
            slice(knowns, n_knowns, "knowns")?,
        )
    };
    let seed = unsafe { slice(seed, n_seed, "seed")? };
    let out = unsafe { slice_mut(sensitivity, n_sensitivity, "sensitivity")? };
    match direction {
        Direction::Tangent => inst.directional_derivative(u, k, seed, out),
        Direction::Adjoint => inst.adjoint_derivative(u, k, seed, out),
    }
    .map_err(Fail::Why)?;
    Ok(Status::Ok)
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    free_instance(c)
}

export! {
    [fmi3Instance, fmi3Status]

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
        lifecycle::instantiate(|| Some(request(FUNCTION, (instance_name, token, resource_path),
            Interface::ModelExchange, (logging_on != 0, false), (environment, log))))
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
        lifecycle::instantiate(|| Some(request(FUNCTION, (instance_name, token, resource_path),
            Interface::CoSimulation, (logging_on != 0, event_mode_used != 0), (environment, log))))
    }

    /// Scheduled execution is not offered: NULL, with the reason logged.
    ///
    /// # Safety
    /// The strings are NUL-terminated or NULL (FMI 3.0).
    unsafe fn fmi3InstantiateScheduledExecution(
        _instance_name: fmi3String,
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
            Logger::new(sink(log, environment), true).error(&format!("{FUNCTION}: scheduled \
                execution is not supported (the models offer model exchange and co-simulation)"));
        });
        std::ptr::null_mut()
    }

    /// # Safety
    /// `categories` points to `n` C strings when `n > 0`.
    unsafe fn fmi3SetDebugLogging(on: fmi3BooleanByte, n: usize, categories: *const fmi3String)
    in mask::ANY => |inst| unsafe {
        lifecycle::set_debug_logging(inst, on != 0, &texts(categories, n, "categories")?)
    }

    fn fmi3EnterInitializationMode(
        tol_defined: fmi3BooleanByte,
        tol: fmi3Float64,
        start: fmi3Float64,
        stop_defined: fmi3BooleanByte,
        stop: fmi3Float64,
    ) in mask::SETUP => |inst| {
        let (tol, stop) = ((tol_defined != 0).then_some(tol), (stop_defined != 0).then_some(stop));
        lifecycle::setup_experiment(inst, tol, start, stop)?;
        lifecycle::enter_initialization_mode(inst)
    }

    fn fmi3ExitInitializationMode() in mask::EXIT_INIT => |inst| {
        lifecycle::exit_initialization_mode(inst, FUNCTION)
    }

    fn fmi3EnterEventMode() in mask::ENTER_EVENT_FMI3 => |inst| {
        events::check_event_mode_entry(inst)?;
        events::enter_event_mode(inst)
    }

    fn fmi3Terminate() in mask::TERMINATE => |inst| { lifecycle::terminate(inst) }

    fn fmi3Reset() in mask::ANY => |inst| { lifecycle::reset(inst) }

    /// # Safety
    /// `state` points to an fmi3FMUState (NULL, or one from this FMU).
    unsafe fn fmi3GetFMUState(state: *mut fmi3FMUState) in mask::ANY => |inst| unsafe {
        get_state(inst, state, "FMUState")
    }

    fn fmi3SetFMUState(state: fmi3FMUState) in mask::ANY => |inst| { set_state(inst, state) }

    /// # Safety
    /// `state` points to an fmi3FMUState.
    unsafe fn fmi3FreeFMUState(state: *mut fmi3FMUState) in mask::ANY => |_| unsafe {
        free_state(state, "FMUState")
    }

    /// # Safety
    /// `size` points to a size_t.
    unsafe fn fmi3SerializedFMUStateSize(state: fmi3FMUState, size: *mut usize)
    in mask::ANY => |inst| unsafe { serialized_size(inst, state, size) }

    /// # Safety
    /// `bytes` points to `size` bytes.
    unsafe fn fmi3SerializeFMUState(state: fmi3FMUState, bytes: *mut fmi3Byte, size: usize)
    in mask::ANY => |inst| unsafe { serialize_state(inst, state, bytes, size) }

    /// # Safety
    /// `bytes` points to `size` bytes, `state` to an fmi3FMUState.
    unsafe fn fmi3DeserializeFMUState(bytes: *const fmi3Byte, size: usize,
        state: *mut fmi3FMUState) in mask::ANY => |inst| unsafe {
        deserialize_state(inst, bytes, size, state, "FMUState")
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
        let request = ((unknowns, n_unknowns), (knowns, n_knowns), (seed, n_seed));
        derivative(inst, Direction::Tangent, request, (sensitivity, n_sensitivity))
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
        let request = ((unknowns, n_unknowns), (knowns, n_knowns), (seed, n_seed));
        derivative(inst, Direction::Adjoint, request, (sensitivity, n_sensitivity))
    }

    fn fmi3EnterConfigurationMode() in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "the models have no structural or tunable parameters")
    }

    fn fmi3ExitConfigurationMode() in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "the models have no structural or tunable parameters")
    }

    fn fmi3EvaluateDiscreteStates() in mask::ANY => |inst| {
        unsupported(inst, FUNCTION, "providesEvaluateDiscreteStates = false")
    }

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
        let d = NO_DISCRETE_STATES;
        put(need_update, d.new_discrete_states_needed);
        put(terminate, d.terminate_simulation);
        put(nominals_changed, d.nominals_changed);
        put(values_changed, d.values_changed);
        put(next_time_defined, d.next_event_time.is_some());
        put(next_time, d.next_event_time.unwrap_or(0.0));
        Ok(Status::Ok)
    }
}
