//! What floats a body: a submerged volume and its centroid.

use rapier3d_f64::math::Vector;

/// A submerged volume (m^3) and its centroid (world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Submerged {
    /// The volume under water `V_s` (m^3).
    pub volume: f64,
    /// Its centroid, the centre of buoyancy (world frame).
    pub centroid: Vector,
}

impl Submerged {
    /// Nothing under water.
    pub const NONE: Submerged = Submerged {
        volume: 0.0,
        centroid: Vector::ZERO,
    };
}
