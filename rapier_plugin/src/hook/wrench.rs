//! A force and its torque about a body's centre of mass: what the water applies to a body in one
//! step, kept to take exactly that back at the next.

use rapier3d_f64::math::Vector;

/// A force (N) and its torque (N m) about the body's centre of mass, world frame.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct Wrench {
    pub(super) force: Vector,
    pub(super) torque: Vector,
}

impl Wrench {
    /// Add force `f` acting at the point `at`, on a body whose centre of mass is `com`: the
    /// force, and its moment `(at - com) x f`.
    pub(super) fn add_at(&mut self, at: Vector, com: Vector, f: Vector) {
        self.force += f;
        self.torque += (at - com).cross(f);
    }
}
