//! The hook: the water and the bodies in it, and the one call per step that applies the water's
//! forces and added mass.

use rapier3d_f64::dynamics::{IntegrationParameters, RigidBodyHandle, RigidBodySet};
use rapier3d_f64::geometry::ColliderSet;
use rapier3d_f64::math::Vector;
use rapier3d_f64::pipeline::PhysicsWorld;

use super::attachment::NoseAttachment;
use super::diagnostics::Diagnostics;
use super::forces::water_forces;
use super::tracked::{Tracked, TrackedNose};
use super::warnings::{coarse_step, raise_velocity_cap};
use crate::error::{PluginError, Result};
use crate::quantities::{ADDED_MASS_TOLERANCE, DEFAULT_ADDED_MASS_TOLERANCE};
use crate::water::Water;
use crate::wetted::WettedBody;
use gannet_core::law::WaterEntryLaw;

/// The water and the bodies in it. One [`Self::apply`] per step does everything: it takes back
/// what it applied last step (other forces stay), sets each nose's added mass with gravity
/// compensation, applies the unsteady and steady drag along the nose axis at the tip, and every
/// floating body's buoyancy at its centre of buoyancy.
///
/// Rapier keeps forces across steps. A scene that calls `reset_forces` on its bodies every step
/// should do it before [`Self::apply`] and add its own forces after: the hook finds the body
/// without forces and has nothing to take back. (Reset after the hook, its forces are gone for
/// that step; reset between the hook and your own forces, the hook cannot tell your forces from
/// its own.)
pub struct WaterEntryHook {
    water: Water,
    tracked: Vec<Tracked>,
    warnings: Vec<String>,
    warned_coarse: bool,
    added_mass_tolerance: f64,
    clip_every_collider: bool,
}

impl WaterEntryHook {
    /// A hook for bodies in `water`, tracking none yet.
    pub fn new(water: Water) -> Self {
        WaterEntryHook {
            water,
            tracked: vec![],
            warnings: vec![],
            warned_coarse: false,
            added_mass_tolerance: DEFAULT_ADDED_MASS_TOLERANCE,
            clip_every_collider: false,
        }
    }

    /// How far the added mass rapier holds may lag the law's `m_a(S)`, as a fraction of the
    /// body's total mass `m + m_a` ([`ADDED_MASS_TOLERANCE`]: default 1e-3, allowed [0, 0.01];
    /// 0 updates it every step).
    ///
    /// Why: every change of a body's mass makes rapier recompute its mass properties from all
    /// its colliders at the next step (an eigen-decomposition per collider), which cost a lone
    /// body 14 % of its step. The lag changes the body's acceleration by at most this fraction;
    /// the forces themselves are the law's, every step.
    pub fn set_added_mass_tolerance(&mut self, tolerance: f64) -> Result<()> {
        self.added_mass_tolerance = ADDED_MASS_TOLERANCE.check(tolerance)?;
        Ok(())
    }

    /// Float every collider by clipping its mesh, also the cones, cylinders and
    /// balls that have exact buoyancy (slower: the reference the exact paths are tested against).
    pub fn clip_every_collider(&mut self, clip: bool) {
        self.clip_every_collider = clip;
    }

    /// The water the bodies are in.
    pub fn water(&self) -> &Water {
        &self.water
    }

    /// Messages about the scene (a step too coarse for the impact, a raised velocity cap), each
    /// given once; also printed to stderr when first raised.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    fn warn(&mut self, m: String) {
        eprintln!("gannet-rapier: {m}");
        self.warnings.push(m);
    }

    fn track(
        &mut self,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        handle: RigidBodyHandle,
    ) -> Result<usize> {
        self.water.validate()?;
        let body = bodies
            .get_mut(handle)
            .ok_or(PluginError::UnknownBody(handle))?;
        if !body.is_dynamic() {
            return Err(PluginError::NotDynamic(handle));
        }
        if body.colliders().is_empty() {
            return Err(PluginError::NoCollider(handle));
        }
        let (fresh, notes) = Tracked::new(handle, body, colliders);
        for n in notes {
            self.warn(n);
        }
        if let Some(i) = self.tracked.iter().position(|t| t.handle == handle) {
            self.tracked[i].meshes = fresh.meshes;
            return Ok(i);
        }
        self.tracked.push(fresh);
        Ok(self.tracked.len() - 1)
    }

    /// Give `handle` buoyancy from its colliders' submerged volume (exact for cones, cylinders
    /// and balls at any pose, clipping of the collider's mesh otherwise).
    pub fn float(
        &mut self,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        handle: RigidBodyHandle,
    ) -> Result<()> {
        self.track(bodies, colliders, handle).map(|_| ())
    }

    /// Make `handle` a wetted body: a law on its nose, and buoyancy. `nose` is a
    /// [`WettedBody`] (the core's law for it) or a [`NoseAttachment`] (its forces from another
    /// [`ForceLaw`](crate::wetted::ForceLaw), an FMU of the law, say). `g` is the scene's
    /// gravity magnitude, the core's law's (its buoyancy stages use it; the applied buoyancy
    /// comes from geometry and the gravity of each step); [`Self::attach_in`] reads it from the
    /// world. The description gives the nose's geometry through the core's law for it in this
    /// scene, which also checks it, whichever law gives the forces.
    pub fn attach(
        &mut self,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        handle: RigidBodyHandle,
        nose: impl Into<NoseAttachment>,
        g: f64,
    ) -> Result<()> {
        let (nose, law) = nose.into().into_parts();
        let core = nose.law(self.water.density, g)?;
        let law = law.unwrap_or_else(|| Box::new(core));
        let i = self.track(bodies, colliders, handle)?;
        self.tracked[i].nose = Some(TrackedNose {
            body: WettedBody {
                axis: nose.axis.normalize(),
                ..nose
            },
            law,
            core,
        });
        Ok(())
    }

    /// [`Self::attach`] on a [`PhysicsWorld`], with its gravity.
    pub fn attach_in(
        &mut self,
        world: &mut PhysicsWorld,
        handle: RigidBodyHandle,
        nose: impl Into<NoseAttachment>,
    ) -> Result<()> {
        let g = world.gravity.length();
        self.attach(&mut world.bodies, &world.colliders, handle, nose, g)
    }

    /// The core's law for the nose of `handle` in this water and the gravity it was attached
    /// with: the law that gives its forces, or, attached with another
    /// [`ForceLaw`](crate::wetted::ForceLaw), the core's for the same description (the hook's
    /// geometry of the nose). `None` if `handle` has no nose here.
    pub fn law(&self, handle: RigidBodyHandle) -> Option<&WaterEntryLaw> {
        self.tracked
            .iter()
            .find(|t| t.handle == handle)
            .and_then(|t| t.nose.as_ref())
            .map(|n| &n.core)
    }

    /// The diagnostics of the last step for `handle`.
    pub fn diagnostics(&self, handle: RigidBodyHandle) -> Option<Diagnostics> {
        self.tracked
            .iter()
            .find(|t| t.handle == handle)
            .map(|t| t.diagnostics)
    }

    /// Stop tracking `handle`: the forces the hook applied are taken back and the body's mass and
    /// gravity scale are its own again. `Ok(false)` if the hook did not track it.
    pub fn detach(&mut self, bodies: &mut RigidBodySet, handle: RigidBodyHandle) -> Result<bool> {
        let Some(i) = self.tracked.iter().position(|t| t.handle == handle) else {
            return Ok(false);
        };
        let t = self.tracked.remove(i);
        let body = bodies
            .get_mut(handle)
            .ok_or(PluginError::UnknownBody(handle))?;
        t.restore(body);
        Ok(true)
    }

    /// One call per step, before `world.step()`.
    pub fn apply(&mut self, world: &mut PhysicsWorld) -> Result<()> {
        self.apply_to(
            &mut world.bodies,
            &world.colliders,
            world.gravity,
            &mut world.integration_parameters,
        )
    }

    /// The same on the parts of a scene, for a hand-made `PhysicsPipeline::step`.
    pub fn apply_to(
        &mut self,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        gravity: Vector,
        params: &mut IntegrationParameters,
    ) -> Result<()> {
        let water = self.water;
        let g = gravity.length();
        let (tolerance, clip_all) = (self.added_mass_tolerance, self.clip_every_collider);
        let mut warned_coarse = self.warned_coarse;
        let mut notes = self.forget_removed(bodies);
        for t in &mut self.tracked {
            // Everything is computed from a shared borrow: rapier's `get_mut` marks a body
            // modified, which costs a re-grouping of the solver's interactions at the next step,
            // so a body whose forces and mass do not change (in the air) is not touched.
            let body = bodies
                .get(t.handle)
                .ok_or(PluginError::UnknownBody(t.handle))?;
            let (applied, d, approach) = water_forces(t, body, colliders, &water, g, clip_all);

            // The added mass at the centre of mass, without rotational inertia; rapier
            // holds it within `tolerance` of the law's (see `set_added_mass_tolerance`).
            let added = d.added_mass;
            let update_mass = t.mass_lags(added, tolerance);
            if !warned_coarse {
                let coarse = t
                    .nose
                    .as_ref()
                    .and_then(|nose| coarse_step(nose, d.depth, approach, params.dt, t.handle));
                if let Some(n) = coarse {
                    warned_coarse = true;
                    notes.push(n);
                }
            }
            notes.extend(raise_velocity_cap(body, params));
            t.diagnostics = d;
            t.forget_reset_forces(body);
            if applied == t.applied && !update_mass {
                continue;
            }

            let body = bodies
                .get_mut(t.handle)
                .ok_or(PluginError::UnknownBody(t.handle))?;
            t.apply(body, applied, added, update_mass);
        }
        self.warned_coarse = warned_coarse;
        for n in notes {
            self.warn(n);
        }
        Ok(())
    }

    /// Forget the bodies removed from the set, as rapier forgets their colliders and joints,
    /// with a note for each.
    fn forget_removed(&mut self, bodies: &RigidBodySet) -> Vec<String> {
        let mut notes = vec![];
        self.tracked.retain(|t| {
            let kept = bodies.contains(t.handle);
            if !kept {
                notes.push(format!(
                    "body {:?} was removed from the RigidBodySet: the hook forgets it",
                    t.handle
                ));
            }
            kept
        });
        notes
    }
}
