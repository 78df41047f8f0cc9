//! The water's forces on one body in one step: the buoyancy of its colliders, and on a nose the
//! law's unsteady force and drag along its axis, the law's buoyancy (in the paper's convention)
//! and the cross-flow drag.

use rapier3d_f64::dynamics::RigidBody;
use rapier3d_f64::geometry::{ColliderHandle, ColliderSet, TypedShape};
use rapier3d_f64::math::{Pose, Vector};
use rapier3d_f64::parry::shape::Shape;

use super::diagnostics::Diagnostics;
use super::tracked::{Tracked, TrackedNose};
use super::wrench::Wrench;
use crate::geometry::{self, ClosedMesh, Submerged};
use crate::water::Water;
use crate::wetted::Buoyancy;

/// The water's force and torque (about the centre of mass) on one tracked body, with its
/// diagnostics and the speed at which its nose approaches the water (0 without a nose).
pub(super) fn water_forces(
    t: &mut Tracked,
    body: &RigidBody,
    colliders: &ColliderSet,
    water: &Water,
    g: f64,
    clip_all: bool,
) -> (Wrench, Diagnostics, f64) {
    let com = body.center_of_mass();
    let mut w = Wrench::default();
    let mut d = Diagnostics::default();
    let mut approach = 0.0;

    // Buoyancy of every collider, at its centre of buoyancy (unless the law gives the nose's).
    let geometric = t
        .nose
        .as_ref()
        .is_none_or(|n| n.body.buoyancy == Buoyancy::Geometry);
    if geometric {
        let (volume, moment, clipped) = submerged(&mut t.meshes, body, colliders, water, clip_all);
        d.clipped = clipped;
        if volume > 0.0 {
            let fb = water.up * (water.density * g * volume);
            let cb = moment / volume;
            w.add_at(cb, com, fb);
            d.buoyancy = fb.length();
            d.submerged_volume = volume;
        }
    }

    // The nose: unsteady and steady drag along its axis at the tip (the added mass is set by
    // the caller).
    if let Some(nose) = &mut t.nose {
        approach = nose_forces(nose, body, com, water, &mut w, &mut d);
    }
    (w, d, approach)
}

/// The submerged volume of `body`'s colliders, its first moment (world frame), and whether a
/// collider's mesh was clipped for it.
fn submerged(
    meshes: &mut [(ColliderHandle, ClosedMesh)],
    body: &RigidBody,
    colliders: &ColliderSet,
    water: &Water,
    clip_all: bool,
) -> (f64, Vector, bool) {
    let (mut volume, mut moment, mut clipped) = (0.0, Vector::ZERO, false);
    for &ch in body.colliders() {
        let c = &colliders[ch];
        let cp = *c.position();
        let exact = if clip_all {
            None
        } else {
            exactly_submerged(c.shape(), &cp, water)
        };
        let sub = match exact {
            Some(s) => s,
            None => match meshes.iter_mut().find(|(h, _)| *h == ch) {
                Some((_, m)) => {
                    clipped = true;
                    m.below(&cp, water)
                }
                None => Submerged::NONE,
            },
        };
        volume += sub.volume;
        moment += sub.centroid * sub.volume;
    }
    (volume, moment, clipped)
}

/// The submerged part of a cone, a cylinder or a ball at pose `cp`, exactly; `None` for the
/// other shapes (they are clipped).
fn exactly_submerged(shape: &dyn Shape, cp: &Pose, water: &Water) -> Option<Submerged> {
    match shape.as_typed_shape() {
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
}

/// Add the law's forces on `nose` (of `body`, centre of mass `com`) to `w`, fill its values in
/// `d`, and return the speed at which the nose approaches the water.
fn nose_forces(
    nose: &mut TrackedNose,
    body: &RigidBody,
    com: Vector,
    water: &Water,
    w: &mut Wrench,
    d: &mut Diagnostics,
) -> f64 {
    let pose = *body.position();
    let up = water.up;
    let tip = pose.transform_point(nose.body.tip);
    let axis = pose.transform_vector(nose.body.axis);
    let v_tip = body.velocity_at_point(tip);
    // Penetration along the axis; for a tilted nose the tip depth over cos(tilt), with the
    // tilt capped at 78 deg (beyond it the law is extrapolated).
    let cos_t = (-axis.dot(up)).max(0.2);
    d.depth = water.depth(tip) / cos_t;
    d.axial_velocity = v_tip.dot(axis);
    let approach = (-v_tip.dot(up)).max(d.axial_velocity);
    let f = nose.law.forces(d.depth, d.axial_velocity);
    d.added_mass = f.added_mass;
    d.unsteady = f.unsteady;
    d.drag = f.drag;
    d.wetted_area = f.wetted_area;
    w.add_at(tip, com, -axis * (f.unsteady + f.drag));
    if nose.body.buoyancy == Buoyancy::Law && f.buoyancy > 0.0 {
        // At the wetted cone's centroid, 3/4 of its length back from the tip.
        let at = tip - axis * (0.75 * d.depth.min(nose.core.cone_height()));
        w.add_at(at, com, up * f.buoyancy);
        d.buoyancy = f.buoyancy;
        d.submerged_volume = f.submerged_volume;
    }
    if nose.body.cross_flow_drag > 0.0 && d.depth > 0.0 {
        let fc = cross_flow(
            nose,
            v_tip - axis * d.axial_velocity,
            d.depth,
            water.density,
        );
        d.cross_flow = fc.length();
        w.add_at(tip, com, fc);
    }
    approach
}

/// The cross-flow drag `F_n = -0.5 rho C_n A_lat |v_n| v_n` on a nose at depth `depth` moving
/// at `vn` normal to its axis, `A_lat` its wetted side.
fn cross_flow(nose: &TrackedNose, vn: Vector, depth: f64, density: f64) -> Vector {
    // The wetted side seen across the axis: the cone's triangle r(S) S, then the body's
    // rectangle d (S - h) beyond the cone.
    let h = nose.core.cone_height();
    let r = nose.core.wetted_radius(depth);
    let side = r * depth.min(h) + nose.body.diameter * (depth - h).max(0.0);
    -vn * (0.5 * density * nose.body.cross_flow_drag * side * vn.length())
}
