//! What the exported functions share: refusing pointers that are not ours, checking the state
//! machine, catching panics, checking the host's pointers and arrays, logging why a call failed,
//! and the bodies common to several functions.

use std::collections::HashSet;
use std::ffi::{CStr, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;

use crate::fmi2::fmi2Status::{fmi2Discard, fmi2Error, fmi2OK};
use crate::fmi2::*;
use crate::instance::{Instance, Interface, ModelState, Snapshot};
use crate::variables::Kind;

/// Instances and FMU states handed out and not yet freed: a pointer not in these sets is
/// refused instead of dereferenced.
pub(super) static INSTANCES: Mutex<Option<HashSet<usize>>> = Mutex::new(None);
pub(super) static STATES: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

pub(super) fn registry(
    set: &Mutex<Option<HashSet<usize>>>,
    f: impl FnOnce(&mut HashSet<usize>) -> bool,
) -> bool {
    let mut g = set.lock().unwrap_or_else(|e| e.into_inner());
    f(g.get_or_insert_with(HashSet::new))
}

fn live(c: fmi2Component) -> bool {
    !c.is_null() && registry(&INSTANCES, |s| s.contains(&(c as usize)))
}

pub(super) fn state_live(s: fmi2FMUstate) -> bool {
    !s.is_null() && registry(&STATES, |set| set.contains(&(s as usize)))
}

/// Why a function's body stopped: a message for [`guard`] to log after the function's name, or
/// the status of an error already logged (by the state machine or a variable's check).
pub(super) enum Fail {
    Why(String),
    Logged(fmi2Status),
}

impl From<fmi2Status> for Fail {
    fn from(s: fmi2Status) -> Self {
        Fail::Logged(s)
    }
}

pub(super) type Checked<T> = Result<T, Fail>;

pub(super) fn fail<T>(why: impl Into<String>) -> Checked<T> {
    Err(Fail::Why(why.into()))
}

/// Run `f` on the instance behind `c` if `function` is allowed now, catching a panic; log why it
/// failed.
pub(super) fn guard(
    c: fmi2Component,
    function: &str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> Checked<fmi2Status>,
) -> fmi2Status {
    if !live(c) {
        return fmi2Error;
    }
    let ptr = c as *mut Instance;
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` is a live instance created by fmi2Instantiate, used by one thread at a time.
        let inst = unsafe { &mut *ptr };
        if let Err(s) = inst.allowed(function, allowed) {
            return s;
        }
        match f(inst) {
            Ok(s) | Err(Fail::Logged(s)) => s,
            Err(Fail::Why(why)) => inst.error(&format!("{function}: {why}")),
        }
    }));
    r.unwrap_or_else(|p| {
        let why = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        // SAFETY: as above; the panic left the instance in an unknown state, so it goes to Error.
        let inst = unsafe { &mut *ptr };
        inst.state = ModelState::Error;
        inst.error(&format!("{function}: internal error: {why}"))
    })
}

/// Refuses a model-exchange function on a co-simulation instance and the other way round.
pub(super) fn only_for(inst: &Instance, interface: Interface, function: &str) -> Checked<()> {
    let (this, other) = match interface {
        Interface::ModelExchange => ("model-exchange", "co-simulation"),
        Interface::CoSimulation => ("co-simulation", "model exchange"),
    };
    if inst.interface != interface {
        let why = format!("{function} is a {this} function; this instance is {other}");
        return Err(Fail::Logged(inst.error(&why)));
    }
    Ok(())
}

/// The answer of a function this FMU does not provide (`why`: the capability flag saying so).
pub(super) fn unsupported(inst: &Instance, function: &str, why: &str) -> Checked<fmi2Status> {
    let s = inst.error(&format!("{function} is not supported ({why})"));
    Err(Fail::Logged(s))
}

/// Refuses a null pointer to one value.
pub(super) fn non_null<T>(p: *const T, what: &str) -> Checked<()> {
    if p.is_null() {
        return fail(format!("{what} is NULL"));
    }
    Ok(())
}

/// Refuses a null host array of `n > 0` elements: the check of [`slice`] and [`slice_mut`].
fn check_array<T>(p: *const T, n: usize, what: &str) -> Checked<()> {
    if n > 0 && p.is_null() {
        return fail(format!("{what} is NULL for {n} elements"));
    }
    Ok(())
}

/// The slice behind a host array of `n` elements.
pub(super) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Checked<&'a [T]> {
    check_array(p, n, what)?;
    match n {
        0 => Ok(&[]),
        // SAFETY: the host promises `n` elements at `p`, which is not null (FMI 2.0).
        _ => Ok(unsafe { std::slice::from_raw_parts(p, n) }),
    }
}

/// The slice behind a host array of `n` elements that the function writes.
pub(super) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Checked<&'a mut [T]> {
    check_array(p, n, what)?;
    match n {
        0 => Ok(&mut []),
        // SAFETY: as in `slice`.
        _ => Ok(unsafe { std::slice::from_raw_parts_mut(p, n) }),
    }
}

pub(super) fn check_len(what: &str, got: usize, want: usize) -> Checked<()> {
    if got != want {
        return fail(format!("{what} = {got}, this model has {want}"));
    }
    Ok(())
}

pub(super) fn text(p: fmi2String) -> Option<String> {
    // SAFETY: a non-null fmi2String is a NUL-terminated C string (FMI 2.0).
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// A snapshot plus its serialization, computed once when the host asks for the size.
pub(super) struct StateBox {
    pub snapshot: Snapshot,
    pub bytes: Option<Vec<u8>>,
}

/// Stores `snapshot` behind the host's handle `*state`: in place if the handle is a live state
/// of ours (as the standard allows), else in a new state.
///
/// # Safety
/// `state` is non-null and points to an fmi2FMUstate.
pub(super) unsafe fn store(state: *mut fmi2FMUstate, snapshot: Snapshot) {
    let new = StateBox {
        snapshot,
        bytes: None,
    };
    // SAFETY: a non-null pointer to the host's handle.
    let old = unsafe { *state };
    if state_live(old) {
        // SAFETY: a live state of ours.
        unsafe { *(old as *mut StateBox) = new };
    } else {
        let p = Box::into_raw(Box::new(new));
        registry(&STATES, |s| s.insert(p as usize));
        unsafe { *state = p as fmi2FMUstate };
    }
}

/// The live state behind `state`, with its serialization.
pub(super) fn serialized(inst: &Instance, state: fmi2FMUstate) -> Checked<&'static mut StateBox> {
    if !state_live(state) {
        return fail("not an FMU state of this FMU (NULL or freed)");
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

/// The body of fmi2GetReal and fmi2GetBoolean.
pub(super) unsafe fn get_values<T>(
    inst: &mut Instance,
    function: &str,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut T,
    conv: impl Fn(f64) -> T,
) -> Checked<fmi2Status> {
    let (vr, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(out, n, "value")?) };
    inst.refresh().map_err(Fail::Why)?;
    for (o, &r) in out.iter_mut().zip(vr) {
        *o = conv(inst.get(r, kind, function)?);
    }
    Ok(fmi2OK)
}

/// The body of fmi2SetReal and fmi2SetBoolean.
pub(super) unsafe fn set_values<T: Copy>(
    inst: &mut Instance,
    function: &str,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    vals: *const T,
    conv: impl Fn(T) -> f64,
) -> Checked<fmi2Status> {
    let (vr, vals) = unsafe { (slice(vr, n, "vr")?, slice(vals, n, "value")?) };
    for (&r, &v) in vr.iter().zip(vals) {
        inst.set(r, conv(v), kind, function)?;
    }
    Ok(fmi2OK)
}

/// The models have no Integer and no String variables: any value reference is an error.
pub(super) unsafe fn no_variables(
    vr: *const fmi2ValueReference,
    n: usize,
    what: &str,
) -> Checked<fmi2Status> {
    match unsafe { slice(vr, n, "vr")? }.first() {
        None => Ok(fmi2OK),
        Some(r) => fail(format!(
            "value reference {r} is not a {what} variable (this model has none)"
        )),
    }
}

/// The body of fmi2GetStatus, fmi2GetRealStatus and fmi2GetBooleanStatus: `answer` for the one
/// `kind` each knows, fmi2Discard for the others.
pub(super) unsafe fn status<T>(
    kind: c_int,
    known: fmi2StatusKind,
    value: *mut T,
    answer: T,
) -> Checked<fmi2Status> {
    non_null(value, "value")?;
    if kind != known as c_int {
        return Ok(fmi2Discard);
    }
    unsafe { *value = answer };
    Ok(fmi2OK)
}

// The FMU-state calls, the same in FMI 2.0 and 3.0 (the handle names differ: `what`).

/// Get: snapshot the instance into the host's handle (reused if it is one of ours).
pub(super) unsafe fn get_state(
    inst: &Instance,
    state: *mut fmi2FMUstate,
    what: &str,
) -> Checked<fmi2Status> {
    non_null(state, what)?;
    unsafe { store(state, inst.snapshot()) };
    Ok(fmi2OK)
}

/// Set: restore a live state of this model.
pub(super) fn set_state(inst: &mut Instance, state: fmi2FMUstate) -> Checked<fmi2Status> {
    if !state_live(state) {
        return fail("not an FMU state of this FMU (NULL or freed)");
    }
    // SAFETY: live state of ours.
    let b = unsafe { &*(state as *const StateBox) };
    if b.snapshot.values.len() != inst.values.len() {
        return fail("the state belongs to another model");
    }
    inst.restore(&b.snapshot);
    Ok(fmi2OK)
}

/// Free: a NULL handle is nothing to do; an unknown one is an error.
pub(super) unsafe fn free_state(state: *mut fmi2FMUstate, what: &str) -> Checked<fmi2Status> {
    non_null(state, what)?;
    let s = unsafe { *state };
    if s.is_null() {
        return Ok(fmi2OK);
    }
    if !registry(&STATES, |set| set.remove(&(s as usize))) {
        return fail("not an FMU state of this FMU (already freed?)");
    }
    drop(unsafe { Box::from_raw(s as *mut StateBox) });
    unsafe { *state = std::ptr::null_mut() };
    Ok(fmi2OK)
}

/// The serialized size of a state.
pub(super) unsafe fn serialized_size(
    inst: &Instance,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Checked<fmi2Status> {
    non_null(size, "size")?;
    let b = serialized(inst, state)?;
    unsafe { *size = b.bytes.as_ref().map_or(0, |v| v.len()) };
    Ok(fmi2OK)
}

/// Serialize a state into the host's `size` bytes.
pub(super) unsafe fn serialize_state(
    inst: &Instance,
    state: fmi2FMUstate,
    bytes: *mut u8,
    size: usize,
) -> Checked<fmi2Status> {
    let data = serialized(inst, state)?
        .bytes
        .as_deref()
        .unwrap_or_default();
    if size < data.len() {
        return fail(format!(
            "size {size} is smaller than the state's {} bytes",
            data.len()
        ));
    }
    let out = unsafe { slice_mut(bytes, data.len(), "serializedState")? };
    out.copy_from_slice(data);
    Ok(fmi2OK)
}

/// Deserialize the host's bytes into a state handle.
pub(super) unsafe fn deserialize_state(
    inst: &Instance,
    bytes: *const u8,
    size: usize,
    state: *mut fmi2FMUstate,
    what: &str,
) -> Checked<fmi2Status> {
    non_null(state, what)?;
    let data = unsafe { slice(bytes, size, "serializedState")? };
    let snapshot = inst.deserialize(data).map_err(Fail::Why)?;
    unsafe { store(state, snapshot) };
    Ok(fmi2OK)
}
