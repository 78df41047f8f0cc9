//! `WaterEntryForce`: the force law at a depth, velocity and acceleration given by the host.

mod derivatives;
mod equations;
mod variables;

pub(crate) use derivatives::{combine, depends_on_velocity};
pub use equations::WaterEntryForce;
