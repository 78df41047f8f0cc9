//! Eigenvalues of a real symmetric tridiagonal matrix in O(N) memory: the lowest few by
//! bisection on Sturm counts (O(N) each), all of them by the implicit QL method with Wilkinson
//! shifts (O(N^2) in all, no eigenvectors).
//!
//! The free-free chain's `M^-1/2 K M^-1/2` is symmetric tridiagonal (SPEC 10), so its
//! frequencies need no N x N matrix. Written here: nalgebra's `SymmetricTridiagonal` is the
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
                // The first negligible off-diagonal at or after l splits the matrix.
                let mut m = l;
                while m + 1 < n {
                    let dd = d[m].abs() + d[m + 1].abs();
                    if e[m].abs() <= f64::EPSILON * dd {
                        break;
                    }
                    m += 1;
                }
                if m == l {
                    break;
                }
                iterations += 1;
                if iterations > 60 {
                    // Not converged (never seen on a chain); keep the current diagonal.
                    break;
                }
                // Wilkinson's shift from the leading 2 x 2 block.
                let mut g = (d[l + 1] - d[l]) / (2.0 * e[l]);
                let mut r = g.hypot(1.0);
                g = d[m] - d[l] + e[l] / (g + r.copysign(g));
                let (mut s, mut c, mut p) = (1.0, 1.0, 0.0);
                let mut deflated = false;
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
                        deflated = true;
                        break;
                    }
                    s = f / r;
                    c = g / r;
                    g = d[i + 1] - p;
                    r = (d[i] - g) * s + 2.0 * c * b;
                    p = s * r;
                    d[i + 1] = g + p;
                    g = c * r - b;
                }
                if deflated {
                    continue;
                }
                d[l] -= p;
                e[l] = g;
                e[m] = 0.0;
            }
        }
        d.sort_by(f64::total_cmp);
        d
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
}
