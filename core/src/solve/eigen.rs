//! Eigenvalues of a real symmetric tridiagonal matrix in O(N) memory: the lowest few by
//! bisection on Sturm counts (O(N) each), all of them by the implicit QL method with Wilkinson
//! shifts (O(N^2) in all, no eigenvectors); and the eigenvectors of given eigenvalues by inverse
//! iteration (O(N) each, the scheme of LAPACK's `dstein`).
//!
//! The free-free chain's `M^-1/2 K M^-1/2` is symmetric tridiagonal (docs/model.md section 5),
//! so its frequencies and modes need no N x N matrix. Written here: nalgebra's `SymmetricTridiagonal` is the
//! Householder reduction of a dense matrix to this form and its `SymmetricEigen` works on the
//! dense matrix (the N = 10^5 neck asked it for 80 GB); LAPACK's `dstebz` / `dsterf` would need a
//! Fortran toolchain. Both methods are backward stable: each eigenvalue is exact for a matrix
//! within a few `eps ||T||` of the given one.

/// A symmetric tridiagonal matrix: `diag[i]`, and `off[i]` joining rows `i` and `i + 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct SymTridiagonal {
    pub diag: Vec<f64>,
    pub off: Vec<f64>,
}

impl SymTridiagonal {
    /// `off` must have one value fewer than `diag` (none for a 1 x 1 matrix).
    pub fn new(diag: Vec<f64>, off: Vec<f64>) -> Self {
        assert_eq!(off.len() + 1, diag.len().max(1), "off-diagonal length");
        SymTridiagonal { diag, off }
    }

    pub fn len(&self) -> usize {
        self.diag.len()
    }

    pub fn is_empty(&self) -> bool {
        self.diag.is_empty()
    }

    /// Gershgorin's interval, which holds every eigenvalue.
    pub fn gershgorin(&self) -> (f64, f64) {
        let n = self.len();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for i in 0..n {
            let r = if i > 0 { self.off[i - 1].abs() } else { 0.0 }
                + if i + 1 < n { self.off[i].abs() } else { 0.0 };
            lo = lo.min(self.diag[i] - r);
            hi = hi.max(self.diag[i] + r);
        }
        (lo, hi)
    }

    /// How many eigenvalues are below `x` (Sylvester's law of inertia on the LDL^T factors of
    /// `T - x I`; a zero pivot is moved off zero by `pivmin`, as LAPACK's `dstebz` does).
    pub fn count_below(&self, x: f64, pivmin: f64) -> usize {
        let mut count = 0;
        let mut q = self.diag[0] - x;
        for i in 0.. {
            if q.abs() < pivmin {
                q = -pivmin;
            }
            if q < 0.0 {
                count += 1;
            }
            if i + 1 == self.len() {
                break;
            }
            let e = self.off[i];
            q = self.diag[i + 1] - x - e * e / q;
        }
        count
    }

    /// The `k` lowest eigenvalues (all if `k >= N`), ascending, by bisection: each bracket is
    /// halved to two ulps of the eigenvalue (or `eps^2` of the matrix's scale, for a zero
    /// eigenvalue), ~60 to ~110 Sturm counts of O(N) each. The counts themselves are exact for a
    /// matrix within a few `eps` of `T` entry by entry, which is what bounds the accuracy.
    pub fn lowest(&self, k: usize) -> Vec<f64> {
        let n = self.len();
        let k = k.min(n);
        if n == 0 || k == 0 {
            return vec![];
        }
        let (g_lo, g_hi) = self.gershgorin();
        let scale = g_lo.abs().max(g_hi.abs()).max(f64::MIN_POSITIVE);
        let pivmin = f64::MIN_POSITIVE.max(
            self.off.iter().map(|e| e * e).fold(0.0_f64, f64::max) * f64::MIN_POSITIVE
                / f64::EPSILON,
        );
        let tol = f64::EPSILON * f64::EPSILON * scale;
        let mut out = Vec::with_capacity(k);
        let mut lo = g_lo - 4.0 * f64::EPSILON * scale;
        for j in 0..k {
            // The j-th eigenvalue (from 0) is the least x with more than j eigenvalues below.
            let (mut a, mut b) = (lo, g_hi + 4.0 * f64::EPSILON * scale);
            for _ in 0..200 {
                if b - a <= tol.max(2.0 * f64::EPSILON * a.abs().max(b.abs())) {
                    break;
                }
                let m = 0.5 * (a + b);
                if self.count_below(m, pivmin) > j {
                    b = m;
                } else {
                    a = m;
                }
            }
            let l = 0.5 * (a + b);
            out.push(l);
            lo = a; // the next one is not below this one
        }
        out
    }

    /// Every eigenvalue, ascending, by the implicit QL method with Wilkinson shifts (the
    /// EISPACK `tql1` scheme, Golub & Van Loan 8.3): O(N) per sweep, ~2 sweeps per eigenvalue.
    pub fn all(&self) -> Vec<f64> {
        let n = self.len();
        let mut d = self.diag.clone();
        let mut e = self.off.clone();
        e.push(0.0);
        for l in 0..n {
            let mut iterations = 0;
            loop {
                let m = split_point(&d, &e, l);
                if m == l {
                    break;
                }
                iterations += 1;
                if iterations > 60 {
                    // Not converged (never seen on a chain); keep the current diagonal.
                    break;
                }
                ql_sweep(&mut d, &mut e, l, m);
            }
        }
        d.sort_by(f64::total_cmp);
        d
    }
}

/// The first negligible off-diagonal `e[m]` at or after `l` (`m = n - 1` if none): it splits
/// the matrix, and `d[l..=m]` is the block the next QL sweep works on.
fn split_point(d: &[f64], e: &[f64], l: usize) -> usize {
    let n = d.len();
    let mut m = l;
    while m + 1 < n {
        let dd = d[m].abs() + d[m + 1].abs();
        if e[m].abs() <= f64::EPSILON * dd {
            break;
        }
        m += 1;
    }
    m
}

/// One implicit QL sweep with Wilkinson's shift on the block `d[l..=m]`, `e[l..m]`: Givens
/// rotations from the block's end up to `l` (or to where an underflow splits it).
fn ql_sweep(d: &mut [f64], e: &mut [f64], l: usize, m: usize) {
    // Wilkinson's shift from the leading 2 x 2 block.
    let mut g = (d[l + 1] - d[l]) / (2.0 * e[l]);
    let mut r = g.hypot(1.0);
    g = d[m] - d[l] + e[l] / (g + r.copysign(g));
    let (mut s, mut c, mut p) = (1.0, 1.0, 0.0);
    let mut i = m;
    while i > l {
        i -= 1;
        let f = s * e[i];
        let b = c * e[i];
        r = f.hypot(g);
        e[i + 1] = r;
        if r == 0.0 {
            // Underflow: the matrix splits at i + 1.
            d[i + 1] -= p;
            e[m] = 0.0;
            return;
        }
        s = f / r;
        c = g / r;
        g = d[i + 1] - p;
        r = (d[i] - g) * s + 2.0 * c * b;
        p = s * r;
        d[i + 1] = g + p;
        g = c * r - b;
    }
    d[l] -= p;
    e[l] = g;
    e[m] = 0.0;
}

/// How many solves inverse iteration does at most for one eigenvector (`dstein` takes 5, and
/// 2 more once converged).
const MAX_SOLVES: usize = 8;
/// Solves done after the residual test first passes: each one multiplies the vector's error by
/// the ratio of the shift's distance to its eigenvalue and to the next one.
const EXTRA_SOLVES: usize = 2;

impl SymTridiagonal {
    /// `max_i sum_j |T_ij|`, the 1-norm (= the infinity norm of a symmetric matrix).
    pub fn norm1(&self) -> f64 {
        let n = self.len();
        (0..n)
            .map(|i| {
                self.diag[i].abs()
                    + if i > 0 { self.off[i - 1].abs() } else { 0.0 }
                    + if i + 1 < n { self.off[i].abs() } else { 0.0 }
            })
            .fold(0.0, f64::max)
    }

    /// `y = T x`.
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        let n = self.len();
        for i in 0..n {
            let mut v = self.diag[i] * x[i];
            if i > 0 {
                v += self.off[i - 1] * x[i - 1];
            }
            if i + 1 < n {
                v += self.off[i] * x[i + 1];
            }
            y[i] = v;
        }
    }

    /// The `k` lowest eigenvalues ([`Self::lowest`]) with their unit eigenvectors
    /// ([`Self::eigenvectors`]): O(k N) time and memory, no N x N matrix.
    pub fn lowest_pairs(&self, k: usize) -> Vec<(f64, Vec<f64>)> {
        let values = self.lowest(k);
        let vectors = self.eigenvectors(&values);
        values.into_iter().zip(vectors).collect()
    }

    /// Unit eigenvectors of the ascending eigenvalues `values` (from [`Self::lowest`]), by
    /// inverse iteration: solve `(T - lambda I) x_new = x` with the LU factors of the shifted
    /// matrix (partial pivoting, O(N)) until `||(T - lambda I) x|| <= N^1.5 eps ||T||`, then
    /// twice more. Eigenvalues closer than `1e-3 ||T||` form a cluster (LAPACK `dstein`'s
    /// criterion), and each vector is orthogonalised against the cluster's earlier ones after
    /// every solve, which keeps repeated and close eigenvalues' vectors orthogonal. Each vector
    /// is the exact eigenvector of a matrix within a few `eps ||T||` of `T`: its angle to the
    /// true one is about `eps ||T|| / gap`, `gap` the distance to the nearest other eigenvalue.
    pub fn eigenvectors(&self, values: &[f64]) -> Vec<Vec<f64>> {
        let n = self.len();
        if n == 0 {
            return values.iter().map(|_| vec![]).collect();
        }
        let norm = self.norm1().max(f64::MIN_POSITIVE);
        let cluster_gap = 1e-3 * norm;
        let tiny = f64::EPSILON * norm;
        let residual_tol = (n as f64).powf(1.5) * tiny;
        let mut out: Vec<Vec<f64>> = Vec::with_capacity(values.len());
        let mut cluster_start = 0;
        let mut last_shift = f64::NEG_INFINITY;
        for (j, &lambda) in values.iter().enumerate() {
            if j > 0 && lambda - values[j - 1] > cluster_gap {
                cluster_start = j;
            }
            // Two equal shifts would give the same vector twice: move the second off by a few
            // ulps of the norm, far less than any gap the vector could be wrong by.
            let shift = if j > cluster_start && lambda - last_shift < 10.0 * tiny {
                last_shift + 10.0 * tiny
            } else {
                lambda
            };
            last_shift = shift;
            let lu = ShiftedLu::factor(self, shift, tiny);
            let mut x = start_vector(n, j);
            let mut passed = 0;
            for _ in 0..MAX_SOLVES {
                lu.solve(&mut x);
                for v in &out[cluster_start..] {
                    let d = dot(v, &x);
                    x.iter_mut().zip(v).for_each(|(xi, vi)| *xi -= d * vi);
                }
                // The input was a unit vector: the growth is 1 / the residual of the output.
                let growth = normalise(&mut x);
                if growth * residual_tol >= 1.0 {
                    passed += 1;
                    if passed > EXTRA_SOLVES {
                        break;
                    }
                }
            }
            out.push(x);
        }
        out
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Scale `x` to unit length; returns the length it had.
fn normalise(x: &mut [f64]) -> f64 {
    let l = dot(x, x).sqrt();
    if l > 0.0 && l.is_finite() {
        x.iter_mut().for_each(|v| *v /= l);
    }
    l
}

/// A deterministic unit start vector with no special structure (a different one per
/// eigenvalue), so that it is not orthogonal to the eigenvector sought; `dstein` draws one at
/// random. A 64-bit xorshift, uniform in (-1, 1).
fn start_vector(n: usize, seed: usize) -> Vec<f64> {
    let mut s: u64 = 0x9E37_79B9_7F4A_7C15 ^ (seed as u64).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    let mut x: Vec<f64> = (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect();
    normalise(&mut x);
    x
}

/// `T - shift I = P L U` for a tridiagonal `T` (LAPACK's `dgttrf`): `L` unit lower bidiagonal
/// with multipliers `low`, `U` upper triangular with diagonal `diag` and two super-diagonals
/// `up1`, `up2`; `swapped[i]` says whether rows `i` and `i + 1` were interchanged.
struct ShiftedLu {
    low: Vec<f64>,
    diag: Vec<f64>,
    up1: Vec<f64>,
    up2: Vec<f64>,
    swapped: Vec<bool>,
    /// A pivot smaller than this is taken as this (with its sign): the shift is an eigenvalue
    /// to working precision and the solve should grow, not divide by zero.
    tiny: f64,
}

impl ShiftedLu {
    fn factor(t: &SymTridiagonal, shift: f64, tiny: f64) -> Self {
        let n = t.len();
        let mut diag: Vec<f64> = t.diag.iter().map(|d| d - shift).collect();
        let mut low = t.off.clone();
        let mut up1 = t.off.clone();
        let mut up2 = vec![0.0; n.saturating_sub(2)];
        let mut swapped = vec![false; n.saturating_sub(1)];
        for i in 0..n.saturating_sub(1) {
            if diag[i].abs() >= low[i].abs() {
                if diag[i] != 0.0 {
                    let f = low[i] / diag[i];
                    low[i] = f;
                    diag[i + 1] -= f * up1[i];
                }
            } else {
                let f = diag[i] / low[i];
                diag[i] = low[i];
                low[i] = f;
                let u = up1[i];
                up1[i] = diag[i + 1];
                diag[i + 1] = u - f * diag[i + 1];
                if i + 2 < n {
                    up2[i] = up1[i + 1];
                    up1[i + 1] *= -f;
                }
                swapped[i] = true;
            }
        }
        ShiftedLu {
            low,
            diag,
            up1,
            up2,
            swapped,
            tiny,
        }
    }

    /// Overwrite `b` with `(T - shift I)^-1 b` (LAPACK's `dgtts2`, small pivots raised to
    /// `tiny`).
    fn solve(&self, b: &mut [f64]) {
        let n = b.len();
        for i in 0..n.saturating_sub(1) {
            if self.swapped[i] {
                let t = b[i] - self.low[i] * b[i + 1];
                b[i] = b[i + 1];
                b[i + 1] = t;
            } else {
                b[i + 1] -= self.low[i] * b[i];
            }
        }
        let pivot = |i: usize| {
            let d = self.diag[i];
            if d.abs() < self.tiny {
                self.tiny.copysign(d)
            } else {
                d
            }
        };
        for i in (0..n).rev() {
            let mut v = b[i];
            if i + 1 < n {
                v -= self.up1[i] * b[i + 1];
            }
            if i + 2 < n {
                v -= self.up2[i] * b[i + 2];
            }
            b[i] = v / pivot(i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 1-D Laplacian `tridiag(-1, 2, -1)` of order n: `2 - 2 cos(j pi / (n + 1))`.
    fn laplacian(n: usize) -> (SymTridiagonal, Vec<f64>) {
        let t = SymTridiagonal::new(vec![2.0; n], vec![-1.0; n - 1]);
        let exact = (1..=n)
            .map(|j| 2.0 - 2.0 * (j as f64 * std::f64::consts::PI / (n + 1) as f64).cos())
            .collect();
        (t, exact)
    }

    #[test]
    fn both_methods_give_the_laplacians_eigenvalues() {
        for n in [1usize, 2, 3, 10, 257] {
            let (t, exact) = laplacian(n);
            let all = t.all();
            let low = t.lowest(5);
            for (j, x) in exact.iter().enumerate() {
                // Backward stable: within a few eps ||T|| (||T|| <= 4).
                assert!(
                    (all[j] - x).abs() < 1e-14 * 4.0 * n as f64,
                    "n {n} j {j}: {} vs {x}",
                    all[j]
                );
                if j < 5 {
                    assert!(
                        (low[j] - x).abs() < 1e-14 * 4.0,
                        "n {n} j {j}: {} vs {x}",
                        low[j]
                    );
                }
            }
            assert_eq!(low.len(), n.min(5));
        }
    }

    #[test]
    fn a_split_matrix_and_repeated_eigenvalues() {
        // Two 2 x 2 blocks [[1, 1], [1, 1]] (eigenvalues 0, 2) joined by nothing.
        let t = SymTridiagonal::new(vec![1.0; 4], vec![1.0, 0.0, 1.0]);
        for (got, want) in t.all().iter().zip([0.0, 0.0, 2.0, 2.0]) {
            assert!((got - want).abs() < 1e-15, "{got}");
        }
        for (got, want) in t.lowest(4).iter().zip([0.0, 0.0, 2.0, 2.0]) {
            assert!((got - want).abs() < 1e-15, "{got}");
        }
    }

    /// `||T x - lambda x||` over `||T||`.
    fn relative_residual(t: &SymTridiagonal, lambda: f64, x: &[f64]) -> f64 {
        let mut y = vec![0.0; x.len()];
        t.apply(x, &mut y);
        y.iter()
            .zip(x)
            .map(|(yi, xi)| (yi - lambda * xi).powi(2))
            .sum::<f64>()
            .sqrt()
            / t.norm1()
    }

    #[test]
    fn inverse_iteration_gives_the_laplacians_sines() {
        // Eigenvector j of tridiag(-1, 2, -1): sin(i j pi / (n + 1)), i = 1..n.
        for n in [1usize, 2, 3, 10, 257] {
            let (t, _) = laplacian(n);
            let pairs = t.lowest_pairs(5);
            assert_eq!(pairs.len(), n.min(5));
            for (j, (lambda, x)) in pairs.iter().enumerate() {
                let mut exact: Vec<f64> = (1..=n)
                    .map(|i| {
                        (i as f64 * (j + 1) as f64 * std::f64::consts::PI / (n + 1) as f64).sin()
                    })
                    .collect();
                normalise(&mut exact);
                let cos = dot(x, &exact).abs();
                // The angle to the true vector is ~ eps ||T|| / gap; the gap is ~3 pi^2 / n^2.
                let gap = 3.0 * 9.87 / ((n + 1) * (n + 1)) as f64;
                assert!(
                    (1.0 - cos) < (1e-13 / gap).powi(2) + 1e-15,
                    "n {n} j {j}: cos {cos}"
                );
                assert!(relative_residual(&t, *lambda, x) < 1e-14, "n {n} j {j}");
                assert!((dot(x, x) - 1.0).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn repeated_eigenvalues_get_orthogonal_vectors() {
        // The split matrix: 0 and 2 twice each; any orthonormal basis of each eigenspace.
        let t = SymTridiagonal::new(vec![1.0; 4], vec![1.0, 0.0, 1.0]);
        let pairs = t.lowest_pairs(4);
        for (a, (la, xa)) in pairs.iter().enumerate() {
            assert!(relative_residual(&t, *la, xa) < 1e-14, "{a}: {xa:?}");
            for (b, (_, xb)) in pairs.iter().enumerate() {
                let want = if a == b { 1.0 } else { 0.0 };
                assert!((dot(xa, xb) - want).abs() < 1e-13, "{a} {b}");
            }
        }
    }
}
