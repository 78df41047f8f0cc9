//! # gannet-fmu
//!
//! FMI 2.0 export of the water-entry force law (`WaterEntryForce`) and of the whole segmented
//! projectile (`SegmentedProjectile`), model exchange and co-simulation, from one shared library.
//!
//! The FMI glue is written once: the state machine, logging and FMU states in [`instance`], the
//! 44 exported functions in [`exports`]. Each model lives in two small files under [`models`]
//! (its variables, its equations) and implements [`model::Model`]; its modelDescription.xml is
//! generated from its declaration by [`description`]. The physics is the core's; the model,
//! its conventions and errata are written up in the repository's `docs/model.md`.

pub mod description;
pub mod exports;
pub mod fmi2;
pub mod instance;
pub mod model;
pub mod models;
pub mod variables;
