//! The implicit (RODAS4) solver against the explicit one, its energy ledger, its events, its
//! snapshots, and how `run.solver` chooses between them (docs/model.md section 4).

use gannet_core::ode::Tolerances;
use gannet_core::prelude::*;
use gannet_core::scenario::ScenarioSpec;
use gannet_core::solver::SolverChoice;

/// The target configuration: 60 deg nose, the firm spring and the paper's damper shared in
/// series over the N - 1 links, 40 g of neck (docs/model.md section 4).
fn neck(n: usize) -> Projectile {
    let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
    Projectile::new(
        presets::neck(60.0, Spring::Firm, 10.0, n, 0.040).unwrap(),
        law,
    )
    .unwrap()
}

fn run(p: &Projectile, solver: SolverChoice, duration: f64) -> Metrics {
    let opts = RunOptions {
        duration,
        solver,
        ..Default::default()
    };
    simulate(p, Entry::Speed(3.1), &opts).unwrap()
}

fn rel(a: Option<f64>, b: Option<f64>) -> f64 {
    let (a, b) = (a.unwrap(), b.unwrap());
    (a - b).abs() / b.abs()
}

#[test]
fn implicit_c_max_matches_the_explicit_to_a_hundredth_of_a_percent() {
    // 20 ms takes the rear body past its slamming peak (t* ~ 1.85, t ~ 9 ms) for every N. Both
    // solvers are converged to ~1e-6 in C_max at the default tolerances (rtol 1e-7; the
    // explicit's convergence test is in paper.rs, and halving rtol moves the implicit's C_max by
    // < 2e-6 here), so 1e-4 leaves room for both and still catches an error of the method.
    let mut worst: f64 = 0.0;
    for n in [2usize, 3, 5, 10, 20, 50, 100] {
        let p = neck(n);
        let (e, i) = (
            run(&p, SolverChoice::Explicit, 0.02),
            run(&p, SolverChoice::Implicit, 0.02),
        );
        for (name, a, b) in [
            ("c_max_body", i.c_max_body, e.c_max_body),
            ("c_max_nose", i.c_max_nose, e.c_max_nose),
            (
                "c_global_max_body",
                i.c_global_max_body,
                e.c_global_max_body,
            ),
            ("impulse_body", i.impulse_body, e.impulse_body),
        ] {
            let d = rel(a, b);
            worst = worst.max(d);
            assert!(d < 1e-4, "N {n}: {name} implicit {a:?} explicit {b:?}");
        }
        // The peak's time too: at a smooth maximum an error eps (relative) in the curve moves
        // the maximum by ~sqrt(2 eps / |C''|), ~sqrt(eps) relative, so 1e-6 in C allows ~1e-3
        // in t* (measured: 3e-4 at N = 20).
        let dt = rel(i.t_star_max_body, e.t_star_max_body);
        assert!(dt < 3e-3, "N {n}: t* {dt}");
        assert!(
            i.ledger_max_residual < 1e-6,
            "N {n}: {}",
            i.ledger_max_residual
        );
    }
    println!("worst relative deviation implicit vs explicit, N = 2..100: {worst:.2e}");
}

#[test]
fn the_implicit_ledger_closes_on_a_long_neck() {
    // The whole 0.1 s of a 1000-segment neck: past the cone's submersion and through the body's
    // entry. The ledger's residual is the solver's own error in the energy terms (rtol 1e-7 on
    // states of order 1): 1e-6 E0 is ten times the tolerance.
    let p = neck(1000);
    let mut sim = Simulation::new(p, Entry::Speed(3.1), Tolerances::default()).unwrap();
    assert!(
        sim.is_implicit(),
        "auto takes the implicit solver for N = 1000"
    );
    sim.advance_to(0.1, None).unwrap();
    let m = sim.metrics();
    assert!(m.ledger_max_residual < 1e-6, "{}", m.ledger_max_residual);
    assert!(m.c_global_max_body.unwrap() > 1.0);
    // N-independent work: a few hundred steps, not the explicit's ~N^2.
    assert!(m.steps < 1000, "{} steps", m.steps);
}

#[test]
fn the_implicit_solver_stops_on_the_same_events() {
    for n in [2usize, 20] {
        let mut t = vec![];
        for solver in [SolverChoice::Explicit, SolverChoice::Implicit] {
            let mut sim =
                Simulation::with_solver(neck(n), Entry::Speed(3.1), Tolerances::default(), solver)
                    .unwrap();
            sim.advance_to(0.1, None).unwrap();
            t.push(sim.events().to_vec());
        }
        assert_eq!(t[0].len(), t[1].len(), "N {n}: {:?} vs {:?}", t[0], t[1]);
        for (a, b) in t[0].iter().zip(&t[1]) {
            assert_eq!(a.kind, b.kind);
            // Both locate the crossing on their dense outputs to ~rtol of the time.
            assert!((a.t - b.t).abs() < 1e-6 * a.t, "N {n}: {a:?} vs {b:?}");
        }
    }
    // From a height: the impact itself is an event.
    let mut sim = Simulation::with_solver(
        neck(50),
        Entry::Height(0.49),
        Tolerances::default(),
        SolverChoice::Implicit,
    )
    .unwrap();
    sim.advance_to(0.02, None).unwrap();
    assert!(sim.impact_time().unwrap() < 0.0);
    assert!(sim.metrics().ledger_max_residual < 1e-6);
}

#[test]
fn auto_keeps_the_paper_prototypes_explicit() {
    for spring in [Spring::Rigid, Spring::Firm, Spring::Soft] {
        let p = gannet_core::paper::prototype(60.0, spring).unwrap();
        let sim = Simulation::new(p, Entry::Speed(5.4), Tolerances::default()).unwrap();
        assert!(!sim.is_implicit(), "{spring:?}");
    }
    let sim = Simulation::new(neck(200), Entry::Speed(3.1), Tolerances::default()).unwrap();
    assert!(sim.is_implicit());
}

#[test]
fn an_implicit_snapshot_goes_on_as_the_original() {
    let mut sim = Simulation::with_solver(
        neck(30),
        Entry::Speed(3.1),
        Tolerances::default(),
        SolverChoice::Implicit,
    )
    .unwrap();
    sim.advance_to(0.004, None).unwrap();
    let json = serde_json::to_string(&sim).unwrap();
    let mut back: Simulation = serde_json::from_str(&json).unwrap();
    let mut copy = sim.clone();
    for s in [&mut sim, &mut back, &mut copy] {
        s.advance_to(0.02, None).unwrap();
    }
    assert_eq!(sim.state(), back.state());
    assert_eq!(sim.state(), copy.state());
    assert_eq!(sim.metrics(), back.metrics());
}

#[test]
fn run_solver_is_read_from_the_scenario_and_checked() {
    let base = "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3.1\n";
    let s = ScenarioSpec::from_toml(&format!("{base}[run]\nsolver = \"implicit\"\n"))
        .unwrap()
        .build()
        .unwrap();
    assert_eq!(s.run.solver, SolverChoice::Implicit);
    let s = ScenarioSpec::from_toml(base).unwrap().build().unwrap();
    assert_eq!(s.run.solver, SolverChoice::Auto);
    let e = ScenarioSpec::from_toml(&format!("{base}[run]\nsolver = \"rk45\"\n"))
        .unwrap()
        .build()
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run.solver") && e.contains("rk45") && e.contains("auto, explicit, implicit"),
        "{e}"
    );
}

#[test]
fn a_long_necks_first_body_peak_is_the_slam_not_a_ripple() {
    // 200 segments: the rear body is in free fall until the compression wave has crossed the
    // neck; its C_body ripples at 1e-14 before that, and those local maxima used to be the
    // "first peak" (0.0 at t* = 0.0026, so jerk_body = 0). The slam's peak is C ~ 1.78 at
    // t* ~ 1.85, the run's largest too.
    let p = neck(200);
    for solver in [SolverChoice::Explicit, SolverChoice::Implicit] {
        let m = run(&p, solver, 0.02);
        let (c, g) = (m.c_max_body.unwrap(), m.c_global_max_body.unwrap());
        assert!((1.7..1.9).contains(&c), "{solver:?}: C_max body {c}");
        assert!(
            (c - g).abs() <= 1e-12 * g,
            "{solver:?}: first {c}, largest {g}"
        );
        let t = m.t_star_max_body.unwrap();
        assert!((1.8..1.9).contains(&t), "{solver:?}: t* {t}");
        assert!(m.jerk_body.unwrap() > 0.0);
        assert_eq!(
            m.peak_kind_body,
            gannet_core::metrics::PeakKind::LocalMaximum
        );
    }
}
