//! The N-segment spring-damper chain (docs/model.md section 4, paper appendix B) and its eigenfrequencies.

use serde::{Deserialize, Serialize};

use crate::eigen::SymTridiagonal;
use crate::error::Result;
use crate::parameters::{DAMPING, MASS, MAX_SEGMENTS, SEGMENTS, STIFFNESS};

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

    /// `M^-1/2 K M^-1/2` of the free-free chain, symmetric tridiagonal (SPEC 10): its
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
        let mut chains = vec![];
        for n in [3usize, 7, 40] {
            chains.push(
                crate::presets::neck(60.0, crate::presets::Spring::Firm, 10.0, n, 0.04).unwrap(),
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
        let law = crate::law::WaterEntryLaw::paper(
            crate::nose::Nose::paper(60.0),
            crate::law::Water::default(),
        )
        .unwrap();
        assert!(crate::projectile::Projectile::new(c, law).is_err());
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
            e.contains("projectile.stiffness[0]") && e.contains(">= 0"),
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
