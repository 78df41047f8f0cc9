//! The water: a free-surface plane and a density. Gravity is the scene's.

use rapier3d_f64::math::Vector;

use crate::error::Result;
use gannet_core::error::{check, invalid};

/// A half-space of water below a plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Water {
    /// A point of the undisturbed free surface.
    pub surface_point: Vector,
    /// Unit normal of the surface, pointing up out of the water.
    pub up: Vector,
    /// Density (kg/m^3).
    pub density: f64,
}

impl Water {
    /// Fresh water (1000 kg/m^3) below the plane through `point` with upward normal `up`.
    pub fn surface(point: Vector, up: Vector) -> Self {
        Water {
            surface_point: point,
            up: up.normalize_or_zero(),
            density: 1000.0,
        }
    }

    pub fn density(mut self, rho: f64) -> Self {
        self.density = rho;
        self
    }

    pub fn validate(&self) -> Result<()> {
        check::positive("water.density", self.density)?;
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
