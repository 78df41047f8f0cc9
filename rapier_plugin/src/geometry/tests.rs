//! The exact sections and the clipping against parry's own clipping of fine meshes.

use super::*;
use crate::water::Water;
use parry3d_f64::mass_properties::MassProperties;
use parry3d_f64::query::SplitResult;
use parry3d_f64::shape::Cone;
use parry3d_f64::shape::TriMesh;
use rapier3d_f64::math::{Pose, Vector};

/// The submerged part of a closed mesh placed at `pose` by parry's own clipping, the
/// reference the exact sections and [`ClosedMesh::below`] are tested against: parry splits
/// it by the surface plane and caps the cut; the volume and centroid are those of the part
/// below.
fn clipped(mesh: &TriMesh, pose: &Pose, water: &Water) -> Submerged {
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

fn cone_mesh(half_height: f64, radius: f64) -> TriMesh {
    let (v, i) = Cone::new(half_height, radius).to_trimesh(2048);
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
        let sub = cone(apex, Vector::Y, h, h * beta.tan(), &water);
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
        let exact = cone(apex, axis, h, r, &water);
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

/// The exact section against a fine mesh's clipping: volumes within 1e-5 of the solid's,
/// centroids within 1e-5 of its `size` where the wet part is more than 1e-4 of it (whether
/// the centroids were compared is returned).
fn agree(exact: Submerged, clip: Submerged, full: f64, size: f64, case: &str) -> bool {
    assert!(
        (exact.volume - clip.volume).abs() < 1e-5 * full,
        "{case}: V {} vs {}",
        exact.volume,
        clip.volume
    );
    let wet = clip.volume > 1e-4 * full;
    if wet {
        assert!(
            (exact.centroid - clip.centroid).length() < 1e-5 * size,
            "{case}: c {:?} vs {:?}",
            exact.centroid,
            clip.centroid
        );
    }
    wet
}

#[test]
fn cylinder_at_any_tilt_matches_parry_clipping() {
    // A segment of the neck (r 26 mm, 0.25 m long) from upright to level, the surface across
    // its side, across an end face, and beyond; against a 1024-sided mesh (area -6e-6).
    use parry3d_f64::shape::Cylinder;
    let water = Water::surface(Vector::ZERO, Vector::Y);
    let (h, r) = (0.125, 0.026);
    let (v, i) = Cylinder::new(h, r).to_trimesh(1024);
    let mesh = oriented_mesh(v, i).unwrap();
    let mut cases = 0;
    for tilt_deg in [
        0.0, 1e-4, 0.5, 20.0, 45.0, 80.0, 89.6, 89.75, 89.9999, 90.0, 135.0,
    ] {
        let tilt = f64::to_radians(tilt_deg);
        let axis = Vector::new(tilt.sin(), tilt.cos(), 0.3 * tilt.sin()).normalize();
        let rot = rapier3d_f64::math::Rotation::from_rotation_arc(Vector::Y, axis);
        let reach = h * axis.y.abs() + r * (1.0 - axis.y * axis.y).sqrt();
        for f in [-1.2, -0.999, -0.6, -0.1, 0.0, 0.3, 0.9, 1.2] {
            let center = Vector::new(0.01, f * reach, -0.02);
            let exact = cylinder(center, axis, h, r, &water);
            let clip = clipped(&mesh, &Pose::from_parts(center, rot), &water);
            let full = std::f64::consts::PI * r * r * 2.0 * h;
            if agree(exact, clip, full, h, &format!("tilt {tilt_deg} f {f}")) {
                cases += 1;
            }
        }
    }
    assert!(cases > 40, "{cases} wet cases");
}

#[test]
fn cone_across_its_base_matches_parry_clipping() {
    // The paper's 60 deg nose at tilts up to level and upside down, the surface across the
    // base disc or the lateral face; against a 2048-sided mesh, and the slices against the
    // closed-form ellipse where that applies.
    let water = Water::surface(Vector::ZERO, Vector::Y);
    let (h, r) = (0.015, 0.026);
    let mesh = cone_mesh(0.5 * h, r);
    let (mut across_base, mut ellipse) = (0, 0);
    for tilt_deg in [0.0, 5.0, 20.0, 45.0, 70.0, 89.9, 90.0, 120.0, 180.0] {
        let tilt = f64::to_radians(tilt_deg);
        // apex -> base, pointing up-ish for small tilts
        let axis = Vector::new(tilt.sin(), tilt.cos(), -0.2 * tilt.sin()).normalize();
        let rot = rapier3d_f64::math::Rotation::from_rotation_arc(-Vector::Y, axis);
        for depth in [-0.02, -0.004, 0.0, 0.003, 0.008, 0.014, 0.02, 0.03] {
            let apex = Vector::new(0.02, -depth, 0.01);
            let center = apex + axis * (0.5 * h);
            let exact = cone(apex, axis, h, r, &water);
            let clip = clipped(&mesh, &Pose::from_parts(center, rot), &water);
            let full = std::f64::consts::PI * r * r * h / 3.0;
            let case = format!("tilt {tilt_deg} depth {depth}");
            if agree(exact, clip, full, h.max(r), &case) {
                let slices = cone_by_slices(apex, axis, h, r, &water);
                assert!(
                    (slices.volume - exact.volume).abs() < 1e-6 * full,
                    "{case}: slices V {} vs {}",
                    slices.volume,
                    exact.volume
                );
                assert!(
                    (slices.centroid - exact.centroid).length() < 1e-6 * h.max(r),
                    "{case}: slices c {:?} vs {:?}",
                    slices.centroid,
                    exact.centroid
                );
                if slices != exact {
                    ellipse += 1;
                } else if exact.volume < full * (1.0 - 1e-9) {
                    across_base += 1;
                }
            }
        }
    }
    assert!(
        across_base > 10 && ellipse > 5,
        "{across_base} across the base, {ellipse} ellipses"
    );
}

#[test]
fn the_tetrahedra_sum_is_parry_clipping() {
    // A box, a 48-sided cylinder and a capsule at tilted poses across the surface: the sum over
    // clipped triangles against parry's split and capped mesh, to rounding.
    use parry3d_f64::shape::{Capsule, Cuboid, Cylinder};
    let water = Water::surface(
        Vector::new(0.3, -0.1, 0.2),
        Vector::new(0.1, 1.0, -0.2).normalize(),
    );
    let meshes = [
        Cuboid::new(Vector::new(0.1, 0.2, 0.3)).to_trimesh(),
        Cylinder::new(0.125, 0.026).to_trimesh(48),
        Capsule::new_y(0.1, 0.04).to_trimesh(16, 8),
    ];
    let mut cases = 0;
    for (v, i) in meshes {
        let mut closed = ClosedMesh::new(v, i).unwrap();
        for tilt_deg in [0.0, 20.0, 63.0, 90.0, 151.0] {
            let tilt = f64::to_radians(tilt_deg);
            let rot = rapier3d_f64::math::Rotation::from_axis_angle(
                Vector::new(1.0, 0.0, 0.4).normalize(),
                tilt,
            );
            for y in [-0.5, -0.12, -0.05, 0.0, 0.03, 0.1, 0.5] {
                let pose = Pose::from_parts(Vector::new(0.25, -0.1 + y, 0.15), rot);
                let fast = closed.below(&pose, &water);
                let parry = clipped(&closed.mesh, &pose, &water);
                assert!(
                    (fast.volume - parry.volume).abs() < 1e-12,
                    "tilt {tilt_deg} y {y}: V {} vs {}",
                    fast.volume,
                    parry.volume
                );
                if parry.volume > 1e-9 {
                    assert!(
                        (fast.centroid - parry.centroid).length() < 1e-9,
                        "tilt {tilt_deg} y {y}: c {:?} vs {:?}",
                        fast.centroid,
                        parry.centroid
                    );
                    cases += 1;
                }
            }
        }
    }
    assert!(cases > 50, "{cases} wet cases");
}

#[test]
fn a_coarse_mesh_scaled_to_its_shape_floats_like_it() {
    // A 32 x 16 ball mesh loses 1.4 % of the ball; scaled, it is the ball's cap within 0.5 %
    // down to caps of 0.6 r (thinner caps meet the coarse ring at the pole: 5 % at 0.1 r).
    use parry3d_f64::shape::Ball;
    let r = 0.05;
    let water = Water::surface(Vector::ZERO, Vector::Y);
    let (v, i) = Ball::new(r).to_trimesh(32, 16);
    let volume = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let mut mesh = ClosedMesh::new(v, i).unwrap().with_volume(volume);
    for y in [-0.06, -0.03, 0.0, 0.02] {
        let pose = Pose::from_translation(Vector::new(0.0, y, 0.0));
        let sub = mesh.below(&pose, &water);
        let exact = ball(Vector::new(0.0, y, 0.0), r, &water);
        assert!(
            (sub.volume - exact.volume).abs() < 5e-3 * exact.volume,
            "y {y}: {} vs {}",
            sub.volume,
            exact.volume
        );
        assert!((sub.centroid - exact.centroid).length() < 2e-3 * r);
    }
}
