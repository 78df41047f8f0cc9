//! Geometry of the conical nose and the cylindrical body behind it (docs/model.md section 2).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::declare::error::{Result, invalid};
use crate::declare::parameters::{BETA, BODY_LENGTH, DIAMETER};

/// A cone of half-angle `beta` and base diameter `d`, followed by a cylinder of length `h_body`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Nose {
    /// Cone half-angle (degrees), in [5, 85] (`nose.beta_deg`).
    pub beta_deg: f64,
    /// Base diameter `d` (m).
    pub diameter: f64,
    /// Length of the cylindrical body behind the cone (m); 0.25 m by default (the paper does not give it: docs/model.md, I6).
    pub body_length: f64,
}

impl Nose {
    pub fn new(beta_deg: f64, diameter: f64, body_length: f64) -> Self {
        Nose {
            beta_deg,
            diameter,
            body_length,
        }
    }

    /// The paper's 52 mm cone with the default body length.
    pub fn paper(beta_deg: f64) -> Self {
        Self::new(
            beta_deg,
            DIAMETER.default_value(),
            BODY_LENGTH.default_value(),
        )
    }

    /// Check the declared ranges, and that the cone's height is a finite length.
    pub fn validate(&self) -> Result<()> {
        BETA.check(self.beta_deg)?;
        DIAMETER.check(self.diameter)?;
        BODY_LENGTH.check(self.body_length)?;
        let h = self.cone_height();
        if !(h.is_finite() && h > 0.0) {
            return Err(invalid(
                BETA.key,
                self.beta_deg,
                format!("a cone of finite height (h = R / tan(beta) = {h} m)"),
            ));
        }
        Ok(())
    }

    /// Base radius `R = d/2` (m).
    pub fn radius(&self) -> f64 {
        0.5 * self.diameter
    }

    pub fn tan_beta(&self) -> f64 {
        self.beta_deg.to_radians().tan()
    }

    /// Cone height `h = R / tan(beta)` (m).
    pub fn cone_height(&self) -> f64 {
        self.radius() / self.tan_beta()
    }

    /// Base area `A = pi R^2` (m^2), the reference area of the force coefficients.
    pub fn base_area(&self) -> f64 {
        PI * self.radius() * self.radius()
    }

    /// The force scale `q = 0.5 rho A U0^2` (N) of the coefficients `C = F / q`.
    pub fn force_scale(&self, rho: f64, u0: f64) -> f64 {
        0.5 * rho * self.base_area() * u0 * u0
    }

    /// Submerged volume `V_s(S)` (m^3), paper eq. 3.5 with erratum E2 (docs/model.md).
    pub fn submerged_volume(&self, depth: f64) -> f64 {
        let t2 = self.tan_beta().powi(2);
        let h = self.cone_height();
        submerged_volume(depth, t2, h, self.body_length)
    }
}

/// `V_s(S)` from `tan^2(beta)`, `h` and `h_body` (erratum E2): the law caches these.
#[inline]
pub(crate) fn submerged_volume(depth: f64, tan2: f64, h: f64, body_length: f64) -> f64 {
    if depth <= 0.0 {
        0.0
    } else if depth < h {
        PI * tan2 * depth * depth * depth / 3.0
    } else {
        let s = depth.min(h + body_length);
        PI * tan2 * (s * h * h - 2.0 * h * h * h / 3.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cone_heights_match_table_1() {
        // Table 1 lists h in mm to 0.1 mm.
        for (beta, h_mm) in [(10.0, 147.4), (45.0, 26.0), (60.0, 15.0), (80.0, 4.6)] {
            let h = Nose::paper(beta).cone_height() * 1e3;
            assert!((h - h_mm).abs() < 0.06, "beta {beta}: {h} mm");
        }
    }

    #[test]
    fn volume_is_continuous_at_both_stages() {
        let n = Nose::paper(30.0);
        let h = n.cone_height();
        let e = 1e-12;
        for s in [h, h + n.body_length] {
            let (a, b) = (n.submerged_volume(s - e), n.submerged_volume(s + e));
            // Over 2e-12 m the slope pi R^2 moves V_s by ~4e-15 m^3 (~1e-10 relative): a jump would be far larger.
            assert!((a - b).abs() < 1e-9 * a, "{a} vs {b} at {s}");
        }
        // Fully submerged: cone plus cylinder.
        let full = n.base_area() * (h / 3.0 + n.body_length);
        assert!((n.submerged_volume(1.0) - full).abs() < 1e-15);
        assert_eq!(n.submerged_volume(-0.1), 0.0);
    }

    #[test]
    fn bad_geometry_names_the_field() {
        let e = Nose::new(95.0, 0.05, 0.2)
            .validate()
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("nose.beta_deg") && e.contains("95") && e.contains("[5, 85]"),
            "{e}"
        );
        let e = Nose::new(45.0, -1.0, 0.2)
            .validate()
            .unwrap_err()
            .to_string();
        assert!(e.contains("nose.diameter") && e.contains("-1"), "{e}");
    }
}
