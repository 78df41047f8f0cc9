//! A solid cut in slices across its axis, each slice a disc whose wet part is the circular
//! segment under the surface's chord: its area, its first moment, and their Gauss-Legendre sum
//! over the slices (the cone's and the nearly level cylinder's).

/// The volume and the moments `(int A dz, int z A dz, int X dz)` of the slices of a solid
/// between the sorted-on-return `cuts`, where slice `z` is a disc `(u, rho) = chord(z)`.
///
/// Between two cuts `A` is smooth but behaves like `(z - a)^(3/2)` at a cut where the chord
/// touches the rim; `z = (a + b)/2 - (b - a)/2 cos(phi)` turns that into a smooth `phi^3`, and
/// Gauss-Legendre in `phi` then converges fast (8 points: within 1e-6 of the closed form, tested).
pub(super) fn slices(mut cuts: [f64; 4], chord: impl Fn(f64) -> (f64, f64)) -> (f64, f64, f64) {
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
