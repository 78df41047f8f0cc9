//! The FMU instances the FMI harnesses make in process, through the exported C functions of
//! gannet-fmu linked as a Rust library (as fmu/tests do): which model, its GUID (the
//! instantiation token), its sizes, and the log its messages go to, checked after each call.

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use gannet_fmu::models::{Package, packages};

use crate::check;

/// The messages an instance logged since the last check.
pub type Log = Mutex<Vec<String>>;

/// The model an instance runs, and what a host knows of it from its modelDescription.
pub struct Model {
    pub package: Package,
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0).
    pub guid: CString,
    /// Continuous states, event indicators and variables (value references 0..variables).
    pub states: usize,
    pub indicators: usize,
    pub variables: usize,
}

/// Model `choice`: 0 WaterEntryForce, 1 to 3 SegmentedProjectile of that many segments.
pub fn model(choice: usize) -> Model {
    let package = match choice % 4 {
        0 => packages(1).expect("the force law").remove(0),
        n => packages(n)
            .expect("a projectile")
            .pop()
            .expect("a projectile"),
    };
    let info = package.model.info();
    let guid = gannet_fmu::description::guid(info, package.segments);
    Model {
        guid: CString::new(guid).expect("a GUID without NUL"),
        states: info.states.len(),
        indicators: info.event_indicators,
        variables: info.variables.len(),
        package,
    }
}

/// The messages logged since the last call, each one line and not empty; the log emptied.
pub fn check_log(what: &str, log: &Log) {
    let mut messages = log.lock().unwrap_or_else(|e| e.into_inner());
    for m in messages.drain(..) {
        check::one_line(what, &m);
    }
}

/// A C string the FMU handed out, as text.
///
/// # Safety
/// `s` is NULL or a C string.
pub unsafe fn text(s: *const c_char) -> String {
    if s.is_null() {
        return String::new();
    }
    unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
}

/// The log behind a host environment pointer.
///
/// # Safety
/// `env` is the `&Log` the harness passed at instantiation.
pub unsafe fn log_of<'a>(env: *mut c_void) -> &'a Log {
    unsafe { &*(env as *const Log) }
}
