//! The physics: the conical nose ([`nose`]) and the fits of its law ([`fits`]), the water-entry
//! force law ([`law`]), the spring-damper chain ([`chain`]), the projectile that joins them and
//! its equations of motion ([`projectile`]), and their exact Jacobian ([`jacobian`], the
//! operator the implicit solver asks the problem for).
//!
//! A new force model is a file here beside [`law`], its inputs declared once in
//! [`crate::declare::parameters`] and its outputs in [`crate::declare::observe`]; the
//! simulation, the FMUs and the rapier hook read it through the projectile.

pub mod chain;
pub mod fits;
pub mod jacobian;
pub mod law;
pub mod nose;
pub mod projectile;
