//! `SegmentedProjectile`: the paper's N-segment projectile (SPEC 3) entering the water.

mod derivatives;
mod equations;
mod variables;

pub use equations::SegmentedProjectile;
pub use variables::Vars;
