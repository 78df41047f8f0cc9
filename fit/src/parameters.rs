//! The parameters a fit varies: any numeric scenario field by its dotted path, with bounds.
//!
//! The default is the paper's appendix A set: `k` (A 3), `L_p/h` (A 2) and `tau` (A 4) free, and
//! `C_ds` held at the paper's cubic (A 1), as the paper fits them (its appendix A fits `L_p`,
//! `kappa` and `tau` by least squares over all heights and trials of a cone).

use gannet_core::parameters::{ADDED_MASS_COEFFICIENT, DECAY, DRAG_COEFFICIENT, PEAK_DEPTH_RATIO};
use gannet_core::scenario::{SPRING_KEY, Scenario, set_path};
use serde::{Deserialize, Serialize};

use crate::error::{Result, input};
use crate::experiment::core_message;

/// A free parameter: a numeric scenario field and the interval it may take.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FreeParameter {
    /// The dotted scenario field, e.g. `nose.fit.decay`.
    pub field: String,
    /// Lower bound (inclusive).
    pub lower: f64,
    /// Upper bound (inclusive).
    pub upper: f64,
    /// Where the fit starts; `None`: the scenario's own value, or the middle of the bounds.
    pub initial: Option<f64>,
}

impl FreeParameter {
    /// `field` free in `[lower, upper]`, starting from the scenario's value.
    pub fn new(field: &str, lower: f64, upper: f64) -> Result<Self> {
        if !(lower.is_finite() && upper.is_finite() && lower < upper) {
            return Err(input(format!(
                "--vary {field}={lower}..{upper}: bounds must be finite with LO < HI"
            )));
        }
        Ok(FreeParameter {
            field: field.to_string(),
            lower,
            upper,
            initial: None,
        })
    }

    /// Parse the CLI's `FIELD=LO..HI`.
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = || {
            input(format!(
                "--vary {spec}: give FIELD=LO..HI, e.g. nose.fit.decay=0.5..4"
            ))
        };
        let (field, range) = spec.split_once('=').ok_or_else(bad)?;
        let (lo, hi) = range.split_once("..").ok_or_else(bad)?;
        let lo: f64 = lo.trim().parse().map_err(|_| bad())?;
        let hi: f64 = hi.trim().parse().map_err(|_| bad())?;
        Self::new(field.trim(), lo, hi)
    }

    /// The middle of the bounds.
    pub fn middle(&self) -> f64 {
        0.5 * (self.lower + self.upper)
    }
}

/// Parse the CLI's `FIELD=VALUE`.
pub fn parse_fixed(spec: &str) -> Result<(String, f64)> {
    let bad = || {
        input(format!(
            "--fix {spec}: give FIELD=VALUE, e.g. nose.fit.drag_coefficient=0.5"
        ))
    };
    let (field, value) = spec.split_once('=').ok_or_else(bad)?;
    let v: f64 = value.trim().parse().map_err(|_| bad())?;
    if !v.is_finite() {
        return Err(bad());
    }
    Ok((field.trim().to_string(), v))
}

/// The scenario field of the law's added-mass coefficient `k` (A 3).
pub fn added_mass_coefficient() -> &'static str {
    ADDED_MASS_COEFFICIENT.key
}
/// The scenario field of the peak depth ratio `L_p/h` (A 2).
pub fn peak_depth_ratio() -> &'static str {
    PEAK_DEPTH_RATIO.key
}
/// The scenario field of the decay `tau` (A 4).
pub fn decay() -> &'static str {
    DECAY.key
}
/// The scenario field of the steady drag coefficient `C_ds` (A 1).
pub fn drag_coefficient() -> &'static str {
    DRAG_COEFFICIENT.key
}

/// The paper's appendix A set, with the fit's own default bounds: `k` in [0.1, 3], `L_p/h` in
/// [0.4, 1.5], `tau` in [0.1, 6] (wide around the paper's values at every angle it tested:
/// 0.21-1.31, 0.82-1.06 and 0.88-2.83; the middle of `L_p/h` is not 1, where the law's two
/// kinks `S = L_p` and `S = h` coincide).
pub fn appendix_a() -> Vec<FreeParameter> {
    [
        (added_mass_coefficient(), 0.1, 3.0),
        (peak_depth_ratio(), 0.4, 1.5),
        (decay(), 0.1, 6.0),
    ]
    .into_iter()
    .map(|(f, lo, hi)| FreeParameter {
        field: f.to_string(),
        lower: lo,
        upper: hi,
        initial: None,
    })
    .collect()
}

/// Set scenario `field` to `value` in `table`, by the core's own dotted-path rule; the spring of
/// a prototype (`projectile.spring`, a string) gets the number as its text.
pub fn set_field(table: &mut toml::Table, field: &str, value: f64) -> Result<()> {
    let prefix = format!("{field}.");
    let inner: Vec<&str> = gannet_core::parameters::ALL
        .iter()
        .map(|q| q.key)
        .filter(|k| k.starts_with(&prefix))
        .collect();
    if !inner.is_empty() {
        return Err(input(format!(
            "{field}: a table of fields, not a number; allowed: one of its fields, {}",
            inner.join(", ")
        )));
    }
    let v = if field == SPRING_KEY {
        toml::Value::String(format!("{value}"))
    } else {
        toml::Value::Float(value)
    };
    set_path(table, field, v).map_err(|e| input(format!("{field}: {}", core_message(&e))))
}

/// The value scenario `field` has in `table`, or, for the law's four fit values, in the built
/// `scenario` (the paper's polynomial where the table gives none).
pub fn field_value(table: &toml::Table, field: &str, scenario: &Scenario) -> Option<f64> {
    let mut at = toml::Value::Table(table.clone());
    let mut found = true;
    for part in field.split('.') {
        let next = match &at {
            toml::Value::Table(t) => t.get(part).cloned(),
            toml::Value::Array(a) => part.parse::<usize>().ok().and_then(|i| a.get(i).cloned()),
            _ => None,
        };
        match next {
            Some(v) => at = v,
            None => {
                found = false;
                break;
            }
        }
    }
    let given = match (found, &at) {
        (true, toml::Value::Float(v)) => Some(*v),
        (true, toml::Value::Integer(i)) => Some(*i as f64),
        (true, toml::Value::String(s)) => s.trim().parse().ok(),
        _ => None,
    };
    given.or_else(|| law_fit_value(field, scenario))
}

/// One of the law's four fit values as the built scenario uses it.
pub fn law_fit_value(field: &str, scenario: &Scenario) -> Option<f64> {
    let f = scenario.projectile.law().fits();
    [
        (added_mass_coefficient(), f.added_mass_coefficient),
        (peak_depth_ratio(), f.peak_depth_ratio),
        (decay(), f.decay),
        (drag_coefficient(), f.drag_coefficient),
    ]
    .into_iter()
    .find(|(k, _)| *k == field)
    .map(|(_, v)| v)
}
