//! The check of a value against its declaration: a [`Quantity`]'s range or a [`Choice`]'s
//! words, and the error that names the field, the value and what is allowed.

use std::fmt;

use super::error::{Error, InvalidParameter, Result};
use super::quantity::{Choice, Quantity, number};

impl Quantity {
    /// `v` if it is allowed, else the error naming this quantity, the value and its range.
    pub fn check(&'static self, v: f64) -> Result<f64> {
        self.check_at(None, v)
    }

    /// [`Self::check`] for element `index` (from 0) of a quantity given per segment or link.
    pub fn check_at(&'static self, index: Option<usize>, v: f64) -> Result<f64> {
        if self.range.contains(v) {
            Ok(v)
        } else {
            Err(self.invalid(index, number(v), self.allowed()))
        }
    }

    /// The error for `value` of this quantity, allowed `allowed`.
    pub fn invalid(
        &'static self,
        index: Option<usize>,
        value: impl fmt::Display,
        allowed: impl Into<String>,
    ) -> Error {
        let field = match index {
            Some(i) => format!("{}[{i}]", self.key),
            None => self.key.to_string(),
        };
        Error::Invalid(InvalidParameter {
            field,
            value: value.to_string(),
            allowed: allowed.into(),
            quantity: Some(self),
            index,
        })
    }
}

impl Choice {
    /// The index in `values` of `s` (case and surrounding blanks ignored), else the error naming
    /// this option, the value and the words allowed.
    pub fn parse(&'static self, s: &str) -> Result<usize> {
        let w = s.trim().to_ascii_lowercase();
        self.values.iter().position(|v| *v == w).ok_or_else(|| {
            Error::Invalid(InvalidParameter {
                field: self.key.to_string(),
                value: format!("{s:?}"),
                allowed: self.allowed(),
                quantity: None,
                index: None,
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::declare::parameters::BETA;

    #[test]
    fn errors_name_the_field_value_and_range() {
        let e = BETA.check(95.0).unwrap_err().to_string();
        assert_eq!(
            e,
            "invalid nose.beta_deg: 95 (allowed: a number in [5, 85] deg)"
        );
        let Error::Invalid(p) = BETA.check_at(Some(2), f64::NAN).unwrap_err() else {
            panic!()
        };
        assert_eq!(p.field, "nose.beta_deg[2]");
        assert_eq!(p.quantity, Some(&BETA));
    }
}
