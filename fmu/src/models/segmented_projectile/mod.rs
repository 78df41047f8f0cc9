//! `SegmentedProjectile`: the paper's N-segment projectile (appendix B) entering the water.

mod derivatives;
pub mod design;
mod equations;
mod variables;

pub use design::Design;
pub use equations::SegmentedProjectile;
pub use variables::Vars;
