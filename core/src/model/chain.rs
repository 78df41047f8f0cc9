//! The N-segment spring-damper chain (docs/model.md section 4, paper appendix B) and its eigenfrequencies.

use serde::{Deserialize, Serialize};

use crate::declare::error::Result;
use crate::declare::parameters::{DAMPING, MASS, MAX_SEGMENTS, SEGMENTS, STIFFNESS};
use crate::solve::eigen::SymTridiagonal;

/// Segments 1..N from the rear (index 0 is the rear body, the last is the nose) joined by links.
///
/// Link `j` joins segments `j` and `j + 1`, with spring `stiffness[j]` (N/m) and damper
/// `damping[j]` (N s/m). N = 1 is the rigid projectile.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Chain {
    pub masses: Vec<f64>,
    pub stiffness: Vec<f64>,
    pub damping: Vec<f64>,
}

impl Chain {
    /// A rigid projectile of mass `m`.
    pub fn rigid(m: f64) -> Self {
        Chain {
            masses: vec![m],
            stiffness: vec![],
            damping: vec![],
        }
    }

    /// Validate: 1 <= N <= [`MAX_SEGMENTS`] segments, N - 1 links, every value in its declared
    /// range.
    pub fn validate(&self) -> Result<()> {
        let n = self.masses.len();
        if n == 0 {
            return Err(MASS.invalid(None, "[] (N = 0 segments)", "at least one segment (N >= 1)"));
        }
        if n > MAX_SEGMENTS {
            return Err(SEGMENTS.invalid(
                None,
                format!("{n} (projectile.masses has {n} values)"),
                SEGMENTS.allowed(),
            ));
        }
        for (i, &m) in self.masses.iter().enumerate() {
            MASS.check_at(Some(i), m)?;
        }
        for (q, v) in [(&STIFFNESS, &self.stiffness), (&DAMPING, &self.damping)] {
            if v.len() != n - 1 {
                return Err(q.invalid(
                    None,
                    format!("{} values", v.len()),
                    format!("N - 1 = {} values, one per link", n - 1),
                ));
            }
            for (j, &x) in v.iter().enumerate() {
                q.check_at(Some(j), x)?;
            }
        }
        Ok(())
    }

    /// Number of segments N.
    pub fn len(&self) -> usize {
        self.masses.len()
    }

    pub fn is_empty(&self) -> bool {
        self.masses.is_empty()
    }

    pub fn total_mass(&self) -> f64 {
        self.masses.iter().sum()
    }

    /// `M^-1/2 K M^-1/2` of the free-free chain, symmetric tridiagonal (docs/model.md section 4): its
    /// eigenvalues are those of `M^-1 K`, the squares of the natural frequencies.
    pub fn scaled_stiffness(&self) -> SymTridiagonal {
        let n = self.len();
        let s: Vec<f64> = self.masses.iter().map(|m| 1.0 / m.sqrt()).collect();
        let mut diag = vec![0.0; n];
        let mut off = vec![0.0; n.saturating_sub(1)];
        for (j, &k) in self.stiffness.iter().enumerate() {
            diag[j] += k * s[j] * s[j];
            diag[j + 1] += k * s[j + 1] * s[j + 1];
            off[j] = -k * s[j] * s[j + 1];
        }
        SymTridiagonal::new(diag, off)
    }

    /// How many eigenvalues of `M^-1 K` are zero: one rigid motion per piece the unsprung
    /// links (`k_j = 0`) cut the chain into. They are not frequencies.
    fn rigid_modes(&self) -> usize {
        1 + self.stiffness.iter().filter(|&&k| k == 0.0).count()
    }

    /// Every non-zero natural frequency (rad/s), ascending: square roots of the eigenvalues of
    /// `M^-1 K` (docs/model.md section 5), from the symmetric tridiagonal `M^-1/2 K M^-1/2` by the QL method,
    /// O(N^2) time and O(N) memory. The rigid-body mode and the modes of unsprung links (the
    /// lowest eigenvalues, one per piece the unsprung links cut the chain into, zero up to
    /// rounding) are left out. Most callers
    /// want [`Self::lowest_eigenfrequencies`].
    pub fn eigenfrequencies(&self) -> Vec<f64> {
        if self.len() < 2 {
            return vec![];
        }
        let l = self.scaled_stiffness().all();
        l[self.rigid_modes().min(l.len())..]
            .iter()
            .map(|l| l.max(0.0).sqrt())
            .collect()
    }

    /// The `k` lowest non-zero natural frequencies (rad/s), ascending (fewer if the chain has
    /// fewer), by bisection on the tridiagonal form: O(k N) time, O(N) memory.
    pub fn lowest_eigenfrequencies(&self, k: usize) -> Vec<f64> {
        if self.len() < 2 {
            return vec![];
        }
        let z = self.rigid_modes();
        let l = self.scaled_stiffness().lowest(z + k);
        l[z.min(l.len())..]
            .iter()
            .map(|l| l.max(0.0).sqrt())
            .collect()
    }

    /// The fundamental `omega0` (rad/s); 0 for a rigid projectile. For N = 2 it is
    /// `sqrt(k (m1 + m2) / (m1 m2))` (Errata E6).
    pub fn omega0(&self) -> f64 {
        self.lowest_eigenfrequencies(1)
            .first()
            .copied()
            .unwrap_or(0.0)
    }
}

/// How many of the lowest frequencies a projectile keeps and a run reports.
pub const REPORTED_MODES: usize = 5;

/// A natural mode of the free-free chain, undamped: `K u = omega^2 M u` (paper (B 2)).
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Its angular frequency `omega` (rad/s), one of [`Chain::lowest_eigenfrequencies`].
    pub omega: f64,
    /// The displacement of each segment, rear body first, normalised in the mass matrix:
    /// `sum m_i u_i^2 = 1` (kg^-1/2). Its sign makes the nose's displacement positive (or, where
    /// the nose does not move, the largest one).
    pub shape: Vec<f64>,
}

impl Mode {
    /// The frequency in Hz, `omega / (2 pi)`.
    pub fn hertz(&self) -> f64 {
        self.omega / std::f64::consts::TAU
    }

    /// The shape scaled so that its largest displacement is 1 (for a plot).
    pub fn unit_peak_shape(&self) -> Vec<f64> {
        let peak = self.shape.iter().fold(0.0_f64, |a, u| a.max(u.abs()));
        self.shape.iter().map(|u| u / peak).collect()
    }
}

impl Chain {
    /// The `k` lowest non-zero modes (fewer if the chain has fewer), ascending: the eigenvalues
    /// of [`Self::lowest_eigenfrequencies`] with their eigenvectors `z` of `M^-1/2 K M^-1/2` by
    /// inverse iteration on the tridiagonal form ([`SymTridiagonal::eigenvectors`]), mapped
    /// back to displacements `u = M^-1/2 z`: then `K u = omega^2 M u`, and `u_a^T M u_b` is 1
    /// for `a = b` and 0 otherwise because the `z` are orthonormal. O(k N) time and memory.
    ///
    /// The rigid motions (one per piece the unsprung links cut the chain into) are computed too,
    /// so that the modes are kept orthogonal to them (each mode's momentum `sum m_i u_i` is 0),
    /// and left out.
    pub fn lowest_modes(&self, k: usize) -> Vec<Mode> {
        if self.len() < 2 {
            return vec![];
        }
        let z = self.rigid_modes();
        let pairs = self.scaled_stiffness().lowest_pairs(z + k);
        pairs
            .into_iter()
            .skip(z)
            .map(|(lambda, v)| {
                let mut shape: Vec<f64> = v
                    .iter()
                    .zip(&self.masses)
                    .map(|(z, m)| z / m.sqrt())
                    .collect();
                orient(&mut shape);
                Mode {
                    omega: lambda.max(0.0).sqrt(),
                    shape,
                }
            })
            .collect()
    }
}

/// Flip `u` so that the nose's displacement is positive, or the largest one where the nose's is
/// zero to rounding: a mode's sign is arbitrary, a plot's should not be.
fn orient(u: &mut [f64]) {
    let peak = u.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let nose = u.last().copied().unwrap_or(0.0);
    let reference = if nose.abs() > 1e-9 * peak {
        nose
    } else {
        u.iter()
            .copied()
            .fold(0.0, |a: f64, x| if x.abs() > a.abs() { x } else { a })
    };
    if reference < 0.0 {
        u.iter_mut().for_each(|x| *x = -*x);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_segment_frequency_is_the_closed_form() {
        let (m1, m2, k) = (0.5268, 0.06428, 8160.0);
        let c = Chain {
            masses: vec![m1, m2],
            stiffness: vec![k],
            damping: vec![10.0],
        };
        let w = (k * (m1 + m2) / (m1 * m2)).sqrt();
        assert!((c.omega0() - w).abs() < 1e-10 * w, "{} vs {w}", c.omega0());
        assert_eq!(c.eigenfrequencies().len(), 1);
    }

    #[test]
    fn uniform_ten_segment_chain_matches_the_lattice_formula() {
        // Free-free uniform chain: omega_n = 2 sqrt(k/m) sin(n pi / (2 N)), n = 1..N-1,
        // an independent closed form (not a matrix computation).
        let (n, m, k) = (10usize, 0.05, 2000.0);
        let c = Chain {
            masses: vec![m; n],
            stiffness: vec![k; n - 1],
            damping: vec![0.0; n - 1],
        };
        let w = c.eigenfrequencies();
        assert_eq!(w.len(), n - 1);
        let low = c.lowest_eigenfrequencies(REPORTED_MODES);
        assert_eq!(low.len(), REPORTED_MODES);
        for (a, b) in low.iter().zip(&w) {
            assert!((a - b).abs() < 1e-12 * b, "{a} vs {b}");
        }
        for (i, wi) in w.iter().enumerate() {
            let exact = 2.0
                * (k / m).sqrt()
                * ((i + 1) as f64 * std::f64::consts::PI / (2.0 * n as f64)).sin();
            assert!(
                (wi - exact).abs() < 1e-9 * exact,
                "mode {}: {wi} vs {exact}",
                i + 1
            );
        }
    }

    /// The dense eigen-decomposition of `M^-1/2 K M^-1/2`, for small chains in tests only.
    fn dense_frequencies(c: &Chain) -> Vec<f64> {
        let n = c.len();
        let mut a = nalgebra::DMatrix::<f64>::zeros(n, n);
        let s: Vec<f64> = c.masses.iter().map(|m| 1.0 / m.sqrt()).collect();
        for (j, &k) in c.stiffness.iter().enumerate() {
            a[(j, j)] += k * s[j] * s[j];
            a[(j + 1, j + 1)] += k * s[j + 1] * s[j + 1];
            a[(j, j + 1)] -= k * s[j] * s[j + 1];
            a[(j + 1, j)] -= k * s[j] * s[j + 1];
        }
        let mut l: Vec<f64> = nalgebra::SymmetricEigen::new(a)
            .eigenvalues
            .iter()
            .copied()
            .collect();
        l.sort_by(f64::total_cmp);
        l[c.rigid_modes()..]
            .iter()
            .map(|l| l.max(0.0).sqrt())
            .collect()
    }

    #[test]
    fn the_tridiagonal_frequencies_are_the_dense_ones() {
        // Uneven chains: the paper's necks (a heavy body, light segments, a nose) and a chain
        // with random-looking masses, stiffnesses and an unsprung link.
        let chains = test_chains(&[3, 7, 40]);
        for c in &chains {
            let dense = dense_frequencies(c);
            let all = c.eigenfrequencies();
            let low = c.lowest_eigenfrequencies(REPORTED_MODES);
            assert_eq!(all.len(), dense.len());
            let top = dense.last().copied().unwrap();
            for (j, w) in dense.iter().enumerate() {
                // Each method is backward stable: an eigenvalue within ~N eps of the largest, so a
                // frequency within ~N eps w_max^2 / (2 w).
                let tol = 1e-13 * top * top / w + 1e-12 * w;
                assert!(
                    (all[j] - w).abs() < tol,
                    "N {} mode {j}: QL {} vs dense {w}",
                    c.len(),
                    all[j]
                );
                if j < low.len() {
                    assert!(
                        (low[j] - w).abs() < tol,
                        "N {} mode {j}: bisection {} vs dense {w}",
                        c.len(),
                        low[j]
                    );
                }
            }
        }
    }

    #[test]
    fn a_long_uniform_chain_needs_no_dense_matrix() {
        // N = 10^5: the dense decomposition would need 80 GB. The lowest modes against the
        // lattice formula; bisection resolves them to ~eps (4 k / m) / (2 omega_1^2) relative.
        let (n, m, k) = (100_000usize, 1e-3, 1e6);
        let c = Chain {
            masses: vec![m; n],
            stiffness: vec![k; n - 1],
            damping: vec![0.0; n - 1],
        };
        let w = c.lowest_eigenfrequencies(REPORTED_MODES);
        for (i, wi) in w.iter().enumerate() {
            let exact = 2.0
                * (k / m).sqrt()
                * ((i + 1) as f64 * std::f64::consts::PI / (2.0 * n as f64)).sin();
            assert!(
                (wi - exact).abs() < 1e-5 * exact,
                "mode {}: {wi} vs {exact}",
                i + 1
            );
        }
    }

    /// The dense `K` and `M` of a chain, for small chains in tests only.
    fn dense_k_m(c: &Chain) -> (nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>) {
        let n = c.len();
        let mut k = nalgebra::DMatrix::<f64>::zeros(n, n);
        for (j, &kj) in c.stiffness.iter().enumerate() {
            k[(j, j)] += kj;
            k[(j + 1, j + 1)] += kj;
            k[(j, j + 1)] -= kj;
            k[(j + 1, j)] -= kj;
        }
        let m = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_vec(c.masses.clone()));
        (k, m)
    }

    /// The chains the mode tests use: the paper's necks and an uneven one with an unsprung link.
    fn test_chains(necks: &[usize]) -> Vec<Chain> {
        let mut chains = vec![];
        for &n in necks {
            chains.push(
                crate::paper::presets::neck(
                    60.0,
                    crate::paper::presets::Spring::Firm,
                    10.0,
                    n,
                    0.04,
                )
                .unwrap(),
            );
        }
        let n = 30;
        chains.push(Chain {
            masses: (0..n)
                .map(|i| 0.01 + 0.2 * ((i * 37 % 11) as f64 / 11.0))
                .collect(),
            stiffness: (0..n - 1)
                .map(|j| {
                    if j == 12 {
                        0.0
                    } else {
                        500.0 + 97.0 * (j % 7) as f64
                    }
                })
                .collect(),
            damping: vec![0.0; n - 1],
        });
        chains
    }

    #[test]
    fn modes_solve_k_u_equals_omega_squared_m_u() {
        for c in test_chains(&[2, 3, 8, 40]) {
            let (k, m) = dense_k_m(&c);
            let modes = c.lowest_modes(REPORTED_MODES);
            let freqs = c.lowest_eigenfrequencies(REPORTED_MODES);
            assert_eq!(modes.len(), freqs.len());
            let k_norm = k.abs().row_sum().max();
            for (a, mode) in modes.iter().enumerate() {
                // The same frequencies, bit for bit: one bisection gives both.
                assert_eq!(mode.omega, freqs[a]);
                let u = nalgebra::DVector::from_vec(mode.shape.clone());
                let r = &k * &u - mode.omega * mode.omega * (&m * &u);
                // Backward stable: a residual of a few eps ||K|| ||u||.
                assert!(
                    r.norm() < 1e-13 * k_norm * u.norm(),
                    "N {} mode {a}: residual {} of {}",
                    c.len(),
                    r.norm(),
                    k_norm * u.norm()
                );
                for (b, other) in modes.iter().enumerate() {
                    let w = nalgebra::DVector::from_vec(other.shape.clone());
                    let want = if a == b { 1.0 } else { 0.0 };
                    let got = (u.transpose() * &m * w)[(0, 0)];
                    assert!(
                        (got - want).abs() < 1e-10,
                        "N {} u{a}' M u{b} = {got}",
                        c.len()
                    );
                }
                // Orthogonal to the rigid motion: a mode carries no momentum.
                let p: f64 = mode.shape.iter().zip(&c.masses).map(|(u, m)| u * m).sum();
                let scale: f64 = mode
                    .shape
                    .iter()
                    .zip(&c.masses)
                    .map(|(u, m)| (u * m).abs())
                    .sum();
                assert!(
                    p.abs() < 1e-10 * scale,
                    "N {} mode {a}: momentum {p}",
                    c.len()
                );
                // The nose moves forward, or (a mode of the piece an unsprung link cuts off)
                // the segment that moves most does.
                let peak = mode.shape.iter().fold(0.0_f64, |a, u| a.max(u.abs()));
                let nose = *mode.shape.last().unwrap();
                let largest = mode
                    .shape
                    .iter()
                    .copied()
                    .find(|u| u.abs() == peak)
                    .unwrap();
                assert!(nose > 1e-9 * peak || (nose.abs() <= 1e-9 * peak && largest > 0.0));
            }
        }
    }

    #[test]
    fn modes_are_the_dense_eigenvectors() {
        for c in test_chains(&[2, 3, 8, 40])
            .into_iter()
            .filter(|c| c.stiffness.iter().all(|&k| k > 0.0))
        {
            let n = c.len();
            let s: Vec<f64> = c.masses.iter().map(|m| 1.0 / m.sqrt()).collect();
            let (k, _) = dense_k_m(&c);
            let scale = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_vec(s.clone()));
            let eig = nalgebra::SymmetricEigen::new(&scale * k * &scale);
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
            let top = eig.eigenvalues.max();
            for (a, mode) in c.lowest_modes(REPORTED_MODES).iter().enumerate() {
                let col = order[a + 1]; // after the rigid mode
                let dense: Vec<f64> = (0..n).map(|i| eig.eigenvectors[(i, col)] * s[i]).collect();
                // The M-weighted cosine of the two shapes (both M-normalised).
                let cos: f64 = (0..n)
                    .map(|i| mode.shape[i] * dense[i] * c.masses[i])
                    .sum::<f64>()
                    .abs();
                let lambda = mode.omega * mode.omega;
                let gap = order
                    .iter()
                    .map(|&o| (eig.eigenvalues[o] - lambda).abs())
                    .filter(|&g| g > 1e-9 * top)
                    .fold(f64::INFINITY, f64::min);
                let angle = 1e-13 * top / gap;
                assert!(
                    1.0 - cos < angle * angle + 1e-13,
                    "N {n} mode {a}: cos {cos}, gap {gap}"
                );
            }
        }
    }

    #[test]
    fn a_long_uniform_chain_has_the_lattice_modes() {
        // N = 10^4: mode n of the uniform free-free chain is cos(n pi (i - 1/2) / N), i = 1..N,
        // an independent closed form; no N x N matrix anywhere.
        let (n, m, k) = (10_000usize, 1e-3, 1e6);
        let c = Chain {
            masses: vec![m; n],
            stiffness: vec![k; n - 1],
            damping: vec![0.0; n - 1],
        };
        let started = std::time::Instant::now();
        let modes = c.lowest_modes(REPORTED_MODES);
        let elapsed = started.elapsed();
        assert_eq!(modes.len(), REPORTED_MODES);
        for (a, mode) in modes.iter().enumerate() {
            let order = (a + 1) as f64;
            let exact: Vec<f64> = (0..n)
                .map(|i| (order * std::f64::consts::PI * (i as f64 + 0.5) / n as f64).cos())
                .collect();
            let norm = exact.iter().map(|x| x * x * m).sum::<f64>().sqrt();
            let cos: f64 = (0..n)
                .map(|i| mode.shape[i] * exact[i] / norm * m)
                .sum::<f64>()
                .abs();
            // The gaps are ~(pi / N)^2 k / m against ||T|| = 4 k / m: ~2.5e-7 relative, so the
            // vector is good to ~eps / 2.5e-7 ~ 1e-9.
            assert!(1.0 - cos < 1e-12, "mode {}: cos {cos}", a + 1);
            // K u - omega^2 M u in O(N).
            let res: f64 = (0..n)
                .map(|i| {
                    let left = if i > 0 {
                        mode.shape[i] - mode.shape[i - 1]
                    } else {
                        0.0
                    };
                    let right = if i + 1 < n {
                        mode.shape[i] - mode.shape[i + 1]
                    } else {
                        0.0
                    };
                    (k * (left + right) - mode.omega * mode.omega * m * mode.shape[i]).powi(2)
                })
                .sum::<f64>()
                .sqrt();
            let u: f64 = mode.shape.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!(res < 1e-13 * 4.0 * k * u, "mode {}: residual {res}", a + 1);
            for other in &modes[..a] {
                let mo: f64 = (0..n).map(|i| mode.shape[i] * other.shape[i] * m).sum();
                assert!(mo.abs() < 1e-9, "mode {}: {mo}", a + 1);
            }
        }
        assert!(elapsed.as_secs_f64() < 2.0, "{elapsed:?}");
    }

    #[test]
    fn too_many_segments_are_refused_before_the_run() {
        let n = MAX_SEGMENTS + 1;
        let c = Chain {
            masses: vec![0.01; n],
            stiffness: vec![1e4; n - 1],
            damping: vec![0.0; n - 1],
        };
        let e = c.validate().unwrap_err().to_string();
        assert!(
            e.contains("projectile.segments") && e.contains("1000001") && e.contains("[1, 1e6]"),
            "{e}"
        );
        // Projectile::new validates before it builds anything.
        let law = crate::model::law::WaterEntryLaw::paper(
            crate::model::nose::Nose::paper(60.0),
            crate::model::law::Water::default(),
        )
        .unwrap();
        assert!(crate::model::projectile::Projectile::new(c, law).is_err());
        let at_limit = Chain {
            masses: vec![0.01; MAX_SEGMENTS],
            stiffness: vec![1e4; MAX_SEGMENTS - 1],
            damping: vec![0.0; MAX_SEGMENTS - 1],
        };
        assert!(at_limit.validate().is_ok());
    }

    #[test]
    fn rigid_has_no_frequency() {
        assert_eq!(Chain::rigid(1.0).omega0(), 0.0);
    }

    #[test]
    fn validation_names_the_bad_field() {
        let c = Chain {
            masses: vec![1.0, -0.1],
            stiffness: vec![1.0],
            damping: vec![0.0],
        };
        let e = c.validate().unwrap_err().to_string();
        assert!(
            e.contains("projectile.masses[1]") && e.contains("-0.1"),
            "{e}"
        );
        let c = Chain {
            masses: vec![1.0, 1.0],
            stiffness: vec![-5.0],
            damping: vec![0.0],
        };
        let e = c.validate().unwrap_err().to_string();
        assert!(
            e.contains("projectile.stiffness[0]") && e.contains("[0, 1e12]"),
            "{e}"
        );
        let e = Chain {
            masses: vec![],
            stiffness: vec![],
            damping: vec![],
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(e.contains("N >= 1"), "{e}");
    }
}
