//! An FMI 3.0 host in process: an instance of a [`Model`] through
//! `fmi3InstantiateModelExchange` or `fmi3InstantiateCoSimulation`, its log, the FMU states it
//! holds, and every call's status checked.

use std::ffi::c_void;

use gannet_fmu::exports::fmi3::*;
use gannet_fmu::fmi3::*;

use crate::fmu::{Log, Model, check_log, log_of, text};
use crate::state_calls::StateCalls;

unsafe extern "C" fn logger(
    env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    let m = unsafe { text(message) };
    unsafe { log_of(env) }
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(m);
}

/// One instance, with the FMU states it got.
pub struct Host3 {
    pub c: fmi3Instance,
    pub log: Box<Log>,
    pub states: Vec<fmi3FMUState>,
}

/// How an instance is made: co-simulation or model exchange, with event mode, with logging.
#[derive(Clone, Copy)]
pub struct Kind {
    pub co_simulation: bool,
    pub event_mode: bool,
    pub logging: bool,
}

impl Host3 {
    /// An instance of `model` made as `kind` says; `None` if refused.
    pub fn new(model: &Model, kind: Kind) -> Option<Host3> {
        let log = Box::new(Log::default());
        let env = &*log as *const Log as *mut c_void;
        let (name, token, logging) = (c"fuzz".as_ptr(), model.guid.as_ptr(), kind.logging);
        let c = unsafe {
            if kind.co_simulation {
                fmi3InstantiateCoSimulation(
                    name,
                    token,
                    std::ptr::null(),
                    0,
                    logging.into(),
                    kind.event_mode.into(),
                    0,
                    std::ptr::null(),
                    0,
                    env,
                    Some(logger),
                    None,
                )
            } else {
                fmi3InstantiateModelExchange(
                    name,
                    token,
                    std::ptr::null(),
                    0,
                    logging.into(),
                    env,
                    Some(logger),
                )
            }
        };
        check_log("fmi3Instantiate", &log);
        (!c.is_null()).then_some(Host3 {
            c,
            log,
            states: vec![],
        })
    }

    /// A call's status checked as valid, and its log as one line a message; whether it is OK.
    pub fn ok(&self, what: &str, s: fmi3Status) -> bool {
        assert!((0..=4).contains(&(s as i32)), "{what}: status {}", s as i32);
        check_log(what, &self.log);
        s == fmi3Status::fmi3OK
    }

    /// `values` that an OK call handed out, each finite; `Some` (the sequence goes on).
    pub fn values(&self, what: &str, s: fmi3Status, values: &[f64]) -> Option<()> {
        if self.ok(what, s) {
            crate::check::finite(&format!("{what} answered OK"), values);
        }
        Some(())
    }
}

impl Drop for Host3 {
    fn drop(&mut self) {
        for mut s in std::mem::take(&mut self.states) {
            unsafe { fmi3FreeFMUState(self.c, &mut s) };
        }
        fmi3FreeInstance(self.c);
    }
}

impl StateCalls for Host3 {
    type State = fmi3FMUState;
    fn held(&mut self) -> &mut Vec<fmi3FMUState> {
        &mut self.states
    }
    fn none() -> fmi3FMUState {
        std::ptr::null_mut()
    }
    fn get(&mut self) -> Option<fmi3FMUState> {
        let mut st = std::ptr::null_mut();
        self.ok("get state", unsafe { fmi3GetFMUState(self.c, &mut st) })
            .then_some(st)
    }
    fn set(&mut self, st: fmi3FMUState) {
        self.ok("set state", fmi3SetFMUState(self.c, st));
    }
    fn free(&mut self, mut st: fmi3FMUState) {
        self.ok("free state", unsafe { fmi3FreeFMUState(self.c, &mut st) });
    }
    unsafe fn size(&self, st: fmi3FMUState) -> Option<usize> {
        let mut size = 0;
        let s = unsafe { fmi3SerializedFMUStateSize(self.c, st, &mut size) };
        self.ok("state size", s).then_some(size)
    }
    unsafe fn write(&self, st: fmi3FMUState, bytes: &mut [u8]) -> bool {
        let s = unsafe { fmi3SerializeFMUState(self.c, st, bytes.as_mut_ptr(), bytes.len()) };
        self.ok("serialize", s)
    }
    fn read(&mut self, bytes: &[u8]) -> Option<fmi3FMUState> {
        let mut st = std::ptr::null_mut();
        let s = unsafe { fmi3DeserializeFMUState(self.c, bytes.as_ptr(), bytes.len(), &mut st) };
        self.ok("fmi3DeserializeFMUState", s).then_some(st)
    }
}
