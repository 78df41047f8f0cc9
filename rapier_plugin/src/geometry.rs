//! Submerged volume and centre of buoyancy: exact for cones, cylinders and balls at any pose, by
//! clipping the collider's mesh for everything else ([`ClosedMesh`]).

use parry3d_f64::mass_properties::MassProperties;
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
/// `u` linear in `z` (as for [`cylinder`]); its wet part is the circular segment `A(u, rho)`.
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

/// The submerged part of a solid cylinder (centre `center`, unit axis `axis`, half-height
/// `half_height`, radius `radius`) at any tilt, exactly.
///
/// Slice the cylinder across its axis at `z` in `[-H, H]`: the surface cuts each disc along a
/// chord at `x = u(z)`, `x` measured across the axis towards the up normal, and `u` is linear in
/// `z`. The disc's part under water is the circular segment `x < u`, of area
/// `A(u) = R^2 acos(-u/R) + u sqrt(R^2 - u^2)` and first moment `X(u) = -2/3 (R^2 - u^2)^(3/2)`
/// (both clamped outside `[-R, R]`), so the volume and the moments are integrals of `A` and `X`
/// over a linear `u`, in closed form through the antiderivatives below. (parry has no
/// plane-cylinder section, and a mesh is only as exact as its sides.)
pub fn cylinder(
    center: Vector,
    axis: Vector,
    half_height: f64,
    radius: f64,
    water: &Water,
) -> Submerged {
    let (n, h, r) = (water.up, half_height, radius);
    let cos_t = axis.dot(n);
    let lateral = (1.0 - cos_t * cos_t).max(0.0).sqrt();
    // Height of the centre above the surface; the height of a point is h0 + z cos_t + x lateral.
    let h0 = -water.depth(center);
    if lateral * r < 1e-12 * (h + r) {
        // Upright: each slice is either dry or wet; the wet length runs from the lower face.
        let wet = (-h0 / cos_t.abs() + h).clamp(0.0, 2.0 * h);
        if wet <= 0.0 {
            return Submerged::NONE;
        }
        let low = if cos_t > 0.0 { -axis } else { axis };
        return Submerged {
            volume: std::f64::consts::PI * r * r * wet,
            centroid: center + low * (h - 0.5 * wet),
        };
    }
    // Fast exits from the extreme heights.
    let reach = h * cos_t.abs() + r * lateral;
    if h0 >= reach {
        return Submerged::NONE;
    }
    let full = std::f64::consts::PI * r * r * 2.0 * h;
    if h0 <= -reach {
        return Submerged {
            volume: full,
            centroid: center,
        };
    }
    // The chord position u(z) = u0 + k z in the slice at z.
    let (u0, k) = (-h0 / lateral, -cos_t / lateral);
    let (ua, ub) = (u0 - k * h, u0 + k * h);
    let (volume, mz, mx) = if (ub - ua).abs() < 0.05 * r {
        // Nearly level: the closed form divides by k^2 and cancels. Gauss-Legendre in z instead,
        // on the pieces between the kinks of A at u = -R and u = R (A is smooth between them).
        let mut cuts = [-h, h, -h, h];
        for (i, edge) in [-r, r].into_iter().enumerate() {
            if k != 0.0 {
                cuts[2 + i] = ((edge - u0) / k).clamp(-h, h);
            }
        }
        slices(cuts, |z| (u0 + k * z, r))
    } else {
        // z = (u - u0) / k: V = [G] / k, Mz = ([Q] - u0 [G]) / k^2, Mx = [P] / k.
        let ((ga, qa, pa), (gb, qb, pb)) = (antiderivatives(ua, r), antiderivatives(ub, r));
        let (dg, dq, dp) = (gb - ga, qb - qa, pb - pa);
        (dg / k, (dq - u0 * dg) / (k * k), dp / k)
    };
    if volume <= 0.0 {
        return Submerged::NONE;
    }
    // The across-axis direction towards the up normal.
    let e = (n - axis * cos_t) / lateral;
    Submerged {
        volume: volume.min(full),
        centroid: center + axis * (mz / volume) + e * (mx / volume),
    }
}

/// The volume and the moments `(int A dz, int z A dz, int X dz)` of the slices of a solid
/// between the sorted-on-return `cuts`, where slice `z` is a disc `(u, rho) = chord(z)`.
///
/// Between two cuts `A` is smooth but behaves like `(z - a)^(3/2)` at a cut where the chord
/// touches the rim; `z = (a + b)/2 - (b - a)/2 cos(phi)` turns that into a smooth `phi^3`, and
/// Gauss-Legendre in `phi` then converges fast (8 points: within 1e-6 of the closed form, tested).
fn slices(mut cuts: [f64; 4], chord: impl Fn(f64) -> (f64, f64)) -> (f64, f64, f64) {
    cuts.sort_by(f64::total_cmp);
    let (mut volume, mut mz, mut mx) = (0.0, 0.0, 0.0);
    for w in cuts.windows(2) {
        let (mid, half) = (0.5 * (w[0] + w[1]), 0.5 * (w[1] - w[0]));
        if half <= 0.0 {
            continue;
        }
        for (t, weight) in CLUSTERED_GAUSS_8 {
            let z = mid + half * t;
            let dz = half * weight;
            let (u, rho) = chord(z);
            let a = segment_area(u, rho) * dz;
            volume += a;
            mz += z * a;
            mx += segment_moment(u, rho) * dz;
        }
    }
    (volume, mz, mx)
}

/// 8-point Gauss-Legendre in `phi` on [0, pi] mapped to `t = -cos(phi)` on [-1, 1]: the nodes
/// `t` and the weights `sin(phi) pi/2 w` (computed once from the standard nodes and weights).
const CLUSTERED_GAUSS_8: [(f64, f64); 8] = [
    (-0.998_055_213_850_506_8, 0.009_912_027_615_086_553),
    (-0.949_425_384_298_818_8, 0.109_682_471_335_215_16),
    (-0.734_889_938_755_432_4, 0.334_189_396_145_488_8),
    (-0.284_167_923_901_928_8, 0.546_216_104_904_207),
    (0.284_167_923_901_928_85, 0.546_216_104_904_207),
    (0.734_889_938_755_432_3, 0.334_189_396_145_488_9),
    (0.949_425_384_298_818_7, 0.109_682_471_335_215_26),
    (0.998_055_213_850_506_9, 0.009_912_027_615_086_515),
];

/// `A(u)`: the area of the part `x < u` of a disc of radius `r`.
fn segment_area(u: f64, r: f64) -> f64 {
    if u <= -r {
        return 0.0;
    }
    if u >= r {
        return std::f64::consts::PI * r * r;
    }
    r * r * (-u / r).clamp(-1.0, 1.0).acos() + u * (r * r - u * u).sqrt()
}

/// `X(u)`: the first moment in `x` of that part.
fn segment_moment(u: f64, r: f64) -> f64 {
    if u.abs() >= r {
        return 0.0;
    }
    let w = r * r - u * u;
    -2.0 / 3.0 * w * w.sqrt()
}

/// The antiderivatives over `u` of a cylinder's slices, `(G, Q, P)`:
/// `G = int A du` (0 below `-R`, `pi R^2 u` above `R`), `Q = int u A du` (continued as
/// `pi R^2 u^2 / 2` plus a constant above `R`), `P = int X du` (constant outside `[-R, R]`).
fn antiderivatives(u: f64, r: f64) -> (f64, f64, f64) {
    use std::f64::consts::{FRAC_PI_2, PI};
    let (r2, r4) = (r * r, r.powi(4));
    let p_at = |asin: f64, u: f64, s: f64| {
        -2.0 / 3.0 * (u / 8.0 * (5.0 * r2 - 2.0 * u * u) * s + 3.0 * r4 / 8.0 * asin)
    };
    if u >= r {
        let q = 7.0 * PI * r4 / 16.0 + PI * r2 * (u * u - r2) / 2.0;
        return (PI * r2 * u, q, p_at(FRAC_PI_2, r, 0.0));
    }
    if u <= -r {
        return (0.0, PI * r4 / 16.0, p_at(-FRAC_PI_2, -r, 0.0));
    }
    let s = (r2 - u * u).max(0.0).sqrt();
    let asin = (u / r).clamp(-1.0, 1.0).asin();
    let acos = FRAC_PI_2 + asin; // acos(-u / r)
    let g = r2 * u * acos + (r2 - s * s / 3.0) * s;
    let q = r2 * (u * u / 2.0 * acos - r2 / 4.0 * asin + u / 4.0 * s)
        + u / 8.0 * (2.0 * u * u - r2) * s
        + r4 / 8.0 * asin;
    (g, q, p_at(asin, u, s))
}

/// A closed, oriented triangle mesh of a shape, for clipping (the cut is capped only for
/// `TriMeshFlags::ORIENTED`).
pub fn oriented_mesh(vertices: Vec<Vector>, indices: Vec<[u32; 3]>) -> Option<TriMesh> {
    TriMesh::with_flags(
        vertices,
        indices,
        TriMeshFlags::ORIENTED | TriMeshFlags::MERGE_DUPLICATE_VERTICES,
    )
    .ok()
}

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

/// A closed, consistently oriented mesh of a collider, ready to float: its whole volume and
/// centroid are kept for when it is wholly wet, and a buffer for its vertices' depths.
#[derive(Clone)]
pub struct ClosedMesh {
    mesh: TriMesh,
    whole: Submerged,
    depths: Vec<f64>,
    /// The shape's true volume over the mesh's (a polygon loses some): applied to every result.
    scale: f64,
}

impl ClosedMesh {
    /// `None` unless parry accepts the mesh as oriented (`TriMeshFlags::ORIENTED`) and it encloses a volume.
    pub fn new(vertices: Vec<Vector>, indices: Vec<[u32; 3]>) -> Option<Self> {
        let mesh = oriented_mesh(vertices, indices)?;
        let solid = MassProperties::from_trimesh(1.0, mesh.vertices(), mesh.indices());
        let whole = Submerged {
            volume: solid.mass(),
            centroid: solid.local_com,
        };
        let depths = vec![0.0; mesh.vertices().len()];
        (whole.volume > 0.0).then_some(ClosedMesh {
            mesh,
            whole,
            depths,
            scale: 1.0,
        })
    }

    /// Scale every volume so that the whole mesh holds `volume`, the shape's own: a ball's or a
    /// capsule's facets lose 0.4 to 1 % of it, nearly uniformly over the surface.
    pub fn with_volume(mut self, volume: f64) -> Self {
        if volume > 0.0 {
            self.scale = volume / self.whole.volume;
        }
        self
    }

    /// The part of the mesh placed at `pose` under the water, without building the cut: the
    /// volume and first moment of a closed surface are sums over its triangles of the tetrahedra
    /// they span with a reference point (divergence theorem), and with the reference point on the
    /// surface plane the cap the plane cuts spans flat tetrahedra, which add nothing. So each
    /// triangle is clipped to its part under water (one or two triangles) and summed. (parry's
    /// `TriMesh::split` builds and triangulates the cap: ~50 times slower on a tilted entry; this
    /// is allocation-free and agrees with it to rounding, tested.)
    pub fn below(&mut self, pose: &Pose, water: &Water) -> Submerged {
        // Work in the mesh's frame: the plane moves there once, not every vertex to the world.
        let inverse = pose.inverse();
        let n = inverse.transform_vector(water.up);
        let surface = inverse.transform_point(water.surface_point);
        let depth = |p: Vector| (surface - p).dot(n);
        let vertices = self.mesh.vertices();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for (d, v) in self.depths.iter_mut().zip(vertices) {
            *d = depth(*v);
            lo = lo.min(*d);
            hi = hi.max(*d);
        }
        if hi <= 0.0 {
            return Submerged::NONE;
        }
        if lo > 0.0 {
            return Submerged {
                volume: self.whole.volume * self.scale,
                centroid: pose.transform_point(self.whole.centroid),
            };
        }
        // The reference point: the mesh's origin dropped onto the plane (well conditioned).
        let origin = n * depth(Vector::ZERO);
        let (mut volume, mut moment) = (0.0, Vector::ZERO);
        let mut add = |p: Vector, q: Vector, r: Vector| {
            let (a, b, c) = (p - origin, q - origin, r - origin);
            let v = a.dot(b.cross(c)) / 6.0;
            volume += v;
            moment += (a + b + c) * (v / 4.0);
        };
        for tri in self.mesh.indices() {
            let [i, j, k] = tri.map(|i| i as usize);
            let (p, d) = (
                [vertices[i], vertices[j], vertices[k]],
                [self.depths[i], self.depths[j], self.depths[k]],
            );
            let wet = d.map(|x| x > 0.0);
            match wet.iter().filter(|w| **w).count() {
                0 => {}
                3 => add(p[0], p[1], p[2]),
                count => {
                    // Start at the odd one out (the lone wet or the lone dry vertex), keeping the
                    // orientation; the surface crosses the edges from it to the other two.
                    let odd = (0..3).find(|&i| wet[i] == (count == 1)).unwrap_or(0);
                    let (i0, i1, i2) = (odd, (odd + 1) % 3, (odd + 2) % 3);
                    let cut = |i: usize, j: usize| p[i] + (p[j] - p[i]) * (d[i] / (d[i] - d[j]));
                    let (c1, c2) = (cut(i0, i1), cut(i0, i2));
                    if count == 1 {
                        add(p[i0], c1, c2);
                    } else {
                        add(c1, p[i1], p[i2]);
                        add(c1, p[i2], c2);
                    }
                }
            }
        }
        if volume == 0.0 {
            return Submerged::NONE;
        }
        Submerged {
            volume: volume.abs() * self.scale,
            centroid: pose.transform_point(origin + moment / volume),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry3d_f64::query::SplitResult;
    use parry3d_f64::shape::Cone;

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
}
