//! A wetted body: its nose described in the body's local frame, and the core's law for it.

use rapier3d_f64::math::Vector;

use crate::error::Result;
use crate::quantities::CROSS_FLOW_DRAG;
use gannet_core::error::invalid;
use gannet_core::fits::{FitOverrides, Fits};
use gannet_core::law::{self, HydroForces, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::parameters::{BODY_LENGTH, DIAMETER};

/// The nose of a rigid body, in the body's local frame: where its tip is, where it points, and
/// the law's geometry and fits (docs/model.md sections 2-3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WettedBody {
    /// Nose tip (local frame).
    pub tip: Vector,
    /// Unit direction the nose points (local frame): from the base to the tip, into the water.
    pub axis: Vector,
    /// Cone half-angle (degrees), in [5, 85] (`nose.beta_deg`).
    pub beta_deg: f64,
    /// Base diameter (m).
    pub diameter: f64,
    /// Length of body behind the cone (m), for the law's buoyancy stages.
    pub body_length: f64,
    /// Your own fits, replacing the paper's polynomials.
    pub fits: FitOverrides,
    /// Cross-flow drag coefficient [`CROSS_FLOW_DRAG`] for velocity normal to the axis (an
    /// extension beyond the paper, off when 0): `F_n = 0.5 rho C_n A_lat |v_n| v_n`, `A_lat`
    /// the wetted side area.
    pub cross_flow_drag: f64,
    /// Where the body's buoyancy comes from: its colliders (the default) or the law.
    pub buoyancy: Buoyancy,
}

/// Where a wetted body's buoyancy comes from.
///
/// A rigid projectile floats alike either way (its colliders are the law's cone and body). A
/// sprung one does not once its rear body is wet: with [`Geometry`](Self::Geometry) the rear
/// body's buoyancy acts on the rear body, with [`Law`](Self::Law) on the nose, through the
/// spring. The paper's 1-D model is the second (its equation (3.5) and appendix B: only the
/// head feels the water), so a scene reproduces the core's peaks with `Law`; `Geometry` is the
/// physical scene. What each floats, when to choose which, and the differences measured on
/// every prototype of the paper: the repository's `docs/rapier.md`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Buoyancy {
    /// Its colliders' submerged volume (exact, or by clipping their meshes) at their centre of
    /// buoyancy, and every other floating body of the scene its own: a projectile's segments
    /// float by their own geometry (`per-segment`).
    #[default]
    Geometry,
    /// The law's `F_b = rho g V_s(S)` on the nose alone, for the cone and the body of length
    /// `h_body` behind it along the nose's penetration: the paper's convention (`paper`), in
    /// which the nose carries a whole projectile's buoyancy.
    Law,
}

impl Buoyancy {
    /// Both conventions, the default first.
    pub const ALL: [Buoyancy; 2] = [Buoyancy::Geometry, Buoyancy::Law];

    /// `per-segment` ([`Geometry`](Self::Geometry)) or `paper` ([`Law`](Self::Law)); an error
    /// names `field` (a flag, a key), the value and what is allowed.
    pub fn parse(field: &str, s: &str) -> gannet_core::Result<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "per-segment" => Ok(Buoyancy::Geometry),
            "paper" => Ok(Buoyancy::Law),
            _ => Err(invalid(field, format!("{s:?}"), "paper or per-segment")),
        }
    }

    /// The name [`Self::parse`] reads.
    pub fn label(&self) -> &'static str {
        match self {
            Buoyancy::Geometry => "per-segment",
            Buoyancy::Law => "paper",
        }
    }

    /// What floats, in words.
    pub fn description(&self) -> &'static str {
        match self {
            Buoyancy::Geometry => "each segment floats by its own geometry",
            Buoyancy::Law => "the law's buoyancy of cone and body on the nose, as the paper",
        }
    }
}

impl WettedBody {
    /// The paper's 52 mm cone of half-angle `beta_deg`, tip at the local origin, pointing along
    /// local -Y (down for a body at rest in a Y-up scene).
    pub fn cone(beta_deg: f64) -> Self {
        WettedBody {
            tip: Vector::ZERO,
            axis: -Vector::Y,
            beta_deg,
            diameter: DIAMETER.default_value(),
            body_length: BODY_LENGTH.default_value(),
            fits: FitOverrides::default(),
            cross_flow_drag: CROSS_FLOW_DRAG.default_value(),
            buoyancy: Buoyancy::Geometry,
        }
    }

    /// Where the nose tip is (local frame).
    pub fn tip(mut self, local: Vector) -> Self {
        self.tip = local;
        self
    }
    /// The direction the nose points (local frame), from the base to the tip; normalized on
    /// attach.
    pub fn axis(mut self, local: Vector) -> Self {
        self.axis = local;
        self
    }
    /// The base diameter (m).
    pub fn diameter(mut self, d: f64) -> Self {
        self.diameter = d;
        self
    }
    /// The length of body behind the cone (m).
    pub fn body_length(mut self, l: f64) -> Self {
        self.body_length = l;
        self
    }
    /// Your own fits in place of the paper's polynomials.
    pub fn fits(mut self, f: FitOverrides) -> Self {
        self.fits = f;
        self
    }
    /// Where the body's buoyancy comes from ([`Buoyancy`]).
    pub fn buoyancy(mut self, b: Buoyancy) -> Self {
        self.buoyancy = b;
        self
    }
    /// The cross-flow drag coefficient [`CROSS_FLOW_DRAG`] (0: off).
    pub fn cross_flow_drag(mut self, c: f64) -> Self {
        self.cross_flow_drag = c;
        self
    }

    /// The core's nose: the cone and the body behind it.
    pub fn nose(&self) -> Nose {
        Nose::new(self.beta_deg, self.diameter, self.body_length)
    }

    /// The fits the core's law takes: the paper's at this angle, with yours in place.
    fn law_fits(&self) -> Fits {
        Fits::paper_with(self.beta_deg, &self.fits)
    }

    /// Check the description, without any water: the nose's geometry and the fits with the
    /// core's declarations, the cross-flow drag with [`CROSS_FLOW_DRAG`], and a finite tip and
    /// axis.
    pub fn validate(&self) -> Result<()> {
        self.nose().validate()?;
        self.law_fits().validate()?;
        CROSS_FLOW_DRAG.check(self.cross_flow_drag)?;
        if !(self.axis.is_finite() && self.axis.length() > 1e-12) {
            return Err(invalid(
                "wetted.axis",
                format!("{:?}", self.axis),
                "a finite non-zero direction",
            )
            .into());
        }
        if !self.tip.is_finite() {
            return Err(invalid("wetted.tip", format!("{:?}", self.tip), "a finite point").into());
        }
        Ok(())
    }

    /// Check the description and build the core's law for it in water of density `rho` under
    /// gravity `g` (the scene's), both checked with the core's declarations.
    pub fn law(&self, rho: f64, g: f64) -> Result<WaterEntryLaw> {
        self.validate()?;
        Ok(WaterEntryLaw::new(
            self.nose(),
            self.law_fits(),
            law::Water { rho, g },
        )?)
    }

    /// Cone height `h` (m).
    pub fn cone_height(&self) -> f64 {
        self.nose().cone_height()
    }
}

/// Where a nose's forces come from: the core's law, or anything that gives the same quantities
/// (an FMU of the law, a user's own model).
pub trait ForceLaw {
    /// The law at penetration `depth` (m) and axial velocity `velocity` (m/s), forces up positive.
    fn forces(&mut self, depth: f64, velocity: f64) -> HydroForces;
}

/// A boxed law is a law: a `Box<dyn ForceLaw>` can be given wherever a law is taken.
impl<L: ForceLaw + ?Sized> ForceLaw for Box<L> {
    fn forces(&mut self, depth: f64, velocity: f64) -> HydroForces {
        (**self).forces(depth, velocity)
    }
}

impl ForceLaw for WaterEntryLaw {
    fn forces(&mut self, depth: f64, velocity: f64) -> HydroForces {
        self.evaluate(depth, velocity)
    }
}
