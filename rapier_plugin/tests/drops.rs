//! The hook in rapier scenes against the core solver and against exact statics.

use gannet_core::presets::{self, Spring};
use gannet_rapier::drop::vertical_drop;
use gannet_rapier::prelude::*;
use rapier3d_f64::prelude::*;
use std::f64::consts::FRAC_PI_2;

/// 1e-5 s resolves the 80 deg impact time h/U0 = 1.5 ms at 3.1 m/s in 150 steps: the rigid
/// peaks are then within 0.3 % of the core (see `rigid_peak_converges_as_the_step_shrinks`).
const DT: f64 = 1e-5;

fn relative(a: Option<f64>, b: Option<f64>) -> f64 {
    ((a.unwrap() - b.unwrap()) / b.unwrap()).abs()
}

#[test]
fn vertical_drops_agree_with_the_core_solver() {
    for beta in [60.0, 80.0] {
        for spring in [Spring::Rigid, Spring::Firm, Spring::Soft] {
            let chain = presets::prototype(beta, spring, presets::PAPER_DAMPING).unwrap();
            let r = vertical_drop(
                SegmentedProjectileBuilder::paper(beta, spring).unwrap(),
                beta,
                &chain.masses,
                3.1,
                DT,
                0.03,
            )
            .unwrap();
            let native = gannet_core::paper::run_prototype(beta, spring, 3.1).unwrap();
            let (dc, dt) = (
                relative(r.c_max_body, native.c_max_body),
                relative(r.t_star_max_body, native.t_star_max_body),
            );
            assert!(
                dc < 0.03 && dt < 0.03,
                "{beta} deg {spring:?}: C_max off by {:.2} %, t*_max by {:.2} %",
                100.0 * dc,
                100.0 * dt
            );
            assert!(r.warnings.is_empty(), "{:?}", r.warnings);
        }
    }
}

#[test]
fn rigid_peak_converges_as_the_step_shrinks() {
    let chain = presets::prototype(80.0, Spring::Rigid, 10.0).unwrap();
    let native = gannet_core::paper::run_prototype(80.0, Spring::Rigid, 3.1).unwrap();
    let err = |dt| {
        let r = vertical_drop(
            SegmentedProjectileBuilder::paper(80.0, Spring::Rigid).unwrap(),
            80.0,
            &chain.masses,
            3.1,
            dt,
            0.01,
        )
        .unwrap();
        (relative(r.c_max_body, native.c_max_body), r.warnings)
    };
    let (e8, w8) = err(8e-5);
    let (e4, _) = err(4e-5);
    let (e2, _) = err(2e-5);
    assert!(
        e8 > e4 && e4 > e2,
        "errors {e8} {e4} {e2} should shrink with the step"
    );
    assert!(
        w8.iter().any(|w| w.contains("coarse for the impact time")),
        "a coarse step is warned about: {w8:?}"
    );
}

fn world(dt: f64) -> PhysicsWorld {
    let mut w = PhysicsWorld::default();
    w.integration_parameters.dt = dt;
    w
}

#[test]
fn free_fall_before_contact_is_exact() {
    let mut w = world(1e-4);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let p = SegmentedProjectileBuilder::paper(45.0, Spring::Rigid)
        .unwrap()
        .tip_at(Vector::new(0.0, 1.0, 0.0))
        .velocity(Vector::new(0.0, -1.0, 0.0))
        .build(&mut w, &mut hook)
        .unwrap();
    for _ in 0..1000 {
        hook.apply(&mut w).unwrap();
        w.step();
    }
    let b = &w.bodies[p.nose];
    let v = b.linvel().y;
    assert!((v - (-1.0 - 9.81 * 0.1)).abs() < 1e-9, "v = {v}");
    assert_eq!(b.gravity_scale(), 1.0);
    let d = hook.diagnostics(p.nose).unwrap();
    assert_eq!(
        (d.added_mass, d.unsteady, d.drag, d.buoyancy),
        (0.0, 0.0, 0.0, 0.0)
    );
    assert!(d.depth < 0.0);
}

/// The first peak of the specific force `a + g` (up) on a rigid 80 deg drop at 3.1 m/s, with the
/// hook's added-mass tolerance `tol`; and how many steps changed the mass rapier holds.
fn rigid_drop_peak(tol: f64) -> (f64, usize) {
    let mut w = world(DT);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    hook.set_added_mass_tolerance(tol).unwrap();
    let p = SegmentedProjectileBuilder::paper(80.0, Spring::Rigid)
        .unwrap()
        .tip_at(Vector::new(0.0, 1e-4, 0.0))
        .velocity(Vector::new(0.0, -3.1, 0.0))
        .build(&mut w, &mut hook)
        .unwrap();
    let base = w.bodies[p.nose].mass();
    let (mut peak, mut updates) = (f64::NEG_INFINITY, 0);
    let mut held = base;
    for _ in 0..3000 {
        let v0 = w.bodies[p.nose].linvel().y;
        hook.apply(&mut w).unwrap();
        w.step();
        let b = &w.bodies[p.nose];
        let added = hook.diagnostics(p.nose).unwrap().added_mass;
        // The mass rapier integrates with is within the tolerance of the law's.
        let total = base + added;
        assert!(
            (b.mass() - total).abs() <= tol * total + 1e-12,
            "held {} vs {total} at tolerance {tol}",
            b.mass()
        );
        updates += usize::from(b.mass() != held);
        held = b.mass();
        let f = (b.linvel().y - v0) / DT + 9.81; // the water's force per unit mass, up
        if peak > 1.0 && f < 0.9 * peak {
            break; // well past the first peak
        }
        peak = peak.max(f);
    }
    (peak, updates)
}

#[test]
fn the_added_mass_tolerance_bounds_the_peak_change() {
    let (exact, every_step) = rigid_drop_peak(0.0);
    let tol = gannet_rapier::hook::DEFAULT_ADDED_MASS_TOLERANCE;
    let (default, fewer) = rigid_drop_peak(tol);
    let (coarse, fewest) = rigid_drop_peak(1e-2);
    // The acceleration changes by at most the tolerance (as a fraction of m + m_a).
    let change = |p: f64| ((p - exact) / exact).abs();
    assert!(
        change(default) < tol,
        "default tolerance: {}",
        change(default)
    );
    assert!(change(coarse) < 1e-2, "1e-2: {}", change(coarse));
    assert!(
        every_step > fewer && fewer > fewest,
        "mass updates {every_step} {fewer} {fewest}"
    );
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let e = hook.set_added_mass_tolerance(0.5).unwrap_err().to_string();
    assert!(
        e.contains("hook.added_mass_tolerance") && e.contains("0.5") && e.contains("[0, 0.01]"),
        "{e}"
    );
}

#[test]
fn a_light_body_floats_at_its_analytic_draft() {
    // An upright cylinder, a level one (a log) and a ball, all exact paths, at 40 % of water's
    // density.
    for shape in ["cylinder", "log", "ball"] {
        let mut w = world(1e-3);
        let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
        let (r, hh) = (0.05, 0.1);
        let (collider, volume) = match shape {
            "cylinder" | "log" => (
                ColliderBuilder::cylinder(hh, r),
                std::f64::consts::PI * r * r * 2.0 * hh,
            ),
            _ => (
                ColliderBuilder::ball(r),
                4.0 / 3.0 * std::f64::consts::PI * r.powi(3),
            ),
        };
        let m = 0.4 * 1000.0 * volume;
        let lying = if shape == "log" { FRAC_PI_2 } else { 0.0 };
        let b = w.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(0.0, 0.02, 0.0))
                .rotation(Vector::new(0.0, 0.0, lying))
                .linear_damping(5.0)
                .angular_damping(5.0),
        );
        w.colliders
            .insert_with_parent(collider.mass(m), b, &mut w.bodies);
        hook.float(&mut w.bodies, &w.colliders, b).unwrap();
        for _ in 0..20_000 {
            hook.apply(&mut w).unwrap();
            w.step();
        }
        let y = w.bodies[b].translation().y;
        let sub = hook.diagnostics(b).unwrap().submerged_volume;
        assert!(
            (sub - 0.4 * volume).abs() < 1e-3 * volume,
            "{shape}: submerged {sub} vs {}",
            0.4 * volume
        );
        if shape == "log" {
            // The log stays level: buoyancy acts through its centre.
            let axis = w.bodies[b].rotation() * Vector::Y;
            assert!(axis.y.abs() < 1e-6, "log axis {axis:?}");
        }
        if shape == "cylinder" {
            // Draft 0.4 of the height: the centre 0.1 * 2 hh above the surface.
            assert!(
                (y - 0.1 * 2.0 * hh).abs() < 1e-3 * 2.0 * hh,
                "cylinder centre at {y}"
            );
        }
    }
}

#[test]
fn an_oblique_entry_floats_alike_exactly_and_by_clipping() {
    // The rigid prototype 20 deg from vertical: the cone's base and the cylinder cross the surface
    // at a tilt. The exact sections against clipping 64- and 48-sided meshes scaled to the
    // shapes' volumes (the facets' loss, 0.16 % and 0.29 %, is then uniform only up to 0.2 %).
    let run = |clip: bool| {
        let mut w = world(1e-5);
        let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
        hook.clip_every_collider(clip);
        let t = 20f64.to_radians();
        let dir = Vector::new(t.sin(), -t.cos(), 0.0);
        let p = SegmentedProjectileBuilder::paper(60.0, Spring::Rigid)
            .unwrap()
            .tip_at(Vector::ZERO)
            .direction(dir)
            .velocity(dir * 1.5)
            .build(&mut w, &mut hook)
            .unwrap();
        let mut volumes = vec![];
        for _ in 0..3000 {
            hook.apply(&mut w).unwrap();
            w.step();
            let d = hook.diagnostics(p.nose).unwrap();
            assert!(d.clipped == clip || d.submerged_volume == 0.0, "{d:?}");
            volumes.push(d.submerged_volume);
        }
        (volumes, *w.bodies[p.nose].position())
    };
    let (exact, pose_exact) = run(false);
    let (clipped, pose_clipped) = run(true);
    let most = exact.iter().cloned().fold(0.0, f64::max);
    // The cone holds 1.06e-5 m^3: beyond it the cylinder is wet too.
    assert!(most > 5e-5, "the cylinder is reached: {most} m^3");
    for (i, (e, c)) in exact.iter().zip(&clipped).enumerate() {
        assert!(
            (e - c).abs() < 2e-3 * e.max(1e-2 * most),
            "step {i}: {e} vs {c}"
        );
    }
    assert!((pose_exact.translation - pose_clipped.translation).length() < 1e-5);
    assert!(pose_exact.rotation.angle_between(pose_clipped.rotation) < 1e-4);
}

#[test]
fn forces_do_not_pile_up_and_other_forces_stay() {
    let mut w = world(1e-5);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let p = SegmentedProjectileBuilder::paper(60.0, Spring::Rigid)
        .unwrap()
        .tip_at(Vector::new(0.0, -0.005, 0.0))
        .velocity(Vector::new(0.0, -3.0, 0.0))
        .build(&mut w, &mut hook)
        .unwrap();
    let mine = Vector::new(1.5, 0.0, 0.0);
    w.bodies[p.nose].add_force(mine, true);
    hook.apply(&mut w).unwrap();
    let once = w.bodies[p.nose].user_force();
    for _ in 0..5 {
        hook.apply(&mut w).unwrap();
    }
    let again = w.bodies[p.nose].user_force();
    assert!((once - again).length() < 1e-12, "{once:?} vs {again:?}");
    let d = hook.diagnostics(p.nose).unwrap();
    let water = Vector::new(0.0, d.unsteady + d.drag + d.buoyancy, 0.0);
    assert!(
        (again - mine - water).length() < 1e-9 * water.length(),
        "the user's force stays: {again:?}"
    );
}

/// A damped ball of radius 5 cm at 0.4 times water's density, floated by `hook`: its handle and
/// volume.
fn floating_ball(w: &mut PhysicsWorld, hook: &mut WaterEntryHook) -> (RigidBodyHandle, f64) {
    let r = 0.05;
    let volume = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let b = w.bodies.insert(
        RigidBodyBuilder::dynamic()
            .linear_damping(5.0)
            .angular_damping(5.0),
    );
    w.colliders.insert_with_parent(
        ColliderBuilder::ball(r).mass(0.4 * 1000.0 * volume),
        b,
        &mut w.bodies,
    );
    hook.float(&mut w.bodies, &w.colliders, b).unwrap();
    (b, volume)
}

#[test]
fn a_scene_that_resets_its_forces_every_step_keeps_the_water() {
    // The rapier habit of `reset_forces` every step, then the hook, then the scene's own forces,
    // on a ball that settles afloat (its buoyancy then the same every step): the water's force
    // is there at every step, and the ball floats at its analytic submerged volume.
    let mut w = world(1e-3);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let (b, volume) = floating_ball(&mut w, &mut hook);
    let mine = Vector::new(0.0, 0.0, 0.25);
    for i in 0..5000 {
        w.bodies[b].reset_forces(false);
        hook.apply(&mut w).unwrap();
        w.bodies[b].add_force(mine, false);
        let d = hook.diagnostics(b).unwrap();
        let expected = mine + Vector::Y * d.buoyancy;
        let got = w.bodies[b].user_force();
        assert!(
            (got - expected).length() < 1e-9,
            "step {i}: {got:?} vs {expected:?}"
        );
        w.step();
    }
    let sub = hook.diagnostics(b).unwrap().submerged_volume;
    assert!((sub - 0.4 * volume).abs() < 1e-3 * volume, "floats: {sub}");
}

#[test]
fn the_hook_keeps_a_bodys_own_mass_and_gives_back_what_it_took() {
    // A body whose mass is an additional mass (colliders of zero density) and whose gravity
    // scale is its own: in the water the added mass comes on top of both, and `detach` gives
    // the body back as it was; a body removed from the set is forgotten, not an error.
    let mut w = world(1e-5);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    hook.set_added_mass_tolerance(0.0).unwrap();
    let b = w.bodies.insert(
        RigidBodyBuilder::dynamic()
            .additional_mass(0.6)
            .gravity_scale(0.5)
            .linvel(Vector::new(0.0, -3.0, 0.0)),
    );
    w.colliders.insert_with_parent(
        ColliderBuilder::cone(0.0075, 0.026)
            .density(0.0)
            .translation(Vector::new(0.0, 0.0075, 0.0))
            .rotation(Vector::new(std::f64::consts::PI, 0.0, 0.0)),
        b,
        &mut w.bodies,
    );
    w.bodies[b].recompute_mass_properties_from_colliders(&w.colliders);
    let inertia = w.bodies[b]
        .mass_properties()
        .local_mprops
        .principal_inertia();
    assert!((w.bodies[b].mass() - 0.6).abs() < 1e-12);
    hook.attach_in(&mut w, b, WettedBody::cone(60.0)).unwrap();
    let mine = Vector::new(0.1, 0.0, 0.0);
    w.bodies[b].add_force(mine, false);
    for _ in 0..300 {
        hook.apply(&mut w).unwrap();
        w.step();
    }
    let added = hook.diagnostics(b).unwrap().added_mass;
    assert!(added > 0.0);
    let body = &w.bodies[b];
    assert!(
        (body.mass() - (0.6 + added)).abs() < 1e-12,
        "mass {}",
        body.mass()
    );
    // The inertia is the body's: its trace to rounding, each moment up to the ~sqrt(eps) of an
    // eigen-decomposition with two equal moments.
    let now = body.mass_properties().local_mprops.principal_inertia();
    let trace = |v: Vector| v.x + v.y + v.z;
    assert!((trace(now) - trace(inertia)).abs() < 1e-12 * trace(inertia));
    assert!(
        (now - inertia).length() < 1e-7 * inertia.length(),
        "{now:?} vs {inertia:?}"
    );
    assert!((body.gravity_scale() - 0.5 * 0.6 / (0.6 + added)).abs() < 1e-12);

    assert!(hook.detach(&mut w.bodies, b).unwrap());
    assert!(!hook.detach(&mut w.bodies, b).unwrap());
    w.step();
    let body = &w.bodies[b];
    assert!(
        (body.user_force() - mine).length() < 1e-12,
        "{:?}",
        body.user_force()
    );
    assert!((body.mass() - 0.6).abs() < 1e-12, "mass {}", body.mass());
    assert_eq!(body.gravity_scale(), 0.5);

    hook.float(&mut w.bodies, &w.colliders, b).unwrap();
    w.remove_body(b);
    hook.apply(&mut w).unwrap();
    assert!(hook.diagnostics(b).is_none());
    assert!(hook.warnings().iter().any(|m| m.contains("removed")));
}

#[test]
fn a_long_run_with_springs_stays_finite_and_gains_no_energy() {
    let mut w = world(1e-5);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let u0 = 5.4;
    let b = SegmentedProjectileBuilder::paper(80.0, Spring::Soft)
        .unwrap()
        .tip_at(Vector::new(0.0, 1e-4, 0.0))
        .velocity(Vector::new(0.0, -u0, 0.0));
    let p = b.build(&mut w, &mut hook).unwrap();
    let chain = presets::prototype(80.0, Spring::Soft, 10.0).unwrap();
    let masses = chain.masses.clone();
    let y0: Vec<f64> = p
        .segments
        .iter()
        .map(|&h| w.bodies[h].translation().y)
        .collect();
    let energy = |w: &PhysicsWorld| {
        let mut e = 0.0;
        for (i, &h) in p.segments.iter().enumerate() {
            let b = &w.bodies[h];
            e += 0.5 * masses[i] * b.linvel().length_squared()
                + masses[i] * 9.81 * (b.translation().y - y0[i]);
        }
        let ext =
            (w.bodies[p.nose].translation().y - y0[1]) - (w.bodies[p.rear].translation().y - y0[0]);
        e + 0.5 * chain.stiffness[0] * ext * ext
    };
    let e0 = energy(&w);
    for k in 0..30_000 {
        hook.apply(&mut w).unwrap();
        w.step();
        if k % 100 == 0 {
            let e = energy(&w);
            assert!(e.is_finite(), "step {k}: energy {e}");
            // Water only takes energy (buoyancy's store is >= 0): mechanical energy never exceeds E0.
            assert!(e <= e0 * (1.0 + 1e-3), "step {k}: energy {e} > E0 {e0}");
        }
    }
    for &h in &p.segments {
        assert!(w.bodies[h].translation().is_finite() && w.bodies[h].linvel().is_finite());
    }
}

#[test]
fn the_link_is_a_physical_spring() {
    // Two free bodies on a firm link, no gravity, no water: stretched and released, they
    // oscillate at omega0 = sqrt(k (m1 + m2) / (m1 m2)).
    let mut w = world(1e-5);
    w.gravity = Vector::ZERO;
    let mut hook = WaterEntryHook::new(Water::surface(Vector::new(0.0, -100.0, 0.0), Vector::Y));
    let chain = presets::prototype(60.0, Spring::Firm, 10.0).unwrap();
    // No damper, for a clean period.
    let b = SegmentedProjectileBuilder::new(60.0, 0.052)
        .nose_mass(chain.masses[1])
        .segment(chain.masses[0], 0.25)
        .link(chain.stiffness[0], 0.0)
        .tip_at(Vector::new(0.0, 1.0, 0.0));
    let p2 = b.build(&mut w, &mut hook).unwrap();
    let gap0 = w.bodies[p2.nose].translation().y - w.bodies[p2.rear].translation().y;
    // Kick the link's own degree of freedom (the last generalized velocity): the bodies then
    // oscillate against each other about their common centre of mass.
    let (mb, _) = w.multibody_joints.get_mut(p2.links[0]).unwrap();
    let mut gv = mb.generalized_velocity_mut();
    let n = gv.len();
    gv[n - 1] = 0.1;
    let mut crossings = vec![];
    let mut last = 0.0;
    for k in 0..20_000 {
        w.step();
        let e = w.bodies[p2.nose].translation().y - w.bodies[p2.rear].translation().y - gap0;
        if k > 0 && last < 0.0 && e >= 0.0 {
            crossings.push(k as f64 * 1e-5);
        }
        last = e;
    }
    assert!(crossings.len() >= 3, "no oscillation: {crossings:?}");
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let (m1, m2, k) = (chain.masses[0], chain.masses[1], chain.stiffness[0]);
    let omega = (k * (m1 + m2) / (m1 * m2)).sqrt();
    let expected = 2.0 * std::f64::consts::PI / omega;
    assert!(
        ((period - expected) / expected).abs() < 0.01,
        "period {period} s vs {expected} s"
    );
}

#[test]
fn bad_configurations_are_errors() {
    // A collider the hook cannot float is said, not silently dry.
    let mut w = world(1e-3);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let b = w.bodies.insert(RigidBodyBuilder::dynamic());
    let seg = w.colliders.insert_with_parent(
        ColliderBuilder::segment(Vector::ZERO, Vector::X),
        b,
        &mut w.bodies,
    );
    w.colliders
        .insert_with_parent(ColliderBuilder::ball(0.1), b, &mut w.bodies);
    hook.float(&mut w.bodies, &w.colliders, b).unwrap();
    assert!(
        hook.warnings()
            .iter()
            .any(|m| m.contains(&format!("{seg:?}"))
                && m.contains("Segment")
                && m.contains("no buoyancy")),
        "{:?}",
        hook.warnings()
    );

    let mut w = world(1e-4);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let e = SegmentedProjectileBuilder::new(60.0, -0.05)
        .segment(0.5, 0.25)
        .build(&mut w, &mut hook)
        .unwrap_err()
        .to_string();
    assert!(e.contains("diameter") && e.contains("-0.05"), "{e}");
    for beta in [0.0, 90.0, 120.0, f64::NAN] {
        let e = SegmentedProjectileBuilder::new(beta, 0.05)
            .build(&mut w, &mut hook)
            .unwrap_err()
            .to_string();
        assert!(e.contains("beta_deg") && e.contains("[5, 85]"), "{e}");
    }
    assert!(SegmentedProjectileBuilder::paper(85.0, Spring::Firm).is_err());
    let e = SegmentedProjectileBuilder::new(60.0, 0.05)
        .segment(0.5, 0.25)
        .segment(0.1, 0.1)
        .link(10.0, 1.0)
        .build(&mut w, &mut hook)
        .unwrap_err()
        .to_string();
    assert!(e.contains("links"), "{e}");
    // A handle not in the set.
    let mut other = RigidBodySet::new();
    let stray = other.insert(RigidBodyBuilder::dynamic());
    let _ = other.insert(RigidBodyBuilder::dynamic());
    let stray2 = other.insert(RigidBodyBuilder::dynamic());
    let _ = stray;
    let e = hook
        .float(&mut w.bodies, &w.colliders, stray2)
        .unwrap_err()
        .to_string();
    assert!(e.contains("not in the RigidBodySet"), "{e}");
    let e = hook
        .attach_in(&mut w, stray2, WettedBody::cone(95.0))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("beta_deg") || e.contains("not in the RigidBodySet"),
        "{e}"
    );
    let fixed = w.bodies.insert(RigidBodyBuilder::fixed());
    assert!(
        hook.float(&mut w.bodies, &w.colliders, fixed)
            .unwrap_err()
            .to_string()
            .contains("not dynamic")
    );
    // A drop's speed, step and duration are checked before anything runs.
    let masses = presets::prototype(60.0, Spring::Rigid, 10.0)
        .unwrap()
        .masses;
    let drop = |u0: f64, dt: f64, duration: f64| {
        let b = SegmentedProjectileBuilder::paper(60.0, Spring::Rigid).unwrap();
        vertical_drop(b, 60.0, &masses, u0, dt, duration)
            .unwrap_err()
            .to_string()
    };
    let e = drop(-1.0, 1e-5, 0.01);
    assert!(e.contains("entry.speed") && e.contains("-1"), "{e}");
    let e = drop(3.1, 0.0, 0.01);
    assert!(
        e.contains("run.rapier_dt") && e.contains("[1e-7, 0.001]"),
        "{e}"
    );
    let e = drop(3.1, 1e-7, 10.0);
    assert!(e.contains("run.rapier_dt") && e.contains("1e-6 s"), "{e}");
    let e = drop(3.1, 1e-5, f64::INFINITY);
    assert!(e.contains("run.duration"), "{e}");
}

#[test]
fn cross_flow_drag_opposes_the_normal_velocity() {
    let mut w = world(1e-5);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let p = SegmentedProjectileBuilder::paper(45.0, Spring::Rigid)
        .unwrap()
        .tip_at(Vector::new(0.0, -0.01, 0.0))
        .velocity(Vector::new(1.0, -3.0, 0.0))
        .cross_flow_drag(1.2)
        .build(&mut w, &mut hook)
        .unwrap();
    hook.apply(&mut w).unwrap();
    let d = hook.diagnostics(p.nose).unwrap();
    assert!(d.cross_flow > 0.0);
    // Expected: 0.5 rho C_n A_lat v_n^2 with A_lat the wetted cone's side triangle r S.
    let s = 0.01f64;
    let expected = 0.5 * 1000.0 * 1.2 * (s * 45f64.to_radians().tan() * s) * 1.0;
    assert!(
        (d.cross_flow - expected).abs() < 1e-9 * expected,
        "{} vs {expected}",
        d.cross_flow
    );
    let f = w.bodies[p.nose].user_force();
    assert!(f.x < 0.0, "pushes back against +x motion: {f:?}");
}

#[test]
fn a_fast_body_raises_the_velocity_cap() {
    let mut w = world(1e-6);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let cap = w.integration_parameters.max_linear_velocity();
    SegmentedProjectileBuilder::paper(80.0, Spring::Rigid)
        .unwrap()
        .tip_at(Vector::new(0.0, 1.0, 0.0))
        .velocity(Vector::new(0.0, -0.8 * cap, 0.0))
        .build(&mut w, &mut hook)
        .unwrap();
    hook.apply(&mut w).unwrap();
    assert!(w.integration_parameters.max_linear_velocity() > 2.0 * cap);
    assert!(
        hook.warnings().iter().any(|m| m.contains("velocity cap")),
        "{:?}",
        hook.warnings()
    );
}

#[test]
fn the_scenes_gravity_is_the_one_used() {
    // A world of 3.7 m/s^2. The buoyancy the hook applies is rho 3.7 V_s: a ball of 0.4 times
    // water's density floats with 0.4 of its volume under, as under any gravity (a buoyancy of
    // rho 9.81 V_s would float it with 0.15 under).
    let g = 3.7;
    let mut w = world(1e-3);
    w.gravity = Vector::new(0.0, -g, 0.0);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let (b, volume) = floating_ball(&mut w, &mut hook);
    for _ in 0..20_000 {
        hook.apply(&mut w).unwrap();
        w.step();
    }
    let d = hook.diagnostics(b).unwrap();
    assert!(
        (d.submerged_volume - 0.4 * volume).abs() < 1e-3 * volume,
        "floats with {} of its volume under",
        d.submerged_volume / volume
    );
    let buoyancy = 1000.0 * g * d.submerged_volume;
    assert!(
        (d.buoyancy - buoyancy).abs() < 1e-12 * buoyancy,
        "{} vs rho g V_s = {buoyancy}",
        d.buoyancy
    );
    let f = w.bodies[b].user_force();
    assert!(
        (f - Vector::Y * buoyancy).length() < 1e-9 * buoyancy,
        "{f:?}"
    );

    // The core's law for a nose attached in this world has its g (attach_in), also when the
    // forces come from another law (NoseAttachment::law): its buoyancy stages are rho 3.7 V_s.
    let nose = gannet_core::nose::Nose::paper(60.0);
    let p = SegmentedProjectileBuilder::paper(60.0, Spring::Rigid)
        .unwrap()
        .tip_at(Vector::new(0.0, 1.0, 0.0))
        .build(&mut w, &mut hook)
        .unwrap();
    let law = *hook.law(p.nose).unwrap();
    assert_eq!(law.water().g, g);
    for s in [0.5 * nose.cone_height(), 2.0 * nose.cone_height(), 1.0] {
        let expected = 1000.0 * g * nose.submerged_volume(s);
        let f = law.evaluate(s, 0.0).buoyancy;
        assert!(
            (f - expected).abs() < 1e-12 * expected,
            "S {s}: {f} vs {expected}"
        );
    }
    // A user's law (here the core's at 9.81 m/s^2, which the hook only evaluates).
    let user = WettedBody::cone(60.0).law(1000.0, 9.81).unwrap();
    let other = w.bodies.insert(RigidBodyBuilder::dynamic());
    w.colliders
        .insert_with_parent(ColliderBuilder::cone(0.0075, 0.026), other, &mut w.bodies);
    hook.attach_in(
        &mut w,
        other,
        NoseAttachment::new(WettedBody::cone(60.0)).law(user),
    )
    .unwrap();
    assert_eq!(hook.law(other).unwrap().water().g, g);
    // A scene's gravity the core refuses is refused, whichever law gives the forces.
    w.gravity = Vector::new(0.0, f64::NAN, 0.0);
    for with_user_law in [false, true] {
        let e = if with_user_law {
            hook.attach_in(
                &mut w,
                other,
                NoseAttachment::new(WettedBody::cone(60.0)).law(user),
            )
        } else {
            hook.attach_in(&mut w, other, WettedBody::cone(60.0))
        }
        .unwrap_err()
        .to_string();
        assert!(e.contains("water.g") && e.contains("NaN"), "{e}");
    }
}

/// The field and the declared quantity an error names.
fn refused(e: PluginError) -> (String, &'static gannet_core::quantity::Quantity) {
    match e {
        PluginError::Invalid(gannet_core::Error::Invalid(p)) => (p.field, p.quantity.unwrap()),
        e => panic!("not an invalid parameter: {e}"),
    }
}

#[test]
fn the_plugins_fields_are_checked_with_their_declarations() {
    use gannet_core::parameters::{DAMPING, DENSITY, MASS, STIFFNESS};
    use gannet_rapier::quantities::{
        BENDING_DAMPING, BENDING_STIFFNESS, CROSS_FLOW_DRAG, SEGMENT_LENGTH,
    };
    let mut w = world(1e-4);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let sprung = |m0: f64, l0: f64, m_nose: f64| {
        SegmentedProjectileBuilder::new(60.0, 0.052)
            .segment(m0, l0)
            .nose_mass(m_nose)
    };
    let cases = [
        (
            sprung(-0.5, 0.25, 0.06).link(10.0, 1.0),
            "projectile.masses[0]",
            &MASS,
        ),
        (
            sprung(0.5, 0.25, 0.0).link(10.0, 1.0),
            "projectile.masses[1]",
            &MASS,
        ),
        (
            sprung(0.5, -0.25, 0.06).link(10.0, 1.0),
            "projectile.segment_lengths[0]",
            &SEGMENT_LENGTH,
        ),
        (
            sprung(0.5, 0.25, 0.06).link(-10.0, 1.0),
            "projectile.stiffness[0]",
            &STIFFNESS,
        ),
        (
            sprung(0.5, 0.25, 0.06).link(10.0, f64::NAN),
            "projectile.damping[0]",
            &DAMPING,
        ),
        (
            sprung(0.5, 0.25, 0.06).link(10.0, 1.0).bending(-5.0, 0.1),
            "projectile.bending_stiffness[0]",
            &BENDING_STIFFNESS,
        ),
        (
            sprung(0.5, 0.25, 0.06).link(10.0, 1.0).bending(5.0, -0.1),
            "projectile.bending_damping[0]",
            &BENDING_DAMPING,
        ),
        (
            sprung(0.5, 0.25, 0.06)
                .link(10.0, 1.0)
                .cross_flow_drag(-1.0),
            "nose.cross_flow_drag",
            &CROSS_FLOW_DRAG,
        ),
    ];
    for (builder, field, quantity) in cases {
        let e = builder.build(&mut w, &mut hook).unwrap_err();
        let text = e.to_string();
        assert!(text.contains(&quantity.allowed()), "{text}");
        let (f, q) = refused(e);
        assert_eq!((f.as_str(), q), (field, quantity), "{text}");
    }
    assert_eq!(w.bodies.len(), 0, "nothing is built from a refused builder");

    let mut bad = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y).density(-1.0));
    let b = w.bodies.insert(RigidBodyBuilder::dynamic());
    w.colliders
        .insert_with_parent(ColliderBuilder::ball(0.1), b, &mut w.bodies);
    let (f, q) = refused(bad.float(&mut w.bodies, &w.colliders, b).unwrap_err());
    assert_eq!((f.as_str(), q), ("water.rho", &DENSITY));

    // A drop's coefficients take one mass per body of the builder's projectile.
    let e = vertical_drop(
        SegmentedProjectileBuilder::paper(60.0, Spring::Firm).unwrap(),
        60.0,
        &[0.6],
        3.1,
        DT,
        0.01,
    )
    .unwrap_err();
    assert_eq!(refused(e).1, &MASS);
    let chain = presets::prototype(60.0, Spring::Firm, presets::PAPER_DAMPING).unwrap();
    let e = vertical_drop(
        SegmentedProjectileBuilder::paper(60.0, Spring::Firm).unwrap(),
        45.0,
        &chain.masses,
        3.1,
        DT,
        0.01,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("nose.beta_deg") && e.contains("45"), "{e}");
}

#[test]
fn diagnostics_are_the_declared_quantities() {
    let mut w = world(1e-5);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let p = SegmentedProjectileBuilder::paper(45.0, Spring::Rigid)
        .unwrap()
        .tip_at(Vector::new(0.0, -0.01, 0.0))
        .velocity(Vector::new(1.0, -3.0, 0.0))
        .cross_flow_drag(1.2)
        .build(&mut w, &mut hook)
        .unwrap();
    hook.apply(&mut w).unwrap();
    let d = hook.diagnostics(p.nose).unwrap();
    let table: Vec<(&str, &str, f64)> = d
        .quantities()
        .iter()
        .map(|(q, v)| (q.name, q.unit, *v))
        .collect();
    assert_eq!(
        table,
        [
            ("S", "m", d.depth),
            ("axial_velocity", "m/s", d.axial_velocity),
            ("added_mass", "kg", d.added_mass),
            ("F_unsteady", "N", d.unsteady),
            ("F_drag", "N", d.drag),
            ("F_cross_flow", "N", d.cross_flow),
            ("F_buoyancy", "N", d.buoyancy),
            ("submerged_volume", "m3", d.submerged_volume),
            ("wetted_area", "m2", d.wetted_area),
        ]
    );
    assert!(table.iter().all(|r| r.2 != 0.0), "{table:?}");
    // The nose's values are its law's at its depth.
    let law = hook.law(p.nose).unwrap();
    let f = law.evaluate(d.depth, d.axial_velocity);
    assert_eq!(
        (d.added_mass, d.unsteady, d.drag, d.wetted_area),
        (f.added_mass, f.unsteady, f.drag, law.wetted_area(d.depth))
    );
}

#[test]
fn a_scenario_builds_the_same_projectile_in_rapier() {
    use gannet_core::scenario::ScenarioSpec;
    // The paper's prototypes: what `paper` builds.
    for spring in [Spring::Rigid, Spring::Firm, Spring::Soft] {
        let sc = ScenarioSpec::prototype(60.0, spring, 3.1).build().unwrap();
        let b = SegmentedProjectileBuilder::from_scenario(&sc).unwrap();
        assert_eq!(b, SegmentedProjectileBuilder::paper(60.0, spring).unwrap());
    }
    // A neck design: its chain, segment for segment, and a drop of it in rapier.
    let sc = ScenarioSpec::from_toml(
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3.1\n[projectile.neck]\nsegments = 5\nmass = 0.03\nmass_profile = { linear = 2.0 }\nstiffness = 8160\nstiffness_profile = { geometric = 1.5 }\ndamping = 10\n",
    )
    .unwrap()
    .build()
    .unwrap();
    let b = SegmentedProjectileBuilder::from_scenario(&sc).unwrap();
    assert_eq!(&b.chain(), sc.projectile.chain());
    let r = vertical_drop(b, 60.0, &sc.projectile.chain().masses, 3.1, 1e-5, 0.01).unwrap();
    assert!(r.c_max_nose.is_some_and(|c| c > 1.0), "{:?}", r.c_max_nose);
}
