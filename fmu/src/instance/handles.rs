//! The handles the host holds: instances and FMU states handed out and not yet freed (a pointer
//! not among them is refused instead of dereferenced), and [`guard`], which runs a function's
//! body on a live instance in the states that allow it, catching panics and logging why a call
//! failed. Nothing panics across the C boundary.

use std::collections::HashSet;
use std::ffi::c_void;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;

use super::instance::Instance;
use super::state::ModelState;
use super::status::Status;

/// A set of live handles, by address.
pub type Registry = Mutex<Option<HashSet<usize>>>;

/// Instances handed out and not yet freed.
pub static INSTANCES: Registry = Mutex::new(None);
/// FMU states handed out and not yet freed.
pub static STATES: Registry = Mutex::new(None);

/// Run `f` on the set `set`.
pub fn registry(set: &Registry, f: impl FnOnce(&mut HashSet<usize>) -> bool) -> bool {
    let mut g = set.lock().unwrap_or_else(|e| e.into_inner());
    f(g.get_or_insert_with(HashSet::new))
}

/// Whether `p` is a live handle of `set`.
pub fn live(set: &Registry, p: *mut c_void) -> bool {
    !p.is_null() && registry(set, |s| s.contains(&(p as usize)))
}

/// Hand out a new instance: its handle.
pub fn register(inst: Box<Instance>) -> *mut c_void {
    let p = Box::into_raw(inst);
    registry(&INSTANCES, |s| s.insert(p as usize));
    p as *mut c_void
}

/// fmiFreeInstance: free a live instance; anything else is ignored.
pub fn free_instance(c: *mut c_void) {
    if !c.is_null() && registry(&INSTANCES, |s| s.remove(&(c as usize))) {
        // SAFETY: it was live and is now out of the registry: freed exactly once.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance) }));
    }
}

/// Why a function's body stopped: a message for [`guard`] to log after the function's name, or
/// the status of an error already logged (by the state machine or a variable's check).
pub enum Fail {
    /// Log this after the function's name, answer Error.
    Why(String),
    /// Already logged: answer this.
    Logged(Status),
}

impl From<Status> for Fail {
    fn from(s: Status) -> Self {
        Fail::Logged(s)
    }
}

/// What a body answers: a status, or why it failed.
pub type Checked<T> = Result<T, Fail>;

/// Stop the body, saying why.
pub fn fail<T>(why: impl Into<String>) -> Checked<T> {
    Err(Fail::Why(why.into()))
}

/// Run `f` on the instance behind `c` if `function` is allowed now, catching a panic; log why it
/// failed.
pub fn guard(
    c: *mut c_void,
    function: &str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> Checked<Status>,
) -> Status {
    if !live(&INSTANCES, c) {
        return Status::Error;
    }
    let ptr = c as *mut Instance;
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` is a live instance created by an instantiate function, used by one thread
        // at a time.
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

/// The answer of a function this FMU does not provide (`why`: the capability flag saying so).
pub fn unsupported(inst: &Instance, function: &str, why: &str) -> Checked<Status> {
    let s = inst.error(&format!("{function} is not supported ({why})"));
    Err(Fail::Logged(s))
}
