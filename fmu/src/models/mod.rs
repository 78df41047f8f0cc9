//! The models this binary carries, each in a folder of small files: its variables (the
//! declaration) and its equations (an implementation of [`crate::model::Model`]).
//!
//! - [`mod@water_entry_force`]: the force law alone, for a host multibody code.
//! - [`mod@segmented_projectile`]: the whole projectile of N segments.
//! - `fits`: the law's fitted coefficients as parameters, shared by both.
//! - [`registry`]: a model by name or by GUID; [`resources`]: the FMU's resource folder;
//!   [`package`]: what goes into one .fmu archive; [`experiment`]: the default experiment.
//!
//! A new model is a new folder here, named in [`registry`]; the FMI glue picks it up unchanged.

pub mod experiment;
mod fits;
pub mod package;
pub mod registry;
pub mod resources;
pub mod segmented_projectile;
pub mod water_entry_force;

pub use experiment::DEFAULT_EXPERIMENT;
pub use package::{Package, design_package, packages};
pub use registry::{
    MAX_SEGMENTS, from_guid, from_token, segmented_projectile, segmented_projectile_of,
    water_entry_force,
};
pub use resources::resource_folder;
pub use segmented_projectile::Design;
