//! A fit table: the law's fit values as polynomials of the cone angle, in the form a scenario
//! names instead of the paper's (its `nose.fit_table`, or an inline `[nose.fit_polynomials]`).
//!
//! ```toml
//! [nose.fit_polynomials]
//! peak_depth_ratio = [7.80e-5, -3.77e-3, 8.63e-1]   # highest power first, beta in degrees
//! added_mass_coefficient = [8.17e-5, 8.38e-3, 1.21e-1]
//! decay = [3.67e-4, -5.19e-3, 8.92e-1]
//! drag_coefficient = [...]                          # optional (omitted: the paper's); radians
//! beta_range_deg = [45, 80]                         # the angles it was fitted on
//! ```
//!
//! Each polynomial keeps the variable of the paper's own (A 1)-(A 4): `C_ds` a cubic in radians,
//! the other three quadratics in degrees ([`crate::family`] fits them so), so that the paper's
//! table is exactly expressible in the same form.

use crate::error::{FitError, Result};
use crate::family::Polynomial;
use crate::parameters::{added_mass_coefficient, decay, drag_coefficient, peak_depth_ratio};

/// The table that holds the polynomials.
pub const TABLE: &str = "fit_polynomials";

/// The key of `field` in `[nose.fit_polynomials]` (`nose.fit.decay` is `decay`), for the law's
/// four fit values; none for any other field (a spring's stiffness has no polynomial of the
/// paper's).
pub fn table_key(field: &str) -> Option<&'static str> {
    [
        peak_depth_ratio(),
        added_mass_coefficient(),
        decay(),
        drag_coefficient(),
    ]
    .into_iter()
    .find(|f| *f == field)
    .and_then(|f| f.rsplit('.').next())
}

/// The fit table's TOML text: the law's polynomials among `polynomials` and the range of angles
/// they went through; `header` becomes comment lines on top. Refuses a family that gives none
/// of the law's three fitted values (`L_p/h`, `k`, `tau`): a table without them would be the
/// paper's.
pub fn fit_table(polynomials: &[Polynomial], header: &[String]) -> Result<String> {
    let mut table = toml::Table::new();
    let mut angles: Vec<f64> = vec![];
    for p in polynomials {
        let Some(key) = table_key(&p.field) else {
            continue;
        };
        let c = p.coefficients.iter().map(|c| toml::Value::Float(*c));
        table.insert(key.to_string(), toml::Value::Array(c.collect()));
        angles.extend(p.points.iter().map(|q| q.beta_deg));
    }
    if !table.keys().any(|k| k != "drag_coefficient") {
        return Err(FitError::Fit(
            "the family fitted none of the law's fit values (nose.fit.peak_depth_ratio, \
             nose.fit.added_mass_coefficient, nose.fit.decay): no fit table to write"
                .into(),
        ));
    }
    let lo = angles.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = angles.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let range = [lo, hi].map(toml::Value::Float);
    table.insert("beta_range_deg".into(), toml::Value::Array(range.to_vec()));
    let mut nose = toml::Table::new();
    nose.insert(TABLE.into(), toml::Value::Table(table));
    let mut top = toml::Table::new();
    top.insert("nose".into(), toml::Value::Table(nose));
    let mut text: String = header.iter().map(|h| format!("# {h}\n")).collect();
    text.push_str(&toml::to_string(&top).expect("a table of numbers serialises"));
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::family::{AngleFit, AngleUnit, polynomial_through};

    fn through(field: &str, f: impl Fn(f64) -> f64) -> Polynomial {
        let points: Vec<AngleFit> = [30.0, 45.0, 60.0]
            .iter()
            .map(|&b| AngleFit {
                beta_deg: b,
                value: f(b),
                stderr: None,
            })
            .collect();
        polynomial_through(field, &points, 2, AngleUnit::Degrees).unwrap()
    }

    #[test]
    fn the_law_s_polynomials_are_written_under_their_short_keys() {
        let k = through(added_mass_coefficient(), |b| {
            (8.17e-5 * b + 8.38e-3) * b + 0.121
        });
        let other = through("projectile.stiffness", |b| 1e4 + b);
        let text = fit_table(&[k, other], &["made in a test".into()]).unwrap();
        assert!(text.starts_with("# made in a test\n"), "{text}");
        let t: toml::Table = toml::from_str(&text).unwrap();
        let table = t["nose"][TABLE].as_table().unwrap();
        let c: Vec<f64> = table["added_mass_coefficient"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_float().unwrap())
            .collect();
        for (c, want) in c.iter().zip([8.17e-5, 8.38e-3, 0.121]) {
            assert!((c - want).abs() < 1e-9, "{c} {want}");
        }
        assert_eq!(
            table.len(),
            2,
            "only the law's fields and the range: {text}"
        );
        assert_eq!(table["beta_range_deg"].as_array().unwrap().len(), 2);
        let none = fit_table(&[through("projectile.stiffness", |b| b)], &[]).unwrap_err();
        assert!(none.to_string().contains("no fit table"), "{none}");
    }
}
