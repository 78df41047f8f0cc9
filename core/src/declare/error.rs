//! One error type for every bad input: each names the field, the value and the allowed range.

use std::fmt;

use crate::declare::quantity::Quantity;

/// A parameter or input outside its allowed range.
///
/// `field` is the user-facing name (a scenario path such as `nose.beta_deg`, an FMU variable, a
/// CLI flag), `value` what was given, `allowed` the range in words.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    pub field: String,
    pub value: String,
    pub allowed: String,
    /// The declared quantity, when the field is one: an interface with names of its own (an
    /// FMU's variables) finds its name for the field from it, not from the text of `field`.
    pub quantity: Option<&'static Quantity>,
    /// The element of a quantity given per segment or link (from 0).
    pub index: Option<usize>,
}

impl fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid {}: {} (allowed: {})",
            self.field, self.value, self.allowed
        )
    }
}

/// Everything the core can refuse.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{0}")]
    Invalid(InvalidParameter),
    #[error("scenario file: {0}")]
    Parse(String),
    /// A run of a sweep, made from the sweep file's base and its grid, cases or `--set`.
    #[error("sweep (its file or --set): {0}")]
    Sweep(String),
    #[error("solver: {0}")]
    Solver(String),
}

impl From<InvalidParameter> for Error {
    fn from(e: InvalidParameter) -> Self {
        Error::Invalid(e)
    }
}

pub type Result<T> = std::result::Result<T, Error>;

/// Build the error for `field = value`, allowed `allowed`.
pub fn invalid(
    field: impl Into<String>,
    value: impl fmt::Display,
    allowed: impl Into<String>,
) -> Error {
    Error::Invalid(InvalidParameter {
        field: field.into(),
        value: value.to_string(),
        allowed: allowed.into(),
        quantity: None,
        index: None,
    })
}
