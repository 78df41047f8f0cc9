//! # gannet-core
//!
//! The water-entry force law of a conical nose (Boom, Truscott, Fish & Habtour, "Tuning body
//! shape and stiffness to mitigate water-entry forces"): a depth-dependent added mass, the
//! unsteady drag of its growth, a steady drag and a three-stage buoyancy ([`law`]); the
//! N-segment spring-damper chain it drives ([`chain`], [`projectile`]); an event-locating
//! Dormand-Prince solver ([`ode`]); and every quantity the paper reports ([`simulate`]).
//!
//! The model is written up in the repository's `docs/model.md` (beside this crate's folder,
//! `core/`): the equations with the paper's numbers, the conventions (SI units, depth and
//! accelerations down positive, forces from the water up positive, segments numbered from the
//! rear body 1 to the nose N, `t* = t U0 / h`, `C = F / (0.5 rho A U0^2)` from the specific
//! force `f = g - a`), the errata E1-E7 and interpretations I1-I7 that these docs cite, with the
//! evidence for each, the paper's prototypes and the model's range of validity. Where these docs
//! say "docs/model.md section n", that is the file's section n. Every input and output with its
//! unit, range and default is in `docs/quantities.md`, generated from [`parameters`],
//! [`observe`] and [`metrics`].
//!
//! ```
//! use gannet_core::prelude::*;
//!
//! let beta = 80.0;
//! let law = WaterEntryLaw::paper(Nose::paper(beta), Water::default()).unwrap();
//! let chain = presets::prototype(beta, Spring::Rigid, presets::PAPER_DAMPING).unwrap();
//! let p = Projectile::new(chain, law).unwrap();
//! let m = simulate(&p, Entry::Speed(2.2), &RunOptions::default()).unwrap();
//! assert!((m.c_max_body.unwrap() - 14.919).abs() < 0.02 * 14.919);
//! ```

pub mod chain;
pub mod eigen;
pub mod error;
pub mod fits;
pub mod jacobian;
pub mod law;
pub mod metrics;
pub mod neck;
pub mod nose;
pub mod observe;
pub mod ode;
pub mod paper;
pub mod parameters;
pub mod peaks;
pub mod presets;
pub mod projectile;
pub mod quantity;
pub mod scenario;
pub mod simulate;
pub mod solver;
pub mod stiff;

pub use error::{Error, InvalidParameter, Result};

/// The names most users need.
pub mod prelude {
    pub use crate::chain::Chain;
    pub use crate::error::{Error, Result};
    pub use crate::fits::{FitOverrides, Fits};
    pub use crate::law::{HydroForces, Water, WaterEntryLaw};
    pub use crate::metrics::Metrics;
    pub use crate::nose::Nose;
    pub use crate::ode::Tolerances;
    pub use crate::presets::{self, Spring};
    pub use crate::projectile::{Energy, Projectile};
    pub use crate::simulate::{Entry, RunOptions, Simulation, simulate};
}
