//! The N-segment spring-damper chain (docs/model.md section 4, paper appendix B) and its eigenfrequencies.

use nalgebra::{DMatrix, SymmetricEigen};
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::parameters::{DAMPING, MASS, STIFFNESS};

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

    /// Validate: N >= 1 segments, N - 1 links, every value in its declared range.
    pub fn validate(&self) -> Result<()> {
        let n = self.masses.len();
        if n == 0 {
            return Err(MASS.invalid(None, "[] (N = 0 segments)", "at least one segment (N >= 1)"));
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

    /// Stiffness matrix `K` of the free-free chain (paper Appendix B).
    pub fn stiffness_matrix(&self) -> DMatrix<f64> {
        let n = self.len();
        let mut k = DMatrix::zeros(n, n);
        for (j, &kj) in self.stiffness.iter().enumerate() {
            k[(j, j)] += kj;
            k[(j + 1, j + 1)] += kj;
            k[(j, j + 1)] -= kj;
            k[(j + 1, j)] -= kj;
        }
        k
    }

    /// The non-zero natural frequencies (rad/s), ascending: square roots of the eigenvalues of
    /// `M^-1 K` (docs/model.md section 5), from the symmetric `M^-1/2 K M^-1/2`.
    ///
    /// The rigid-body mode (eigenvalue 0) and the modes of unsprung links are left out.
    pub fn eigenfrequencies(&self) -> Vec<f64> {
        let n = self.len();
        if n < 2 {
            return vec![];
        }
        let k = self.stiffness_matrix();
        let s: Vec<f64> = self.masses.iter().map(|m| 1.0 / m.sqrt()).collect();
        let a = DMatrix::from_fn(n, n, |i, j| s[i] * k[(i, j)] * s[j]);
        let scale = a.amax().max(f64::MIN_POSITIVE);
        let mut w: Vec<f64> = SymmetricEigen::new(a)
            .eigenvalues
            .iter()
            .filter(|&&l| l > 1e-9 * scale)
            .map(|l| l.sqrt())
            .collect();
        w.sort_by(f64::total_cmp);
        w
    }

    /// The fundamental `omega0` (rad/s); 0 for a rigid projectile. For N = 2 it is
    /// `sqrt(k (m1 + m2) / (m1 m2))` (Errata E6).
    pub fn omega0(&self) -> f64 {
        self.eigenfrequencies().first().copied().unwrap_or(0.0)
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
