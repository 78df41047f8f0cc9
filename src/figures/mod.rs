//! Drawing: PNG charts ([`plot`]) and every figure the commands write. A figure takes data that
//! the `study` wing (or the core) has computed and draws it; it never runs a simulation itself.
//!
//! - [`plot`]: panels of labelled series, their looks and legends, drawn into a PNG;
//! - [`style`]: the paper's convention for a sweep's runs (a colour per spring, a line style per
//!   cone);
//! - [`table3`], [`sweep`], [`force_time`]: the paper's Figs. 5, 7 to 10, and 4 and 6;
//! - [`mod@drop`]: one drop's coefficients and forces, and the rapier drop beside the core's;
//! - [`search`]: the optimiser's search and its best design;
//! - [`neck`]: a neck study's link forces, energy and modes;
//! - [`mod@fit`]: `gannet fit`'s records against the fitted model, with the residuals.
//!
//! A new figure: a file here with a function that takes its data and a path and calls
//! [`plot::draw`] (or, for a figure `plot` cannot draw, plotters through `plot`'s helpers, as
//! [`neck`] does); the command that wants it computes the data and calls it.

pub mod drop;
pub mod fit;
pub mod force_time;
pub mod neck;
pub mod plot;
pub mod search;
pub mod style;
pub mod sweep;
pub mod table3;
