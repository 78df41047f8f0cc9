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

//!
//! The crate is in wings, each a folder whose module doc says what lives there: [`declare`] (the
//! one declaration of every input and output), [`model`] (the nose, the law, the chain, the
//! projectile and its Jacobian), [`solve`] (the solvers, apart from the problem), [`simulate`]
//! (a drop run across the law's events, its peaks and metrics), [`paper`] (the paper's
//! prototypes and numbers) and [`scenario`] (scenario and sweep files). No module imports one
//! that imports it back. Between wings the arrows point down, from `scenario` through `paper`,
//! `simulate` and `model` to `solve` and `declare`, with two exceptions that stay file to file:
//! the output tables of `declare::observe` read the model's forces and projectile to say how
//! each output is computed, and the damper's default in `declare::parameters` is the paper's,
//! from `paper::prototypes` (numbers only, importing nothing).
//! Every module keeps its earlier path at the crate root (`gannet_core::law`,
//! `gannet_core::simulate::simulate`, ...).

pub mod declare;
pub mod model;
pub mod paper;
pub mod scenario;
pub mod simulate;
pub mod solve;

pub use declare::{error, metrics, observe, parameters, quantity};
pub use error::{Error, InvalidParameter, Result};
pub use model::{chain, fits, jacobian, law, nose, projectile};
pub use paper::presets;
pub use scenario::neck;
pub use simulate::{peaks, solver};
pub use solve::eigen;

/// The explicit integrator and what it shares with the implicit one, at their earlier path:
/// now in [`crate::solve`].
pub mod ode {
    pub use crate::solve::dense::DenseStep;
    pub use crate::solve::dormand_prince::{Dopri5, DormandPrince};
    pub use crate::solve::root::{brent_max, brent_root};
    pub use crate::solve::stepper::{MAX_SHRINK, Method, SAFETY, Stats, StepState, Stepper, Trial};
    pub use crate::solve::system::{OdeSystem, Tolerances};
}

/// The implicit integrator at its earlier path: now [`crate::solve::rosenbrock`].
pub mod stiff {
    pub use crate::solve::rosenbrock::{Rodas4, Rosenbrock, ShiftedSolve, StiffSystem};
}

/// The names most users need.
pub mod prelude {
    pub use crate::declare::error::{Error, Result};
    pub use crate::declare::metrics::Metrics;
    pub use crate::model::chain::Chain;
    pub use crate::model::fits::{FitOverrides, Fits};
    pub use crate::model::law::{HydroForces, Water, WaterEntryLaw};
    pub use crate::model::nose::Nose;
    pub use crate::model::projectile::{Energy, Projectile};
    pub use crate::paper::presets::{self, Spring};
    pub use crate::simulate::{Entry, RunOptions, Simulation, simulate};
    pub use crate::solve::system::Tolerances;
}
