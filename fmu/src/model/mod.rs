//! What a model is, in the manner of the Reference-FMUs' `model.h`: the interface every model
//! fills in (its declaration of variables and its equations) and nothing of FMI's C glue. The
//! bottom of the crate: it imports no other module of it.
//!
//! - [`variables`]: one scalar variable, declared from the core's quantities, and the
//!   [`Declaration`](variables::Declaration) that hands out value references.
//! - [`info`]: the static description of a model ([`ModelInfo`]), from which the
//!   modelDescription.xml is written; the log categories every description declares.
//! - [`equations`]: the [`Model`] trait, the equations the FMI core calls.
//! - [`messages`]: the core's errors and unused parameters in the model's own names.
//! - [`units`]: the units the variables use. [`extra`]: the variables FMI 3.0 adds.
//!
//! A new model is a folder under [`crate::models`] that declares its variables and implements
//! [`Model`]; it never touches the FMI glue.

pub mod equations;
pub mod extra;
pub mod info;
pub mod messages;
pub mod units;
pub mod variables;

pub use equations::Model;
pub use info::{DefaultExperiment, LOG_CATEGORIES, ModelInfo};
pub use messages::{core_error, ignored};
