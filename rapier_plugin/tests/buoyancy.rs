//! The two buoyancy conventions of a rapier scene against the core's 1-D model, on every
//! prototype of the paper (docs/rapier.md): with the paper's convention the scene is the core's
//! model; with each segment floating by its own geometry a sprung prototype differs once its
//! rear body is wet.
//!
//! `cargo test --release -p gannet-rapier --test buoyancy -- --nocapture` prints the table of
//! docs/rapier.md.

use gannet_core::presets::{self, Spring};
use gannet_core::simulate::{Entry, RunOptions, simulate};
use gannet_rapier::compare::{Comparison, paper_prototype};
use gannet_rapier::prelude::Buoyancy;
use rayon::prelude::*;

/// The step of the plugin's other drop tests: the rigid peaks are within 0.3 % of the core.
const DT: f64 = 1e-5;

/// A prototype: cone (deg), spring, impact speed (m/s).
type Case = (f64, Spring, f64);

/// Every prototype of the paper: the ten cones, rigid, firm and soft, at the three speeds.
fn prototypes() -> Vec<Case> {
    let mut all = vec![];
    for beta in presets::CONE_ANGLES {
        for spring in [Spring::Rigid, Spring::Firm, Spring::Soft] {
            for u0 in presets::IMPACT_SPEEDS {
                all.push((beta, spring, u0));
            }
        }
    }
    all
}

/// A prototype under both conventions ([`Buoyancy::ALL`]: per-segment, paper), each run up to
/// a little past the core's first body peak (a local maximum, or the value at `S = L_p` where
/// there is none): the same peaks as the example's 0.1 s, in a fraction of the steps.
fn both((beta, spring, u0): Case) -> [Comparison; 2] {
    let p = gannet_core::paper::prototype(beta, spring).unwrap();
    let full = simulate(&p, Entry::Speed(u0), &RunOptions::default()).unwrap();
    let duration = 1.3 * full.t_max_body.unwrap();
    Buoyancy::ALL.map(|b| paper_prototype(beta, spring, u0, DT, duration, b).unwrap())
}

fn label((beta, spring, u0): Case) -> String {
    format!("{beta} deg {} {u0} m/s", spring.label())
}

/// `(C_max, t*)` relative to the core.
fn differences(case: Case, c: &Comparison) -> (f64, f64) {
    let none = || panic!("{} {}: no body peak", label(case), c.buoyancy.label());
    (
        c.c_max_body_difference().unwrap_or_else(none),
        c.t_star_max_body_difference().unwrap_or_else(none),
    )
}

/// Whether the rear body was wet at the body's peak: the nose deeper than its cone.
fn rear_body_wet(c: &Comparison) -> bool {
    let t = c.t_star_max_body.unwrap() * c.core.cone_height / c.core.u0;
    let s = c.scene.samples.iter().find(|s| s.t >= t).unwrap();
    s.depth > c.core.cone_height
}

#[test]
fn the_papers_buoyancy_reproduces_the_core_and_per_segment_differs_once_the_rear_body_is_wet() {
    let cases = prototypes();
    assert_eq!(cases.len(), 90);
    let runs: Vec<[Comparison; 2]> = cases.par_iter().map(|&case| both(case)).collect();
    let mut worst_paper = (0.0_f64, String::new());
    let (mut c_rows, mut t_rows) = (String::new(), String::new());
    for (&case, [geometry, law]) in cases.iter().zip(&runs) {
        let ((gc, gt), (lc, lt)) = (differences(case, geometry), differences(case, law));
        for w in [lc.abs(), lt.abs()] {
            if w > worst_paper.0 {
                worst_paper = (w, label(case));
            }
        }
        assert!(
            geometry.scene.warnings.is_empty() && law.scene.warnings.is_empty(),
            "{}: {:?} {:?}",
            label(case),
            geometry.scene.warnings,
            law.scene.warnings
        );
        let wet = rear_body_wet(law);
        if case.1 == Spring::Rigid || !wet {
            // One body whose colliders are the law's cone and body, or a nose whose rear body is
            // still dry: it floats alike either way.
            assert!(
                (gc - lc).abs() < 5e-4 && (gt - lt).abs() < 5e-4,
                "{}: per-segment {gc} {gt}, paper {lc} {lt}",
                label(case)
            );
        } else {
            // Sprung with a wet rear body: per segment, the body's peak is off the core's by
            // more than the paper's convention leaves.
            assert!(
                gc.abs() > lc.abs() + 0.003,
                "{}: per-segment {gc}, paper {lc}",
                label(case)
            );
        }
        // The markdown tables of docs/rapier.md: one row per cone and spring, the three speeds.
        let mark = if case.1 != Spring::Rigid && !wet {
            " (dry)"
        } else {
            ""
        };
        for (table, g, l) in [(&mut c_rows, gc, lc), (&mut t_rows, gt, lt)] {
            if case.2 == presets::IMPACT_SPEEDS[0] {
                *table += &format!("| {} | {} |", case.0, case.1.label());
            }
            *table += &format!(" {:+.2} / {:+.2}{mark} |", 100.0 * g, 100.0 * l);
            if case.2 == presets::IMPACT_SPEEDS[2] {
                *table += "\n";
            }
        }
    }
    let head =
        "| cone (deg) | spring | 2.2 m/s | 3.1 m/s | 5.4 m/s |\n| --- | --- | --- | --- | --- |";
    println!(
        "rapier - core, relative (%), per-segment / paper\n\nC_max body:\n\n{head}\n{c_rows}\n\
         t*_max body:\n\n{head}\n{t_rows}"
    );
    // The paper's convention: every prototype's C_max and t* of the body within 1 % of the core.
    assert!(
        worst_paper.0 < 0.01,
        "paper buoyancy worst {:.3} % ({})",
        100.0 * worst_paper.0,
        worst_paper.1
    );
    // Per segment, the three cases: the rear body's own buoyancy raises its peak by
    // about 1, 2 and 4 %.
    let find = |case: Case| &runs[cases.iter().position(|&c| c == case).unwrap()];
    for (case, low, high) in [
        ((60.0, Spring::Firm, 3.1), 0.005, 0.015),
        ((80.0, Spring::Soft, 5.4), 0.01, 0.03),
        ((45.0, Spring::Soft, 2.2), 0.025, 0.06),
    ] {
        let (g, _) = differences(case, &find(case)[0]);
        assert!(
            (low..high).contains(&g),
            "{}: per-segment {:+.2} %",
            label(case),
            100.0 * g
        );
    }
    // The sharpest cones on the soft spring at 5.4 m/s: per segment, the body's C pauses on a
    // shoulder at t* ~ 1.55 before the peak the core has, and that shoulder is its first local
    // maximum, far earlier and lower than the core's.
    for beta in [10.0, 12.0] {
        let case = (beta, Spring::Soft, 5.4);
        let (g, gt) = differences(case, &find(case)[0]);
        assert!(
            g < -0.1 && gt < -0.3,
            "{}: per-segment {:+.2} %, t* {:+.2} %",
            label(case),
            100.0 * g,
            100.0 * gt
        );
    }
}
