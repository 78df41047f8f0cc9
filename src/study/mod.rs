//! Many runs and what is computed from them: a sweep run in parallel and its CSV ([`sweep`]),
//! the energy against the depth ([`energy`]), the design optimiser ([`optimizer`]), what a neck
//! study keeps of a run ([`neck`]), a run's time series ([`series`]), one slice of a sweep's runs ([`shard`]), and the runs of the
//! paper's force-time figures ([`force_time`]) and of its rapier drop ([`rapier_drop`]).
//! Everything here computes; the `figures` wing draws the results.
//!
//! A new study: a file here that runs the core's simulations and returns plain data (rows,
//! traces, metrics); its figure goes in `figures/`, its command in `cli/commands/`.

pub mod energy;
pub mod force_time;
pub mod neck;
pub mod optimizer;
pub mod rapier_drop;
pub mod series;
pub mod shard;
pub mod sweep;
