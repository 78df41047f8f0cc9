//! The four fitted parameters of the law (paper appendix A, eqs. A 1-A 4 and Table 4; docs/model.md section 3.2)
//! and fit tables, the polynomials in the cone angle that give them ([`FitPolynomials`]).

use serde::{Deserialize, Serialize};

use crate::declare::error::Result;
use crate::declare::parameters::{
    ADDED_MASS_COEFFICIENT, BETA, DECAY, DRAG_COEFFICIENT, FIT_POLY_ADDED_MASS_COEFFICIENT,
    FIT_POLY_BETA_RANGE, FIT_POLY_DECAY, FIT_POLY_DRAG_COEFFICIENT, FIT_POLY_PEAK_DEPTH_RATIO,
    PEAK_DEPTH_RATIO,
};
use crate::declare::quantity::{Quantity, number};

/// Fitted law parameters for one cone angle.
///
/// Every value can come from the paper's polynomials ([`Fits::paper`]) or from a user's own fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fits {
    /// Steady drag coefficient `C_ds` (-).
    pub drag_coefficient: f64,
    /// Peak depth over cone height `L_p / h` (-).
    pub peak_depth_ratio: f64,
    /// Added-mass coefficient `k` (-), with `kappa = k tan^3(beta)` (Errata E1).
    pub added_mass_coefficient: f64,
    /// Decay rate `tau` of `dm/dS` past the peak (-).
    pub decay: f64,
}

/// User values that replace some of the paper's fits.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitOverrides {
    pub drag_coefficient: Option<f64>,
    pub peak_depth_ratio: Option<f64>,
    pub added_mass_coefficient: Option<f64>,
    pub decay: Option<f64>,
}

/// The paper's (A 1): `C_ds` as a cubic in `b`, the half-angle in radians (Errata E3),
/// highest power first.
pub const PAPER_DRAG_COEFFICIENT: [f64; 4] = [3.4e-2, -2.7e-1, 8.5e-1, -3.8e-2];
/// The paper's (A 2): `L_p/h` as a quadratic in `B`, the half-angle in degrees.
pub const PAPER_PEAK_DEPTH_RATIO: [f64; 3] = [7.80e-5, -3.77e-3, 8.63e-1];
/// The paper's (A 3): `k` as a quadratic in `B` (degrees).
pub const PAPER_ADDED_MASS_COEFFICIENT: [f64; 3] = [8.17e-5, 8.38e-3, 1.21e-1];
/// The paper's (A 4): `tau` as a quadratic in `B` (degrees).
pub const PAPER_DECAY: [f64; 3] = [3.67e-4, -5.19e-3, 8.92e-1];

/// A polynomial's value at `x` by Horner's rule, `coefficients` highest power first (0 for
/// none). Started from the leading coefficient, so that the paper's polynomials evaluate
/// exactly as written out: `(c0 x + c1) x + c2`.
pub fn polynomial(coefficients: &[f64], x: f64) -> f64 {
    match coefficients.split_first() {
        Some((c0, rest)) => rest.iter().fold(*c0, |acc, c| acc * x + c),
        None => 0.0,
    }
}

/// A fit table: the law's fit values as polynomials of the cone angle, in the form of the
/// paper's Table 4 (appendix A, eqs. A 1-A 4), coefficients highest power first. `L_p/h`, `k`
/// and `tau` take `B`, the half-angle in degrees; `C_ds` takes `b` in radians (Errata E3), and
/// is the paper's (A 1) when not given. A scenario gives one as `[nose.fit_polynomials]` or
/// names a file holding one with `nose.fit_table`; `gannet fit --family` writes one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitPolynomials {
    /// `L_p / h` in `B` (degrees).
    pub peak_depth_ratio: Vec<f64>,
    /// `k` in `B` (degrees).
    pub added_mass_coefficient: Vec<f64>,
    /// `tau` in `B` (degrees).
    pub decay: Vec<f64>,
    /// `C_ds` in `b` (radians); the paper's (A 1) when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_coefficient: Option<Vec<f64>>,
    /// The cone angles (degrees) the table was fitted on, `[low, high]`: outside them it
    /// extrapolates, and a scenario there is warned ([`Self::range_warning`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_range_deg: Option<[f64; 2]>,
}

impl FitPolynomials {
    /// The paper's own table (A 1)-(A 4), fitted on its 10 to 80 degree cones.
    pub fn paper() -> Self {
        FitPolynomials {
            peak_depth_ratio: PAPER_PEAK_DEPTH_RATIO.to_vec(),
            added_mass_coefficient: PAPER_ADDED_MASS_COEFFICIENT.to_vec(),
            decay: PAPER_DECAY.to_vec(),
            drag_coefficient: Some(PAPER_DRAG_COEFFICIENT.to_vec()),
            beta_range_deg: None,
        }
    }

    /// Each polynomial with the quantity it gives, the one that declares its coefficients, and
    /// its coefficients (the paper's `C_ds` when not given).
    fn fields(&self) -> [(&'static Quantity, &'static Quantity, &[f64]); 4] {
        let drag = self.drag_coefficient.as_deref();
        [
            (
                &DRAG_COEFFICIENT,
                &FIT_POLY_DRAG_COEFFICIENT,
                drag.unwrap_or(&PAPER_DRAG_COEFFICIENT),
            ),
            (
                &PEAK_DEPTH_RATIO,
                &FIT_POLY_PEAK_DEPTH_RATIO,
                &self.peak_depth_ratio,
            ),
            (
                &ADDED_MASS_COEFFICIENT,
                &FIT_POLY_ADDED_MASS_COEFFICIENT,
                &self.added_mass_coefficient,
            ),
            (&DECAY, &FIT_POLY_DECAY, &self.decay),
        ]
    }

    /// Its coefficients all finite, at least one a polynomial, and its angle range within
    /// `(0, 90)` degrees and increasing; else the error naming the field.
    pub fn validate(&self) -> Result<()> {
        for (_, key, c) in self.fields() {
            if c.is_empty() {
                return Err(key.invalid(
                    None,
                    "[]",
                    "one coefficient or more, highest power first",
                ));
            }
            for (i, &v) in c.iter().enumerate() {
                key.check_at(Some(i), v)?;
            }
        }
        if let Some([lo, hi]) = self.beta_range_deg {
            BETA.check(lo).and(BETA.check(hi)).map_err(|_| {
                FIT_POLY_BETA_RANGE.invalid(
                    None,
                    format!("[{lo}, {hi}]"),
                    "two angles in (0, 90) deg, low first",
                )
            })?;
            if lo > hi {
                return Err(FIT_POLY_BETA_RANGE.invalid(
                    None,
                    format!("[{lo}, {hi}]"),
                    "low first",
                ));
            }
        }
        Ok(())
    }

    /// A warning when `beta_deg` lies outside the angles the table was fitted on.
    pub fn range_warning(&self, beta_deg: f64) -> Option<String> {
        let [lo, hi] = self.beta_range_deg?;
        (beta_deg < lo || beta_deg > hi).then(|| {
            format!(
                "nose.beta_deg = {} is outside the fit table's {} = [{}, {}]: its polynomials extrapolate there",
                number(beta_deg),
                FIT_POLY_BETA_RANGE.key,
                number(lo),
                number(hi)
            )
        })
    }
}

impl Fits {
    /// The paper's polynomial fits at `beta_deg` (Table 4, [`FitPolynomials::paper`]).
    ///
    /// `C_ds` takes beta in radians, the other three in degrees (Errata E3).
    pub fn paper(beta_deg: f64) -> Self {
        let (b, d) = (beta_deg.to_radians(), beta_deg);
        Fits {
            drag_coefficient: polynomial(&PAPER_DRAG_COEFFICIENT, b),
            peak_depth_ratio: polynomial(&PAPER_PEAK_DEPTH_RATIO, d),
            added_mass_coefficient: polynomial(&PAPER_ADDED_MASS_COEFFICIENT, d),
            decay: polynomial(&PAPER_DECAY, d),
        }
    }

    /// The fits of the table `t` at `beta_deg` (its `C_ds` the paper's when it has none),
    /// unchecked: [`Self::from_table_with`] checks them.
    pub fn from_polynomials(beta_deg: f64, t: &FitPolynomials) -> Self {
        let [drag, lp, k, tau] = t.fields().map(|(_, _, c)| c);
        let (b, d) = (beta_deg.to_radians(), beta_deg);
        Fits {
            drag_coefficient: polynomial(drag, b),
            peak_depth_ratio: polynomial(lp, d),
            added_mass_coefficient: polynomial(k, d),
            decay: polynomial(tau, d),
        }
    }

    /// The fits at `beta_deg` of the table `t` (the paper's when none) with the user values `o`
    /// in place: checked, a value the table gives out of its declared range is an error
    /// naming the table's polynomial, the value and the angle.
    pub fn from_table_with(
        beta_deg: f64,
        t: Option<&FitPolynomials>,
        o: &FitOverrides,
    ) -> Result<Self> {
        let Some(t) = t else {
            return Ok(Self::paper_with(beta_deg, o));
        };
        t.validate()?;
        let f = Self::from_polynomials(beta_deg, t).with(o);
        let given = [
            o.drag_coefficient,
            o.peak_depth_ratio,
            o.added_mass_coefficient,
            o.decay,
        ];
        let values = [
            f.drag_coefficient,
            f.peak_depth_ratio,
            f.added_mass_coefficient,
            f.decay,
        ];
        for (((q, key, _), v), user) in t.fields().into_iter().zip(values).zip(given) {
            if user.is_none() && !q.range.contains(v) {
                return Err(key.invalid(
                    None,
                    format!(
                        "{} = {} at nose.beta_deg = {}",
                        q.symbol,
                        number(v),
                        number(beta_deg)
                    ),
                    format!("polynomials giving {} {}", q.key, q.allowed()),
                ));
            }
        }
        Ok(f)
    }

    /// The paper's fits with the given user values in place.
    pub fn paper_with(beta_deg: f64, o: &FitOverrides) -> Self {
        Self::paper(beta_deg).with(o)
    }

    /// These fits with the user values `o` in place.
    pub fn with(self, o: &FitOverrides) -> Self {
        Fits {
            drag_coefficient: o.drag_coefficient.unwrap_or(self.drag_coefficient),
            peak_depth_ratio: o.peak_depth_ratio.unwrap_or(self.peak_depth_ratio),
            added_mass_coefficient: o
                .added_mass_coefficient
                .unwrap_or(self.added_mass_coefficient),
            decay: o.decay.unwrap_or(self.decay),
        }
    }

    /// Check the declared ranges.
    pub fn validate(&self) -> Result<()> {
        DRAG_COEFFICIENT.check(self.drag_coefficient)?;
        PEAK_DEPTH_RATIO.check(self.peak_depth_ratio)?;
        ADDED_MASS_COEFFICIENT.check(self.added_mass_coefficient)?;
        DECAY.check(self.decay)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_fits_at_60_degrees() {
        let f = Fits::paper(60.0);
        let b = 60f64.to_radians();
        let cds = 3.4e-2 * b.powi(3) - 2.7e-1 * b * b + 8.5e-1 * b - 3.8e-2;
        assert!((f.drag_coefficient - cds).abs() < 1e-15);
        assert!((f.peak_depth_ratio - (7.8e-5 * 3600.0 - 3.77e-3 * 60.0 + 0.863)).abs() < 1e-15);
        assert!(
            (f.added_mass_coefficient - (8.17e-5 * 3600.0 + 8.38e-3 * 60.0 + 0.121)).abs() < 1e-15
        );
        assert!((f.decay - (3.67e-4 * 3600.0 - 5.19e-3 * 60.0 + 0.892)).abs() < 1e-15);
    }

    #[test]
    fn overrides_replace_only_what_is_given() {
        let o = FitOverrides {
            decay: Some(2.0),
            ..Default::default()
        };
        let f = Fits::paper_with(45.0, &o);
        assert_eq!(f.decay, 2.0);
        assert_eq!(f.drag_coefficient, Fits::paper(45.0).drag_coefficient);
    }

    #[test]
    fn a_negative_fit_is_refused_with_its_name() {
        // The paper's C_ds polynomial turns negative below about 2.6 degrees.
        let e = Fits::paper(1.0).validate().unwrap_err().to_string();
        assert!(e.contains("nose.fit.drag_coefficient"), "{e}");
        assert!(e.contains(">= 0"), "{e}");
    }
}
