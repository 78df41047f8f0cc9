//! What a run is asked for: how the projectile meets the water ([`Entry`]) and what the run
//! computes over ([`RunOptions`]).

use serde::Serialize;

use crate::declare::error::Result;
use crate::declare::parameters::{ATOL, DURATION, HEIGHT, MAX_STEP, RTOL, SPEED};
use crate::declare::quantity::number;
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

    /// [`Self::validate`], and the impact speed a height gives at gravity `g` within
    /// `entry.speed`'s range (blamed on the height: a drop without gravity never lands).
    pub fn validate_at(&self, g: f64) -> Result<()> {
        self.validate()?;
        let u0 = self.impact_speed(g);
        match *self {
            Entry::Height(h) if !SPEED.range.contains(u0) => Err(HEIGHT.invalid(
                None,
                number(h),
                format!(
                    "a height whose impact speed sqrt(2 g H) = {} m/s (g = {g} m/s2) lies in entry.speed's {} m/s",
                    number(u0),
                    SPEED.range.interval()
                ),
            )),
            _ => Ok(()),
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

/// The most steps a run may be asked for at its largest step, `run.duration / run.max_step`:
/// 10^7 steps of the explicit solver on a two-segment chain are about a minute.
pub const MAX_REQUESTED_STEPS: f64 = 1e7;

/// The steps (accepted and rejected) one advance of a run may take to cover `span` seconds at
/// steps of at most `max_step`: ten times the least it needs, and at least 10^6, which covers
/// every stiff chain the declared ranges allow with the implicit solver. Past it the run
/// stops with a "step budget exceeded" error rather than run on unbounded.
pub fn step_budget(span: f64, max_step: f64) -> f64 {
    (10.0 * span / max_step).max(1e6)
}

impl RunOptions {
    pub fn validate(&self) -> Result<()> {
        DURATION.check(self.duration)?;
        RTOL.check(self.tolerances.rtol)?;
        ATOL.check(self.tolerances.atol)?;
        MAX_STEP.check(self.tolerances.max_step)?;
        let steps = self.duration / self.tolerances.max_step;
        if steps > MAX_REQUESTED_STEPS {
            return Err(MAX_STEP.invalid(
                None,
                number(self.tolerances.max_step),
                format!(
                    "at least run.duration / {} = {} s (run.duration = {} s over at most {} steps); raise run.max_step or shorten run.duration",
                    number(MAX_REQUESTED_STEPS),
                    number(self.duration / MAX_REQUESTED_STEPS),
                    number(self.duration),
                    number(MAX_REQUESTED_STEPS)
                ),
            ));
        }
        Ok(())
    }
}

/// The impulse window of docs/model.md section 5 (s).
pub const IMPULSE_WINDOW: f64 = 0.1;
