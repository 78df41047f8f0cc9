//! The FMU-state calls, the same in FMI 2.0 (FMUstate) and 3.0 (FMUState): get, set, free,
//! serialize and deserialize. A state is a [`Snapshot`] behind a handle of [`STATES`]; the
//! handle's name in the version's words (`what`) is the shell's.

use std::ffi::c_void;

use super::handles::{Checked, STATES, fail, live, registry};
use super::host::{non_null, slice, slice_mut};
use super::instance::Instance;
use super::snapshot::Snapshot;
use super::status::Status;

/// A host's FMU-state handle.
pub type StateHandle = *mut c_void;

/// A snapshot plus its serialization, computed once when the host asks for the size.
struct StateBox {
    snapshot: Snapshot,
    bytes: Option<Vec<u8>>,
}

/// Stores `snapshot` behind the host's handle `*state`: in place if the handle is a live state
/// of ours (as the standard allows), else in a new state.
///
/// # Safety
/// `state` is non-null and points to a state handle.
unsafe fn store(state: *mut StateHandle, snapshot: Snapshot) {
    let new = StateBox {
        snapshot,
        bytes: None,
    };
    // SAFETY: a non-null pointer to the host's handle.
    let old = unsafe { *state };
    if live(&STATES, old) {
        // SAFETY: a live state of ours.
        unsafe { *(old as *mut StateBox) = new };
    } else {
        let p = Box::into_raw(Box::new(new));
        registry(&STATES, |s| s.insert(p as usize));
        unsafe { *state = p as StateHandle };
    }
}

/// The live state behind `state`, with its serialization.
fn serialized(inst: &Instance, state: StateHandle) -> Checked<&'static mut StateBox> {
    if !live(&STATES, state) {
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

/// Get: snapshot the instance into the host's handle (reused if it is one of ours).
///
/// # Safety
/// A non-null `state` points to a state handle.
pub unsafe fn get_state(inst: &Instance, state: *mut StateHandle, what: &str) -> Checked<Status> {
    non_null(state, what)?;
    unsafe { store(state, inst.snapshot()) };
    Ok(Status::Ok)
}

/// Set: restore a live state of this model.
pub fn set_state(inst: &mut Instance, state: StateHandle) -> Checked<Status> {
    if !live(&STATES, state) {
        return fail("not an FMU state of this FMU (NULL or freed)");
    }
    // SAFETY: live state of ours.
    let b = unsafe { &*(state as *const StateBox) };
    if b.snapshot.values.len() != inst.values.len() {
        return fail("the state belongs to another model");
    }
    inst.restore(&b.snapshot);
    Ok(Status::Ok)
}

/// Free: a NULL handle is nothing to do; an unknown one is an error.
///
/// # Safety
/// A non-null `state` points to a state handle.
pub unsafe fn free_state(state: *mut StateHandle, what: &str) -> Checked<Status> {
    non_null(state, what)?;
    let s = unsafe { *state };
    if s.is_null() {
        return Ok(Status::Ok);
    }
    if !registry(&STATES, |set| set.remove(&(s as usize))) {
        return fail("not an FMU state of this FMU (already freed?)");
    }
    drop(unsafe { Box::from_raw(s as *mut StateBox) });
    unsafe { *state = std::ptr::null_mut() };
    Ok(Status::Ok)
}

/// The serialized size of a state.
///
/// # Safety
/// A non-null `size` points to a size_t.
pub unsafe fn serialized_size(
    inst: &Instance,
    state: StateHandle,
    size: *mut usize,
) -> Checked<Status> {
    non_null(size, "size")?;
    let b = serialized(inst, state)?;
    unsafe { *size = b.bytes.as_ref().map_or(0, |v| v.len()) };
    Ok(Status::Ok)
}

/// Serialize a state into the host's `size` bytes.
///
/// # Safety
/// A non-null `bytes` points to `size` bytes.
pub unsafe fn serialize_state(
    inst: &Instance,
    state: StateHandle,
    bytes: *mut u8,
    size: usize,
) -> Checked<Status> {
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
    Ok(Status::Ok)
}

/// Deserialize the host's bytes into a state handle.
///
/// # Safety
/// A non-null `bytes` points to `size` bytes, a non-null `state` to a state handle.
pub unsafe fn deserialize_state(
    inst: &Instance,
    bytes: *const u8,
    size: usize,
    state: *mut StateHandle,
    what: &str,
) -> Checked<Status> {
    non_null(state, what)?;
    let data = unsafe { slice(bytes, size, "serializedState")? };
    let snapshot = inst.deserialize(data).map_err(super::handles::Fail::Why)?;
    unsafe { store(state, snapshot) };
    Ok(Status::Ok)
}
