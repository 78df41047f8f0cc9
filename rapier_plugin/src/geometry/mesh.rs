//! Any other collider floats by clipping its closed triangle mesh against the surface.

use parry3d_f64::mass_properties::MassProperties;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use rapier3d_f64::math::{Pose, Vector};

use super::submerged::Submerged;
use crate::water::Water;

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

/// A closed, consistently oriented mesh of a collider, ready to float: its whole volume and
/// centroid are kept for when it is wholly wet, and a buffer for its vertices' depths.
#[derive(Clone)]
pub struct ClosedMesh {
    pub(super) mesh: TriMesh,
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
            clip_triangle(p, d, &mut add);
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

/// Pass the part under water of the triangle `p` (its vertices' depths `d`) to `add`, as one or
/// two triangles of the same orientation: the surface crosses the edges from the odd vertex out.
fn clip_triangle(p: [Vector; 3], d: [f64; 3], add: &mut impl FnMut(Vector, Vector, Vector)) {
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
