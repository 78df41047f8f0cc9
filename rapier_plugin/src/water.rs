//! The water: a free-surface plane and a density. Gravity is the scene's.

use rapier3d_f64::math::Vector;

use crate::error::Result;
use gannet_core::error::invalid;
use gannet_core::parameters::DENSITY;

/// A half-space of water below a plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Water {
    /// A point of the undisturbed free surface.
    pub surface_point: Vector,
    /// Unit normal of the surface, pointing up out of the water.
    pub up: Vector,
    /// Density `rho` (kg/m^3), the core's [`DENSITY`].
    pub density: f64,
}

impl Water {
    /// Water of the core's default density (fresh water, 1000 kg/m^3) below the plane through
    /// `point` with upward normal `up`.
    pub fn surface(point: Vector, up: Vector) -> Self {
        Water {
            surface_point: point,
            up: up.normalize_or_zero(),
            density: DENSITY.default_value(),
        }
    }

    /// The water's density `rho` (kg/m^3), checked with [`DENSITY`] when the hook takes a body.
    pub fn density(mut self, rho: f64) -> Self {
        self.density = rho;
        self
    }

    /// The density in [`DENSITY`]'s range, and a finite surface with a unit normal.
    pub fn validate(&self) -> Result<()> {
        DENSITY.check(self.density)?;
        if !(self.up.is_finite()
            && (self.up.length() - 1.0).abs() < 1e-9
            && self.surface_point.is_finite())
        {
            return Err(invalid(
                "water.up",
                format!("{:?}", self.up),
                "a finite non-zero normal",
            )
            .into());
        }
        Ok(())
    }

    /// Depth of a point below the surface (m), negative above it.
    pub fn depth(&self, p: Vector) -> f64 {
        (self.surface_point - p).dot(self.up)
    }
}
