//! Scenario and sweep files (TOML): what to drop, into what, how, and for how long.
//!
//! - [`spec`]: the file as written ([`ScenarioSpec`] and its sections);
//! - [`build`]: the scenario checked and built ([`Scenario`]); every field is checked, and an
//!   error names the field, the value and the allowed range;
//! - [`fit_table`]: the fit table file a scenario names (`nose.fit_table`), read where the
//!   scenario is read;
//! - [`keys`]: which dotted keys the reader takes and which a scenario must give;
//! - [`neck`]: a neck described as a designer varies it (`[projectile.neck]`);
//! - [`per_link`]: a value for every link or one per link;
//! - [`three_d`]: the engine a sweep drops its cases with, and the fields only the rapier
//!   scene takes (oblique entry, bending necks);
//! - [`sweep`]: sweep files, varying any field by its dotted path (`nose.beta_deg`,
//!   `projectile.spring`, `entry.speed`).

pub mod build;
pub mod fit_table;
pub mod keys;
pub mod neck;
pub mod per_link;
pub mod spec;
pub mod sweep;
pub mod three_d;

pub use build::Scenario;
pub use fit_table::FIT_TABLE_KEY;
pub use per_link::PerLink;
pub use spec::{EntrySpec, NoseSpec, ProjectileSpec, RunSpec, SPRING_KEY, ScenarioSpec, WaterSpec};
pub use sweep::{MAX_SWEEP_RUNS, SweepRun, SweepSpec, set_path};
pub use three_d::{Engine, THREE_D, ThreeD};

#[cfg(test)]
mod tests;
