//! The paper's polynomials in the cone angle through several cones' fits (appendix A, eqs.
//! A 1-A 4): each cone is calibrated on its own, then each fitted field is fitted by weighted
//! least squares as a polynomial of the angle, the form of the paper's Table 4: `C_ds` a cubic
//! in radians (A 1), `L_p/h`, `k` and `tau` quadratics in degrees (A 2-A 4), any other field a
//! quadratic in degrees.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{FitError, Result};
use crate::parameters::drag_coefficient;
use crate::report::FitReport;

/// The angle variable of a polynomial.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum AngleUnit {
    /// `B`, the half-angle in degrees.
    #[serde(rename = "deg")]
    Degrees,
    /// `b`, the half-angle in radians.
    #[serde(rename = "rad")]
    Radians,
}

/// One cone's fitted value of a field.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AngleFit {
    /// The cone half-angle (degrees).
    pub beta_deg: f64,
    /// The fitted value.
    pub value: f64,
    /// Its standard error (the weight is its inverse square), if known.
    pub stderr: Option<f64>,
}

/// A polynomial of the angle through several cones' fits of one field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Polynomial {
    /// The dotted scenario field.
    pub field: String,
    /// The variable: `B` in degrees or `b` in radians.
    pub unit: AngleUnit,
    /// Coefficients, highest power first (as Table 4 lists them).
    pub coefficients: Vec<f64>,
    /// Their standard errors (from the weights, or the scatter when there are none).
    pub stderr: Vec<Option<f64>>,
    /// The cones it went through.
    pub points: Vec<AngleFit>,
}

impl Polynomial {
    /// Its value at `beta_deg`.
    pub fn value(&self, beta_deg: f64) -> f64 {
        let x = self.variable(beta_deg);
        self.coefficients.iter().fold(0.0, |acc, c| acc * x + c)
    }

    fn variable(&self, beta_deg: f64) -> f64 {
        match self.unit {
            AngleUnit::Degrees => beta_deg,
            AngleUnit::Radians => beta_deg.to_radians(),
        }
    }
}

/// The polynomial of `degree` in `unit` through `points` (at least `degree + 1` cones), by
/// least squares weighted by `1 / stderr^2` when every point has an error.
pub fn polynomial_through(
    field: &str,
    points: &[AngleFit],
    degree: usize,
    unit: AngleUnit,
) -> Result<Polynomial> {
    if points.len() <= degree {
        return Err(FitError::Fit(format!(
            "{field}: {} cones for a polynomial of degree {degree}: fit at least {}",
            points.len(),
            degree + 1
        )));
    }
    let mut p = Polynomial {
        field: field.to_string(),
        unit,
        coefficients: vec![],
        stderr: vec![],
        points: points.to_vec(),
    };
    let weighted = points.iter().all(|q| q.stderr.is_some_and(|s| s > 0.0));
    let w: Vec<f64> = points
        .iter()
        .map(|q| {
            if weighted {
                1.0 / q.stderr.unwrap()
            } else {
                1.0
            }
        })
        .collect();
    let a = DMatrix::from_fn(points.len(), degree + 1, |i, j| {
        w[i] * p.variable(points[i].beta_deg).powi((degree - j) as i32)
    });
    let y = DVector::from_fn(points.len(), |i, _| w[i] * points[i].value);
    let normal = a.transpose() * &a;
    let inv = normal.clone().try_inverse().ok_or_else(|| {
        FitError::Fit(format!(
            "{field}: the cones' angles do not determine a polynomial of degree {degree}"
        ))
    })?;
    let c = &inv * a.transpose() * &y;
    let dof = points.len() - degree - 1;
    let scale = if weighted || dof == 0 {
        1.0
    } else {
        (&a * &c - &y).norm_squared() / dof as f64
    };
    p.coefficients = c.iter().copied().collect();
    p.stderr = (0..=degree)
        .map(|j| crate::report::finite((inv[(j, j)] * scale).sqrt()))
        .collect();
    Ok(p)
}

/// The paper's polynomials through several cones' reports `(beta_deg, report)`: one per field
/// fitted in every report.
pub fn family(reports: &[(f64, &FitReport)]) -> Result<Vec<Polynomial>> {
    let Some((_, first)) = reports.first() else {
        return Err(FitError::Fit(
            "a family needs the fits of several cones".into(),
        ));
    };
    first
        .params
        .keys()
        .filter(|f| reports.iter().all(|(_, r)| r.params.contains_key(*f)))
        .map(|field| {
            let points: Vec<AngleFit> = reports
                .iter()
                .map(|(beta, r)| AngleFit {
                    beta_deg: *beta,
                    value: r.params[field].value,
                    stderr: r.params[field].stderr_cluster,
                })
                .collect();
            let (degree, unit) = if field == drag_coefficient() {
                (3, AngleUnit::Radians)
            } else {
                (2, AngleUnit::Degrees)
            };
            polynomial_through(field, &points, degree, unit)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quadratic_through_exact_points_is_recovered() {
        // The paper's (A 3): k = 8.17e-5 B^2 + 8.38e-3 B + 1.21e-1.
        let k = |b: f64| (8.17e-5 * b + 8.38e-3) * b + 1.21e-1;
        let points: Vec<AngleFit> = [10.0, 25.0, 45.0, 60.0, 80.0]
            .iter()
            .map(|&b| AngleFit {
                beta_deg: b,
                value: k(b),
                stderr: Some(0.01),
            })
            .collect();
        let p = polynomial_through(
            "nose.fit.added_mass_coefficient",
            &points,
            2,
            AngleUnit::Degrees,
        )
        .unwrap();
        for (c, want) in p.coefficients.iter().zip([8.17e-5, 8.38e-3, 1.21e-1]) {
            assert!((c - want).abs() < 1e-9 * want.abs().max(1.0), "{c} {want}");
        }
        assert!((p.value(70.0) - k(70.0)).abs() < 1e-9);
        assert!(p.stderr.iter().all(|s| s.is_some()));
        let e = polynomial_through("x", &points[..2], 2, AngleUnit::Degrees).unwrap_err();
        assert!(e.to_string().contains("at least 3"), "{e}");
    }
}
