//! `gannet`: the command line that reproduces the paper and runs design sweeps, and its shared
//! pieces, also used by the examples. In wings:
//!
//! - [`cli`]: the commands, their shared flags and the one-line error report;
//! - [`study`]: many runs and what is computed from them (sweeps, the optimiser, neck studies,
//!   time series);
//! - [`figures`]: PNG charts and the paper's figures, drawn from data the study computed;
//! - [`package`]: FMU building (the archive of either FMI version, the library it ships, the
//!   portable check);
//! - [`output`]: the checks of output paths and stdout that ends quietly on a closed pipe, used
//!   by every other wing.
//!
//! The paths the examples and tests use (`gannet::plot`, `gannet::optimizer`, `gannet::paths`,
//! `gannet::report`, `gannet::neck_plots`) are kept as re-exports below.

pub mod cli;
pub mod figures;
pub mod output;
pub mod package;
pub mod study;

pub use cli::report;
pub use figures::plot;
pub use output::{paths, stdout};
pub use study::optimizer;

/// The neck study's plots and what they keep of a run (see [`figures::neck`] and
/// [`study::neck`]).
pub mod neck_plots {
    pub use crate::cli::neck_study::for_scenario;
    pub use crate::figures::neck::*;
    pub use crate::study::neck::*;
}
