//! # gannet-fit
//!
//! Calibration of the water-entry law on measured drops (the paper's appendix A): read the
//! records ([`record_csv`], [`record_mat`]) an experiment file lists ([`experiment`]), model each
//! trial through the core's own scenario ([`model`]), and fit the law's parameters by a bounded
//! Levenberg-Marquardt least squares over all trials at once ([`problem`], [`solve`]), with the
//! per-trial nuisances a real record has (the contact time, the accelerometer's bias:
//! [`nuisance`]). The result carries standard errors, cluster-robust ones and a trial bootstrap
//! ([`uncertainty`], [`bootstrap`]), a report that serialises to `fit.json` ([`report`]) and a
//! scenario fragment `fit.toml` the core reads back ([`fragment`]). [`calibrate`] runs it all.
//!
//! The physics is the core's alone: this crate sets scenario fields and reads the core's runs.

pub mod error;
pub mod experiment;
pub mod model;
pub mod parameters;
pub mod record;
pub mod record_csv;
pub mod record_mat;

pub use error::{FitError, Result};
