//! A minimal FMI host over the exported C functions, capturing the log.
#![allow(dead_code)]

pub mod xml;

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use gannet_fmu::exports::*;
use gannet_fmu::fmi2::*;
use gannet_fmu::models::Package;

/// A host logger. The C type is variadic; gannet always passes ("%s", message), which on the
/// x86_64 and aarch64 C ABIs arrives in the same registers as this fixed-argument function.
unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    fmt: fmi2String,
    msg: *const c_char,
) {
    let log = unsafe { &*(env as *const Mutex<Vec<String>>) };
    let fmt = unsafe { CStr::from_ptr(fmt) }
        .to_string_lossy()
        .into_owned();
    assert_eq!(fmt, "%s", "messages go through a %s format");
    let cat = unsafe { CStr::from_ptr(category) }
        .to_string_lossy()
        .into_owned();
    let m = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    log.lock()
        .unwrap()
        .push(format!("[{status:?}] [{cat}] {m}"));
}

pub fn callbacks(log: &Mutex<Vec<String>>) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe {
            std::mem::transmute::<*const c_void, fmi2CallbackLoggerFn>(logger as *const c_void)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const _ as *mut c_void,
    }
}

pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Mutex<Vec<String>>>,
    pub names: Vec<String>,
}

pub const ME: i32 = 0;
pub const CS: i32 = 1;

impl Fmu {
    pub fn new(package: &Package, kind: i32) -> Fmu {
        Self::try_at(package, kind, c"file:///tmp")
            .unwrap_or_else(|log| panic!("instantiate failed: {log:?}"))
    }

    /// Instantiated with the resource location `resources` (a URI); the log if it fails.
    pub fn try_at(package: &Package, kind: i32, resources: &CStr) -> Result<Fmu, Vec<String>> {
        let log = Box::new(Mutex::new(vec![]));
        let cb = callbacks(&log);
        let guid = CString::new(gannet_fmu::description::guid(
            package.model.info(),
            package.segments,
        ))
        .unwrap();
        let c = unsafe {
            fmi2Instantiate(
                c"test".as_ptr(),
                kind,
                guid.as_ptr(),
                resources.as_ptr(),
                &cb,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(log.lock().unwrap().clone());
        }
        let names = package
            .model
            .info()
            .variables
            .iter()
            .map(|v| v.name.clone())
            .collect();
        Ok(Fmu { c, log, names })
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no variable {name}")) as u32
    }

    pub fn set(&self, name: &str, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &self.vr(name), 1, &v) }
    }

    pub fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        let b: fmi2Boolean = v.into();
        unsafe { fmi2SetBoolean(self.c, &self.vr(name), 1, &b) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &self.vr(name), 1, &mut v) };
        assert_eq!(s, fmi2Status::fmi2OK, "get {name}: {:?}", self.log());
        v
    }

    pub fn init(&self, start: f64, tol: Option<f64>) -> fmi2Status {
        assert_eq!(
            fmi2SetupExperiment(
                self.c,
                tol.is_some() as i32,
                tol.unwrap_or(0.0),
                start,
                0,
                0.0
            ),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(self.c), fmi2Status::fmi2OK);
        fmi2ExitInitializationMode(self.c)
    }

    pub fn log(&self) -> Vec<String> {
        self.log.lock().unwrap().clone()
    }

    pub fn last_log(&self) -> String {
        self.log().last().cloned().unwrap_or_default()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        fmi2FreeInstance(self.c);
    }
}
