//! Both FMUs through the `fmi` crate (an independent FMI 2.0 importer), model exchange and
//! co-simulation, against the core.

use std::cell::RefCell;
use std::path::PathBuf;
use std::process::Command;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceME, ModelExchange};
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::ode::{Dopri5, OdeSystem, Tolerances};
use gannet_core::presets::Spring;
use gannet_core::simulate::{Entry, Simulation};

/// The FMUs, packaged once per test process (the tests run in parallel threads).
fn fmus() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("gannet-fmi-crate-{}", std::process::id()));
        let ok = Command::new(env!("CARGO_BIN_EXE_gannet"))
            .args(["fmu", "--out", dir.to_str().unwrap()])
            .status()
            .unwrap();
        assert!(ok.success());
        dir
    })
    .clone()
}

fn vr(name: &str, model: usize) -> u32 {
    let m = gannet_fmu::models::packages(2).unwrap().remove(model);
    m.model
        .info()
        .index(name)
        .unwrap_or_else(|| panic!("no {name}")) as u32
}

#[test]
fn water_entry_force_in_me_and_cs_is_the_core_law() {
    let import: Fmi2Import = fmi::import::from_path(fmus().join("WaterEntryForce.fmu")).unwrap();
    let law = WaterEntryLaw::paper(Nose::paper(70.0), Water::default()).unwrap();
    let (beta, s, v, out) = (
        vr("beta_deg", 0),
        vr("depth", 0),
        vr("velocity", 0),
        [vr("added_mass", 0), vr("F_hydro", 0), vr("Cd", 0)],
    );
    let check = |get: &mut dyn FnMut(&[u32], &mut [f64]), set: &mut dyn FnMut(&[u32], &[f64])| {
        for i in 0..30 {
            for vel in [-1.0, 2.2, 5.4] {
                let depth = -0.005 + i as f64 * 0.002;
                set(&[s, v], &[depth, vel]);
                let mut got = [0.0; 3];
                get(&out, &mut got);
                let e = law.evaluate(depth, vel);
                for (g, w) in got.iter().zip([e.added_mass, e.hydro, e.drag_coefficient]) {
                    assert!(
                        (g - w).abs() <= 1e-9 * w.abs().max(1e-300),
                        "S {depth}, v {vel}: {g} vs {w}"
                    );
                }
            }
        }
    };
    let mut me = import.instantiate_me("law-me", false, true).unwrap();
    me.setup_experiment(None, 0.0, None).unwrap();
    me.set_real(&[beta], &[70.0]).unwrap();
    me.enter_initialization_mode().unwrap();
    me.exit_initialization_mode().unwrap();
    {
        let me = RefCell::new(me);
        check(
            &mut |r, o| {
                let _ = me.borrow_mut().get_real(r, o).unwrap();
            },
            &mut |r, x| {
                let _ = me.borrow_mut().set_real(r, x).unwrap();
            },
        );
    }
    let mut cs = import.instantiate_cs("law-cs", false, true).unwrap();
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.set_real(&[beta], &[70.0]).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    cs.do_step(0.0, 1e-3, true).unwrap();
    let cs = RefCell::new(cs);
    check(
        &mut |r, o| {
            let _ = cs.borrow_mut().get_real(r, o).unwrap();
        },
        &mut |r, x| {
            let _ = cs.borrow_mut().set_real(r, x).unwrap();
        },
    );
}

/// The ME instance as an ODE system for the core's integrator: the host side of model exchange.
struct MeSystem(RefCell<InstanceME>, usize);

impl OdeSystem for MeSystem {
    fn dim(&self) -> usize {
        self.1
    }
    /// As the core's projectile: positions and velocities steer the step, the work integrals follow.
    fn controlled_dim(&self) -> usize {
        self.1 - gannet_core::projectile::QUADRATURES
    }
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let mut me = self.0.borrow_mut();
        me.set_time(t).unwrap();
        me.set_continuous_states(y).unwrap();
        me.get_derivatives(dy).unwrap();
    }
}

#[test]
fn segmented_projectile_in_me_and_cs_follows_the_native_solver() {
    let import: Fmi2Import =
        fmi::import::from_path(fmus().join("SegmentedProjectile.fmu")).unwrap();
    let tol = Tolerances {
        rtol: 1e-9,
        atol: 1e-12,
        max_step: 1e-3,
    };
    let native = gannet_core::paper::prototype(60.0, Spring::Firm).unwrap();
    let mut sim = Simulation::new(native.clone(), Entry::Speed(3.1), tol).unwrap();
    let s_vr = vr("S", 1);
    let c_vr = vr("C_body", 1);

    // Co-simulation: fixed communication steps, the FMU's own error control inside.
    let mut cs = import.instantiate_cs("proj-cs", false, true).unwrap();
    cs.setup_experiment(Some(1e-9), 0.0, None).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    let h = 1e-4;
    let mut c_fmu: Vec<f64> = vec![];
    for k in 1..=200 {
        cs.do_step((k - 1) as f64 * h, h, true).unwrap();
        sim.advance_to(k as f64 * h, None).unwrap();
        let mut v = [0.0; 2];
        cs.get_real(&[s_vr, c_vr], &mut v).unwrap();
        assert!(
            (v[0] - sim.state()[1]).abs() < 1e-9,
            "CS step {k}: S {} vs {}",
            v[0],
            sim.state()[1]
        );
        c_fmu.push(v[1]);
    }
    let peak = c_fmu.iter().cloned().fold(f64::MIN, f64::max);
    let native_peak = sim.metrics().c_max_body.unwrap();
    assert!(
        (peak - native_peak).abs() < 0.005 * native_peak,
        "CS C_body peak {peak} vs {native_peak}"
    );

    // Model exchange: the core's integrator as the host, on the FMU's derivatives.
    let mut me = import.instantiate_me("proj-me", false, true).unwrap();
    me.setup_experiment(None, 0.0, None).unwrap();
    me.enter_initialization_mode().unwrap();
    me.exit_initialization_mode().unwrap();
    let mut flags = fmi::EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    me.enter_continuous_time_mode().unwrap();
    let n = native.state_len();
    let mut x0 = vec![0.0; n];
    me.get_continuous_states(&mut x0).unwrap();
    assert_eq!(x0, native.impact_state(3.1));
    let sys = MeSystem(RefCell::new(me), n);
    let mut host = Dopri5::new(&sys, tol, 0.0, &x0).unwrap();
    let mut reference = Dopri5::new(&native, tol, 0.0, &x0).unwrap();
    while host.t() < 0.02 {
        host.step(&sys, 0.02).unwrap();
    }
    while reference.t() < 0.02 {
        reference.step(&native, 0.02).unwrap();
    }
    assert_eq!(
        host.y(),
        reference.y(),
        "the FMU's derivatives are the core's: identical solves"
    );
}
