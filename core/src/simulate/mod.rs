//! Running a drop: the problem (a [`crate::model::projectile::Projectile`]) handed to a solver
//! of [`crate::solve`], driven across the law's events, with the paper's peaks located on the
//! dense solution (docs/model.md section 5).
//!
//! - [`entry`]: what a run is asked for (the entry, the duration, the tolerances, the solver);
//! - [`solver`]: which integrator runs it (`run.solver`, and `auto`'s cost estimate);
//! - [`simulation`]: the run itself, stepping from event to event ([`Simulation`]);
//! - [`trackers`], [`locate`] and [`peaks`]: the peaks, bracketed at the step ends and located
//!   on the dense output, by the one first-peak rule;
//! - [`report`]: the paper's quantities of the run ([`crate::declare::metrics::Metrics`]).
//!
//! A new solver is chosen here by name ([`solver::SolverChoice`]); the solver itself is a file
//! of [`crate::solve`].

pub mod entry;
pub mod locate;
pub mod peaks;
pub mod report;
pub mod simulation;
pub mod solver;
pub mod trackers;

pub use entry::{Entry, IMPULSE_WINDOW, RunOptions};
pub use peaks::{PEAK_PROMINENCE, Peak};
pub use simulation::{EventRecord, Sample, SampleOutput, Simulation, simulate, simulate_sampled};
