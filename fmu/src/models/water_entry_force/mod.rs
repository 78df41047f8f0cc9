//! `WaterEntryForce`: the force law at a depth, velocity and acceleration given by the host.

mod equations;
mod variables;

pub use equations::WaterEntryForce;
