//! The submerged part of a solid cylinder at any tilt, exactly, through the antiderivatives of
//! its slices' circular segments.

use rapier3d_f64::math::Vector;

use super::slices::slices;
use super::submerged::Submerged;
use crate::water::Water;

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
    let (volume, mz, mx) = moments(u0, k, h, r);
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

/// The volume and the moments `(int A dz, int z A dz, int X dz)` over `z` in `[-h, h]` of the
/// slices of a cylinder of radius `r` whose chord is at `u(z) = u0 + k z`.
fn moments(u0: f64, k: f64, h: f64, r: f64) -> (f64, f64, f64) {
    let (ua, ub) = (u0 - k * h, u0 + k * h);
    if (ub - ua).abs() < 0.05 * r {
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
    }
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
