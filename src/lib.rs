//! The `gannet` CLI's shared pieces, also used by the examples: PNG charts and the design
//! optimiser (`gannet optimize`'s search, for studies written in Rust).

pub mod optimizer;
pub mod plot;
