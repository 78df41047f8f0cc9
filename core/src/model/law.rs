//! The water-entry force law: added mass, unsteady drag, steady drag and buoyancy (docs/model.md section 3).

use serde::{Deserialize, Serialize};

use crate::declare::error::Result;
use crate::declare::parameters::{DENSITY, GRAVITY};
use crate::model::fits::Fits;
use crate::model::nose::{self, Nose};

/// Water properties.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Water {
    /// Density `rho` (kg/m^3).
    pub rho: f64,
    /// Gravity `g` (m/s^2), positive downward.
    pub g: f64,
}

impl Default for Water {
    /// Fresh water (1000 kg/m^3) under standard gravity (9.81 m/s^2), the paper's.
    fn default() -> Self {
        Water {
            rho: DENSITY.default_value(),
            g: GRAVITY.default_value(),
        }
    }
}

impl Water {
    pub fn validate(&self) -> Result<()> {
        DENSITY.check(self.rho)?;
        GRAVITY.check(self.g)?;
        Ok(())
    }
}

/// A depth the law changes form at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// `S = 0`: the nose touches the water.
    Impact,
    /// `S = L_p`: the added-mass slope peaks.
    PeakDepth,
    /// `S = h`: the cone is submerged.
    ConeSubmerged,
    /// `S = h + h_body`: the body is submerged.
    BodySubmerged,
}

/// Everything the law gives at one depth and velocity (SI units, forces positive upward).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct HydroForces {
    /// Added mass `m_a(S)` (kg).
    pub added_mass: f64,
    /// Its slope `dm/dS` (kg/m).
    pub dm_ds: f64,
    /// Unsteady force `F_u = dm/dS v max(v, 0)` (N).
    pub unsteady: f64,
    /// Steady drag `F_d = rho C_ds A_b v |v| / 2` (N).
    pub drag: f64,
    /// Buoyancy `F_b = rho g V_s` (N).
    pub buoyancy: f64,
    /// `F_h = F_u + F_d + F_b` (N).
    pub hydro: f64,
    /// The paper's total drag coefficient `C_d(S) = 2 dm/dS / (rho A_b) + C_ds` (-), 0 out of the water.
    pub drag_coefficient: f64,
    /// Projected wetted area `A_b` (m^2).
    pub wetted_area: f64,
    /// Submerged volume `V_s` (m^3).
    pub submerged_volume: f64,
}

impl HydroForces {
    /// The added mass's inertia `m_a a` (N, up positive) at acceleration `a` (down positive):
    /// with it, `F_h + m_a a` is the whole force of the water on the nose (`C_nose q`).
    pub fn added_inertia(&self, acceleration: f64) -> f64 {
        self.added_mass * acceleration
    }
}

/// The law for one nose in one water, with its constants computed once.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WaterEntryLaw {
    nose: Nose,
    fits: Fits,
    water: Water,
    tan2: f64,
    cone_height: f64,
    /// `kappa = k tan^3(beta)` (Errata E1).
    kappa: f64,
    peak_depth: f64,
    /// `rho kappa L_p^3`, the added mass at the peak depth.
    peak_added_mass: f64,
    /// `3 rho kappa L_p^2`, `dm/dS` at the peak depth.
    peak_slope: f64,
    /// `1 / L_p`, `6 / tau^2` and `6 kappa / (pi tan^2 beta)`: divisions done once.
    inv_peak_depth: f64,
    six_over_tau2: f64,
    cone_unsteady_cd: f64,
}

impl WaterEntryLaw {
    /// Build the law; fails with the field name when a value is out of range.
    pub fn new(nose: Nose, fits: Fits, water: Water) -> Result<Self> {
        nose.validate()?;
        fits.validate()?;
        water.validate()?;
        let t = nose.tan_beta();
        let h = nose.cone_height();
        let kappa = fits.added_mass_coefficient * t * t * t;
        let lp = fits.peak_depth_ratio * h;
        Ok(WaterEntryLaw {
            nose,
            fits,
            water,
            tan2: t * t,
            cone_height: h,
            kappa,
            peak_depth: lp,
            peak_added_mass: water.rho * kappa * lp * lp * lp,
            peak_slope: 3.0 * water.rho * kappa * lp * lp,
            inv_peak_depth: 1.0 / lp,
            six_over_tau2: 6.0 / (fits.decay * fits.decay),
            cone_unsteady_cd: 6.0 * kappa / (std::f64::consts::PI * t * t),
        })
    }

    /// The law with the paper's fits for this nose.
    pub fn paper(nose: Nose, water: Water) -> Result<Self> {
        Self::new(nose, Fits::paper(nose.beta_deg), water)
    }

    pub fn nose(&self) -> &Nose {
        &self.nose
    }
    pub fn fits(&self) -> &Fits {
        &self.fits
    }
    pub fn water(&self) -> &Water {
        &self.water
    }
    /// `kappa = k tan^3(beta)` (-).
    pub fn kappa(&self) -> f64 {
        self.kappa
    }
    /// Depth of the added-mass peak `L_p` (m).
    pub fn peak_depth(&self) -> f64 {
        self.peak_depth
    }
    /// Cone height `h` (m).
    pub fn cone_height(&self) -> f64 {
        self.cone_height
    }
    /// Depth of full submersion `h + h_body` (m).
    pub fn full_depth(&self) -> f64 {
        self.cone_height + self.nose.body_length
    }

    /// Added mass and its slope `(m_a, dm/dS)` at depth `S` (paper eqs. 3.8-3.13).
    #[inline]
    pub fn added_mass(&self, depth: f64) -> (f64, f64) {
        let rho = self.water.rho;
        if depth <= 0.0 {
            (0.0, 0.0)
        } else if depth < self.peak_depth {
            // (3.8), (3.9), S < L_p: m_a = rho kappa S^3
            let s2 = depth * depth;
            (rho * self.kappa * s2 * depth, 3.0 * rho * self.kappa * s2)
        } else {
            // (3.10), (3.11), S >= L_p: u = sqrt(S/L_p - 1), dm/dS = 3 rho kappa L_p^2 exp(-tau u),
            // m_a = rho kappa L_p^3 [1 + (6/tau^2)(1 - exp(-tau u)(tau u + 1))]
            // max(0): S * (1/L_p) can round below 1 at S = L_p.
            let tu = self.fits.decay * (depth * self.inv_peak_depth - 1.0).max(0.0).sqrt();
            let ex = (-tu).exp();
            let m = self.peak_added_mass * (1.0 + self.six_over_tau2 * (1.0 - ex * (tu + 1.0)));
            (m, self.peak_slope * ex)
        }
    }

    /// Submerged volume `V_s(S)` (m^3).
    #[inline]
    pub fn submerged_volume(&self, depth: f64) -> f64 {
        nose::submerged_volume(depth, self.tan2, self.cone_height, self.nose.body_length)
    }

    /// Wetted radius `r(S) = min(S, h) tan(beta)` (m), zero out of the water.
    #[inline]
    pub fn wetted_radius(&self, depth: f64) -> f64 {
        depth.clamp(0.0, self.cone_height) * self.tan2.sqrt()
    }

    /// Projected wetted area `A_b(S) = pi r(S)^2` (m^2).
    #[inline]
    pub fn wetted_area(&self, depth: f64) -> f64 {
        let r2 = depth.clamp(0.0, self.cone_height).powi(2) * self.tan2;
        std::f64::consts::PI * r2
    }

    /// The depths where the law changes form, in the order a drop reaches them: `L_p` (the
    /// added-mass slope peaks), `h` (the cone is under) and `h + h_body` (the body is under).
    pub fn event_depths(&self) -> [(EventKind, f64); 3] {
        [
            (EventKind::PeakDepth, self.peak_depth),
            (EventKind::ConeSubmerged, self.cone_height),
            (EventKind::BodySubmerged, self.full_depth()),
        ]
    }

    /// The whole law at depth `S` (m, down positive) and velocity `v = dS/dt` (m/s).
    ///
    /// Out of the water (`S <= 0`) every force is zero.
    #[inline]
    pub fn evaluate(&self, depth: f64, velocity: f64) -> HydroForces {
        if depth <= 0.0 {
            return HydroForces::default();
        }
        let (added_mass, dm_ds) = self.added_mass(depth);
        let rho = self.water.rho;
        let area = self.wetted_area(depth);
        let volume = self.submerged_volume(depth);
        // (3.1), (3.3): F_u = dm/dS v max(v, 0), zero while the nose moves up.
        let unsteady = if velocity > 0.0 {
            dm_ds * velocity * velocity
        } else {
            0.0
        };
        // (3.3): F_d = 0.5 rho C_ds A_b v |v|
        let drag = 0.5 * rho * self.fits.drag_coefficient * area * velocity * velocity.abs();
        // (3.3), (3.5): F_b = rho g V_s
        let buoyancy = rho * self.water.g * volume;
        // Paper eq. 2.4: C_d = 2 dm/dS / (rho A_b) + C_ds. For S < min(h, L_p) the ratio
        // dm/dS / A_b is the constant 3 kappa / (pi tan^2 beta): use it so S -> 0 is exact.
        let unsteady_cd = if depth < self.cone_height.min(self.peak_depth) {
            self.cone_unsteady_cd
        } else {
            2.0 * dm_ds / (rho * area)
        };
        HydroForces {
            added_mass,
            dm_ds,
            unsteady,
            drag,
            buoyancy,
            hydro: unsteady + drag + buoyancy,
            drag_coefficient: unsteady_cd + self.fits.drag_coefficient,
            wetted_area: area,
            submerged_volume: volume,
        }
    }
}

impl WaterEntryLaw {
    /// `d2m/dS2` (kg/m^2): `6 rho kappa S` below the peak depth; past it the slope decays as
    /// `exp(-tau u)`, `u = sqrt(S/L_p - 1)`, whose derivative `-tau exp(-tau u) / (2 L_p u)`
    /// tends to minus infinity at `L_p` (the law's kink): at `L_p` itself, the value from below.
    #[inline]
    fn added_mass_curvature(&self, depth: f64) -> f64 {
        let rho = self.water.rho;
        if depth <= 0.0 {
            0.0
        } else if depth <= self.peak_depth {
            6.0 * rho * self.kappa * depth
        } else {
            let u = (depth * self.inv_peak_depth - 1.0).max(0.0).sqrt();
            let tau = self.fits.decay;
            if u == 0.0 {
                return 6.0 * rho * self.kappa * depth;
            }
            -self.peak_slope * tau * (-tau * u).exp() * 0.5 * self.inv_peak_depth / u
        }
    }

    /// The waterline area `dV_s/dS` (m^2): the cone's section, the body's, then nothing.
    #[inline]
    fn waterline_area(&self, depth: f64) -> f64 {
        let h = self.cone_height;
        if depth <= 0.0 || depth >= self.full_depth() {
            0.0
        } else {
            std::f64::consts::PI * self.tan2 * depth.min(h).powi(2)
        }
    }

    /// The law's partial derivatives at depth `S` and velocity `v`: every field of
    /// [`HydroForces`] differentiated by `S` (first) and by `v` (second), in the same units per
    /// metre and per m/s. At a kink (`S = 0`, `L_p`, `h`, `h + h_body`) the derivative from
    /// below. Exact, for the Jacobians of a stiff solver and of an FMU's directional derivatives.
    pub fn partials(&self, depth: f64, velocity: f64) -> (HydroForces, HydroForces) {
        if depth <= 0.0 {
            return (HydroForces::default(), HydroForces::default());
        }
        let (rho, g, cds) = (self.water.rho, self.water.g, self.fits.drag_coefficient);
        let (_, dm) = self.added_mass(depth);
        let d2m = self.added_mass_curvature(depth);
        let area = self.wetted_area(depth);
        let d_area = if depth < self.cone_height {
            2.0 * std::f64::consts::PI * self.tan2 * depth
        } else {
            0.0
        };
        let d_volume = self.waterline_area(depth);
        let v = velocity;
        let ahead = v.max(0.0);
        // F_u = dm/dS v max(v, 0); F_d = 0.5 rho C_ds A_b v |v|; F_b = rho g V_s ((3.1), (3.3), (3.5)).
        let (du_ds, du_dv) = (d2m * v * ahead, 2.0 * dm * ahead);
        let (dd_ds, dd_dv) = (
            0.5 * rho * cds * d_area * v * v.abs(),
            rho * cds * area * v.abs(),
        );
        let db_ds = rho * g * d_volume;
        // C_d = 2 dm/dS / (rho A_b) + C_ds, constant on the cone below L_p (see `evaluate`).
        let dcd_ds = if depth < self.cone_height.min(self.peak_depth) {
            0.0
        } else {
            2.0 * (d2m * area - dm * d_area) / (rho * area * area)
        };
        let by_depth = HydroForces {
            added_mass: dm,
            dm_ds: d2m,
            unsteady: du_ds,
            drag: dd_ds,
            buoyancy: db_ds,
            hydro: du_ds + dd_ds + db_ds,
            drag_coefficient: dcd_ds,
            wetted_area: d_area,
            submerged_volume: d_volume,
        };
        let by_velocity = HydroForces {
            unsteady: du_dv,
            drag: dd_dv,
            hydro: du_dv + dd_dv,
            ..HydroForces::default()
        };
        (by_depth, by_velocity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law(beta: f64) -> WaterEntryLaw {
        WaterEntryLaw::paper(Nose::paper(beta), Water::default()).unwrap()
    }

    #[test]
    fn no_force_above_the_water() {
        let l = law(60.0);
        for s in [-1.0, -1e-9, 0.0] {
            assert_eq!(l.evaluate(s, 3.0), HydroForces::default());
        }
    }

    #[test]
    fn added_mass_is_the_integral_of_its_slope() {
        for beta in [10.0, 45.0, 80.0] {
            let l = law(beta);
            let top = 3.0 * l.peak_depth();
            let n = 200_000;
            let ds = top / n as f64;
            let mut m = 0.0;
            // midpoint rule on dm/dS, error O(ds^2)
            for i in 0..n {
                m += l.added_mass((i as f64 + 0.5) * ds).1 * ds;
            }
            let exact = l.added_mass(top).0;
            assert!(
                (m - exact).abs() < 1e-6 * exact,
                "beta {beta}: {m} vs {exact}"
            );
        }
    }

    #[test]
    fn slope_is_continuous_at_the_peak_depth() {
        let l = law(45.0);
        let lp = l.peak_depth();
        let (m0, d0) = l.added_mass(lp * (1.0 - 1e-12));
        let (m1, d1) = l.added_mass(lp * (1.0 + 1e-12));
        assert!((m0 - m1).abs() < 1e-9 * m0);
        assert!((d0 - d1).abs() < 1e-5 * d0);
    }

    #[test]
    fn added_mass_tends_to_its_limit() {
        let l = law(60.0);
        let tau = l.fits().decay;
        let lim = l.water().rho * l.kappa() * l.peak_depth().powi(3) * (1.0 + 6.0 / (tau * tau));
        let m = l.added_mass(1e6 * l.peak_depth()).0;
        assert!((m - lim).abs() < 1e-9 * lim);
    }

    #[test]
    fn drag_coefficient_matches_its_definition() {
        let l = law(30.0);
        for s in [0.001, 0.02, 0.04, 0.2] {
            let f = l.evaluate(s, 2.0);
            let cd = 2.0 * f.dm_ds / (l.water().rho * f.wetted_area) + l.fits().drag_coefficient;
            assert!((f.drag_coefficient - cd).abs() < 1e-12 * cd, "S {s}");
            // F_u + F_d = 0.5 rho C_d A_b v^2 while moving down.
            let fcd = 0.5 * l.water().rho * f.drag_coefficient * f.wetted_area * 4.0;
            assert!((f.unsteady + f.drag - fcd).abs() < 1e-12 * fcd);
        }
    }

    /// Central differences of every output of the law against [`WaterEntryLaw::partials`], on
    /// the cone before and past `L_p`, on the body, moving down and up.
    #[test]
    fn partials_are_the_laws_derivatives() {
        for beta in [30.0, 60.0, 80.0] {
            let l = law(beta);
            let (lp, h) = (l.peak_depth(), l.cone_height());
            for s in [
                0.3 * lp,
                0.9 * lp,
                1.5 * lp,
                3.0 * lp,
                0.5 * h,
                1.5 * h,
                2.0 * l.full_depth(),
            ] {
                for v in [-1.5, 0.7, 3.1] {
                    let (ds, dv) = l.partials(s, v);
                    let (es, ev) = (1e-7 * s, 1e-6);
                    let fs = |f: fn(&HydroForces) -> f64| {
                        (f(&l.evaluate(s + es, v)) - f(&l.evaluate(s - es, v))) / (2.0 * es)
                    };
                    let fv = |f: fn(&HydroForces) -> f64| {
                        (f(&l.evaluate(s, v + ev)) - f(&l.evaluate(s, v - ev))) / (2.0 * ev)
                    };
                    for o in crate::declare::observe::law::ALL {
                        let (a, b) = ((o.value)(&ds), fs(o.value));
                        // A central difference is good to ~1e-6 of the function's scale here.
                        let scale = (o.value)(&l.evaluate(s, v)).abs().max(a.abs()) / s + 1e-9;
                        assert!(
                            (a - b).abs() <= 1e-5 * scale.max(a.abs()),
                            "beta {beta} S {s} v {v} d{}/dS: {a} vs {b}",
                            o.quantity.name
                        );
                        let (a, b) = ((o.value)(&dv), fv(o.value));
                        assert!(
                            (a - b).abs() <= 1e-6 * (1.0 + a.abs()),
                            "beta {beta} S {s} v {v} d{}/dv: {a} vs {b}",
                            o.quantity.name
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn unsteady_force_vanishes_moving_up() {
        let f = law(60.0).evaluate(0.01, -1.0);
        assert_eq!(f.unsteady, 0.0);
        assert!(f.drag < 0.0, "drag opposes upward motion");
    }
}
