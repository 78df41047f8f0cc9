//! Putting a projectile into a world: its bodies and colliders, rigid or segmented, the links
//! between them as multibody joints, and the multibody's starting velocity.

use rapier3d_f64::dynamics::{
    GenericJoint, GenericJointBuilder, JointAxesMask, JointAxis, MotorModel, MultibodyJointHandle,
    RigidBodyBuilder, RigidBodyHandle,
};
use rapier3d_f64::geometry::ColliderBuilder;
use rapier3d_f64::math::{Pose, Rotation, Vector};
use rapier3d_f64::pipeline::PhysicsWorld;

use super::parts::{Link, Segment};
use crate::error::Result;
use gannet_core::error::invalid;

/// Where a projectile starts: its nose tip, the unit direction the nose points, the rotation
/// that takes the bodies' local +Y there, and the velocity of every body (all world).
pub(super) struct Placement {
    pub(super) tip: Vector,
    pub(super) direction: Vector,
    pub(super) rotation: Rotation,
    pub(super) velocity: Vector,
}

/// The nose's cone: its height and base radius (m), and its mass (kg).
pub(super) struct NoseCone {
    pub(super) height: f64,
    pub(super) radius: f64,
    pub(super) mass: f64,
}

impl Placement {
    /// The pose of a body whose centre is `center_back` behind the tip.
    fn body_at(&self, center_back: f64) -> Pose {
        Pose::from_parts(self.tip - self.direction * center_back, self.rotation)
    }
}

/// One body: the cone at its origin and the segments as further colliders behind it.
pub(super) fn insert_rigid(
    world: &mut PhysicsWorld,
    at: &Placement,
    cone: &NoseCone,
    segments: &[Segment],
) -> RigidBodyHandle {
    let (h, r) = (cone.height, cone.radius);
    let body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .pose(at.body_at(0.5 * h))
            .linvel(at.velocity)
            .ccd_enabled(false),
    );
    world.colliders.insert_with_parent(
        ColliderBuilder::cone(0.5 * h, r).mass(cone.mass),
        body,
        &mut world.bodies,
    );
    let mut off = 0.5 * h;
    for s in segments {
        let c = ColliderBuilder::cylinder(0.5 * s.length, r)
            .mass(s.mass)
            .translation(Vector::new(0.0, -(off + 0.5 * s.length), 0.0));
        world
            .colliders
            .insert_with_parent(c, body, &mut world.bodies);
        off += s.length;
    }
    body
}

/// The nose body, then one body per segment from the nose backwards: the handles rear first,
/// nose last, and each body's half-length along its +Y, to place the joint anchors.
pub(super) fn insert_bodies(
    world: &mut PhysicsWorld,
    at: &Placement,
    cone: &NoseCone,
    segments: &[Segment],
) -> (Vec<RigidBodyHandle>, Vec<f64>) {
    let (h, r) = (cone.height, cone.radius);
    let nose_body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .pose(at.body_at(0.5 * h))
            .linvel(at.velocity),
    );
    world.colliders.insert_with_parent(
        ColliderBuilder::cone(0.5 * h, r).mass(cone.mass),
        nose_body,
        &mut world.bodies,
    );
    let mut back = h; // distance from the tip to the back of the part placed last
    let mut placed = vec![];
    for s in segments.iter().rev() {
        let b = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(at.body_at(back + 0.5 * s.length))
                .linvel(at.velocity),
        );
        world.colliders.insert_with_parent(
            ColliderBuilder::cylinder(0.5 * s.length, r).mass(s.mass),
            b,
            &mut world.bodies,
        );
        placed.push((b, s.length));
        back += s.length;
    }
    placed.reverse();
    let mut handles: Vec<RigidBodyHandle> = placed.iter().map(|p| p.0).collect();
    handles.push(nose_body);
    let mut half: Vec<f64> = placed.iter().map(|p| 0.5 * p.1).collect();
    half.push(0.5 * h);
    (handles, half)
}

/// Link `j` joins `handles[j]` and `handles[j + 1]` (of half-lengths `half`): one multibody
/// joint each, rear first.
pub(super) fn insert_links(
    world: &mut PhysicsWorld,
    handles: &[RigidBodyHandle],
    half: &[f64],
    links: &[Link],
) -> Result<Vec<MultibodyJointHandle>> {
    let mut inserted = vec![];
    for (j, l) in links.iter().enumerate() {
        let (parent, child) = (handles[j], handles[j + 1]);
        let handle = world
            .multibody_joints
            .insert(parent, child, joint(l, half[j], half[j + 1]), true)
            .ok_or_else(|| {
                invalid(
                    "projectile.links",
                    format!("link {j}"),
                    "a tree of bodies (rapier refused the multibody joint)",
                )
            })?;
        inserted.push(handle);
    }
    Ok(inserted)
}

/// The joint of link `l` between a parent of half-length `half1` and a child of `half2`: the
/// axial spring-damper as a force-based motor, and the bending ones if it bends.
fn joint(l: &Link, half1: f64, half2: f64) -> GenericJoint {
    // A bending link frees all three rotations: rapier 0.36's multibody joints do not
    // implement exactly two free angular axes (`todo!()` in MultibodyJoint::jacobian), so
    // the twist gets a torsion spring as stiff as the bending one.
    let locked = if l.bending.is_some() {
        JointAxesMask::LIN_Y | JointAxesMask::LIN_Z
    } else {
        JointAxesMask::LOCKED_PRISMATIC_AXES
    };
    let mut jb = GenericJointBuilder::new(locked)
        .local_axis1(Vector::Y)
        .local_axis2(Vector::Y)
        .local_anchor1(Vector::new(0.0, half1, 0.0))
        .local_anchor2(Vector::new(0.0, -half2, 0.0))
        .contacts_enabled(false)
        .motor_position(JointAxis::LinX, 0.0, l.stiffness, l.damping)
        .motor_model(JointAxis::LinX, MotorModel::ForceBased);
    if let Some((kb, cb)) = l.bending {
        for ax in [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ] {
            jb = jb
                .motor_position(ax, 0.0, kb, cb)
                .motor_model(ax, MotorModel::ForceBased);
        }
    }
    jb.build()
}

/// Start the multibody of `links` at `velocity`, every link at rest relative to its root.
pub(super) fn start_multibody(
    world: &mut PhysicsWorld,
    links: &[MultibodyJointHandle],
    velocity: Vector,
) {
    // A multibody keeps its velocity in generalized coordinates: the free root's first three
    // are its linear velocity; every link starts at rest relative to it.
    if let Some((mb, _)) = links
        .first()
        .and_then(|&l| world.multibody_joints.get_mut(l))
    {
        let mut gv = mb.generalized_velocity_mut();
        gv.fill(0.0);
        if gv.len() >= 3 {
            gv[0] = velocity.x;
            gv[1] = velocity.y;
            gv[2] = velocity.z;
        }
    }
}
