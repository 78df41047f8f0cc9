//! The FMI 2.0 shell: the C types of fmi2TypesPlatform.h and fmi2FunctionTypes.h, and the 44
//! exported functions (25 common, 10 model exchange, 9 co-simulation). Each export reads its C
//! arguments, calls the version-neutral core ([`crate::instance`]) and answers an
//! [`fmi2Status`]: no state machine, stepping or physics here.
//!
//! The exports are in `common.rs`, `model_exchange.rs` and `co_simulation.rs`, all re-exported
//! here and in [`functions`]. A new FMI 2.0 function: its body once in the core, then one
//! declaration in the file of its interface that passes its C arguments to it.

mod co_simulation;
mod common;
mod model_exchange;
mod types;

pub use functions::*;
pub use types::*;

/// Every exported FMI 2.0 function.
pub mod functions {
    pub use super::co_simulation::*;
    pub use super::common::*;
    pub use super::model_exchange::*;
}
