//! A vertical drop of a segmented projectile in rapier, measured as the paper measures it: the
//! force coefficients of the rear body and the nose from their accelerations.

use rapier3d_f64::math::Vector;
use rapier3d_f64::pipeline::PhysicsWorld;

use crate::error::Result;
use crate::hook::WaterEntryHook;
use crate::projectile::SegmentedProjectileBuilder;
use crate::water::Water;
use crate::wetted::ForceLaw;
use gannet_core::nose::Nose;

/// One sample of a drop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DropSample {
    /// Time since the tip touched the water (s).
    pub t: f64,
    /// Nose depth along the axis (m).
    pub depth: f64,
    pub c_body: f64,
    pub c_nose: f64,
    pub added_mass: f64,
}

/// The result of [`vertical_drop`].
#[derive(Debug, Clone, PartialEq)]
pub struct DropResult {
    pub samples: Vec<DropSample>,
    /// First local maximum of `C_body` and its `t* = t U0 / h`.
    pub c_max_body: Option<f64>,
    pub t_star_max_body: Option<f64>,
    pub c_max_nose: Option<f64>,
    pub t_star_max_nose: Option<f64>,
    pub warnings: Vec<String>,
}

/// First local maximum of a sampled series: `(value, time)`.
pub fn first_peak(t: &[f64], c: &[f64]) -> Option<(f64, f64)> {
    (1..c.len().saturating_sub(1))
        .find(|&i| c[i] > c[i - 1] && c[i] >= c[i + 1])
        .map(|i| (c[i], t[i]))
}

/// Drop `builder`'s projectile nose-first at `u0` from just above the water, in steps of `dt`,
/// for `duration` after impact; `masses` are its segments' masses (rear first), for `C`.
pub fn vertical_drop(
    builder: SegmentedProjectileBuilder,
    beta_deg: f64,
    masses: &[f64],
    u0: f64,
    dt: f64,
    duration: f64,
) -> Result<DropResult> {
    vertical_drop_with_law(builder, beta_deg, masses, u0, dt, duration, None)
}

/// [`vertical_drop`] with the nose's forces from `law` (an FMU of the law, say).
pub fn vertical_drop_with_law(
    builder: SegmentedProjectileBuilder,
    beta_deg: f64,
    masses: &[f64],
    u0: f64,
    dt: f64,
    duration: f64,
    law: Option<Box<dyn ForceLaw>>,
) -> Result<DropResult> {
    let mut world = PhysicsWorld::default();
    world.integration_parameters.dt = dt;
    let g = 9.81;
    world.gravity = Vector::new(0.0, -g, 0.0);
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    // Start the tip one step above the surface, moving so that it arrives at u0.
    let gap = u0 * dt;
    let v_start = (u0 * u0 - 2.0 * g * gap).max(0.0).sqrt();
    let p = builder
        .tip_at(Vector::new(0.0, gap, 0.0))
        .direction(-Vector::Y)
        .velocity(Vector::new(0.0, -v_start, 0.0))
        .build_with_law(&mut world, &mut hook, law)?;
    let nose = Nose::paper(beta_deg);
    let q = nose.force_scale(hook.water().density, u0);
    let h = nose.cone_height();
    let n = p.segments.len();
    let mut samples = vec![];
    let vel = |w: &PhysicsWorld, i: usize| -w.bodies[p.segments[i]].linvel().y;
    let mut prev: Vec<f64> = (0..n).map(|i| vel(&world, i)).collect();
    let mut t_impact: Option<f64> = None;
    let mut t = 0.0;
    let steps = ((duration + 2.0 * dt) / dt).ceil() as usize + 2;
    for _ in 0..steps {
        hook.apply(&mut world)?;
        world.step();
        t += dt;
        let now: Vec<f64> = (0..n).map(|i| vel(&world, i)).collect();
        let a: Vec<f64> = now
            .iter()
            .zip(&prev)
            .map(|(v1, v0)| (v1 - v0) / dt)
            .collect();
        prev = now;
        let d = hook.diagnostics(p.nose).unwrap_or_default();
        if t_impact.is_none() && d.depth > 0.0 {
            // The tip crossed the surface during this step: interpolate the crossing.
            t_impact = Some(t - d.depth / u0.max(1e-9));
        }
        let Some(t0) = t_impact else { continue };
        // Specific forces f = g - a (down positive).
        let f: Vec<f64> = a.iter().map(|ai| g - ai).collect();
        let c_body = masses[0] * f[0] / q;
        let c_nose = if n == 1 {
            c_body
        } else {
            // C_nose q = m_N f_N - L_(N-1) = F_h + m_a a_N (SPEC 4): the water's force on the nose.
            (d.unsteady + d.drag + d.buoyancy + d.added_mass * a[n - 1]) / q
        };
        samples.push(DropSample {
            t: t - t0,
            depth: d.depth,
            c_body,
            c_nose,
            added_mass: d.added_mass,
        });
        if t - t0 > duration {
            break;
        }
    }
    let ts: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let cb: Vec<f64> = samples.iter().map(|s| s.c_body).collect();
    let cn: Vec<f64> = samples.iter().map(|s| s.c_nose).collect();
    let body = first_peak(&ts, &cb);
    let nose_pk = first_peak(&ts, &cn);
    Ok(DropResult {
        c_max_body: body.map(|b| b.0),
        t_star_max_body: body.map(|b| b.1 * u0 / h),
        c_max_nose: nose_pk.map(|b| b.0),
        t_star_max_nose: nose_pk.map(|b| b.1 * u0 / h),
        samples,
        warnings: hook.warnings().to_vec(),
    })
}
