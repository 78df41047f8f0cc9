//! The paper's polynomials in the cone angle through several cones' fits (appendix A, eqs.
//! A 1-A 4): each cone is calibrated on its own, then each fitted field is fitted by weighted
//! least squares as a polynomial of the angle, the form of the paper's Table 4: `C_ds` a cubic
//! in radians (A 1), `L_p/h`, `k` and `tau` quadratics in degrees (A 2-A 4), any other field a
//! quadratic in degrees. [`fit_table`] puts them in the fit table a scenario names
//! (`nose.fit_table`, the core's [`FitPolynomials`]), [`fit_table_toml`] writes its file.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use gannet_core::fits::FitPolynomials;
use gannet_core::parameters::{ADDED_MASS_COEFFICIENT, DECAY, DRAG_COEFFICIENT, PEAK_DEPTH_RATIO};
use gannet_core::quantity::Quantity;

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

/// A polynomial of `degree` is only determined by as many different angles as it has
/// coefficients: repeated angles add nothing about its shape in the angle.
fn enough_angles(field: &str, points: &[AngleFit], degree: usize) -> Result<()> {
    let mut angles: Vec<f64> = points.iter().map(|q| q.beta_deg).collect();
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    if angles.len() > degree {
        return Ok(());
    }
    Err(FitError::Fit(format!(
        "{field}: {} cones at {} different angles ({angles:?} deg) for a polynomial of degree \
         {degree} in the angle: fit cones of at least {} different angles",
        points.len(),
        angles.len(),
        degree + 1
    )))
}

/// The polynomial of `degree` in `unit` through `points` (cones of at least `degree + 1`
/// different angles), by least squares weighted by `1 / stderr^2` when every point has an error.
pub fn polynomial_through(
    field: &str,
    points: &[AngleFit],
    degree: usize,
    unit: AngleUnit,
) -> Result<Polynomial> {
    enough_angles(field, points, degree)?;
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

/// The fit table of a family's polynomials ([`family`]), in the form a scenario names
/// (`nose.fit_table`, [`FitPolynomials`]): `L_p/h`, `k` and `tau` must have been fitted (a
/// quadratic in degrees each), `C_ds` is kept when it was (a cubic in radians) and left to the
/// paper's otherwise; the angle range is that of the cones fitted. Other fields a family fitted
/// have no place in a fit table and are left out.
pub fn fit_table(polynomials: &[Polynomial]) -> Result<FitPolynomials> {
    let find = |q: &Quantity, unit: AngleUnit| -> Result<Option<Vec<f64>>> {
        let Some(p) = polynomials.iter().find(|p| p.field == q.key) else {
            return Ok(None);
        };
        if p.unit != unit {
            return Err(FitError::Fit(format!(
                "{}: a polynomial in {:?}, where a fit table takes {unit:?}",
                q.key, p.unit
            )));
        }
        Ok(Some(p.coefficients.clone()))
    };
    let needed = |q: &Quantity| {
        find(q, AngleUnit::Degrees)?.ok_or_else(|| {
            FitError::Fit(format!(
                "{}: not fitted on every cone, and a fit table needs it: free it in every cone's fit",
                q.key
            ))
        })
    };
    let angles = polynomials
        .iter()
        .flat_map(|p| p.points.iter().map(|q| q.beta_deg));
    let (lo, hi) = angles.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), b| {
        (lo.min(b), hi.max(b))
    });
    let table = FitPolynomials {
        peak_depth_ratio: needed(&PEAK_DEPTH_RATIO)?,
        added_mass_coefficient: needed(&ADDED_MASS_COEFFICIENT)?,
        decay: needed(&DECAY)?,
        drag_coefficient: find(&DRAG_COEFFICIENT, AngleUnit::Radians)?,
        beta_range_deg: (lo <= hi).then_some([lo, hi]),
    };
    table
        .validate()
        .map_err(|e| FitError::Fit(format!("the family's fit table: {e}")))?;
    Ok(table)
}

/// A fit table file's text: `[nose.fit_polynomials]`, which a scenario names with
/// `nose.fit_table = "FILE"` or copies inline.
pub fn fit_table_toml(table: &FitPolynomials) -> Result<String> {
    #[derive(Serialize)]
    struct File<'a> {
        nose: Nose<'a>,
    }
    #[derive(Serialize)]
    struct Nose<'a> {
        fit_polynomials: &'a FitPolynomials,
    }
    let file = File {
        nose: Nose {
            fit_polynomials: table,
        },
    };
    toml::to_string(&file).map_err(|e| FitError::Fit(format!("the fit table: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three cones at two angles do not make a quadratic in the angle: refused, naming them.
    #[test]
    fn repeated_angles_do_not_count_twice() {
        let points: Vec<AngleFit> = [30.0, 45.0, 45.0]
            .iter()
            .map(|&b| AngleFit {
                beta_deg: b,
                value: 0.6,
                stderr: Some(0.01),
            })
            .collect();
        let e = polynomial_through("nose.fit.decay", &points, 2, AngleUnit::Degrees)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("2 different angles") && e.contains("at least 3"),
            "{e}"
        );
    }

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

    /// The paper's four polynomials sampled at `angles` (exact points, one error each).
    fn paper_family(angles: &[f64]) -> Vec<Polynomial> {
        let fields = [
            (PEAK_DEPTH_RATIO.key, AngleUnit::Degrees, 2),
            (ADDED_MASS_COEFFICIENT.key, AngleUnit::Degrees, 2),
            (DECAY.key, AngleUnit::Degrees, 2),
            (DRAG_COEFFICIENT.key, AngleUnit::Radians, 3),
        ];
        fields
            .iter()
            .map(|&(field, unit, degree)| {
                let value = |b: f64| {
                    let f = gannet_core::fits::Fits::paper(b);
                    match field {
                        f_ if f_ == PEAK_DEPTH_RATIO.key => f.peak_depth_ratio,
                        f_ if f_ == ADDED_MASS_COEFFICIENT.key => f.added_mass_coefficient,
                        f_ if f_ == DECAY.key => f.decay,
                        _ => f.drag_coefficient,
                    }
                };
                let points: Vec<AngleFit> = angles
                    .iter()
                    .map(|&b| AngleFit {
                        beta_deg: b,
                        value: value(b),
                        stderr: Some(0.01),
                    })
                    .collect();
                polynomial_through(field, &points, degree, unit).unwrap()
            })
            .collect()
    }

    #[test]
    fn the_family_writes_the_fit_table_a_scenario_names() {
        let angles = [25.0, 45.0, 60.0, 80.0];
        let table = fit_table(&paper_family(&angles)).unwrap();
        assert_eq!(table.beta_range_deg, Some([25.0, 80.0]));
        // Through the paper's own values, the table is the paper's (to the least squares'
        // rounding: the normal equations in B^2 ~ 6400 lose ~8 digits of the constant term).
        let paper = FitPolynomials::paper();
        let pairs = [
            (&table.peak_depth_ratio, &paper.peak_depth_ratio),
            (&table.added_mass_coefficient, &paper.added_mass_coefficient),
            (&table.decay, &paper.decay),
            (
                table.drag_coefficient.as_ref().unwrap(),
                paper.drag_coefficient.as_ref().unwrap(),
            ),
        ];
        for (got, want) in pairs {
            for (g, w) in got.iter().zip(want.iter()) {
                assert!((g - w).abs() < 1e-7 * w.abs().max(1e-3), "{got:?} {want:?}");
            }
        }
        // Its file is read back by the core as a scenario's fit table, unchanged.
        let text = fit_table_toml(&table).unwrap();
        assert!(text.starts_with("[nose.fit_polynomials]"), "{text}");
        let spec = gannet_core::scenario::ScenarioSpec::from_toml(&format!(
            "[nose]\nbeta_deg = 45\n[entry]\nspeed = 3.1\n{text}"
        ))
        .unwrap();
        assert_eq!(spec.nose.fit_polynomials.as_ref(), Some(&table));
        // Without C_ds fitted it is left to the paper's; without tau there is no table.
        let mut no_drag = paper_family(&angles);
        no_drag.pop();
        assert_eq!(fit_table(&no_drag).unwrap().drag_coefficient, None);
        no_drag.remove(2);
        let e = fit_table(&no_drag).unwrap_err().to_string();
        assert!(e.contains("nose.fit.decay"), "{e}");
    }
}
