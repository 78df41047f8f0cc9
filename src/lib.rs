//! The `gannet` CLI's shared pieces, also used by the examples: PNG charts and the checks of the
//! paths a user names for output.

pub mod paths;
pub mod plot;
