//! What a run is asked for: how the projectile meets the water ([`Entry`]) and what the run
//! computes over ([`RunOptions`]).

use serde::Serialize;

use crate::declare::error::Result;
use crate::declare::parameters::{ATOL, DURATION, HEIGHT, MAX_STEP, RTOL, SPEED};
use crate::simulate::solver::SolverChoice;
use crate::solve::system::Tolerances;

/// How the projectile meets the water.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub enum Entry {
    /// Impact at t = 0 with every segment moving down at this speed (m/s).
    Speed(f64),
    /// Released at rest with the nose this high above the surface (m); impact speed
    /// `sqrt(2 g H)` (air drag neglected, docs/model.md section 1).
    Height(f64),
}

impl Entry {
    pub fn validate(&self) -> Result<()> {
        match *self {
            Entry::Speed(u) => SPEED.check(u).map(|_| ()),
            Entry::Height(h) => HEIGHT.check(h).map(|_| ()),
        }
    }

    /// The impact speed `U0` (m/s).
    pub fn impact_speed(&self, g: f64) -> f64 {
        match *self {
            Entry::Speed(u) => u,
            Entry::Height(h) => (2.0 * g * h).sqrt(),
        }
    }
}

/// What a run computes over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Simulated time after impact (s), > 0.
    pub duration: f64,
    pub tolerances: Tolerances,
    /// The integrator (`run.solver`).
    pub solver: SolverChoice,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            duration: DURATION.default_value(),
            tolerances: Tolerances::default(),
            solver: SolverChoice::Auto,
        }
    }
}

impl RunOptions {
    pub fn validate(&self) -> Result<()> {
        DURATION.check(self.duration)?;
        RTOL.check(self.tolerances.rtol)?;
        ATOL.check(self.tolerances.atol)?;
        MAX_STEP.check(self.tolerances.max_step)?;
        Ok(())
    }
}

/// The impulse window of docs/model.md section 5 (s).
pub const IMPULSE_WINDOW: f64 = 0.1;
