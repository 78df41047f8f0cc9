//! # gannet-rapier
//!
//! Water-entry forces for rapier3d scenes: the wetted nose of a rigid body gets the paper's
//! depth-dependent added mass, unsteady and steady drag, and every floating body its buoyancy,
//! from one call per step before `PhysicsPipeline::step`. And a builder for segmented
//! projectiles (springs as multibody joints, N segments, bending necks). The force law is the
//! core's; the model, its conventions and errata are written up in the repository's
//! `docs/model.md`.
//!
//! Built on `rapier3d-f64` and `parry3d-f64`: the slam happens over millimetres of penetration
//! in a scene of metres, with forces that change by 10^3 within a millisecond, and the hook is
//! compared against the core's f64 solver; f64 removes rounding from that comparison.
//!
//! ```no_run
//! use gannet_rapier::prelude::*;
//! use rapier3d_f64::prelude::*;
//!
//! let mut world = PhysicsWorld::default();
//! world.integration_parameters.dt = 1e-5;
//! let mut water = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
//! let projectile = SegmentedProjectileBuilder::paper(60.0, Spring::Firm)
//!     .unwrap()
//!     .tip_at(Vector::new(0.0, 0.0, 0.0))
//!     .velocity(Vector::new(0.0, -3.1, 0.0))
//!     .build(&mut world, &mut water)
//!     .unwrap();
//! for _ in 0..10_000 {
//!     water.apply(&mut world).unwrap();
//!     world.step();
//! }
//! let nose = water.diagnostics(projectile.nose).unwrap();
//! println!("depth {} m, added mass {} kg", nose.depth, nose.added_mass);
//! ```
//!
//! A nose's forces can come from another [`ForceLaw`](wetted::ForceLaw) (an FMU of the law, a
//! user's model) as a builder option, `.law(my_law)`: on the projectile's builder
//! ([`SegmentedProjectileBuilder::law`](projectile::SegmentedProjectileBuilder::law)) or on a
//! nose attached by hand ([`NoseAttachment::law`](hook::NoseAttachment::law)).
//!
//! The modules, bottom up: [`error`], [`quantities`] (the plugin's declared inputs and
//! outputs), [`water`] and [`wetted`] (the water, a wetted nose and its force law),
//! [`geometry`] (submerged volumes, one file a shape), [`hook`] (the per-step forces),
//! [`projectile`] (the segmented projectile's builder), and the studies on top: [`drop`](mod@drop) (a
//! vertical drop measured as the paper measures it), [`scenario_drop`] (a scenario's drop,
//! oblique or bending, measured into the core's metrics: a sweep's `engine = "rapier"`) and
//! [`compare`] (a drop beside the core's run).

pub mod compare;
pub mod drop;
pub mod error;
pub mod geometry;
pub mod hook;
pub mod projectile;
pub mod quantities;
pub mod scenario_drop;
pub mod water;
pub mod wetted;

/// The names a scene needs.
pub mod prelude {
    pub use crate::error::PluginError;
    pub use crate::hook::{Diagnostics, NoseAttachment, WaterEntryHook};
    pub use crate::projectile::{SegmentedProjectile, SegmentedProjectileBuilder};
    pub use crate::water::Water;
    pub use crate::wetted::{Buoyancy, ForceLaw, WettedBody};
    pub use gannet_core::presets::Spring;
}
