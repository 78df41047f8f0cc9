//! The `gannet` CLI's shared pieces, also used by the examples: PNG charts.

pub mod neck_plots;
pub mod plot;
