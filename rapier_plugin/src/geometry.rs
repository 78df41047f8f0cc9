//! Submerged volume and centre of buoyancy: exact for cones, cylinders and balls at any pose, by
//! clipping the collider's mesh for everything else ([`ClosedMesh`]).
//!
//! One file a shape, over what they share: [`Submerged`] (the result) and the slices of a solid
//! across its axis (`slices`, the circular segments the cone and the cylinder integrate).

mod ball;
mod cone;
mod cylinder;
mod mesh;
mod slices;
mod submerged;
#[cfg(test)]
mod tests;

pub use ball::ball;
pub use cone::{cone, cone_by_slices};
pub use cylinder::cylinder;
pub use mesh::{ClosedMesh, oriented_mesh};
pub use submerged::Submerged;
