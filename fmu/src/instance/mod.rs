//! The version-neutral FMU core, in the manner of the Reference-FMUs' shared glue: one instance
//! state machine and every FMI function's body, written once for FMI 2.0 and 3.0. The shells
//! ([`crate::fmi2`], [`crate::fmi3`]) only read the C arguments, call these, and translate
//! [`Status`] into their own status type.
//!
//! - [`instance`]: the instance (value vector, model, evaluation on demand, checked get/set);
//!   [`state`]: the state machine and its masks; [`status`]: the version-neutral status;
//!   [`log`]: the one logger.
//! - [`handles`]: the live instances and FMU states, and [`handles::guard`], which runs
//!   every body; [`host`]: the host's pointers and arrays, checked; [`exports`]: the one export
//!   macro.
//! - The bodies: [`lifecycle`] (instantiate, set up, initialize, terminate, reset),
//!   [`values`] (get and set), [`events`] (model exchange), [`step`] (co-simulation),
//!   [`derivatives`] (directional and adjoint), [`fmu_state`] (get, set, serialize) over
//!   [`snapshot`].
//!
//! A new FMI function goes here once, as a body taking `&mut Instance` and answering
//! `Checked<Status>`; each shell then declares it with one line of its C signature in
//! `export!`.

pub mod derivatives;
pub mod events;
pub mod exports;
pub mod fmu_state;
pub mod handles;
pub mod host;
#[allow(clippy::module_inception)]
pub mod instance;
pub mod lifecycle;
pub mod log;
pub mod snapshot;
pub mod state;
pub mod status;
pub mod step;
pub mod values;

pub use crate::model::LOG_CATEGORIES;
pub use handles::{Checked, Fail, fail, guard, unsupported};
pub use instance::Instance;
pub use log::{Logger, Sink, c_text};
pub use snapshot::Snapshot;
pub use state::{Interface, ModelState, mask};
pub use status::Status;
