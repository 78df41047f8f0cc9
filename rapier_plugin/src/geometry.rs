//! Submerged volume and centre of buoyancy: exact for cones and axis-aligned cylinders, by
//! parry's mesh clipping for everything else.

use parry3d_f64::mass_properties::MassProperties;
use parry3d_f64::query::SplitResult;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use rapier3d_f64::math::{Pose, Vector};

use crate::water::Water;

/// A submerged volume (m^3) and its centroid (world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Submerged {
    pub volume: f64,
    pub centroid: Vector,
}

impl Submerged {
    pub const NONE: Submerged = Submerged {
        volume: 0.0,
        centroid: Vector::ZERO,
    };
}

/// The submerged part of a solid cone (apex `apex`, unit axis `axis` from apex to base, radius
/// `radius`, height `height`), exactly, when the free surface does not cut the base disc: the part
/// under water is then an elliptic cone over the plane section with its apex at the tip, of
/// volume `A_ellipse * delta / 3` and centroid 3/4 of the way from the apex to the ellipse's
/// centre. Returns `None` when the surface cuts the base (then clip a mesh).
pub fn cone(
    apex: Vector,
    axis: Vector,
    height: f64,
    radius: f64,
    water: &Water,
) -> Option<Submerged> {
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
        return Some(Submerged::NONE);
    }
    let full = std::f64::consts::PI * radius * radius * height / 3.0;
    if rim_lo >= 0.0 && delta >= 0.0 {
        return Some(Submerged {
            volume: full,
            centroid: apex + axis * (0.75 * height),
        });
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
        return Some(Submerged {
            volume,
            centroid: apex + (center - apex) * 0.75,
        });
    }
    None
}

/// The submerged part of a solid cylinder whose axis is along the surface normal, exactly.
/// `None` when it is tilted (then clip a mesh).
pub fn upright_cylinder(
    center: Vector,
    axis: Vector,
    half_height: f64,
    radius: f64,
    water: &Water,
) -> Option<Submerged> {
    if axis.dot(water.up).abs() < 1.0 - 1e-12 {
        return None;
    }
    let d = water.depth(center);
    let bottom = (d + half_height).clamp(0.0, 2.0 * half_height); // submerged length from the bottom
    if bottom <= 0.0 {
        return Some(Submerged::NONE);
    }
    let volume = std::f64::consts::PI * radius * radius * bottom;
    // The bottom face is half_height below the centre; the submerged slab's middle is bottom/2 above it.
    let centroid = center - water.up * (half_height - 0.5 * bottom);
    Some(Submerged { volume, centroid })
}

/// A closed, oriented triangle mesh of a shape, for clipping (the cut is capped only for
/// `TriMeshFlags::ORIENTED`, SPEC 9).
pub fn oriented_mesh(vertices: Vec<Vector>, indices: Vec<[u32; 3]>) -> Option<TriMesh> {
    TriMesh::with_flags(
        vertices,
        indices,
        TriMeshFlags::ORIENTED | TriMeshFlags::MERGE_DUPLICATE_VERTICES,
    )
    .ok()
}

/// The submerged part of a closed mesh placed at `pose`: parry splits it by the surface plane and
/// caps the cut; the volume and centroid are those of the part below.
pub fn clipped(mesh: &TriMesh, pose: &Pose, water: &Water) -> Submerged {
    // Only a mesh the surface actually crosses is split (the split allocates and triangulates
    // the cap); a dry or a wholly wet one is answered from its vertices.
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in mesh.vertices() {
        let d = water.depth(pose.transform_point(*v));
        lo = lo.min(d);
        hi = hi.max(d);
    }
    if hi <= 0.0 {
        return Submerged::NONE;
    }
    let bias = water.surface_point.dot(water.up);
    let split;
    let below = if lo >= 0.0 {
        mesh
    } else {
        split = match mesh.split(pose, water.up, bias, 1e-12) {
            SplitResult::Pair(below, _) => below,
            SplitResult::Negative => mesh.clone(),
            SplitResult::Positive => return Submerged::NONE,
        };
        &split
    };
    let mp = MassProperties::from_trimesh(1.0, below.vertices(), below.indices());
    if mp.mass() <= 0.0 {
        return Submerged::NONE;
    }
    let centroid = pose.transform_point(mp.local_com);
    Submerged {
        volume: mp.mass(),
        centroid,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry3d_f64::shape::Cone;

    fn cone_mesh(half_height: f64, radius: f64) -> TriMesh {
        let (v, i) = Cone::new(half_height, radius).to_trimesh(512);
        oriented_mesh(v, i).unwrap()
    }

    #[test]
    fn clipping_a_box_dry_wet_and_halfway() {
        use parry3d_f64::shape::Cuboid;
        let water = Water::surface(Vector::ZERO, Vector::Y);
        let (v, i) = Cuboid::new(Vector::new(0.1, 0.2, 0.3)).to_trimesh();
        let mesh = oriented_mesh(v, i).unwrap();
        let full = 0.2 * 0.4 * 0.6;
        let at = |y: f64| {
            clipped(
                &mesh,
                &Pose::from_translation(Vector::new(0.0, y, 0.0)),
                &water,
            )
        };
        assert_eq!(at(1.0), Submerged::NONE);
        let wet = at(-1.0);
        assert!((wet.volume - full).abs() < 1e-12 && (wet.centroid.y + 1.0).abs() < 1e-12);
        let half = at(0.0);
        assert!((half.volume - 0.5 * full).abs() < 1e-12, "{}", half.volume);
        assert!((half.centroid.y + 0.1).abs() < 1e-12, "{:?}", half.centroid);
    }

    #[test]
    fn vertical_cone_is_the_spec_volume() {
        let water = Water::surface(Vector::ZERO, Vector::Y);
        let (beta, h) = (60f64.to_radians(), 0.015);
        for s in [0.001, 0.007, 0.0149] {
            let apex = Vector::new(0.0, -s, 0.0);
            let sub = cone(apex, Vector::Y, h, h * beta.tan(), &water).unwrap();
            let exact = std::f64::consts::PI * beta.tan().powi(2) * s.powi(3) / 3.0;
            assert!(
                (sub.volume - exact).abs() < 1e-12 * exact.max(1e-12),
                "{} vs {exact}",
                sub.volume
            );
            assert!((sub.centroid.y - (-s + 0.75 * s)).abs() < 1e-12);
        }
    }

    #[test]
    fn tilted_cone_matches_parry_clipping() {
        // Nose 20 deg from vertical, apex 6 mm deep: the exact formula against a fine mesh.
        let water = Water::surface(Vector::ZERO, Vector::Y);
        let (beta, h) = (45f64.to_radians(), 0.026);
        let r = h * beta.tan();
        let tilt = 20f64.to_radians();
        let axis = Vector::new(tilt.sin(), tilt.cos(), 0.0); // apex -> base, pointing up-ish
        for depth in [0.002, 0.006, 0.010] {
            let apex = Vector::new(0.0, -depth, 0.0);
            let exact =
                cone(apex, axis, h, r, &water).expect("the surface cuts the lateral face only");
            // parry's Cone has its apex at +half_height on Y: rotate -Y onto the axis.
            let rot = rapier3d_f64::math::Rotation::from_rotation_arc(-Vector::Y, axis);
            let center = apex + axis * (0.5 * h);
            let pose = Pose::from_parts(center, rot);
            let clip = clipped(&cone_mesh(0.5 * h, r), &pose, &water);
            assert!(
                ((exact.volume - clip.volume) / exact.volume).abs() < 1e-3,
                "V {} vs {}",
                exact.volume,
                clip.volume
            );
            assert!(
                (exact.centroid - clip.centroid).length() < 1e-3 * h,
                "c {:?} vs {:?}",
                exact.centroid,
                clip.centroid
            );
        }
    }
}
