//! A segmented projectile in rapier: N bodies from the rear body to the conical nose, joined by
//! axial spring-dampers (and optional bending springs), with the nose attached to the hook.
//!
//! Links are multibody joints whose motors use `MotorModel::ForceBased` with target position 0:
//! the force is then `k e + c de/dt` in N, the physical spring of the chain's equations (docs/model.md section 4; the default
//! acceleration-based motor model of rapier would scale it by mass). Multibody joints integrate the
//! springs implicitly, which keeps stiff springs on light segments stable.
//!
//! The wing, bottom up: the parts ([`Segment`], [`Link`]) and what a build gives
//! ([`SegmentedProjectile`]); the law a builder's projectiles share (`shared_law`); putting the
//! bodies, colliders and joints into a world (`insert`); and the builder,
//! [`SegmentedProjectileBuilder`] (`projectile/builder.rs`).

mod builder;
mod insert;
mod parts;
mod shared_law;

pub use builder::SegmentedProjectileBuilder;
pub use parts::{Link, Segment, SegmentedProjectile};
