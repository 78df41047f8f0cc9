//! The `gannet` CLI's shared pieces, also used by the examples: PNG charts.

pub mod plot;
