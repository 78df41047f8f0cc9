//! The per-step force hook: call [`WaterEntryHook::apply`] before every `PhysicsPipeline::step`.

use rapier3d_f64::dynamics::{
    IntegrationParameters, RigidBody, RigidBodyAdditionalMassProps, RigidBodyHandle, RigidBodySet,
};
use rapier3d_f64::geometry::{ColliderHandle, ColliderSet, TypedShape};
use rapier3d_f64::math::Vector;
use rapier3d_f64::parry::mass_properties::MassProperties;
use rapier3d_f64::pipeline::PhysicsWorld;

use crate::error::{PluginError, Result};
use crate::geometry::{self, ClosedMesh, Submerged};
use crate::quantities::{ADDED_MASS_TOLERANCE, AXIAL_VELOCITY, CROSS_FLOW_FORCE};
use crate::water::Water;
use crate::wetted::{Buoyancy, ForceLaw, WettedBody};
use gannet_core::law::WaterEntryLaw;
use gannet_core::observe;
use gannet_core::quantity::Quantity;

/// What the hook computed for one body at the last [`WaterEntryHook::apply`].
///
/// Each value is a declared quantity, the core's where the core has it:
/// [`Self::quantities`] pairs them with their declarations, for names and units.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Diagnostics {
    /// Penetration `S` of the nose along its axis (m), negative above the water: the core's
    /// nose depth [`DEPTH`](gannet_core::observe::projectile::DEPTH) (for a tilted nose the
    /// tip's depth over the cosine of the tilt, capped at 78 deg).
    pub depth: f64,
    /// Velocity of the tip along the nose axis `dS/dt` (m/s), [`AXIAL_VELOCITY`].
    pub axial_velocity: f64,
    /// Added mass `m_a(S)` (kg), the law's
    /// [`ADDED_MASS`](gannet_core::observe::law::ADDED_MASS); rapier's additional mass follows
    /// it within [`WaterEntryHook::set_added_mass_tolerance`].
    pub added_mass: f64,
    /// Unsteady force `F_u` (N), the law's
    /// [`F_UNSTEADY`](gannet_core::observe::law::F_UNSTEADY), along the axis against the entry.
    pub unsteady: f64,
    /// Steady drag `F_d` (N), the law's [`F_DRAG`](gannet_core::observe::law::F_DRAG), along
    /// the axis against the entry.
    pub drag: f64,
    /// Cross-flow drag magnitude (N), [`CROSS_FLOW_FORCE`], 0 unless enabled.
    pub cross_flow: f64,
    /// Buoyancy `F_b = rho g V_s` (N), up: the core's
    /// [`F_BUOYANCY`](gannet_core::observe::law::F_BUOYANCY), from the submerged volume of the
    /// body's colliders and the scene's gravity.
    pub buoyancy: f64,
    /// Submerged volume `V_s` (m^3) of the body's colliders, the core's
    /// [`SUBMERGED_VOLUME`](gannet_core::observe::law::SUBMERGED_VOLUME).
    pub submerged_volume: f64,
    /// Projected wetted area `A_b` (m^2) of the nose, the law's
    /// [`WETTED_AREA`](gannet_core::observe::law::WETTED_AREA).
    pub wetted_area: f64,
    /// Whether the buoyancy came from clipping a collider's mesh (else: exact geometry).
    pub clipped: bool,
}

impl Diagnostics {
    /// Every value with the quantity it is (the core's declaration where the core has one), in
    /// the order of the fields: to print or tabulate them with their names and units.
    ///
    /// ```
    /// # let d = gannet_rapier::hook::Diagnostics::default();
    /// for (q, v) in d.quantities() {
    ///     println!("{} = {v} {}", q.name, q.unit);
    /// }
    /// ```
    pub fn quantities(&self) -> [(&'static Quantity, f64); 9] {
        use observe::{law, projectile};
        [
            (&projectile::DEPTH.quantity, self.depth),
            (&AXIAL_VELOCITY, self.axial_velocity),
            (&law::ADDED_MASS.quantity, self.added_mass),
            (&law::F_UNSTEADY.quantity, self.unsteady),
            (&law::F_DRAG.quantity, self.drag),
            (&CROSS_FLOW_FORCE, self.cross_flow),
            (&law::F_BUOYANCY.quantity, self.buoyancy),
            (&law::SUBMERGED_VOLUME.quantity, self.submerged_volume),
            (&law::WETTED_AREA.quantity, self.wetted_area),
        ]
    }
}

/// What was added to a body, to take exactly that back next step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Applied {
    force: Vector,
    torque: Vector,
}

struct Tracked {
    handle: RigidBodyHandle,
    nose: Option<TrackedNose>,
    /// The body's own mass (its colliders and any additional mass set before), without water.
    base_mass: f64,
    /// The additional mass properties the body had before the hook took it (restored on
    /// detach), and their equivalent to add the added mass to (`None`: nothing to add to).
    own_additional: Option<RigidBodyAdditionalMassProps>,
    own_equivalent: Option<MassProperties>,
    /// The body's gravity scale before the hook (the compensation multiplies it).
    own_gravity_scale: f64,
    /// The added mass rapier holds now (within the hook's tolerance of the law's `m_a`).
    held_added_mass: f64,
    applied: Applied,
    diagnostics: Diagnostics,
    /// A closed mesh of every collider that has one, for clipping.
    meshes: Vec<(ColliderHandle, ClosedMesh)>,
}

/// A nose: its description, where its forces come from, and the core's law for it in the scene
/// (the forces' law itself unless attached with another [`ForceLaw`]), whose geometry the hook
/// reads.
struct TrackedNose {
    body: WettedBody,
    law: Box<dyn ForceLaw>,
    core: WaterEntryLaw,
}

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

/// The default of [`WaterEntryHook::set_added_mass_tolerance`], declared in
/// [`ADDED_MASS_TOLERANCE`].
pub const DEFAULT_ADDED_MASS_TOLERANCE: f64 = 1e-3;

impl WaterEntryHook {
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
        // The hook adds the added mass to the body's additional mass: what the colliders and any
        // additional mass set before give now is the body's own mass.
        body.recompute_mass_properties_from_colliders(colliders);
        let base_mass = body.mass();
        let own_additional = body
            .mass_properties()
            .additional_local_mprops
            .as_deref()
            .copied();
        let own_gravity_scale = body.gravity_scale();
        let own_equivalent = match own_additional {
            None => None,
            Some(RigidBodyAdditionalMassProps::MassProps(p)) => Some(p),
            // rapier scales the colliders' inertia for a bare mass: keep what that gives.
            Some(RigidBodyAdditionalMassProps::Mass(_)) => {
                let from_colliders = body
                    .colliders()
                    .iter()
                    .filter_map(|h| colliders.get(*h))
                    .filter(|c| c.is_enabled())
                    .fold(MassProperties::default(), |sum, c| {
                        let at = c.position_wrt_parent().copied().unwrap_or_default();
                        sum + c.mass_properties().transform_by(&at)
                    });
                Some(body.mass_properties().local_mprops - from_colliders)
            }
        };
        let (mut meshes, mut notes) = (vec![], vec![]);
        for &ch in body.colliders() {
            let c = &colliders[ch];
            // A mesh of every collider: for the shapes without exact buoyancy, for a cone whose
            // base the surface cuts, and for `clip_every_collider`; scaled to the shape's own
            // volume (parry's, exact for these shapes). Clipping costs ~30 ns a triangle.
            let shape = c.shape();
            let (v, i) = match shape.as_typed_shape() {
                TypedShape::Cylinder(s) => s.to_trimesh(48),
                TypedShape::Cone(s) => s.to_trimesh(64),
                TypedShape::Ball(s) => s.to_trimesh(32, 16),
                TypedShape::Cuboid(s) => s.to_trimesh(),
                TypedShape::Capsule(s) => s.to_trimesh(32, 8),
                TypedShape::TriMesh(s) => (s.vertices().to_vec(), s.indices().to_vec()),
                TypedShape::ConvexPolyhedron(s) => s.to_trimesh(),
                _ => {
                    notes.push(format!(
                        "collider {ch:?} of body {handle:?} is a {:?}, which has no buoyancy here (cones, cylinders, balls, cuboids, capsules, convex polyhedra and closed triangle meshes float)",
                        shape.shape_type()
                    ));
                    continue;
                }
            };
            match ClosedMesh::new(v, i) {
                Some(m) => meshes.push((ch, m.with_volume(shape.mass_properties(1.0).mass()))),
                None => notes.push(format!(
                    "collider {ch:?} of body {handle:?}: its triangle mesh is not closed and oriented, so it has no buoyancy"
                )),
            }
        }
        for n in notes {
            self.warn(n);
        }
        if let Some(i) = self.tracked.iter().position(|t| t.handle == handle) {
            self.tracked[i].meshes = meshes;
            return Ok(i);
        }
        self.tracked.push(Tracked {
            handle,
            nose: None,
            base_mass,
            own_additional,
            own_equivalent,
            own_gravity_scale,
            held_added_mass: 0.0,
            applied: Applied::default(),
            diagnostics: Diagnostics::default(),
            meshes,
        });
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

    /// Make `handle` a wetted body: the core's law on its nose, and buoyancy. `g` is the
    /// scene's gravity magnitude, the law's (its buoyancy stages use it; the applied buoyancy
    /// comes from geometry and the gravity of each step); [`Self::attach_in`] reads it from
    /// the world.
    pub fn attach(
        &mut self,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        handle: RigidBodyHandle,
        nose: WettedBody,
        g: f64,
    ) -> Result<()> {
        let law = nose.law(self.water.density, g)?;
        self.attach_nose(bodies, colliders, handle, nose, Box::new(law), law)
    }

    /// Attach with the nose's forces from another [`ForceLaw`] (an FMU of the law, say). The
    /// description still gives the geometry, through the core's law for it in this scene (of
    /// gravity magnitude `g`, the scene's), which also checks the description;
    /// [`Self::attach_with_law_in`] reads `g` from the world.
    pub fn attach_with_law(
        &mut self,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        handle: RigidBodyHandle,
        nose: WettedBody,
        law: Box<dyn ForceLaw>,
        g: f64,
    ) -> Result<()> {
        let core = nose.law(self.water.density, g)?;
        self.attach_nose(bodies, colliders, handle, nose, law, core)
    }

    fn attach_nose(
        &mut self,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        handle: RigidBodyHandle,
        nose: WettedBody,
        law: Box<dyn ForceLaw>,
        core: WaterEntryLaw,
    ) -> Result<()> {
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
        nose: WettedBody,
    ) -> Result<()> {
        let g = world.gravity.length();
        self.attach(&mut world.bodies, &world.colliders, handle, nose, g)
    }

    /// [`Self::attach_with_law`] on a [`PhysicsWorld`], with its gravity.
    pub fn attach_with_law_in(
        &mut self,
        world: &mut PhysicsWorld,
        handle: RigidBodyHandle,
        nose: WettedBody,
        law: Box<dyn ForceLaw>,
    ) -> Result<()> {
        let g = world.gravity.length();
        self.attach_with_law(&mut world.bodies, &world.colliders, handle, nose, law, g)
    }

    /// The core's law for the nose of `handle` in this water and the gravity it was attached
    /// with: the law that gives its forces, or, attached with another [`ForceLaw`], the core's
    /// for the same description (the hook's geometry of the nose). `None` if `handle` has no
    /// nose here.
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
        body.add_force(-t.applied.force, true);
        body.add_torque(-t.applied.torque, true);
        match t.own_additional {
            None => body.set_additional_mass_properties(MassProperties::default(), true),
            Some(RigidBodyAdditionalMassProps::MassProps(p)) => {
                body.set_additional_mass_properties(p, true)
            }
            Some(RigidBodyAdditionalMassProps::Mass(m)) => body.set_additional_mass(m, true),
        }
        body.set_gravity_scale(t.own_gravity_scale, true);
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
        let mut notes = vec![];
        // A body removed from the set is forgotten, as rapier forgets its colliders and joints.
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
        for t in &mut self.tracked {
            // Everything is computed from a shared borrow: rapier's `get_mut` marks a body
            // modified, which costs a re-grouping of the solver's interactions at the next step,
            // so a body whose forces and mass do not change (in the air) is not touched.
            let body = bodies
                .get(t.handle)
                .ok_or(PluginError::UnknownBody(t.handle))?;
            let (force, torque, d, approach) =
                water_forces(t, body, colliders, &water, g, clip_all);

            // The added mass at the centre of mass, without rotational inertia; rapier
            // holds it within `tolerance` of the law's (see `set_added_mass_tolerance`).
            let added = d.added_mass;
            let lag = (added - t.held_added_mass).abs();
            let update_mass = lag > tolerance * (t.base_mass + added)
                || (added == 0.0 && t.held_added_mass != 0.0);

            if let Some(nose) = &t.nose {
                // A warning when the step cannot resolve the impact time h / U0.
                let h = nose.core.cone_height();
                if approach > 0.0 && d.depth > -3.0 * h {
                    let t_impact = h / approach;
                    if params.dt > t_impact / 20.0 && !warned_coarse {
                        warned_coarse = true;
                        notes.push(format!(
                            "step dt = {:e} s is coarse for the impact time h/U0 = {:e} s of body {:?}: use dt <= {:e} s to resolve the slamming peak",
                            params.dt,
                            t_impact,
                            t.handle,
                            t_impact / 50.0
                        ));
                    }
                }
            }
            // Rapier caps linear speed per substep: keep the cap well above any tracked body.
            let speed = body.linvel().length();
            if speed > 0.5 * params.max_linear_velocity() {
                params.normalized_max_linear_velocity = 4.0 * speed / params.length_unit;
                notes.push(format!(
                    "raised rapier's linear velocity cap to {} m/s for a body at {speed} m/s",
                    params.max_linear_velocity()
                ));
            }
            t.diagnostics = d;
            // A scene that calls `reset_forces` before the hook has removed our forces already: the
            // body's forces are exactly zero then (ours and the user's cancelling to the last bit
            // is not a case), and there is nothing to take back.
            // Forces and torques are reset apart (`reset_forces`, `reset_torques`).
            if body.user_force() == Vector::ZERO {
                t.applied.force = Vector::ZERO;
            }
            if body.user_torque() == Vector::ZERO {
                t.applied.torque = Vector::ZERO;
            }
            let applied = Applied { force, torque };
            if applied == t.applied && !update_mass {
                continue;
            }

            let body = bodies
                .get_mut(t.handle)
                .ok_or(PluginError::UnknownBody(t.handle))?;
            // Take back exactly what was applied last step; other forces on the body stay.
            body.add_force(-t.applied.force, false);
            body.add_torque(-t.applied.torque, false);
            body.add_force(force, true);
            body.add_torque(torque, true);
            t.applied = applied;
            if update_mass {
                let local_com = body.mass_properties().local_mprops.local_com;
                let point = MassProperties::new(local_com, added, Vector::ZERO);
                body.set_additional_mass_properties(
                    t.own_equivalent.map_or(point, |own| own + point),
                    false,
                );
                // The gravity compensation: gravity pulls the body's own mass only.
                body.set_gravity_scale(
                    t.own_gravity_scale * t.base_mass / (t.base_mass + added),
                    false,
                );
                t.held_added_mass = added;
            }
        }
        self.warned_coarse = warned_coarse;
        for n in notes {
            self.warn(n);
        }
        Ok(())
    }
}

/// The water's force and torque (about the centre of mass) on one tracked body, with its
/// diagnostics and the speed at which its nose approaches the water (0 without a nose).
fn water_forces(
    t: &mut Tracked,
    body: &RigidBody,
    colliders: &ColliderSet,
    water: &Water,
    g: f64,
    clip_all: bool,
) -> (Vector, Vector, Diagnostics, f64) {
    let up = water.up;
    let pose = *body.position();
    let com = body.center_of_mass();
    let (mut force, mut torque) = (Vector::ZERO, Vector::ZERO);
    let mut d = Diagnostics::default();
    let mut approach = 0.0;

    // Buoyancy of every collider, at its centre of buoyancy (unless the law gives the nose's).
    let mut volume = 0.0;
    let mut moment = Vector::ZERO;
    let geometric = t
        .nose
        .as_ref()
        .is_none_or(|n| n.body.buoyancy == Buoyancy::Geometry);
    for &ch in body.colliders().iter().filter(|_| geometric) {
        let c = &colliders[ch];
        let cp = *c.position();
        let exact = if clip_all {
            None
        } else {
            match c.shape().as_typed_shape() {
                TypedShape::Cone(s) => {
                    let axis = cp.transform_vector(-Vector::Y);
                    let apex = cp.transform_point(Vector::Y * s.half_height);
                    Some(geometry::cone(
                        apex,
                        axis,
                        2.0 * s.half_height,
                        s.radius,
                        water,
                    ))
                }
                TypedShape::Cylinder(s) => Some(geometry::cylinder(
                    cp.translation,
                    cp.transform_vector(Vector::Y),
                    s.half_height,
                    s.radius,
                    water,
                )),
                TypedShape::Ball(b) => Some(geometry::ball(cp.translation, b.radius, water)),
                _ => None,
            }
        };
        let sub = match exact {
            Some(s) => s,
            None => match t.meshes.iter_mut().find(|(h, _)| *h == ch) {
                Some((_, m)) => {
                    d.clipped = true;
                    m.below(&cp, water)
                }
                None => Submerged::NONE,
            },
        };
        volume += sub.volume;
        moment += sub.centroid * sub.volume;
    }
    if volume > 0.0 {
        let fb = up * (water.density * g * volume);
        let cb = moment / volume;
        force += fb;
        torque += (cb - com).cross(fb);
        d.buoyancy = fb.length();
        d.submerged_volume = volume;
    }

    // The nose: unsteady and steady drag along its axis at the tip (the added mass is set by
    // the caller).
    if let Some(nose) = &mut t.nose {
        let tip = pose.transform_point(nose.body.tip);
        let axis = pose.transform_vector(nose.body.axis);
        let v_tip = body.velocity_at_point(tip);
        // Penetration along the axis; for a tilted nose the tip depth over cos(tilt), with the
        // tilt capped at 78 deg (beyond it the law is extrapolated).
        let cos_t = (-axis.dot(up)).max(0.2);
        d.depth = water.depth(tip) / cos_t;
        d.axial_velocity = v_tip.dot(axis);
        approach = (-v_tip.dot(up)).max(d.axial_velocity);
        let f = nose.law.forces(d.depth, d.axial_velocity);
        d.added_mass = f.added_mass;
        d.unsteady = f.unsteady;
        d.drag = f.drag;
        d.wetted_area = f.wetted_area;
        let fa = -axis * (f.unsteady + f.drag);
        force += fa;
        torque += (tip - com).cross(fa);
        if nose.body.buoyancy == Buoyancy::Law && f.buoyancy > 0.0 {
            // At the wetted cone's centroid, 3/4 of its length back from the tip.
            let at = tip - axis * (0.75 * d.depth.min(nose.core.cone_height()));
            let fb = up * f.buoyancy;
            force += fb;
            torque += (at - com).cross(fb);
            d.buoyancy = f.buoyancy;
            d.submerged_volume = f.submerged_volume;
        }
        let cross_flow = nose.body.cross_flow_drag;
        if cross_flow > 0.0 && d.depth > 0.0 {
            let vn = v_tip - axis * d.axial_velocity;
            // The wetted side seen across the axis: the cone's triangle r(S) S, then the body's
            // rectangle d (S - h) beyond the cone.
            let h = nose.core.cone_height();
            let r = nose.core.wetted_radius(d.depth);
            let side = r * d.depth.min(h) + nose.body.diameter * (d.depth - h).max(0.0);
            let fc = -vn * (0.5 * water.density * cross_flow * side * vn.length());
            d.cross_flow = fc.length();
            force += fc;
            torque += (tip - com).cross(fc);
        }
    }
    (force, torque, d, approach)
}
