//! # gannet-fmu
//!
//! FMI 2.0 and FMI 3.0 export of the water-entry force law (`WaterEntryForce`) and of the whole
//! segmented projectile (`SegmentedProjectile`), model exchange and co-simulation, from one shared
//! library.
//!
//! The wings, from the bottom up (each imports only those below it):
//!
//! - [`model`]: what a model is: its declaration of variables ([`model::variables`]) and the
//!   [`Model`](model::Model) trait of its equations.
//! - [`description`]: modelDescription.xml (one writer, FMI 2.0 or 3.0) and
//!   documentation/index.html, generated from the declaration.
//! - [`models`]: the models this binary carries, each in two small files (its variables, its
//!   equations), found by GUID; what goes into a .fmu archive.
//! - [`instance`]: the version-neutral FMU core: the state machine, logging, FMU states,
//!   stepping, events, directional and adjoint derivatives, written once.
//! - [`fmi2`], [`fmi3`]: the thin shells, the C types and exported functions of each version,
//!   which only translate the C signatures and status codes.
//!
//! The physics is the core's; the model, its conventions and errata are written up in the
//! repository's `docs/model.md`.

pub mod description;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod model;
pub mod models;

/// The earlier path of the FMI 2.0 exports ([`fmi2::functions`]) and, in [`exports::fmi3`], of
/// the FMI 3.0 ones.
pub mod exports {
    pub use crate::fmi2::functions::*;

    /// The earlier path of the FMI 3.0 exports ([`crate::fmi3::functions`]).
    pub mod fmi3 {
        pub use crate::fmi3::functions::*;
    }
}

/// The earlier path of the FMI 3.0 description ([`description::fmi3`]).
pub mod description3 {
    pub use crate::description::fmi3::{Extra, extra, indicator_vr, time_vr};
    pub use crate::description::model_description3 as model_description;
}

pub use description::xml;
pub use model::variables;
