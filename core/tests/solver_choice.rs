//! `run.solver = "auto"` against both solvers' measured work: the step counts
//! `solver::estimate_cost` expects are near the ones the solvers take, and the solver it
//! prefers is the cheaper at those counts.

use gannet_core::paper;
use gannet_core::prelude::*;
use gannet_core::solver::{RunSpan, SolverChoice, estimate_cost};

fn neck(n: usize, damping: Option<f64>) -> Projectile {
    let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
    let chain = match damping {
        // The paper's damper shared over the links, like the spring.
        None => presets::neck(60.0, Spring::Firm, 10.0, n, 0.040).unwrap(),
        // Each link damped at this fraction of a neck segment's critical damping.
        Some(z) => {
            let mut c = presets::neck(60.0, Spring::Firm, 0.0, n, 0.05).unwrap();
            let d = 2.0 * z * (c.stiffness[0] * c.masses[1]).sqrt();
            c.damping.fill(d);
            c
        }
    };
    Projectile::new(chain, law).unwrap()
}

fn steps(p: &Projectile, u0: f64, duration: f64, solver: SolverChoice) -> f64 {
    let opts = RunOptions {
        duration,
        solver,
        ..Default::default()
    };
    simulate(p, Entry::Speed(u0), &opts).unwrap().steps as f64
}

#[test]
fn auto_prefers_the_solver_that_takes_less_work() {
    let mut cases: Vec<(String, Projectile, f64, f64)> = vec![];
    for (beta, spring) in [
        (45.0, Spring::Rigid),
        (80.0, Spring::Firm),
        (80.0, Spring::Soft),
    ] {
        for t in [1e-3, 0.1] {
            let p = paper::prototype(beta, spring).unwrap();
            cases.push((format!("{beta} deg {spring:?}"), p, 5.4, t));
        }
    }
    for n in [3, 10, 50] {
        for t in [1e-3, 0.01, 0.1] {
            cases.push((format!("shared neck N = {n}"), neck(n, None), 3.1, t));
        }
    }
    for n in [10, 30, 100] {
        for t in [0.01, 0.1] {
            cases.push((
                format!("5 %-damped neck N = {n}"),
                neck(n, Some(0.05)),
                3.1,
                t,
            ));
        }
    }
    let (mut worst_e, mut worst_i, mut worst_choice): (f64, f64, f64) = (1.0, 1.0, 1.0);
    for (name, p, u0, t) in &cases {
        let run = RunSpan {
            u0: *u0,
            after_impact: *t,
            before_impact: 0.0,
            tolerances: Tolerances::default(),
        };
        let e = estimate_cost(p, &run);
        let (se, si) = (
            steps(p, *u0, *t, SolverChoice::Explicit),
            steps(p, *u0, *t, SolverChoice::Implicit),
        );
        // The measured steps at the estimate's cost per step.
        let (ce, ci) = (
            e.explicit_cost / e.explicit_steps * se,
            e.implicit_cost / e.implicit_steps * si,
        );
        let chosen = if e.prefers_implicit() { ci } else { ce };
        let (re, ri) = (e.explicit_steps / se, e.implicit_steps / si);
        println!(
            "{name}, {t} s: explicit {se} steps (estimate x{re:.2}), implicit {si} (x{ri:.2}), \
             auto {}",
            if e.prefers_implicit() {
                "implicit"
            } else {
                "explicit"
            }
        );
        let off = |r: f64| r.max(1.0 / r);
        // Where the explicit's own accuracy sets its steps the estimate is rough (half the
        // implicit's), and does not decide; where stability does, it is close.
        if e.explicit_steps > 2.0 * e.implicit_steps {
            worst_e = worst_e.max(off(re));
        }
        worst_i = worst_i.max(off(ri));
        worst_choice = worst_choice.max(chosen / ce.min(ci));
    }
    println!(
        "worst: stiff explicit x{worst_e:.2}, implicit x{worst_i:.2}, choice x{worst_choice:.3}"
    );
    assert!(worst_e < 1.25, "stiff explicit steps off by {worst_e}");
    assert!(worst_i < 1.8, "implicit steps off by {worst_i}");
    assert!(
        worst_choice < 1.1,
        "auto's choice costs {worst_choice} times the other's"
    );
}

#[test]
fn a_run_knows_its_length() {
    // The shared neck of ten segments: explicit over a 0.2 ms run, implicit over 0.1 s.
    let p = neck(10, None);
    for (t, implicit) in [(2e-4, false), (0.1, true)] {
        let opts = RunOptions {
            duration: t,
            ..Default::default()
        };
        let mut implicit_seen = None;
        gannet_core::simulate::simulate_sampled(&p, Entry::Speed(3.1), &opts, t / 4.0, &mut |_| {})
            .map(|sim| implicit_seen = Some(sim.is_implicit()))
            .unwrap();
        assert_eq!(implicit_seen, Some(implicit), "{t} s");
        let sim = Simulation::with_solver_until(
            p.clone(),
            Entry::Speed(3.1),
            Tolerances::default(),
            SolverChoice::Auto,
            t,
        )
        .unwrap();
        assert_eq!(sim.is_implicit(), implicit, "{t} s");
    }
    // Without a length, the default 0.1 s.
    let sim = Simulation::new(p, Entry::Speed(3.1), Tolerances::default()).unwrap();
    assert!(sim.is_implicit());
}
