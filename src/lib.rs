//! The `gannet` CLI's shared pieces, also used by the examples: PNG charts, the checks of the
//! paths a user names for output, errors reported in one line, and the design optimiser
//! (`gannet optimize`'s search, for studies written in Rust).

pub mod neck_plots;
pub mod optimizer;
pub mod paths;
pub mod plot;
pub mod report;
