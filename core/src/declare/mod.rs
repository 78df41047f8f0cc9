//! The one declaration of every quantity: what a quantity is ([`quantity`]) and how a value is
//! checked against it ([`check`], with the [`error`] it gives), every input ([`parameters`]),
//! every output of the law and of a projectile at one instant ([`observe`]) and every number a
//! run reports ([`metrics`]). Validation, scenario errors, the FMU variables and their
//! modelDescription, the CSV headers and docs/quantities.md all read from these tables.
//!
//! A new input or output is declared here once; the interfaces pick it up from the tables.

pub mod check;
pub mod error;
pub mod metrics;
pub mod observe;
pub mod parameters;
pub mod quantity;
