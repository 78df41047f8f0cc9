//! A vertical drop of a segmented projectile in rapier, measured as the paper measures it: the
//! force coefficients of the rear body and the nose from their accelerations.

use rapier3d_f64::math::Vector;
use rapier3d_f64::pipeline::PhysicsWorld;

use crate::error::{PluginError, Result};
use crate::hook::WaterEntryHook;
use crate::projectile::{SegmentedProjectile, SegmentedProjectileBuilder};
use crate::quantities::TIME_STEP;
use crate::water::Water;
use gannet_core::chain::Chain;
use gannet_core::parameters::{BETA, DURATION, GRAVITY, MASS, MAX_SAMPLES, SPEED};
use gannet_core::peaks::first_local_maximum;
use gannet_core::projectile::Projectile;
use gannet_core::quantity::number;

/// One sample of a drop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DropSample {
    /// Time since the tip touched the water (s).
    pub t: f64,
    /// Nose depth along the axis (m).
    pub depth: f64,
    /// The rear body's force coefficient `C_body`.
    pub c_body: f64,
    /// The nose's force coefficient `C_nose`.
    pub c_nose: f64,
    /// The nose's added mass `m_a` (kg).
    pub added_mass: f64,
}

/// The result of [`vertical_drop`].
#[derive(Debug, Clone, PartialEq)]
pub struct DropResult {
    /// One sample per step from the impact on.
    pub samples: Vec<DropSample>,
    /// First local maximum of the sampled `C_body` ([`first_local_maximum`]) and its
    /// `t* = t U0 / h`.
    pub c_max_body: Option<f64>,
    /// `t*` of [`Self::c_max_body`].
    pub t_star_max_body: Option<f64>,
    /// First local maximum of the sampled `C_nose`.
    pub c_max_nose: Option<f64>,
    /// `t*` of [`Self::c_max_nose`].
    pub t_star_max_nose: Option<f64>,
    /// The hook's messages about the scene.
    pub warnings: Vec<String>,
}

/// Drop `builder`'s projectile nose-first at `u0` from just above the water, in steps of `dt`,
/// for `duration` after impact, in fresh water under the core's default gravity
/// ([`GRAVITY`], 9.81 m/s^2), its nose's forces from the builder's
/// [`law`](SegmentedProjectileBuilder::law) (the core's unless given, an FMU of the law, say).
/// `beta_deg` is the builder's cone half-angle (checked) and `masses` are its bodies' masses
/// (rear first, one per body), for `C`. `u0`, `dt` and `duration` are checked with their
/// declarations ([`SPEED`], [`TIME_STEP`], [`DURATION`]); the drop keeps one sample per step, at
/// most [`MAX_SAMPLES`]' default.
///
/// The coefficients are the core's (docs/model.md section 5), on the core's projectile of these masses and the
/// builder's links with the core's law for the nose in this scene: `C_body = m_1 f_1 / q`
/// ([`Projectile::body_force`], the specific force `f = g - a` from rapier's accelerations and
/// the scene's `g`) and `q` = [`Projectile::force_scale`]. `C_nose q = m_N f_N - L_(N-1)` is,
/// by the nose's equation of motion (docs/model.md section 4), the water's force on it `F_h + m_a a_N`: read
/// from the forces the hook applied, since rapier's link force is internal to its multibody
/// solver.
pub fn vertical_drop(
    builder: SegmentedProjectileBuilder,
    beta_deg: f64,
    masses: &[f64],
    u0: f64,
    dt: f64,
    duration: f64,
) -> Result<DropResult> {
    check_steps(u0, dt, duration, MAX_SAMPLES.default_value())?;
    let links = builder.chain();
    let mut scene = Scene::new(builder, u0, dt)?;
    let projectile = scene.core_model(links, beta_deg, masses)?;
    let samples = scene.samples(&projectile, u0, dt, duration)?;
    let h = projectile.law().cone_height();
    let body = first_local_maximum(samples.iter().map(|s| (s.t, s.c_body)));
    let nose = first_local_maximum(samples.iter().map(|s| (s.t, s.c_nose)));
    Ok(DropResult {
        c_max_body: body.map(|b| b.value),
        t_star_max_body: body.map(|b| b.t * u0 / h),
        c_max_nose: nose.map(|b| b.value),
        t_star_max_nose: nose.map(|b| b.t * u0 / h),
        samples,
        warnings: scene.hook.warnings().to_vec(),
    })
}

/// `u0`, `dt` and `duration` in their declarations' ranges, and at most `limit` steps (one
/// sample each: `run.max_samples`).
pub(crate) fn check_steps(u0: f64, dt: f64, duration: f64, limit: f64) -> Result<()> {
    SPEED.check(u0)?;
    TIME_STEP.check(dt)?;
    DURATION.check(duration)?;
    if duration / dt > limit {
        return Err(TIME_STEP
            .invalid(
                None,
                format!("{} s", number(dt)),
                format!(
                    "at least duration / {} = {} s: a drop keeps one sample per step",
                    number(limit),
                    number(duration / limit)
                ),
            )
            .into());
    }
    Ok(())
}

/// The scene of a drop: the world, the hook, and the projectile in them.
struct Scene {
    world: PhysicsWorld,
    hook: WaterEntryHook,
    p: SegmentedProjectile,
}

impl Scene {
    /// `builder`'s projectile pointing down with its tip one step above the surface, moving so
    /// that it arrives at `u0`, in steps of `dt`.
    fn new(builder: SegmentedProjectileBuilder, u0: f64, dt: f64) -> Result<Self> {
        let mut world = PhysicsWorld::default();
        world.integration_parameters.dt = dt;
        let g = GRAVITY.default_value();
        world.gravity = Vector::new(0.0, -g, 0.0);
        let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
        // Start the tip one step above the surface, moving so that it arrives at u0.
        let gap = u0 * dt;
        let v_start = (u0 * u0 - 2.0 * g * gap).max(0.0).sqrt();
        let p = builder
            .tip_at(Vector::new(0.0, gap, 0.0))
            .direction(-Vector::Y)
            .velocity(Vector::new(0.0, -v_start, 0.0))
            .build(&mut world, &mut hook)?;
        Ok(Scene { world, hook, p })
    }

    /// The core's projectile of `masses` (checked: one per body) and the builder's `links`,
    /// with the core's law for the scene's nose, whose cone must be `beta_deg`.
    fn core_model(&self, links: Chain, beta_deg: f64, masses: &[f64]) -> Result<Projectile> {
        let (p, n) = (&self.p, self.p.segments.len());
        let nose_law = *self
            .hook
            .law(p.nose)
            .ok_or(PluginError::UnknownBody(p.nose))?;
        if beta_deg != nose_law.nose().beta_deg {
            return Err(BETA
                .invalid(
                    None,
                    beta_deg,
                    format!("the builder's cone, {} deg", nose_law.nose().beta_deg),
                )
                .into());
        }
        if masses.len() != n {
            return Err(MASS
                .invalid(
                    None,
                    format!("{} masses", masses.len()),
                    format!("one per body of the projectile, {n}"),
                )
                .into());
        }
        let chain = Chain {
            masses: masses.to_vec(),
            ..links
        };
        Ok(Projectile::new(chain, nose_law)?)
    }

    /// Step the scene from before the impact to `duration` after it: one sample a step from
    /// the impact on, the coefficients those of `projectile` at `u0`.
    fn samples(
        &mut self,
        projectile: &Projectile,
        u0: f64,
        dt: f64,
        duration: f64,
    ) -> Result<Vec<DropSample>> {
        let n = self.p.segments.len();
        let q = projectile.force_scale(u0);
        let mut samples = vec![];
        let segments = self.p.segments.clone();
        let vel = |w: &PhysicsWorld, i: usize| -w.bodies[segments[i]].linvel().y;
        let mut prev: Vec<f64> = (0..n).map(|i| vel(&self.world, i)).collect();
        // The state derivative of the core's projectile: velocities, then accelerations (down
        // positive) over the last step.
        let mut dy = vec![0.0; projectile.state_len()];
        let mut t_impact: Option<f64> = None;
        let mut t = 0.0;
        let steps = ((duration + 2.0 * dt) / dt).ceil() as usize + 2;
        for _ in 0..steps {
            self.hook.apply(&mut self.world)?;
            self.world.step();
            t += dt;
            for (i, v0) in prev.iter_mut().enumerate() {
                let v1 = vel(&self.world, i);
                dy[i] = v1;
                dy[n + i] = (v1 - *v0) / dt;
                *v0 = v1;
            }
            let d = self.hook.diagnostics(self.p.nose).unwrap_or_default();
            if t_impact.is_none() && d.depth > 0.0 {
                // The tip crossed the surface during this step: interpolate the crossing.
                t_impact = Some(t - d.depth / u0.max(1e-9));
            }
            let Some(t0) = t_impact else { continue };
            let c_body = projectile.body_force(&dy) / q;
            let c_nose = if n == 1 {
                c_body
            } else {
                (d.unsteady + d.drag + d.buoyancy + d.added_mass * dy[2 * n - 1]) / q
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
        Ok(samples)
    }
}
