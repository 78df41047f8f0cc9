//! What the hook keeps of each body: the body's own mass before the water, the nose and its law,
//! the meshes it clips, and what it applied last step.

use rapier3d_f64::dynamics::{RigidBody, RigidBodyAdditionalMassProps, RigidBodyHandle};
use rapier3d_f64::geometry::{ColliderHandle, ColliderSet, TypedShape};
use rapier3d_f64::math::Vector;
use rapier3d_f64::parry::mass_properties::MassProperties;
use rapier3d_f64::parry::shape::Shape;

use super::diagnostics::Diagnostics;
use super::wrench::Wrench;
use crate::geometry::ClosedMesh;
use crate::wetted::{ForceLaw, WettedBody};
use gannet_core::law::WaterEntryLaw;

/// A body in the water.
pub(super) struct Tracked {
    pub(super) handle: RigidBodyHandle,
    pub(super) nose: Option<TrackedNose>,
    /// The body's own mass (its colliders and any additional mass set before), without water.
    pub(super) base_mass: f64,
    /// The additional mass properties the body had before the hook took it (restored on
    /// detach), and their equivalent to add the added mass to (`None`: nothing to add to).
    pub(super) own_additional: Option<RigidBodyAdditionalMassProps>,
    pub(super) own_equivalent: Option<MassProperties>,
    /// The body's gravity scale before the hook (the compensation multiplies it).
    pub(super) own_gravity_scale: f64,
    /// The added mass rapier holds now (within the hook's tolerance of the law's `m_a`).
    pub(super) held_added_mass: f64,
    /// What the hook added to the body's forces last step, to take back.
    pub(super) applied: Wrench,
    pub(super) diagnostics: Diagnostics,
    /// A closed mesh of every collider that has one, for clipping.
    pub(super) meshes: Vec<(ColliderHandle, ClosedMesh)>,
}

/// A nose: its description, where its forces come from, and the core's law for it in the scene
/// (the forces' law itself unless attached with another [`ForceLaw`]), whose geometry the hook
/// reads.
pub(super) struct TrackedNose {
    pub(super) body: WettedBody,
    pub(super) law: Box<dyn ForceLaw>,
    pub(super) core: WaterEntryLaw,
}

impl Tracked {
    /// Take `body` into the water as it is now, and the notes about colliders that cannot float.
    pub(super) fn new(
        handle: RigidBodyHandle,
        body: &mut RigidBody,
        colliders: &ColliderSet,
    ) -> (Self, Vec<String>) {
        // The hook adds the added mass to the body's additional mass: what the colliders and any
        // additional mass set before give now is the body's own mass.
        body.recompute_mass_properties_from_colliders(colliders);
        let own_additional = body
            .mass_properties()
            .additional_local_mprops
            .as_deref()
            .copied();
        let (meshes, notes) = collider_meshes(body, colliders, handle);
        let tracked = Tracked {
            handle,
            nose: None,
            base_mass: body.mass(),
            own_additional,
            own_equivalent: own_equivalent(body, colliders, own_additional),
            own_gravity_scale: body.gravity_scale(),
            held_added_mass: 0.0,
            applied: Wrench::default(),
            diagnostics: Diagnostics::default(),
            meshes,
        };
        (tracked, notes)
    }

    /// Whether rapier's added mass must follow the law's `added` now: it lags by more than
    /// `tolerance` of the body's total mass (see `set_added_mass_tolerance`), or the nose left
    /// the water.
    pub(super) fn mass_lags(&self, added: f64, tolerance: f64) -> bool {
        let lag = (added - self.held_added_mass).abs();
        lag > tolerance * (self.base_mass + added) || (added == 0.0 && self.held_added_mass != 0.0)
    }

    /// Forget what was applied if the scene reset the body's forces before the hook.
    pub(super) fn forget_reset_forces(&mut self, body: &RigidBody) {
        // A scene that calls `reset_forces` before the hook has removed our forces already: the
        // body's forces are exactly zero then (ours and the user's cancelling to the last bit
        // is not a case), and there is nothing to take back.
        // Forces and torques are reset apart (`reset_forces`, `reset_torques`).
        if body.user_force() == Vector::ZERO {
            self.applied.force = Vector::ZERO;
        }
        if body.user_torque() == Vector::ZERO {
            self.applied.torque = Vector::ZERO;
        }
    }

    /// Replace last step's forces on `body` by `applied`, and, if `update_mass`, hold the added
    /// mass `added` with its gravity compensation.
    pub(super) fn apply(
        &mut self,
        body: &mut RigidBody,
        applied: Wrench,
        added: f64,
        update_mass: bool,
    ) {
        // Take back exactly what was applied last step; other forces on the body stay.
        body.add_force(-self.applied.force, false);
        body.add_torque(-self.applied.torque, false);
        body.add_force(applied.force, true);
        body.add_torque(applied.torque, true);
        self.applied = applied;
        if update_mass {
            let local_com = body.mass_properties().local_mprops.local_com;
            let point = MassProperties::new(local_com, added, Vector::ZERO);
            body.set_additional_mass_properties(
                self.own_equivalent.map_or(point, |own| own + point),
                false,
            );
            // The gravity compensation: gravity pulls the body's own mass only.
            body.set_gravity_scale(
                self.own_gravity_scale * self.base_mass / (self.base_mass + added),
                false,
            );
            self.held_added_mass = added;
        }
    }

    /// Take back the forces the hook applied and give `body` its own mass and gravity scale.
    pub(super) fn restore(self, body: &mut RigidBody) {
        body.add_force(-self.applied.force, true);
        body.add_torque(-self.applied.torque, true);
        match self.own_additional {
            None => body.set_additional_mass_properties(MassProperties::default(), true),
            Some(RigidBodyAdditionalMassProps::MassProps(p)) => {
                body.set_additional_mass_properties(p, true)
            }
            Some(RigidBodyAdditionalMassProps::Mass(m)) => body.set_additional_mass(m, true),
        }
        body.set_gravity_scale(self.own_gravity_scale, true);
    }
}

/// The additional mass properties `own` of `body` as mass properties, to add the added mass to.
fn own_equivalent(
    body: &RigidBody,
    colliders: &ColliderSet,
    own: Option<RigidBodyAdditionalMassProps>,
) -> Option<MassProperties> {
    match own {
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
    }
}

/// A closed mesh of every collider of `body` (of handle `handle`) that has one, and a note for
/// each that has none.
fn collider_meshes(
    body: &RigidBody,
    colliders: &ColliderSet,
    handle: RigidBodyHandle,
) -> (Vec<(ColliderHandle, ClosedMesh)>, Vec<String>) {
    let (mut meshes, mut notes) = (vec![], vec![]);
    for &ch in body.colliders() {
        // A mesh of every collider: for the shapes without exact buoyancy, for a cone whose
        // base the surface cuts, and for `clip_every_collider`; scaled to the shape's own
        // volume (parry's, exact for these shapes). Clipping costs ~30 ns a triangle.
        let shape = colliders[ch].shape();
        let Some((v, i)) = triangles(shape) else {
            notes.push(format!(
                "collider {ch:?} of body {handle:?} is a {:?}, which has no buoyancy here (cones, cylinders, balls, cuboids, capsules, convex polyhedra and closed triangle meshes float)",
                shape.shape_type()
            ));
            continue;
        };
        match ClosedMesh::new(v, i) {
            Some(m) => meshes.push((ch, m.with_volume(shape.mass_properties(1.0).mass()))),
            None => notes.push(format!(
                "collider {ch:?} of body {handle:?}: its triangle mesh is not closed and oriented, so it has no buoyancy"
            )),
        }
    }
    (meshes, notes)
}

/// The triangles of a shape that floats, `None` for the others.
fn triangles(shape: &dyn Shape) -> Option<(Vec<Vector>, Vec<[u32; 3]>)> {
    Some(match shape.as_typed_shape() {
        TypedShape::Cylinder(s) => s.to_trimesh(48),
        TypedShape::Cone(s) => s.to_trimesh(64),
        TypedShape::Ball(s) => s.to_trimesh(32, 16),
        TypedShape::Cuboid(s) => s.to_trimesh(),
        TypedShape::Capsule(s) => s.to_trimesh(32, 8),
        TypedShape::TriMesh(s) => (s.vertices().to_vec(), s.indices().to_vec()),
        TypedShape::ConvexPolyhedron(s) => s.to_trimesh(),
        _ => return None,
    })
}
