//! # gannet-fmu
//!
//! FMI 2.0 and FMI 3.0 export of the water-entry force law (`WaterEntryForce`) and of the whole
//! segmented projectile (`SegmentedProjectile`), model exchange and co-simulation, from one shared
//! library.
//!
//! The FMI glue is written once: the state machine, logging and FMU states in [`instance`], the
//! 44 exported FMI 2.0 functions in [`exports`], the FMI 3.0 ones in [`exports::fmi3`],
//! directional derivatives in [`directional`]. Each model lives in two small files under [`models`]
//! (its variables, its equations) and implements [`model::Model`]; its modelDescription.xml is
//! generated from its declaration by [`description`]. The physics is the core's; the model,
//! its conventions and errata are written up in the repository's `docs/model.md`.

pub mod description;
pub mod description3;
pub mod directional;
pub mod exports;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod model;
pub mod models;
pub mod variables;
pub mod xml;
