//! # gannet-fit
//!
//! Calibration of the water-entry law on measured drops (the paper's appendix A): read the
//! records ([`record_csv`], [`record_mat`]) an experiment file lists ([`experiment`]), model each
//! trial through the core's own scenario ([`model`]), and fit the law's parameters by a bounded
//! Levenberg-Marquardt least squares over all trials at once ([`problem`], [`solve`],
//! [`bounded`]), with the per-trial nuisances a real record has (the contact time, the
//! accelerometer's bias: [`nuisance`]). The result carries standard errors, cluster-robust ones
//! and a trial bootstrap ([`uncertainty`], [`bootstrap`]), a report that serialises to
//! `fit.json` ([`report`], [`summary`]), a scenario fragment `fit.toml` the core reads back
//! ([`fragment`]) and record-against-model traces for plots ([`trace`]); [`family`] fits the
//! paper's polynomials in the cone angle through several cones' reports, which [`family::fit_table`]
//! writes as a table a scenario can name. [`calibrate()`] runs it all:
//!
//! ```no_run
//! use gannet_fit::{Experiment, FitOptions, calibrate};
//!
//! let exp = Experiment::from_file("drops/45deg.toml".as_ref())?;
//! let fit = calibrate(&exp, &FitOptions::default())?;
//! println!("{}", fit.report.to_json());
//! fit.write("out".as_ref())?;
//! # Ok::<(), gannet_fit::FitError>(())
//! ```
//!
//! The physics is the core's alone: this crate sets scenario fields and reads the core's runs.

#![warn(missing_docs)]

pub mod bootstrap;
pub mod bounded;
pub mod calibrate;
pub mod error;
pub mod experiment;
pub mod family;
pub mod fields;
pub mod fragment;
pub mod model;
pub mod nuisance;
pub mod options;
pub mod parameters;
pub mod prepare;
pub mod problem;
pub mod record;
pub mod record_csv;
pub mod record_mat;
pub mod report;
pub mod solve;
pub mod summary;
pub mod trace;
pub mod uncertainty;

pub use calibrate::{
    Calibration, MAX_BOOTSTRAP, MIN_BOOTSTRAP, calibrate, calibrate_with_progress,
};
pub use error::{FitError, Result};
pub use experiment::Experiment;
pub use fields::check_fields;
pub use options::FitOptions;
pub use report::FitReport;
