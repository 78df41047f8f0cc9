//! The FMI 3.0 shell: the C types of fmi3PlatformTypes.h and fmi3FunctionTypes.h, and every
//! function of the standard (common, model exchange, co-simulation, scheduled execution), from
//! the same shared library as the FMI 2.0 ones. Each export reads its C arguments, calls the
//! version-neutral core ([`crate::instance`]) and answers an [`fmi3Status`]. Those the models
//! do not need (clocks, configuration mode, scheduled execution, the other variable types)
//! answer fmi3Error with a logged reason.
//!
//! FMI 3.0's states map onto the core's: Step Mode is `StepComplete`, Step Discarded
//! `StepFailed`. Beyond the model's variables, the value reference
//! [`time_vr`](crate::model::extra::time_vr) is the independent variable and the next ones the
//! event indicators (see [`crate::model::extra`]).
//!
//! The exports are in `common.rs`, `values.rs`, `model_exchange.rs` and `co_simulation.rs`, all
//! re-exported here and in [`functions`]. A new FMI 3.0 function: its body once in the core,
//! then one declaration in the file of its kind that passes its C arguments to it.

mod co_simulation;
mod common;
mod model_exchange;
mod types;
mod values;

pub use functions::*;
pub use types::*;

/// Every exported FMI 3.0 function.
pub mod functions {
    pub use super::co_simulation::*;
    pub use super::common::*;
    pub use super::model_exchange::*;
    pub use super::values::*;
}
