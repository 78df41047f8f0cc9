//! fmi2GetDirectionalDerivative through the exported C functions: the exact partials against
//! central differences of the FMU's own outputs, at depths before and past L_p, and its checks.

mod common;

use common::{CS, Fmu, ME};
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_fmu::exports::*;
use gannet_fmu::fmi2::fmi2Status::{fmi2Error, fmi2OK};
use gannet_fmu::models::{Package, packages};
use gannet_fmu::variables::Causality;

fn projectile(n: usize) -> Package {
    packages(n).unwrap().pop().unwrap()
}
fn force() -> Package {
    packages(2).unwrap().remove(0)
}

fn law() -> WaterEntryLaw {
    WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap()
}

/// The unknowns (outputs and derivatives) of a package, by value reference.
fn unknowns(p: &Package) -> Vec<u32> {
    let info = p.model.info();
    (0..info.variables.len())
        .filter(|&i| {
            info.variables[i].causality == Causality::Output || info.derivatives.contains(&i)
        })
        .map(|i| i as u32)
        .collect()
}

fn get_all(f: &Fmu, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![0.0; vrs.len()];
    assert_eq!(
        unsafe { fmi2GetReal(f.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
        fmi2OK,
        "{:?}",
        f.log()
    );
    v
}

fn directional(f: &Fmu, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Vec<f64> {
    let mut out = vec![f64::NAN; unknowns.len()];
    let s = unsafe {
        fmi2GetDirectionalDerivative(
            f.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(s, fmi2OK, "{:?}", f.log());
    out
}

/// Compares column `known` of the exact Jacobian with a central difference made by `set(x)`
/// (which moves the known to `x`) and reading every unknown; the worst relative error.
fn check_column(f: &Fmu, unknowns: &[u32], known: u32, x0: f64, h: f64, set: &dyn Fn(f64)) -> f64 {
    set(x0);
    let exact = directional(f, unknowns, &[known], &[1.0]);
    let base = get_all(f, unknowns);
    set(x0 + h);
    let up = get_all(f, unknowns);
    set(x0 - h);
    let down = get_all(f, unknowns);
    set(x0);
    let mut worst: f64 = 0.0;
    for i in 0..unknowns.len() {
        let fd = (up[i] - down[i]) / (2.0 * h);
        // Relative to the derivative, with a floor for derivatives that are (nearly) zero: the
        // difference's own rounding, about eps |value| / h.
        let floor = 1e-6 * (1.0 + base[i].abs()) + 1e-9 * fd.abs().max(exact[i].abs());
        let err = (exact[i] - fd).abs() / fd.abs().max(exact[i].abs()).max(floor);
        assert!(
            err < 1e-4,
            "d {} / d {}: exact {} vs central difference {fd}",
            f.names[unknowns[i] as usize],
            f.names[known as usize],
            exact[i]
        );
        worst = worst.max(err);
    }
    worst
}

/// A state with the nose at `depth`, every segment moving and every link strained.
fn state(n: usize, depth: f64) -> Vec<f64> {
    let mut y = vec![0.0; 2 * n + 4];
    for i in 0..n {
        y[i] = depth - 1e-4 * (n - 1 - i) as f64 * (1.0 + 0.3 * (i % 3) as f64);
        y[n + i] = 3.1 - 0.05 * i as f64;
    }
    for (k, w) in y[2 * n..].iter_mut().enumerate() {
        *w = 0.01 * (k + 1) as f64;
    }
    y
}

#[test]
fn projectile_partials_match_central_differences_before_and_past_the_peak_depth() {
    let l = law();
    let mut worst: f64 = 0.0;
    for n in [1, 2, 5] {
        let p = projectile(n);
        let unknowns = unknowns(&p);
        let states: Vec<u32> = p.model.info().states.iter().map(|&s| s as u32).collect();
        let f = Fmu::new(&p, ME);
        assert_eq!(f.init(0.0, None), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
        for depth in [
            0.5 * l.peak_depth(),
            1.5 * l.peak_depth(),
            1.2 * l.cone_height(),
        ] {
            let y = state(n, depth);
            for (col, &known) in states.iter().enumerate() {
                let set = |x: f64| {
                    let mut z = y.clone();
                    z[col] = x;
                    let s = unsafe { fmi2SetContinuousStates(f.c, z.as_ptr(), z.len()) };
                    assert_eq!(s, fmi2OK);
                };
                // Positions move by micrometres (the chain's springs are stiff), the rest less
                // finely.
                let h = if col < 2 * n && col % (2 * n) < n {
                    1e-8
                } else {
                    1e-6 * (1.0 + y[col].abs())
                };
                worst = worst.max(check_column(&f, &unknowns, known, y[col], h, &set));
            }
            // A seed on several knowns is the sum of their columns.
            let set_all = unsafe { fmi2SetContinuousStates(f.c, y.as_ptr(), y.len()) };
            assert_eq!(set_all, fmi2OK);
            let (a, b) = (states[n - 1], states[2 * n - 1]);
            let both = directional(&f, &unknowns, &[a, b], &[0.3, -2.0]);
            let ca = directional(&f, &unknowns, &[a], &[1.0]);
            let cb = directional(&f, &unknowns, &[b], &[1.0]);
            for i in 0..unknowns.len() {
                let want = 0.3 * ca[i] - 2.0 * cb[i];
                assert!((both[i] - want).abs() <= 1e-12 * (1.0 + want.abs()));
            }
        }
    }
    println!("SegmentedProjectile: worst relative error against central differences {worst:.2e}");
}

#[test]
fn force_partials_match_central_differences_before_and_past_the_peak_depth() {
    let l = law();
    let p = force();
    let unknowns = unknowns(&p);
    let mut worst: f64 = 0.0;
    for kind in [ME, CS] {
        let f = Fmu::new(&p, kind);
        assert_eq!(f.init(0.0, None), fmi2OK);
        let inputs = ["depth", "velocity", "acceleration"];
        for depth in [
            0.5 * l.peak_depth(),
            1.5 * l.peak_depth(),
            1.2 * l.cone_height(),
        ] {
            for v in [3.1, -0.7] {
                let at = [depth, v, 40.0];
                for (k, name) in inputs.iter().enumerate() {
                    let set = |x: f64| {
                        for (j, other) in inputs.iter().enumerate() {
                            assert_eq!(f.set(other, if j == k { x } else { at[j] }), fmi2OK);
                        }
                    };
                    let h = 1e-6 * (1.0 + at[k].abs()) * if k == 0 { 1e-2 } else { 1.0 };
                    worst = worst.max(check_column(&f, &unknowns, f.vr(name), at[k], h, &set));
                }
            }
        }
    }
    println!("WaterEntryForce: worst relative error against central differences {worst:.2e}");
}

/// Unknowns, knowns, seed, and what the log says.
type Case<'a> = (&'a [u32], &'a [u32], &'a [f64], &'a str);

#[test]
fn bad_directional_derivative_calls_are_errors_with_a_log() {
    let p = projectile(2);
    let f = Fmu::new(&p, ME);
    let (s, c_body) = (f.vr("x[2]"), f.vr("C_body"));
    let mut out = [0.0];
    let call = |u: &[u32], k: &[u32], seed: &[f64], out: *mut f64| unsafe {
        fmi2GetDirectionalDerivative(
            f.c,
            u.as_ptr(),
            u.len(),
            k.as_ptr(),
            k.len(),
            seed.as_ptr(),
            out,
        )
    };
    // Before initialization: not allowed.
    assert_eq!(call(&[c_body], &[s], &[1.0], out.as_mut_ptr()), fmi2Error);
    assert!(
        f.last_log().contains("not allowed in state Instantiated"),
        "{}",
        f.last_log()
    );
    assert_eq!(f.init(0.0, None), fmi2OK);
    assert_eq!(call(&[c_body], &[s], &[1.0], out.as_mut_ptr()), fmi2OK);
    assert!(out[0].is_finite());
    let cases: [Case; 6] = [
        (&[c_body], &[f.vr("U0")], &[1.0], "U0 is a parameter"),
        (
            &[c_body],
            &[9999],
            &[1.0],
            "unknown value reference 9999 among the knowns",
        ),
        (
            &[9999],
            &[s],
            &[1.0],
            "unknown value reference 9999 among the unknowns",
        ),
        (
            &[s],
            &[s],
            &[1.0],
            "x[2] is neither an output nor a state derivative",
        ),
        (&[c_body], &[s], &[f64::NAN], "seed 0 = NaN is not finite"),
        // Two finite seeds of one known that add up to an infinite one: the derivative is not
        // finite, and the host is told so instead of getting it with OK.
        (
            &[c_body],
            &[s, s],
            &[1e308, 1e308],
            "the derivative of C_body is",
        ),
    ];
    for (u, k, seed, why) in cases {
        out[0] = 7.0;
        assert_eq!(call(u, k, seed, out.as_mut_ptr()), fmi2Error, "{why}");
        assert!(f.last_log().contains(why), "{why}: {}", f.last_log());
        assert_eq!(out[0], 7.0, "nothing written on error");
    }
    assert_eq!(
        call(&[c_body], &[s], &[1.0], std::ptr::null_mut()),
        fmi2Error
    );
    assert!(
        f.last_log().contains("dvUnknown is NULL"),
        "{}",
        f.last_log()
    );
    let null = unsafe {
        fmi2GetDirectionalDerivative(
            f.c,
            &c_body,
            1,
            std::ptr::null(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(null, fmi2Error);
    assert!(
        f.last_log().contains("vKnown_ref is NULL"),
        "{}",
        f.last_log()
    );
    // Nothing to compute: fine.
    assert_eq!(call(&[], &[], &[], std::ptr::null_mut()), fmi2OK);
}

#[test]
fn the_model_structure_declares_the_dependencies_the_partials_have() {
    // Every nonzero partial is declared: a host may trust the sparsity.
    let l = law();
    for p in [projectile(1), projectile(3), force()] {
        let info = p.model.info();
        let unknowns = unknowns(&p);
        let knowns: Vec<u32> = (0..info.variables.len())
            .filter(|&i| {
                info.states.contains(&i) || info.variables[i].causality == Causality::Input
            })
            .map(|i| i as u32)
            .collect();
        let f = Fmu::new(&p, ME);
        assert_eq!(f.init(0.0, None), fmi2OK);
        for depth in [0.5 * l.peak_depth(), 1.5 * l.peak_depth()] {
            if info.states.is_empty() {
                for (name, v) in [("depth", depth), ("velocity", 3.1), ("acceleration", 40.0)] {
                    assert_eq!(f.set(name, v), fmi2OK);
                }
            } else {
                assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
                let y = state(info.states.len().saturating_sub(4) / 2, depth);
                assert_eq!(
                    unsafe { fmi2SetContinuousStates(f.c, y.as_ptr(), y.len()) },
                    fmi2OK
                );
            }
            let mut nonzero = 0;
            for &k in &knowns {
                let col = directional(&f, &unknowns, &[k], &[1.0]);
                for (i, &u) in unknowns.iter().enumerate() {
                    let deps = info.variables[u as usize].dependencies.as_ref().unwrap();
                    if col[i] != 0.0 {
                        nonzero += 1;
                        assert!(
                            deps.contains(&(k as usize)),
                            "{} depends on {} but does not declare it",
                            f.names[u as usize],
                            f.names[k as usize]
                        );
                    }
                }
            }
            assert!(nonzero > unknowns.len(), "the partials are not all zero");
            if !info.states.is_empty() {
                assert_eq!(fmi2EnterEventMode(f.c), fmi2OK);
            }
        }
        let xml = p.model_description();
        assert!(xml.contains(r#"providesDirectionalDerivative="true""#));
        assert!(xml.contains(r#"dependenciesKind="dependent"#));
    }
}
