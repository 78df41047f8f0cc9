//! A ball's submerged cap, exactly.

use rapier3d_f64::math::Vector;

use super::submerged::Submerged;
use crate::water::Water;

/// A ball's submerged cap, exactly.
pub fn ball(center: Vector, r: f64, water: &Water) -> Submerged {
    let d = water.depth(center); // > 0: centre under water
    let h = (r + d).clamp(0.0, 2.0 * r); // height of the submerged cap
    if h <= 0.0 {
        return Submerged::NONE;
    }
    let volume = std::f64::consts::PI * h * h * (3.0 * r - h) / 3.0;
    // Centroid of a cap of height h measured from the sphere's centre: 3 (2r - h)^2 / (4 (3r - h)).
    let from_center = 3.0 * (2.0 * r - h).powi(2) / (4.0 * (3.0 * r - h));
    Submerged {
        volume,
        centroid: center - water.up * from_center,
    }
}
