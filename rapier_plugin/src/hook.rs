//! The per-step force hook: call [`WaterEntryHook::apply`] before every `PhysicsPipeline::step`.
//!
//! The wing, bottom up: [`Diagnostics`] (what the hook computed for a body, each value a declared
//! quantity) and [`NoseAttachment`] (a nose to attach, and where its forces come from); what the
//! hook keeps of each body and the force and torque it applied (`tracked`, `wrench`); the
//! water's forces on one body (`water_forces` in `hook/forces.rs`) and the messages about the
//! scene (`warnings`); and the hook itself, [`WaterEntryHook`], that runs them once per step.

mod attachment;
mod diagnostics;
mod forces;
mod tracked;
mod warnings;
mod water_entry_hook;
mod wrench;

pub use crate::quantities::DEFAULT_ADDED_MASS_TOLERANCE;
pub use attachment::NoseAttachment;
pub use diagnostics::Diagnostics;
pub use water_entry_hook::WaterEntryHook;
