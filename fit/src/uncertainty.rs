//! Standard errors of a fit: from `J^T J`, cluster-robust with trials as clusters, and the
//! correlation of the free parameters.
//!
//! The residuals of a drop are correlated ringing, not white noise, so the classical
//! `s^2 (J^T J)^-1` understates the uncertainty; the cluster-robust (sandwich) covariance
//! `(J^T J)^-1 (sum_c J_c^T r_c r_c^T J_c) (J^T J)^-1`, with each trial a cluster `c` and the
//! small-sample factor `G / (G - 1) (m - 1) / (m - n)` (CR1), trusts only that trials are
//! independent of each other.

use nalgebra::DMatrix;

/// The covariances of a fit, over all its unknowns (globals first).
#[derive(Debug, Clone, PartialEq)]
pub struct Covariances {
    /// `s^2 (J^T J)^-1`, `s^2 = r.r / (m - n)`.
    pub classical: DMatrix<f64>,
    /// The cluster-robust (CR1) sandwich, trials as clusters.
    pub cluster: DMatrix<f64>,
}

impl Covariances {
    /// Both covariances from the Jacobian `j` (physical units), the residuals `r` and the
    /// first row of each cluster (`offsets`, with the row count last).
    pub fn new(j: &DMatrix<f64>, r: &[f64], offsets: &[usize]) -> Self {
        let (m, n) = j.shape();
        let jtj = j.transpose() * j;
        let bread = invert(&jtj);
        let ssr: f64 = r.iter().map(|v| v * v).sum();
        let dof = (m as f64 - n as f64).max(1.0);
        let classical = &bread * (ssr / dof);
        let mut meat = DMatrix::zeros(n, n);
        for w in offsets.windows(2) {
            let (a, len) = (w[0], w[1] - w[0]);
            let jc = j.rows(a, len);
            let rc = nalgebra::DVector::from_column_slice(&r[a..a + len]);
            let score = jc.transpose() * rc;
            meat += &score * score.transpose();
        }
        let clusters = (offsets.len() - 1) as f64;
        let factor = if clusters > 1.0 {
            clusters / (clusters - 1.0) * (m as f64 - 1.0) / dof
        } else {
            f64::NAN
        };
        let cluster = &bread * meat * &bread * factor;
        Covariances { classical, cluster }
    }
}

/// The inverse of a symmetric positive semi-definite matrix: Cholesky, or the pseudo-inverse
/// when it is singular (a parameter the data do not determine gets a huge variance).
fn invert(a: &DMatrix<f64>) -> DMatrix<f64> {
    if let Some(c) = a.clone().cholesky() {
        return c.inverse();
    }
    let eps = 1e-12 * a.diagonal().amax();
    a.clone()
        .pseudo_inverse(eps)
        .unwrap_or_else(|_| DMatrix::from_element(a.nrows(), a.ncols(), f64::NAN))
}

/// The standard errors: square roots of the diagonal (NaN where it is not positive).
pub fn standard_errors(cov: &DMatrix<f64>) -> Vec<f64> {
    cov.diagonal()
        .iter()
        .map(|v| if *v >= 0.0 { v.sqrt() } else { f64::NAN })
        .collect()
}

/// The correlation matrix of the first `k` unknowns.
pub fn correlation(cov: &DMatrix<f64>, k: usize) -> Vec<Vec<f64>> {
    let se = standard_errors(cov);
    (0..k)
        .map(|a| {
            (0..k)
                .map(|b| {
                    if a == b {
                        1.0
                    } else {
                        cov[(a, b)] / (se[a] * se[b])
                    }
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_line_has_the_textbook_errors() {
        // y = a + b x + noise, two clusters.
        let x: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let r: Vec<f64> = (0..10)
            .map(|i| if i % 2 == 0 { 0.1 } else { -0.1 })
            .collect();
        let j = DMatrix::from_fn(10, 2, |i, c| if c == 0 { 1.0 } else { x[i] });
        let cov = Covariances::new(&j, &r, &[0, 5, 10]);
        let s2 = 0.1 / 8.0;
        let sxx: f64 = x.iter().map(|v| (v - 4.5) * (v - 4.5)).sum();
        let se_b = (s2 / sxx).sqrt();
        assert!((standard_errors(&cov.classical)[1] - se_b).abs() < 1e-12);
        let rho = correlation(&cov.classical, 2)[0][1];
        assert!(rho < 0.0 && rho > -1.0);
        assert!(standard_errors(&cov.cluster).iter().all(|v| v.is_finite()));
    }
}
