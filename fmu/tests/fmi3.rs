//! The FMI 3.0 functions as a host calls them: the FMI 2.0 bad-call tests against the 3.0
//! interface (calls out of order, NULLs, unknown value references, bad values, garbage FMU
//! states), event mode, FMU states, directional and adjoint derivatives, dependencies, and the
//! checked-in 3.0 descriptions.

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use gannet_fmu::description3::{self, indicator_vr, time_vr};
use gannet_fmu::exports::fmi3::*;
use gannet_fmu::fmi3::fmi3Status::{fmi3Error, fmi3OK, fmi3Warning};
use gannet_fmu::fmi3::*;
use gannet_fmu::models::{Package, packages};

fn projectile(n: usize) -> Package {
    packages(n).unwrap().pop().unwrap()
}
fn force() -> Package {
    packages(2).unwrap().remove(0)
}

unsafe extern "C" fn logger(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    msg: fmi3String,
) {
    let log = unsafe { &*(env as *const Mutex<Vec<String>>) };
    let cat = unsafe { CStr::from_ptr(category) }.to_string_lossy();
    let m = unsafe { CStr::from_ptr(msg) }.to_string_lossy();
    log.lock()
        .unwrap()
        .push(format!("[{status:?}] [{cat}] {m}"));
}

struct Fmu3 {
    c: fmi3Instance,
    log: Box<Mutex<Vec<String>>>,
    names: Vec<String>,
}

const ME: bool = false;
const CS: bool = true;

fn token(p: &Package) -> CString {
    CString::new(gannet_fmu::description::guid(p.model.info(), p.segments)).unwrap()
}

impl Fmu3 {
    fn with(p: &Package, cs: bool, event_mode: bool) -> Fmu3 {
        Self::at(p, cs, event_mode, std::ptr::null()).unwrap_or_else(|log| panic!("{log:?}"))
    }
    /// Instantiated with the resource path `resources` (NULL or a C string); the log if not.
    fn at(
        p: &Package,
        cs: bool,
        event_mode: bool,
        resources: *const c_char,
    ) -> Result<Fmu3, Vec<String>> {
        let log = Box::new(Mutex::new(vec![]));
        let env = &*log as *const _ as *mut c_void;
        let token = token(p);
        let c = unsafe {
            if cs {
                fmi3InstantiateCoSimulation(
                    c"t3".as_ptr(),
                    token.as_ptr(),
                    resources,
                    0,
                    0,
                    event_mode as u8,
                    0,
                    std::ptr::null(),
                    0,
                    env,
                    Some(logger),
                    None,
                )
            } else {
                fmi3InstantiateModelExchange(
                    c"t3".as_ptr(),
                    token.as_ptr(),
                    resources,
                    0,
                    0,
                    env,
                    Some(logger),
                )
            }
        };
        if c.is_null() {
            return Err(log.lock().unwrap().clone());
        }
        let names = p
            .model
            .info()
            .variables
            .iter()
            .map(|v| v.name.clone())
            .collect();
        Ok(Fmu3 { c, log, names })
    }
    fn new(p: &Package, cs: bool) -> Fmu3 {
        Self::with(p, cs, false)
    }
    fn vr(&self, name: &str) -> u32 {
        self.names.iter().position(|n| n == name).unwrap() as u32
    }
    fn set(&self, name: &str, v: f64) -> fmi3Status {
        unsafe { fmi3SetFloat64(self.c, &self.vr(name), 1, &v, 1) }
    }
    fn get_vr(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        let s = unsafe { fmi3GetFloat64(self.c, &vr, 1, &mut v, 1) };
        assert_eq!(s, fmi3OK, "{:?}", self.log());
        v
    }
    fn get(&self, name: &str) -> f64 {
        self.get_vr(self.vr(name))
    }
    fn init(&self, tol: Option<f64>) -> fmi3Status {
        let s = fmi3EnterInitializationMode(
            self.c,
            tol.is_some() as u8,
            tol.unwrap_or(0.0),
            0.0,
            0,
            0.0,
        );
        assert_eq!(s, fmi3OK, "{:?}", self.log());
        fmi3ExitInitializationMode(self.c)
    }
    fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe { fmi3DoStep(self.c, t, h, 0, &mut ev, &mut term, &mut early, &mut last) };
        if s == fmi3OK {
            assert!(!ev && !term && !early && last == t + h);
        }
        s
    }
    fn log(&self) -> Vec<String> {
        self.log.lock().unwrap().clone()
    }
    fn last_log(&self) -> String {
        self.log().last().cloned().unwrap_or_default()
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        fmi3FreeInstance(self.c);
    }
}

#[test]
fn instantiate_refuses_bad_tokens_and_scheduled_execution() {
    let log = Mutex::new(Vec::<String>::new());
    let env = &log as *const _ as *mut c_void;
    let me = |name: *const c_char, token: *const c_char| unsafe {
        fmi3InstantiateModelExchange(name, token, std::ptr::null(), 0, 0, env, Some(logger))
    };
    assert!(me(c"x".as_ptr(), c"{wrong}".as_ptr()).is_null());
    assert!(
        log.lock()
            .unwrap()
            .last()
            .unwrap()
            .contains("instantiationToken {wrong} does not match")
    );
    let good = token(&force());
    assert!(me(std::ptr::null(), good.as_ptr()).is_null());
    assert!(
        log.lock()
            .unwrap()
            .last()
            .unwrap()
            .contains("instanceName is NULL")
    );
    assert!(me(c"x".as_ptr(), std::ptr::null()).is_null());
    // Without a logger (allowed in 3.0) it works and stays silent.
    let quiet = unsafe {
        fmi3InstantiateModelExchange(
            c"q".as_ptr(),
            good.as_ptr(),
            std::ptr::null(),
            0,
            1,
            env,
            None,
        )
    };
    assert!(!quiet.is_null());
    assert_eq!(do_step_on(quiet), fmi3Error);
    fmi3FreeInstance(quiet);
    let se = unsafe {
        fmi3InstantiateScheduledExecution(
            c"s".as_ptr(),
            good.as_ptr(),
            std::ptr::null(),
            0,
            0,
            env,
            Some(logger),
            None,
            None,
            None,
        )
    };
    assert!(se.is_null());
    assert!(
        log.lock()
            .unwrap()
            .last()
            .unwrap()
            .contains("scheduled execution is not supported")
    );
    // Null and foreign instances are refused, not dereferenced.
    assert_eq!(fmi3Terminate(std::ptr::null_mut()), fmi3Error);
    assert_eq!(fmi3Terminate(0x1234usize as fmi3Instance), fmi3Error);
    fmi3FreeInstance(std::ptr::null_mut());
    assert_eq!(unsafe { CStr::from_ptr(fmi3GetVersion()) }, c"3.0");
}

/// A DoStep on a model-exchange instance.
fn do_step_on(c: fmi3Instance) -> fmi3Status {
    let (mut a, mut b, mut e, mut l) = (false, false, false, 0.0);
    unsafe { fmi3DoStep(c, 0.0, 1e-3, 0, &mut a, &mut b, &mut e, &mut l) }
}

#[test]
fn calls_out_of_order_are_errors_with_a_log() {
    let f = Fmu3::new(&projectile(2), CS);
    assert_eq!(f.step(0.0, 1e-3), fmi3Error);
    assert!(
        f.last_log()
            .contains("fmi3DoStep is not allowed in state Instantiated"),
        "{}",
        f.last_log()
    );
    assert_eq!(fmi3ExitInitializationMode(f.c), fmi3Error);
    let mut dx = [0.0; 8];
    assert_eq!(
        unsafe { fmi3GetContinuousStateDerivatives(f.c, dx.as_mut_ptr(), 8) },
        fmi3Error
    );
    assert_eq!(f.init(None), fmi3OK);
    assert_eq!(
        fmi3EnterContinuousTimeMode(f.c),
        fmi3Error,
        "a model-exchange call on co-simulation"
    );
    assert_eq!(fmi3EnterEventMode(f.c), fmi3Error, "eventModeUsed = false");
    assert!(
        f.last_log().contains("eventModeUsed = false"),
        "{}",
        f.last_log()
    );
    assert_eq!(
        fmi3EnterInitializationMode(f.c, 0, 0.0, 0.0, 0, 0.0),
        fmi3Error
    );
    assert_eq!(f.step(0.5, 1e-3), fmi3Error, "wrong communication point");
    assert!(f.last_log().contains("currentCommunicationPoint"));
    assert_eq!(f.step(0.0, -1.0), fmi3Error);
    let null = unsafe {
        fmi3DoStep(
            f.c,
            0.0,
            1e-3,
            0,
            std::ptr::null_mut(),
            &mut false,
            &mut false,
            &mut 0.0,
        )
    };
    assert_eq!(null, fmi3Error);
    assert!(f.last_log().contains("eventHandlingNeeded is NULL"));
    assert_eq!(f.step(0.0, 1e-3), fmi3OK);
    assert_eq!(fmi3Terminate(f.c), fmi3OK);
    assert_eq!(f.step(1e-3, 1e-3), fmi3Error);
    assert!(f.last_log().contains("not allowed in state Terminated"));
    assert_eq!(fmi3Reset(f.c), fmi3OK);
    assert_eq!(f.init(None), fmi3OK, "reset goes back to Instantiated");
    // Model exchange: continuous-time calls only in continuous-time mode.
    let m = Fmu3::new(&projectile(2), ME);
    assert_eq!(update_discrete_states(&m), fmi3Error, "not in Instantiated");
    assert_eq!(m.init(None), fmi3OK);
    let x = [0.0; 8];
    assert_eq!(
        unsafe { fmi3SetContinuousStates(m.c, x.as_ptr(), 8) },
        fmi3Error
    );
    assert!(
        m.last_log().contains("not allowed in state EventMode"),
        "{}",
        m.last_log()
    );
    assert_eq!(
        fmi3EnterStepMode(m.c),
        fmi3Error,
        "a co-simulation call on model exchange"
    );
    assert_eq!(update_discrete_states(&m), fmi3OK);
    assert_eq!(fmi3EnterContinuousTimeMode(m.c), fmi3OK);
    assert_eq!(
        update_discrete_states(&m),
        fmi3Error,
        "not in continuous-time mode"
    );
    assert_eq!(
        unsafe { fmi3SetContinuousStates(m.c, x.as_ptr(), 7) },
        fmi3Error
    );
    assert!(m.last_log().contains("nContinuousStates = 7"));
    assert_eq!(fmi3SetTime(m.c, f64::NAN), fmi3Error);
    assert_eq!(fmi3EnterConfigurationMode(m.c), fmi3Error);
    assert!(m.last_log().contains("not supported"));
}

fn update_discrete_states(f: &Fmu3) -> fmi3Status {
    let (mut a, mut b, mut c, mut d, mut e, mut t) = (true, true, true, true, true, f64::NAN);
    let s =
        unsafe { fmi3UpdateDiscreteStates(f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t) };
    if s == fmi3OK {
        assert!(!(a || b || c || d || e));
    }
    s
}

#[test]
fn bad_values_name_the_variable_and_its_range() {
    let f = Fmu3::new(&projectile(2), ME);
    assert_eq!(f.set("beta_deg", 95.0), fmi3Error);
    let l = f.last_log();
    assert!(l.contains("beta_deg = 95") && l.contains("[5, 85]"), "{l}");
    assert_eq!(f.set("k[1]", f64::NAN), fmi3Error);
    assert!(f.last_log().contains("k[1] = NaN"), "{}", f.last_log());
    assert_eq!(f.set("S", 1.0), fmi3Error, "outputs cannot be set");
    let v = 0.0;
    assert_eq!(unsafe { fmi3SetFloat64(f.c, &9999, 1, &v, 1) }, fmi3Error);
    assert!(f.last_log().contains("unknown value reference 9999"));
    assert_eq!(
        unsafe { fmi3SetFloat64(f.c, std::ptr::null(), 1, &v, 1) },
        fmi3Error
    );
    assert_eq!(unsafe { fmi3SetFloat64(f.c, &0, 1, &v, 2) }, fmi3Error);
    assert!(f.last_log().contains("nValues = 2"));
    let info = projectile(2).model.info().clone();
    let t = time_vr(&info) as u32;
    assert_eq!(unsafe { fmi3SetFloat64(f.c, &t, 1, &v, 1) }, fmi3Error);
    assert!(f.last_log().contains("fmi3SetTime"));
    assert_eq!(f.init(None), fmi3OK);
    let mut out = 0.0;
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, &0, 1, std::ptr::null_mut(), 1) },
        fmi3Error
    );
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, &9999, 1, &mut out, 1) },
        fmi3Error
    );
    assert_eq!(unsafe { fmi3GetInt32(f.c, &0, 1, &mut 0, 1) }, fmi3Error);
    assert!(
        f.last_log().contains("not a Int32 variable"),
        "{}",
        f.last_log()
    );
    assert_eq!(
        unsafe { fmi3GetInt32(f.c, std::ptr::null(), 0, std::ptr::null_mut(), 0) },
        fmi3OK
    );
    assert_eq!(unsafe { fmi3GetClock(f.c, &0, 1, &mut false) }, fmi3Error);
    assert_eq!(
        f.set("U0", 4.0),
        fmi3Error,
        "fixed parameters are frozen after initialization"
    );
    assert!(f.last_log().contains("fixed parameter"));
    // The time and the event indicators read as variables.
    assert_eq!(f.get_vr(t), 0.0);
    let z1 = f.get_vr(indicator_vr(&info, 0) as u32);
    let law = gannet_core::law::WaterEntryLaw::paper(
        gannet_core::nose::Nose::paper(60.0),
        gannet_core::law::Water::default(),
    )
    .unwrap();
    assert_eq!(z1, 0.0 - law.peak_depth());
    let mut ni = 0usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfEventIndicators(f.c, &mut ni) },
        fmi3OK
    );
    assert_eq!(ni, 3);
    // A Boolean: any nonzero byte is true; the other types have no variables.
    let g = Fmu3::new(&force(), CS);
    let b = g.vr("use_paper_fit");
    assert_eq!(unsafe { fmi3SetBoolean(g.c, &b, 1, &7u8, 1) }, fmi3OK);
    g.set("C_ds", 0.5);
    assert_eq!(
        g.init(None),
        fmi3Warning,
        "a C_ds of its own is unused while the paper's fit is on"
    );
    assert!(
        g.last_log().contains("C_ds") && g.last_log().contains("not used"),
        "{}",
        g.last_log()
    );
    let mut on = false;
    assert_eq!(unsafe { fmi3GetBoolean(g.c, &b, 1, &mut on, 1) }, fmi3OK);
    assert!(on);
    // A percent sign in a message is safe.
    assert_eq!(
        unsafe { fmi3SetDebugLogging(g.c, 1, 1, [c"%s%n".as_ptr()].as_ptr()) },
        fmi3Error
    );
    assert!(g.last_log().contains("%s%n"));
}

fn run_cs(f: &Fmu3, from: f64, steps: usize, h: f64) -> Vec<u64> {
    let mut out = vec![];
    for k in 0..steps {
        assert_eq!(f.step(from + k as f64 * h, h), fmi3OK, "{:?}", f.log());
        for name in ["S", "C_body", "C_nose", "x[1]", "v[2]", "W_drag"] {
            out.push(f.get(name).to_bits());
        }
    }
    out
}

#[test]
fn fmu_states_and_garbage_states() {
    let f = Fmu3::new(&projectile(2), CS);
    assert_eq!(f.init(Some(1e-8)), fmi3OK);
    run_cs(&f, 0.0, 10, 1e-4);
    let mut st: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(f.c, &mut st) }, fmi3OK);
    let first = run_cs(&f, 1e-3, 30, 1e-4);
    assert_eq!(fmi3SetFMUState(f.c, st), fmi3OK);
    assert_eq!(run_cs(&f, 1e-3, 30, 1e-4), first, "set back: bit-identical");
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi3SerializedFMUStateSize(f.c, st, &mut size) },
        fmi3OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(f.c, st, bytes.as_mut_ptr(), size) },
        fmi3OK
    );
    assert_eq!(
        unsafe { fmi3SerializeFMUState(f.c, st, bytes.as_mut_ptr(), size - 1) },
        fmi3Error
    );
    let g = Fmu3::new(&projectile(2), CS);
    let mut st2: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, bytes.as_ptr(), size, &mut st2) },
        fmi3OK
    );
    assert_eq!(fmi3SetFMUState(g.c, st2), fmi3OK);
    assert_eq!(
        run_cs(&g, 1e-3, 30, 1e-4),
        first,
        "deserialized: bit-identical"
    );
    let h = Fmu3::new(&force(), CS);
    let mut junk: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(h.c, bytes.as_ptr(), size, &mut junk) },
        fmi3Error
    );
    assert!(
        h.last_log().contains("not a state of WaterEntryForce"),
        "{}",
        h.last_log()
    );
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(h.c, b"{junk".as_ptr(), 5, &mut junk) },
        fmi3Error
    );
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(h.c, std::ptr::null(), 5, &mut junk) },
        fmi3Error
    );
    assert!(junk.is_null());
    assert_eq!(unsafe { fmi3FreeFMUState(f.c, &mut st) }, fmi3OK);
    assert!(st.is_null());
    assert_eq!(unsafe { fmi3FreeFMUState(g.c, &mut st2) }, fmi3OK);
    let mut dangling = 0x1234usize as fmi3FMUState;
    assert_eq!(fmi3SetFMUState(f.c, dangling), fmi3Error);
    assert_eq!(unsafe { fmi3FreeFMUState(f.c, &mut dangling) }, fmi3Error);
    assert_eq!(
        unsafe { fmi3SerializedFMUStateSize(f.c, dangling, &mut size) },
        fmi3Error
    );
}

#[test]
fn co_simulation_with_event_mode_matches_without() {
    let plain = Fmu3::new(&projectile(2), CS);
    assert_eq!(plain.init(None), fmi3OK);
    let ev = Fmu3::with(&projectile(2), CS, true);
    assert_eq!(ev.init(None), fmi3OK);
    assert_eq!(
        ev.step(0.0, 1e-4),
        fmi3Error,
        "in event mode after initialization"
    );
    assert_eq!(update_discrete_states(&ev), fmi3OK);
    assert_eq!(fmi3EnterStepMode(ev.c), fmi3OK);
    let h = 1e-4;
    let run = |f: &Fmu3, ks: std::ops::Range<usize>| -> Vec<u64> {
        let mut out = vec![];
        for k in ks {
            assert_eq!(f.step(k as f64 * h, h), fmi3OK, "{:?}", f.log());
            out.extend(["S", "C_body", "v[2]"].map(|n| f.get(n).to_bits()));
        }
        out
    };
    let a = run(&plain, 0..20);
    let mut b = run(&ev, 0..10);
    assert_eq!(fmi3EnterEventMode(ev.c), fmi3OK);
    assert_eq!(update_discrete_states(&ev), fmi3OK);
    assert_eq!(fmi3EnterStepMode(ev.c), fmi3OK);
    b.extend(run(&ev, 10..20));
    assert_eq!(a, b);
}

#[test]
fn model_exchange_derivatives_are_the_core_right_hand_side() {
    let p = projectile(3);
    let f = Fmu3::new(&p, ME);
    assert_eq!(f.init(None), fmi3OK);
    assert_eq!(update_discrete_states(&f), fmi3OK);
    assert_eq!(fmi3EnterContinuousTimeMode(f.c), fmi3OK);
    let mut nx = 0usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfContinuousStates(f.c, &mut nx) },
        fmi3OK
    );
    assert_eq!(nx, 10);
    let mut x = vec![0.0; nx];
    assert_eq!(
        unsafe { fmi3GetContinuousStates(f.c, x.as_mut_ptr(), nx) },
        fmi3OK
    );
    x[2] = 0.004;
    x[1] = 0.001;
    assert_eq!(
        unsafe { fmi3SetContinuousStates(f.c, x.as_ptr(), nx) },
        fmi3OK
    );
    assert_eq!(fmi3SetTime(f.c, 1e-3), fmi3OK);
    let mut dx = vec![0.0; nx];
    assert_eq!(
        unsafe { fmi3GetContinuousStateDerivatives(f.c, dx.as_mut_ptr(), nx) },
        fmi3OK
    );
    let law = gannet_core::law::WaterEntryLaw::paper(
        gannet_core::nose::Nose::paper(60.0),
        gannet_core::law::Water::default(),
    )
    .unwrap();
    let proj = gannet_core::projectile::Projectile::new(
        gannet_core::chain::Chain {
            masses: (0..3).map(|i| f.get(&format!("m[{}]", i + 1))).collect(),
            stiffness: (0..2).map(|i| f.get(&format!("k[{}]", i + 1))).collect(),
            damping: (0..2).map(|i| f.get(&format!("c[{}]", i + 1))).collect(),
        },
        law,
    )
    .unwrap();
    let mut want = vec![0.0; nx];
    proj.derivatives(&x, &mut want);
    assert_eq!(dx, want);
    let info = p.model.info().clone();
    assert_eq!(f.get_vr(time_vr(&info) as u32), 1e-3);
    let mut ev = [0.0; 3];
    assert_eq!(
        unsafe { fmi3GetEventIndicators(f.c, ev.as_mut_ptr(), 3) },
        fmi3OK
    );
    assert_eq!(ev[0], 0.004 - law.peak_depth());
    assert_eq!(f.get_vr(indicator_vr(&info, 0) as u32), ev[0]);
    let (mut enter, mut term) = (true, true);
    assert_eq!(
        unsafe { fmi3CompletedIntegratorStep(f.c, 1, &mut enter, &mut term) },
        fmi3OK
    );
    assert!(!enter && !term);
    assert_eq!(fmi3EnterEventMode(f.c), fmi3OK);
    assert_eq!(fmi3Terminate(f.c), fmi3OK);
}

#[test]
fn directional_and_adjoint_derivatives_are_transposes() {
    let p = projectile(3);
    let info = p.model.info().clone();
    let f = Fmu3::new(&p, ME);
    assert_eq!(f.init(None), fmi3OK);
    assert_eq!(fmi3EnterContinuousTimeMode(f.c), fmi3OK);
    let mut x = vec![0.0; 10];
    assert_eq!(
        unsafe { fmi3GetContinuousStates(f.c, x.as_mut_ptr(), 10) },
        fmi3OK
    );
    for (i, s) in x.iter_mut().take(3).enumerate() {
        *s = 0.02 - 1e-4 * i as f64;
    }
    assert_eq!(
        unsafe { fmi3SetContinuousStates(f.c, x.as_ptr(), 10) },
        fmi3OK
    );
    let knowns: Vec<u32> = info.states.iter().map(|&s| s as u32).collect();
    let unknowns: Vec<u32> = info
        .derivatives
        .iter()
        .map(|&d| d as u32)
        .chain([f.vr("C_body"), f.vr("C_nose"), f.vr("F_hydro")])
        .collect();
    let (nk, nu) = (knowns.len(), unknowns.len());
    // J by columns (directional) and by rows (adjoint): the same matrix.
    let mut jac = vec![vec![0.0; nk]; nu];
    for (j, &k) in knowns.iter().enumerate() {
        let mut col = vec![0.0; nu];
        let s = unsafe {
            fmi3GetDirectionalDerivative(
                f.c,
                unknowns.as_ptr(),
                nu,
                &k,
                1,
                &1.0,
                1,
                col.as_mut_ptr(),
                nu,
            )
        };
        assert_eq!(s, fmi3OK, "{:?}", f.log());
        for i in 0..nu {
            jac[i][j] = col[i];
        }
    }
    let mut nonzero = 0;
    for (i, &u) in unknowns.iter().enumerate() {
        let mut row = vec![0.0; nk];
        let s = unsafe {
            fmi3GetAdjointDerivative(
                f.c,
                &u,
                1,
                knowns.as_ptr(),
                nk,
                &1.0,
                1,
                row.as_mut_ptr(),
                nk,
            )
        };
        assert_eq!(s, fmi3OK, "{:?}", f.log());
        for j in 0..nk {
            assert!((row[j] - jac[i][j]).abs() <= 1e-12 * (1.0 + jac[i][j].abs()));
            nonzero += (row[j] != 0.0) as usize;
        }
    }
    assert!(nonzero > nu, "the Jacobian is not all zero");
    // An adjoint whose finite seeds overflow it: an error, the host's array left as it was.
    let (i, j) = (0..nu)
        .flat_map(|i| (0..nk).map(move |j| (i, j)))
        .max_by(|a, b| jac[a.0][a.1].abs().total_cmp(&jac[b.0][b.1].abs()))
        .unwrap();
    assert!(jac[i][j].abs() > 1.0, "a partial above 1 to overflow");
    let (twice, mut kept) = ([unknowns[i], unknowns[i]], [7.0]);
    let s = unsafe {
        fmi3GetAdjointDerivative(
            f.c,
            twice.as_ptr(),
            2,
            &knowns[j],
            1,
            [f64::MAX, f64::MAX].as_ptr(),
            2,
            kept.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(s, fmi3Error, "{:?}", f.log());
    assert!(
        f.last_log()
            .contains("the adjoint derivative with respect to"),
        "{}",
        f.last_log()
    );
    assert_eq!(kept, [7.0]);
    // Bad calls.
    let mut out = [0.0];
    let k0 = knowns[0];
    let u0 = unknowns[0];
    let call = |n_seed: usize, n_sens: usize, known: u32| unsafe {
        fmi3GetDirectionalDerivative(
            f.c,
            &u0,
            1,
            &known,
            1,
            &1.0,
            n_seed,
            out.as_ptr() as *mut f64,
            n_sens,
        )
    };
    assert_eq!(call(2, 1, k0), fmi3Error);
    assert!(f.last_log().contains("nSeed = 2"));
    assert_eq!(call(1, 0, k0), fmi3Error);
    assert_eq!(call(1, 1, f.vr("U0")), fmi3Error);
    assert!(f.last_log().contains("U0 is a parameter"));
    assert_eq!(call(1, 1, time_vr(&info) as u32), fmi3Error);
    let adj = unsafe {
        fmi3GetAdjointDerivative(
            f.c,
            &u0,
            1,
            &k0,
            1,
            std::ptr::null(),
            1,
            out.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(adj, fmi3Error);
    assert!(f.last_log().contains("seed is NULL"));
}

#[test]
fn variable_dependencies_are_the_model_structures() {
    let p = projectile(2);
    let info = p.model.info().clone();
    let f = Fmu3::new(&p, ME);
    let xml = description3::model_description(&info, Some(2));
    for (vr, v) in info.variables.iter().enumerate() {
        let Some(d) = &v.dependencies else {
            let mut n = 0usize;
            assert_eq!(
                unsafe { fmi3GetNumberOfVariableDependencies(f.c, vr as u32, &mut n) },
                fmi3Error
            );
            continue;
        };
        let mut n = 99usize;
        assert_eq!(
            unsafe { fmi3GetNumberOfVariableDependencies(f.c, vr as u32, &mut n) },
            fmi3OK
        );
        assert_eq!(n, d.len());
        let (mut e, mut ind, mut ei) = (vec![9usize; n], vec![0u32; n], vec![9usize; n]);
        let mut kinds = vec![fmi3DependencyKind::fmi3Independent; n];
        let s = unsafe {
            fmi3GetVariableDependencies(
                f.c,
                vr as u32,
                e.as_mut_ptr(),
                ind.as_mut_ptr(),
                ei.as_mut_ptr(),
                kinds.as_mut_ptr(),
                n,
            )
        };
        assert_eq!(s, fmi3OK);
        assert_eq!(ind.iter().map(|&i| i as usize).collect::<Vec<_>>(), *d);
        assert!(
            kinds
                .iter()
                .all(|k| *k == fmi3DependencyKind::fmi3Dependent)
        );
        let listed: Vec<String> = d.iter().map(|k| k.to_string()).collect();
        assert!(
            xml.contains(&format!(
                r#"valueReference="{vr}" dependencies="{}""#,
                listed.join(" ")
            )),
            "{} in the ModelStructure",
            v.name
        );
    }
}

#[test]
fn checked_in_fmi3_descriptions_match_the_generator() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription/fmi3");
    for m in packages(2).unwrap() {
        let path = format!("{root}/{}/modelDescription.xml", m.identifier());
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            on_disk == description3::model_description(m.model.info(), m.segments),
            "{path} differs from the generator: run `cargo run --release -- fmu --descriptions modelDescription` and commit"
        );
        assert!(on_disk.contains(r#"fmiVersion="3.0""#));
        assert!(on_disk.contains(&format!(
            r#"instantiationToken="{}""#,
            gannet_fmu::description::guid(m.model.info(), m.segments)
        )));
    }
}

#[test]
fn a_scenario_fmu_takes_its_design_from_the_resource_path() {
    use gannet_core::scenario::ScenarioSpec;
    use gannet_fmu::models::{Design, design_package};
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/neck.toml"
    ))
    .unwrap();
    let (design, _) =
        Design::from_scenario(&ScenarioSpec::from_toml(&text).unwrap(), "neck.toml").unwrap();
    let p = design_package(design).unwrap();
    let dir = std::env::temp_dir().join(format!("gannet-fmi3-scenario-{}", std::process::id()));
    let res = dir.join("resources");
    std::fs::create_dir_all(&res).unwrap();
    for (name, text) in p.resources() {
        std::fs::write(res.join(name), text).unwrap();
    }
    // FMI 3.0 gives the folder as a path, with its trailing separator.
    let path = CString::new(format!("{}/", res.display())).unwrap();
    for cs in [ME, CS] {
        let f = Fmu3::at(&p, cs, false, path.as_ptr()).unwrap();
        assert_eq!(f.init(Some(1e-7)), fmi3OK, "{:?}", f.log());
        assert_eq!(f.get("m[2]"), 0.02);
        assert_eq!(f.get("k[1]"), 32640.0);
    }
    // Without it the token is refused, naming the design's file.
    let log = Fmu3::at(&p, CS, false, std::ptr::null())
        .err()
        .expect("refused")
        .join("\n");
    assert!(log.contains("resources/design.json"), "{log}");
}

#[test]
fn a_step_past_a_defined_stop_time_is_an_error() {
    let f = Fmu3::new(&projectile(2), CS);
    assert_eq!(
        fmi3EnterInitializationMode(f.c, 0, 0.0, 0.0, 1, 0.01),
        fmi3OK
    );
    assert_eq!(fmi3ExitInitializationMode(f.c), fmi3OK);
    assert_eq!(f.step(0.0, 0.009), fmi3OK, "{:?}", f.log());
    assert_eq!(f.step(0.009, 0.002), fmi3Error);
    assert!(
        f.last_log().contains("past stopTime = 0.01"),
        "{}",
        f.last_log()
    );
    // Refused before any work: the step to the stop time itself is taken.
    assert_eq!(f.step(0.009, 0.001), fmi3OK, "{:?}", f.log());
}
