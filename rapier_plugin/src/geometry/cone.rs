//! The submerged part of a solid cone, exactly: an elliptic cone while the free surface cuts
//! only its side, slices across its axis once the surface cuts its base.

use rapier3d_f64::math::Vector;

use super::slices::slices;
use super::submerged::Submerged;
use crate::water::Water;

/// The submerged part of a solid cone (apex `apex`, unit axis `axis` from apex to base, radius
/// `radius`, height `height`), exactly, when the free surface does not cut the base disc: the part
/// under water is then an elliptic cone over the plane section with its apex at the tip, of
/// volume `A_ellipse * delta / 3` and centroid 3/4 of the way from the apex to the ellipse's
/// centre. When the surface cuts the base, the section is integrated slice by slice across
/// the axis ([`cone_by_slices`]).
pub fn cone(apex: Vector, axis: Vector, height: f64, radius: f64, water: &Water) -> Submerged {
    // sin and cos of the half-angle from the sides, without trigonometry (this runs every step).
    let slant = height.hypot(radius);
    let (s, c) = (radius / slant, height / slant);
    let n = water.up;
    let base_center = apex + axis * height;
    // Depths of the apex and of the base rim's deepest and shallowest points.
    let delta = water.depth(apex);
    let cos_t = axis.dot(n); // cos of the angle between the axis (apex to base) and the up normal
    let lateral = (1.0 - cos_t * cos_t).max(0.0).sqrt();
    let base_depth = water.depth(base_center);
    let (rim_lo, rim_hi) = (base_depth - radius * lateral, base_depth + radius * lateral);
    if delta <= 0.0 && rim_hi <= 0.0 {
        return Submerged::NONE;
    }
    let full = std::f64::consts::PI * radius * radius * height / 3.0;
    if rim_lo >= 0.0 && delta >= 0.0 {
        return Submerged {
            volume: full,
            centroid: apex + axis * (0.75 * height),
        };
    }
    // Only the apex is under water and the surface cuts the lateral surface alone: the section is
    // an ellipse iff every generator going down from the apex crosses the plane, cos_t > sin(beta).
    if delta > 0.0 && rim_hi <= 0.0 && cos_t > s {
        let q = cos_t * cos_t - s * s;
        let volume = std::f64::consts::PI * delta.powi(3) * s * s * c / (3.0 * q * q.sqrt());
        // The section's centre: midpoint of the two generators in the plane of axis and normal.
        let e = if lateral > 1e-12 {
            (n - axis * cos_t) / lateral
        } else {
            Vector::ZERO
        };
        let reach = |g: Vector| delta / g.dot(n);
        let (g1, g2) = (axis * c + e * s, axis * c - e * s);
        let center = apex + (g1 * reach(g1) + g2 * reach(g2)) * 0.5;
        return Submerged {
            volume,
            centroid: apex + (center - apex) * 0.75,
        };
    }
    cone_by_slices(apex, axis, height, radius, water)
}

/// The submerged part of a cone by slices across its axis: the slice at distance `z` from the
/// apex is a disc of radius `rho = z R / H` that the surface cuts along a chord at `x = u(z)`,
/// `u` linear in `z` (as for [`cylinder`](super::cylinder)); its wet part is the circular segment `A(u, rho)`.
/// `A` is smooth in `z` between the slices where the chord touches the rim (`u = +-rho`), so
/// Gauss-Legendre in a variable that smooths those ends converges fast (within 1e-6 of the
/// closed form where both apply, tested).
/// (A mesh, the alternative, is only as exact as its sides.)
pub fn cone_by_slices(
    apex: Vector,
    axis: Vector,
    height: f64,
    radius: f64,
    water: &Water,
) -> Submerged {
    let n = water.up;
    let cos_t = axis.dot(n);
    let lateral = (1.0 - cos_t * cos_t).max(0.0).sqrt();
    let h_apex = -water.depth(apex);
    let taper = radius / height;
    if lateral < 1e-12 {
        // Axis along the normal: the wet slices are z in [za, zb], whole discs.
        let z_surface = -h_apex / cos_t;
        let (za, zb) = if cos_t > 0.0 {
            (0.0, z_surface.clamp(0.0, height))
        } else {
            (z_surface.clamp(0.0, height), height)
        };
        let c = std::f64::consts::PI * taper * taper;
        let volume = c * (zb.powi(3) - za.powi(3)) / 3.0;
        if volume <= 0.0 {
            return Submerged::NONE;
        }
        let mz = c * (zb.powi(4) - za.powi(4)) / 4.0;
        return Submerged {
            volume,
            centroid: apex + axis * (mz / volume),
        };
    }
    let (u0, k) = (-h_apex / lateral, -cos_t / lateral);
    let mut cuts = [0.0, height, 0.0, height];
    for (i, side) in [-taper, taper].into_iter().enumerate() {
        if side != k {
            let z = u0 / (side - k);
            if z.is_finite() {
                cuts[2 + i] = z.clamp(0.0, height);
            }
        }
    }
    let (volume, mz, mx) = slices(cuts, |z| (u0 + k * z, taper * z));
    if volume <= 0.0 {
        return Submerged::NONE;
    }
    let e = (n - axis * cos_t) / lateral;
    Submerged {
        volume,
        centroid: apex + axis * (mz / volume) + e * (mx / volume),
    }
}
