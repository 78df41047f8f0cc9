//! The FMI functions as a host calls them: the state machine, bad input, bad hosts, FMU states
//! and threads.

mod common;

use std::ffi::CString;
use std::sync::Mutex;

use common::{CS, Fmu, ME, callbacks};
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::ode::OdeSystem;
use gannet_fmu::exports::*;
use gannet_fmu::fmi2::fmi2Status::{fmi2Error, fmi2OK};
use gannet_fmu::fmi2::*;
use gannet_fmu::models::{self, Package, packages};

fn projectile(n: usize) -> Package {
    packages(n).unwrap().pop().unwrap()
}
fn force() -> Package {
    packages(2).unwrap().remove(0)
}

#[test]
fn instantiate_refuses_bad_hosts() {
    let log = Mutex::new(vec![]);
    let cb = callbacks(&log);
    let good = CString::new(gannet_fmu::description::guid(
        models::water_entry_force().info(),
        None,
    ))
    .unwrap();
    unsafe {
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                ME,
                c"{wrong}".as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            log.lock()
                .unwrap()
                .last()
                .unwrap()
                .contains("fmuGUID {wrong} does not match"),
            "{:?}",
            log.lock().unwrap()
        );
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                ME,
                good.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null()
        );
        let mut no_logger = cb;
        no_logger.logger = None;
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                ME,
                good.as_ptr(),
                std::ptr::null(),
                &no_logger,
                0,
                0
            )
            .is_null()
        );
        assert!(
            fmi2Instantiate(c"x".as_ptr(), 7, good.as_ptr(), std::ptr::null(), &cb, 0, 0).is_null()
        );
        assert!(
            fmi2Instantiate(
                std::ptr::null(),
                ME,
                good.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            fmi2Instantiate(
                c"x".as_ptr(),
                ME,
                std::ptr::null(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        // Calls on pointers that are not instances answer fmi2Error instead of crashing.
        assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0), fmi2Error);
        let mut junk = 0u64;
        assert_eq!(
            fmi2Terminate(&mut junk as *mut u64 as fmi2Component),
            fmi2Error
        );
        fmi2FreeInstance(&mut junk as *mut u64 as fmi2Component);
    }
}

#[test]
fn calls_out_of_order_are_errors_with_a_log() {
    let f = Fmu::new(&projectile(2), CS);
    assert_eq!(fmi2DoStep(f.c, 0.0, 1e-3, 0), fmi2Error);
    assert!(
        f.last_log()
            .contains("fmi2DoStep is not allowed in state Instantiated"),
        "{}",
        f.last_log()
    );
    assert_eq!(fmi2ExitInitializationMode(f.c), fmi2Error);
    assert!(f.last_log().contains("InitializationMode") || f.last_log().contains("Instantiated"));
    let mut dx = [0.0; 8];
    assert_eq!(
        unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), 8) },
        fmi2Error
    );
    assert_eq!(f.init(0.0, None), fmi2OK);
    assert_eq!(
        fmi2EnterEventMode(f.c),
        fmi2Error,
        "a model-exchange call on a co-simulation instance"
    );
    assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
    assert_eq!(
        fmi2DoStep(f.c, 0.5, 1e-3, 0),
        fmi2Error,
        "wrong communication point"
    );
    assert!(f.last_log().contains("currentCommunicationPoint"));
    assert_eq!(fmi2DoStep(f.c, 0.0, -1.0, 0), fmi2Error);
    // A step is bounded as a run's duration is: a million seconds would not return for long.
    assert_eq!(fmi2DoStep(f.c, 0.0, 1e6, 0), fmi2Error);
    assert!(
        f.last_log().contains("communicationStepSize = 1000000")
            && f.last_log().contains("(0, 1000] s"),
        "{}",
        f.last_log()
    );
    assert_eq!(fmi2DoStep(f.c, 0.0, 1e-3, 0), fmi2OK);
    assert_eq!(fmi2Terminate(f.c), fmi2OK);
    assert_eq!(fmi2DoStep(f.c, 1e-3, 1e-3, 0), fmi2Error);
    assert!(f.last_log().contains("not allowed in state Terminated"));
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2OK, "reset goes back to Instantiated");
}

#[test]
fn bad_values_name_the_variable_and_its_range() {
    let f = Fmu::new(&projectile(2), ME);
    assert_eq!(f.set("beta_deg", 95.0), fmi2Error);
    let l = f.last_log();
    assert!(l.contains("beta_deg = 95") && l.contains("[5, 85]"), "{l}");
    assert_eq!(f.set("m[2]", -0.1), fmi2Error);
    assert!(f.last_log().contains("m[2] = -0.1"), "{}", f.last_log());
    assert_eq!(f.set("k[1]", f64::NAN), fmi2Error);
    assert!(f.last_log().contains("k[1] = NaN"), "{}", f.last_log());
    assert_eq!(f.set("S", 1.0), fmi2Error, "outputs cannot be set");
    assert!(f.last_log().contains("S cannot be set"));
    // Unknown references and null arrays.
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2SetReal(f.c, &9999, 1, &v) }, fmi2Error);
    assert!(f.last_log().contains("unknown value reference 9999"));
    assert_eq!(
        unsafe { fmi2SetReal(f.c, std::ptr::null(), 1, &v) },
        fmi2Error
    );
    assert_eq!(f.init(0.0, None), fmi2OK);
    assert_eq!(
        unsafe { fmi2GetReal(f.c, &0, 1, std::ptr::null_mut()) },
        fmi2Error
    );
    assert_eq!(unsafe { fmi2GetReal(f.c, &9999, 1, &mut v) }, fmi2Error);
    assert_eq!(unsafe { fmi2GetInteger(f.c, &0, 1, &mut 0) }, fmi2Error);
    assert_eq!(
        f.set("U0", 4.0),
        fmi2Error,
        "fixed parameters are frozen after initialization"
    );
    assert!(f.last_log().contains("fixed parameter"), "{}", f.last_log());
    // The paper's C_ds fit is negative below ~2.6 deg: such a needle is outside the declared
    // range, refused when set, by name.
    let g = Fmu::new(&force(), ME);
    assert_eq!(g.set("beta_deg", 1.0), fmi2Error);
    assert!(
        g.last_log().contains("beta_deg = 1") && g.last_log().contains("[5, 85]"),
        "{}",
        g.last_log()
    );
    // A percent sign in a message is safe: the logger gets it through "%s".
    assert_eq!(
        unsafe { fmi2SetDebugLogging(g.c, 1, 1, [c"%s%n%d".as_ptr()].as_ptr()) },
        fmi2Error
    );
    assert!(g.last_log().contains("%s%n%d"));
}

#[test]
fn water_entry_force_is_the_core_law() {
    let f = Fmu::new(&force(), CS);
    assert_eq!(f.set("beta_deg", 45.0), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2OK);
    let law = WaterEntryLaw::paper(Nose::paper(45.0), Water::default()).unwrap();
    for i in 0..40 {
        for v in [-2.0, 0.5, 3.1, 5.4] {
            let s = -0.01 + i as f64 * 0.01;
            assert_eq!(f.set("depth", s), fmi2OK);
            assert_eq!(f.set("velocity", v), fmi2OK);
            assert_eq!(f.set("acceleration", -30.0), fmi2OK);
            let e = law.evaluate(s, v);
            for (name, want) in [
                ("added_mass", e.added_mass),
                ("F_hydro", e.hydro),
                ("F_drag", e.drag),
                ("F_unsteady", e.unsteady),
                ("Cd", e.drag_coefficient),
                ("F_total", e.hydro - 30.0 * e.added_mass),
            ] {
                let got = f.get(name);
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1e-12),
                    "{name} at S = {s}, v = {v}: {got} vs {want}"
                );
            }
        }
    }
}

#[test]
fn model_exchange_derivatives_are_the_core_right_hand_side() {
    let f = Fmu::new(&projectile(3), ME);
    assert_eq!(f.init(0.0, None), fmi2OK);
    assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
    let n = 2 * 3 + 4;
    let mut x = vec![0.0; n];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), n) },
        fmi2OK
    );
    assert_eq!(x[3..6], [3.1, 3.1, 3.1]);
    x[2] = 0.004;
    x[1] = 0.001;
    assert_eq!(
        unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), n) },
        fmi2OK
    );
    let mut dx = vec![0.0; n];
    assert_eq!(
        unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), n) },
        fmi2OK
    );
    let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
    let p = gannet_core::projectile::Projectile::new(
        gannet_core::chain::Chain {
            masses: vec![0.5268, 0.01, 0.06428],
            stiffness: vec![16320.0; 2],
            damping: vec![20.0; 2],
        },
        law,
    )
    .unwrap();
    let mut want = vec![0.0; n];
    p.rhs(0.0, &x, &mut want);
    assert_eq!(dx, want);
    // GetDerivatives computes the derivatives alone; the outputs read after it are still those
    // of the new states.
    assert_eq!(f.get("S"), 0.004);
    assert_eq!(f.get("added_mass"), law.evaluate(0.004, 3.1).added_mass);
    x[2] = 0.005;
    assert_eq!(
        unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), n) },
        fmi2OK
    );
    assert_eq!(
        unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), n) },
        fmi2OK
    );
    p.rhs(0.0, &x, &mut want);
    assert_eq!(dx, want);
    assert_eq!(f.get("S"), 0.005);
    let mut ev = [0.0; 3];
    assert_eq!(
        unsafe { fmi2GetEventIndicators(f.c, ev.as_mut_ptr(), 3) },
        fmi2OK
    );
    assert!((ev[0] - (0.005 - law.peak_depth())).abs() < 1e-15 && ev.iter().all(|e| *e != 0.0));
    assert_eq!(
        unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), n - 1) },
        fmi2Error,
        "wrong length"
    );
}

fn run_cs(f: &Fmu, from: f64, steps: usize, h: f64) -> Vec<u64> {
    let mut out = vec![];
    for k in 0..steps {
        assert_eq!(
            fmi2DoStep(f.c, from + k as f64 * h, h, 0),
            fmi2OK,
            "{:?}",
            f.log()
        );
        for name in ["S", "C_body", "C_nose", "x[1]", "v[2]", "W_drag"] {
            out.push(f.get(name).to_bits());
        }
    }
    out
}

#[test]
fn fmu_state_get_set_and_serialize_are_bit_identical() {
    let f = Fmu::new(&projectile(2), CS);
    assert_eq!(f.init(0.0, Some(1e-8)), fmi2OK);
    run_cs(&f, 0.0, 10, 1e-4);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut st) }, fmi2OK);
    let first = run_cs(&f, 1e-3, 30, 1e-4);
    assert_eq!(fmi2SetFMUstate(f.c, st), fmi2OK);
    let again = run_cs(&f, 1e-3, 30, 1e-4);
    assert_eq!(first, again, "set back and continued: bit-identical");
    // Serialize, continue elsewhere, deserialize into another instance.
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(f.c, st, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0 as c_char_t; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, st, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    let g = Fmu::new(&projectile(2), CS);
    let mut st2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), size, &mut st2) },
        fmi2OK,
        "{:?}",
        g.log()
    );
    assert_eq!(fmi2SetFMUstate(g.c, st2), fmi2OK);
    assert_eq!(
        run_cs(&g, 1e-3, 30, 1e-4),
        first,
        "deserialized: bit-identical"
    );
    // A state of another model, garbage bytes, freed states: errors.
    let h = Fmu::new(&force(), CS);
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(h.c, bytes.as_ptr(), size, &mut std::ptr::null_mut()) },
        fmi2Error
    );
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(h.c, c"{junk".as_ptr(), 5, &mut std::ptr::null_mut()) },
        fmi2Error
    );
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut st) }, fmi2OK);
    assert!(st.is_null());
    assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut st2) }, fmi2OK);
    let mut dangling = 0x1234usize as fmi2FMUstate;
    assert_eq!(fmi2SetFMUstate(f.c, dangling), fmi2Error);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut dangling) }, fmi2Error);
}

#[allow(non_camel_case_types)]
type c_char_t = std::ffi::c_char;

#[test]
fn instances_in_threads_are_independent_and_identical() {
    let run = || {
        let f = Fmu::new(&projectile(2), CS);
        assert_eq!(f.init(0.0, None), fmi2OK);
        run_cs(&f, 0.0, 200, 1e-4)
    };
    let a = std::thread::spawn(run);
    let b = std::thread::spawn(run);
    let (a, b) = (a.join().unwrap(), b.join().unwrap());
    assert_eq!(a, b);
    assert_eq!(a, run());
}

#[test]
fn co_simulation_matches_the_native_solver() {
    let f = Fmu::new(&projectile(2), CS);
    assert_eq!(f.init(0.0, Some(1e-9)), fmi2OK);
    let h = 1e-4;
    let mut sim = gannet_core::simulate::Simulation::new(
        gannet_core::paper::prototype(60.0, gannet_core::presets::Spring::Firm).unwrap(),
        gannet_core::simulate::Entry::Speed(3.1),
        gannet_core::ode::Tolerances {
            rtol: 1e-9,
            atol: 1e-12,
            max_step: 1e-2,
        },
    )
    .unwrap();
    for k in 1..=300 {
        assert_eq!(fmi2DoStep(f.c, (k - 1) as f64 * h, h, 0), fmi2OK);
        sim.advance_to(k as f64 * h, None).unwrap();
        let s = f.get("S");
        assert!(
            (s - sim.state()[1]).abs() < 1e-12,
            "step {k}: S {s} vs {}",
            sim.state()[1]
        );
    }
}

#[test]
fn a_step_past_a_defined_stop_time_is_an_error() {
    let f = Fmu::new(&projectile(2), CS);
    assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, 0.01), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    // Three steps of a third of the stop time land on it within rounding (0.01 / 3 * 3 is not
    // 0.01 exactly), as a host stepping by a fixed interval does: accepted.
    let h = 0.01 / 3.0;
    for k in 0..3 {
        assert_eq!(fmi2DoStep(f.c, k as f64 * h, h, 0), fmi2OK, "{:?}", f.log());
    }
    let t = 3.0 * h;
    assert_eq!(fmi2DoStep(f.c, t, 1e-3, 0), fmi2Error);
    assert!(
        f.last_log().contains("past stopTime = 0.01"),
        "{}",
        f.last_log()
    );
    // Refused before any work: the instance can still step (by nothing past the stop).
    assert_eq!(fmi2DoStep(f.c, t, 1e-12, 0), fmi2OK, "{:?}", f.log());
    // Without a stop time, the same step is taken.
    let g = Fmu::new(&projectile(2), CS);
    assert_eq!(g.init(0.0, None), fmi2OK);
    assert_eq!(fmi2DoStep(g.c, 0.0, 0.011, 0), fmi2OK, "{:?}", g.log());
}
