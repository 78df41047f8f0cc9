//! The four fitted parameters of the law (paper appendix A, eqs. A 1-A 4 and Table 4; docs/model.md section 3.2).

use serde::{Deserialize, Serialize};

use crate::declare::error::Result;
use crate::declare::parameters::{
    ADDED_MASS_COEFFICIENT, DECAY, DRAG_COEFFICIENT, PEAK_DEPTH_RATIO,
};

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

impl Fits {
    /// The paper's polynomial fits at `beta_deg` (Table 4).
    ///
    /// `C_ds` takes beta in radians, the other three in degrees (Errata E3).
    pub fn paper(beta_deg: f64) -> Self {
        let b = beta_deg.to_radians();
        let d = beta_deg;
        Fits {
            // (A 1): C_ds = 3.4e-2 b^3 - 2.7e-1 b^2 + 8.5e-1 b - 3.8e-2 (radians)
            drag_coefficient: ((3.4e-2 * b - 2.7e-1) * b + 8.5e-1) * b - 3.8e-2,
            // (A 2): L_p/h = 7.80e-5 B^2 - 3.77e-3 B + 8.63e-1 (degrees)
            peak_depth_ratio: (7.80e-5 * d - 3.77e-3) * d + 8.63e-1,
            // (A 3): k = 8.17e-5 B^2 + 8.38e-3 B + 1.21e-1 (degrees)
            added_mass_coefficient: (8.17e-5 * d + 8.38e-3) * d + 1.21e-1,
            // (A 4): tau = 3.67e-4 B^2 - 5.19e-3 B + 8.92e-1 (degrees)
            decay: (3.67e-4 * d - 5.19e-3) * d + 8.92e-1,
        }
    }

    /// The paper's fits with the given user values in place.
    pub fn paper_with(beta_deg: f64, o: &FitOverrides) -> Self {
        let p = Self::paper(beta_deg);
        Fits {
            drag_coefficient: o.drag_coefficient.unwrap_or(p.drag_coefficient),
            peak_depth_ratio: o.peak_depth_ratio.unwrap_or(p.peak_depth_ratio),
            added_mass_coefficient: o.added_mass_coefficient.unwrap_or(p.added_mass_coefficient),
            decay: o.decay.unwrap_or(p.decay),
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
