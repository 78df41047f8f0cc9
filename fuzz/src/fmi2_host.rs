//! An FMI 2.0 host in process: an instance of a [`Model`] through
//! `fmi2Instantiate`, its log, the FMU states it holds, and every call's status checked.

use std::ffi::{c_char, c_void};

use gannet_fmu::exports::*;
use gannet_fmu::fmi2::*;

use crate::fmu::{Log, Model, check_log, log_of, text};
use crate::state_calls::StateCalls;

/// The host logger. The C type is variadic; gannet always passes ("%s", message), which on the
/// x86_64 and aarch64 C ABIs arrives in the same registers as this fixed-argument function (as
/// in fmu/tests/common).
unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _fmt: fmi2String,
    message: *const c_char,
) {
    let m = unsafe { text(message) };
    unsafe { log_of(env) }
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(m);
}

/// One instance, with the FMU states it got.
pub struct Host2 {
    pub c: fmi2Component,
    pub log: Box<Log>,
    pub states: Vec<fmi2FMUstate>,
}

impl Host2 {
    /// An instance of `model` (`kind` 0 model exchange, 1 co-simulation); `None` if refused.
    pub fn new(model: &Model, kind: i32, logging: bool) -> Option<Host2> {
        let log = Box::new(Log::default());
        let callbacks = fmi2CallbackFunctions {
            // SAFETY: see `logger`.
            logger: Some(unsafe {
                std::mem::transmute::<*const c_void, fmi2CallbackLoggerFn>(logger as *const c_void)
            }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        };
        let c = unsafe {
            fmi2Instantiate(
                c"fuzz".as_ptr(),
                kind,
                model.guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                &callbacks,
                0,
                logging.into(),
            )
        };
        check_log("fmi2Instantiate", &log);
        (!c.is_null()).then_some(Host2 {
            c,
            log,
            states: vec![],
        })
    }

    /// A call's status checked as valid, and its log as one line a message; whether it is OK.
    pub fn ok(&self, what: &str, s: fmi2Status) -> bool {
        assert!((0..=5).contains(&(s as i32)), "{what}: status {}", s as i32);
        check_log(what, &self.log);
        s == fmi2Status::fmi2OK
    }

    /// `values` that an OK call handed out, each finite; `Some` (the sequence goes on).
    pub fn values(&self, what: &str, s: fmi2Status, values: &[f64]) -> Option<()> {
        if self.ok(what, s) {
            crate::check::finite(&format!("{what} answered OK"), values);
        }
        Some(())
    }
}

impl Drop for Host2 {
    fn drop(&mut self) {
        for mut s in std::mem::take(&mut self.states) {
            unsafe { fmi2FreeFMUstate(self.c, &mut s) };
        }
        fmi2FreeInstance(self.c);
    }
}

impl StateCalls for Host2 {
    type State = fmi2FMUstate;
    fn held(&mut self) -> &mut Vec<fmi2FMUstate> {
        &mut self.states
    }
    fn none() -> fmi2FMUstate {
        std::ptr::null_mut()
    }
    fn get(&mut self) -> Option<fmi2FMUstate> {
        let mut st = std::ptr::null_mut();
        self.ok("get state", unsafe { fmi2GetFMUstate(self.c, &mut st) })
            .then_some(st)
    }
    fn set(&mut self, st: fmi2FMUstate) {
        self.ok("set state", fmi2SetFMUstate(self.c, st));
    }
    fn free(&mut self, mut st: fmi2FMUstate) {
        self.ok("free state", unsafe { fmi2FreeFMUstate(self.c, &mut st) });
    }
    unsafe fn size(&self, st: fmi2FMUstate) -> Option<usize> {
        let mut size = 0;
        let s = unsafe { fmi2SerializedFMUstateSize(self.c, st, &mut size) };
        self.ok("state size", s).then_some(size)
    }
    unsafe fn write(&self, st: fmi2FMUstate, bytes: &mut [u8]) -> bool {
        let s = unsafe {
            fmi2SerializeFMUstate(self.c, st, bytes.as_mut_ptr() as *mut fmi2Byte, bytes.len())
        };
        self.ok("serialize", s)
    }
    fn read(&mut self, bytes: &[u8]) -> Option<fmi2FMUstate> {
        let mut st = std::ptr::null_mut();
        let s = unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut st,
            )
        };
        self.ok("fmi2DeSerializeFMUstate", s).then_some(st)
    }
}
