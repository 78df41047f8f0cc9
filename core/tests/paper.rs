//! docs/model.md section 8: the numbers the model must reproduce, and the solver's own consistency checks.

use gannet_core::chain::Chain;
use gannet_core::law::EventKind;
use gannet_core::metrics::PeakKind;
use gannet_core::ode::Tolerances;
use gannet_core::paper::{self, TABLE3, TABLE3_CHECKED};
use gannet_core::prelude::*;

#[test]
fn table3_model_columns_within_two_percent() {
    let rows = paper::table3().unwrap();
    for beta in TABLE3_CHECKED {
        let r = rows.iter().find(|r| r.beta_deg == beta).unwrap();
        let t = TABLE3.iter().find(|t| t.beta_deg == beta).unwrap();
        assert!(
            (r.c_max - t.c_max_model).abs() <= 0.02 * t.c_max_model,
            "beta {beta}: C_max {} vs {}",
            r.c_max,
            t.c_max_model
        );
        assert!(
            (r.t_star_max - t.t_star_model).abs() <= 0.02 * t.t_star_model,
            "beta {beta}: t*_max {} vs {}",
            r.t_star_max,
            t.t_star_model
        );
    }
}

#[test]
fn sharp_cones_peak_at_the_peak_depth() {
    // docs/model.md section 5: for 10 to 25 deg the first maximum falls on the kink S = L_p.
    for beta in [10.0, 12.0, 25.0] {
        let p = paper::prototype(beta, Spring::Rigid).unwrap();
        let mut sim = Simulation::new(p, Entry::Speed(2.2), Tolerances::default()).unwrap();
        sim.advance_to(0.1, None).unwrap();
        let lp = sim
            .events()
            .iter()
            .find(|e| e.kind == EventKind::PeakDepth)
            .unwrap()
            .t;
        let m = sim.metrics();
        // The step redone to end on the event lands within ~rtol of S = L_p, so the kink of the
        // numerical solution lies within ~1e-7 t of the located event time.
        let t = m.t_max_body.unwrap();
        assert!(
            (t - lp).abs() < 1e-7 * lp,
            "beta {beta}: peak at {t} s, L_p at {lp} s"
        );
    }
}

#[test]
fn section_6_claims_at_5_4_m_per_s() {
    let c = paper::claims().unwrap();
    // "about 98 %, 99 %, 97 %": within one percentage point.
    assert!((c.jerk_reduction_45_rigid - 0.98).abs() < 0.01, "{c:?}");
    assert!((c.jerk_reduction_80_soft - 0.99).abs() < 0.01, "{c:?}");
    assert!((c.jerk_reduction_80_firm - 0.97).abs() < 0.01, "{c:?}");
    // "about 90 %" for the blunt nose: both springs within five points.
    assert!((c.peak_reduction_80_firm - 0.90).abs() < 0.05, "{c:?}");
    assert!((c.peak_reduction_80_soft - 0.90).abs() < 0.05, "{c:?}");
    // "within about 1.5 %".
    assert!(c.impulse_per_mass_max_difference < 0.015, "{c:?}");
}

#[test]
fn c_max_is_converged_to_a_hundredth_of_a_percent_at_default_tolerances() {
    let tight = Tolerances {
        rtol: 1e-12,
        atol: 1e-14,
        max_step: 1e-3,
    };
    for spring in [Spring::Rigid, Spring::Firm, Spring::Soft] {
        for beta in [10.0, 45.0, 80.0] {
            for u in [2.2, 5.4] {
                let p = paper::prototype(beta, spring).unwrap();
                let run = |tolerances| {
                    simulate(
                        &p,
                        Entry::Speed(u),
                        &RunOptions {
                            duration: 0.1,
                            tolerances,
                            ..Default::default()
                        },
                    )
                    .unwrap()
                };
                let (m, r) = (run(Tolerances::default()), run(tight));
                for (a, b, what) in [
                    (m.c_max_body, r.c_max_body, "C_max body"),
                    (m.c_max_nose, r.c_max_nose, "C_max nose"),
                    (m.t_star_max_body, r.t_star_max_body, "t*_max body"),
                ] {
                    let (a, b) = (a.unwrap(), b.unwrap());
                    assert!(
                        ((a - b) / b).abs() < 1e-4,
                        "{spring:?} {beta} deg {u} m/s {what}: {a} vs {b}"
                    );
                }
            }
        }
    }
}

#[test]
fn energy_ledger_closes() {
    let tol = Tolerances {
        rtol: 1e-10,
        atol: 1e-13,
        max_step: 1e-3,
    };
    for (beta, spring, u) in [
        (80.0, Spring::Firm, 5.4),
        (25.0, Spring::Soft, 2.2),
        (60.0, Spring::Rigid, 3.1),
    ] {
        let p = paper::prototype(beta, spring).unwrap();
        let m = simulate(
            &p,
            Entry::Speed(u),
            &RunOptions {
                duration: 0.1,
                tolerances: tol,
                ..Default::default()
            },
        )
        .unwrap();
        assert!(
            m.ledger_max_residual < 1e-6,
            "{beta} {spring:?}: {}",
            m.ledger_max_residual
        );
        // Water only takes energy, except that a sharp cone keeps gaining speed under gravity
        // (the paper, section 5.1): the 25 deg run may end above E0.
        if beta >= 30.0 {
            assert!(
                m.energy_end_over_e0 < 1.0 + m.ledger_max_residual,
                "{beta}: {}",
                m.energy_end_over_e0
            );
        }
    }
    // A ten-segment neck with dampers everywhere, from a height.
    let law = WaterEntryLaw::paper(Nose::paper(70.0), Water::default()).unwrap();
    let chain = Chain {
        masses: vec![0.3, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.06],
        stiffness: vec![3000.0; 9],
        damping: vec![2.0; 9],
    };
    let p = Projectile::new(chain, law).unwrap();
    let m = simulate(
        &p,
        Entry::Height(1.0),
        &RunOptions {
            duration: 0.1,
            tolerances: tol,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        m.ledger_max_residual < 1e-6,
        "N = 10: {}",
        m.ledger_max_residual
    );
}

#[test]
fn a_stiff_spring_tends_to_the_rigid_projectile() {
    let beta = 60.0;
    let law = WaterEntryLaw::paper(Nose::paper(beta), Water::default()).unwrap();
    let (m1, m2) = (0.55, 0.064);
    let rigid = simulate(
        &Projectile::new(Chain::rigid(m1 + m2), law).unwrap(),
        Entry::Speed(3.1),
        &RunOptions::default(),
    )
    .unwrap();
    let c_rigid = rigid.c_max_body.unwrap();
    let mut last = f64::INFINITY;
    for k in [1e5, 1e6, 1e7, 1e8] {
        let chain = Chain {
            masses: vec![m1, m2],
            stiffness: vec![k],
            damping: vec![2.0 * (k * m2).sqrt()],
        };
        let m = simulate(
            &Projectile::new(chain, law).unwrap(),
            Entry::Speed(3.1),
            &RunOptions::default(),
        )
        .unwrap();
        // The body sees the whole force less the nose's share: C_body m/m1 -> C_rigid.
        let c = m.c_global_max_body.unwrap() * (m1 + m2) / m1;
        let gap = ((c - c_rigid) / c_rigid).abs();
        assert!(gap < last, "k = {k}: gap {gap} did not shrink from {last}");
        last = gap;
    }
    assert!(last < 5e-3, "k = 1e8: still {last} from rigid");
}

#[test]
fn free_fall_before_entry_and_no_force_above_water() {
    let p = paper::prototype(45.0, Spring::Firm).unwrap();
    let g = 9.81;
    let h = 0.5;
    let mut sim = Simulation::new(p.clone(), Entry::Height(h), Tolerances::default()).unwrap();
    let t_fall = (2.0 * h / g).sqrt();
    assert!((sim.time() + t_fall).abs() < 1e-15);
    // Half-way down: exactly free fall, every segment together, springs unloaded.
    sim.advance_to(-0.5 * t_fall, None).unwrap();
    let tau = 0.5 * t_fall;
    let y = sim.state();
    for i in 0..2 {
        assert!(
            (y[i] - (-h + 0.5 * g * tau * tau)).abs() < 1e-12,
            "x_{i} = {}",
            y[i]
        );
        assert!((y[2 + i] - g * tau).abs() < 1e-12);
        assert!(
            (p.specific_force(sim.derivative(), i)).abs() < 1e-12,
            "an accelerometer reads 0 in free fall"
        );
    }
    assert_eq!(p.hydro(y), HydroForces::default());
    sim.advance_to(0.01, None).unwrap();
    let imp = sim.impact_time().unwrap();
    // Free fall is a quadratic, which the 5th-order steps integrate exactly up to rounding and
    // the atol = 1e-10 m position control: 1e-10 m at 3.1 m/s is ~3e-11 s.
    assert!(imp.abs() < 1e-10, "impact at {imp} s, expected 0");
    assert!((sim.impact_speed() - (2.0 * g * h).sqrt()).abs() < 1e-15);
    assert_eq!(sim.events()[0].kind, EventKind::Impact);
    // The same drop started at impact gives the same peak.
    let a = sim.metrics();
    let mut b =
        Simulation::new(p, Entry::Speed((2.0 * g * h).sqrt()), Tolerances::default()).unwrap();
    b.advance_to(0.01, None).unwrap();
    let b = b.metrics();
    assert!((a.c_max_body.unwrap() - b.c_max_body.unwrap()).abs() < 1e-6 * b.c_max_body.unwrap());
}

#[test]
fn events_are_located_in_order() {
    let p = paper::prototype(80.0, Spring::Rigid).unwrap();
    let law = *p.law();
    let mut sim = Simulation::new(p.clone(), Entry::Speed(5.4), Tolerances::default()).unwrap();
    sim.advance_to(0.1, None).unwrap();
    let kinds: Vec<EventKind> = sim.events().iter().map(|e| e.kind).collect();
    // L_p > h for 80 deg (L_p/h = 1.06).
    assert_eq!(
        kinds,
        vec![
            EventKind::ConeSubmerged,
            EventKind::PeakDepth,
            EventKind::BodySubmerged
        ]
    );
    assert!(law.peak_depth() > law.cone_height());
}

/// A sharp rigid cone's slamming peak is on the kink of `dm/dS` at `S = L_p` (the paper's
/// convention for 10 to 25 deg) at every impact speed, also where the value falls just past
/// the kink and recovers within the solver's next step (12 deg at 5.4 m/s, where a later
/// buoyancy-driven maximum at t* = 3 was reported before).
#[test]
fn a_sharp_cones_first_peak_is_on_the_kink() {
    for beta in [10.0, 12.0, 25.0] {
        for u0 in presets::IMPACT_SPEEDS {
            let p = paper::prototype(beta, Spring::Rigid).unwrap();
            let mut sim = Simulation::new(p, Entry::Speed(u0), Tolerances::default()).unwrap();
            sim.advance_to(0.1, None).unwrap();
            let m = sim.metrics();
            let kink = sim
                .events()
                .iter()
                .find(|e| e.kind == EventKind::PeakDepth)
                .unwrap()
                .t;
            let t = m.t_max_body.unwrap();
            assert!(
                (t - kink).abs() < 1e-6 * kink,
                "{beta} deg {u0} m/s: peak at {t} s, kink at {kink} s"
            );
            assert_eq!(m.peak_kind_body, PeakKind::LocalMaximum);
        }
    }
}

/// `max_compression` is the largest shortening of any link, located on the solution: a dense
/// sampling of it (every 1 us) never exceeds it and comes within 1e-6 of it.
#[test]
fn max_compression_is_the_largest_shortening() {
    use gannet_core::simulate::{Sample, simulate_sampled};
    for (beta, spring, u0) in [(80.0, Spring::Soft, 5.4), (60.0, Spring::Firm, 3.1)] {
        let p = paper::prototype(beta, spring).unwrap();
        let mut sampled: f64 = 0.0;
        let sim = simulate_sampled(
            &p,
            Entry::Speed(u0),
            &RunOptions::default(),
            1e-6,
            &mut |s: &Sample| sampled = sampled.max(s.y[0] - s.y[1]),
        )
        .unwrap();
        let m = sim.metrics().max_compression;
        assert!(m > 1e-4, "{beta} {spring:?}: {m}");
        assert!(sampled <= m * (1.0 + 1e-9), "{sampled} > {m}");
        assert!(sampled >= m * (1.0 - 1e-6), "{sampled} vs {m}");
    }
    // A rigid projectile has no link to shorten.
    let m = paper::run_prototype(60.0, Spring::Rigid, 3.1).unwrap();
    assert_eq!(m.max_compression, 0.0);
}

/// `max_neck_compression` is the largest shortening `x_1 - x_N` of the whole chain: the link's
/// own for N = 2, and on a neck of 8 segments at least any link's and within 1e-6 of a dense
/// (1 us) sampling, never below it.
#[test]
fn max_neck_compression_is_the_whole_chains_shortening() {
    use gannet_core::neck::NeckSpec;
    use gannet_core::projectile::Projectile;
    use gannet_core::simulate::{Sample, simulate_sampled};
    let two = paper::run_prototype(60.0, Spring::Firm, 5.4).unwrap();
    assert_eq!(two.max_neck_compression, two.max_compression);
    let rigid = paper::run_prototype(60.0, Spring::Rigid, 5.4).unwrap();
    assert_eq!(rigid.max_neck_compression, 0.0);
    let law = *paper::prototype(60.0, Spring::Firm).unwrap().law();
    let p = Projectile::new(NeckSpec::uniform(8, 0.04).chain(60.0).unwrap(), law).unwrap();
    let mut sampled: f64 = 0.0;
    let sim = simulate_sampled(
        &p,
        Entry::Speed(5.4),
        &RunOptions::default(),
        1e-6,
        &mut |s: &Sample| sampled = sampled.max(s.y[0] - s.y[7]),
    )
    .unwrap();
    let m = sim.metrics();
    // Seven links in series share the stroke: the whole neck shortens by several links' worth.
    assert!(
        m.max_neck_compression > 3.0 * m.max_compression,
        "{} vs {}",
        m.max_neck_compression,
        m.max_compression
    );
    assert!(
        sampled <= m.max_neck_compression * (1.0 + 1e-9),
        "{sampled}"
    );
    assert!(
        sampled >= m.max_neck_compression * (1.0 - 1e-6),
        "{sampled}"
    );
}
