//! What a named quantity is: its name, symbol, unit, meaning, allowed range and default.
//!
//! Every quantity of the model is declared once, as a [`Quantity`] constant: the inputs in
//! [`crate::declare::parameters`], the law's and the projectile's outputs in [`crate::declare::observe`], the
//! metrics of a run in [`crate::declare::metrics`]. Validation, scenario errors, the FMU variables and
//! their modelDescription, the CSV headers and the documentation tables all read from them.
//! The check of a value against its declaration, and the error it gives, are in
//! [`super::check`].

use std::fmt;

/// `LO..HI` as two finite numbers with `LO < HI`, the form of the CLI's ranges (`--vary`,
/// `--window`); `None` for anything else.
pub fn interval(text: &str) -> Option<(f64, f64)> {
    let (lo, hi) = text.split_once("..")?;
    let (lo, hi): (f64, f64) = (lo.trim().parse().ok()?, hi.trim().parse().ok()?);
    (lo.is_finite() && hi.is_finite() && lo < hi).then_some((lo, hi))
}

/// A number as people write it: `0.052`, `1e-6`, `1e6`.
pub fn number(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && a.is_finite() && !(1e-3..1e6).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// One end of an allowed range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// The end itself is allowed: `[lo` or `hi]`.
    Closed(f64),
    /// Only values strictly beyond it are allowed: `(lo` or `hi)`.
    Open(f64),
}

impl Bound {
    pub fn value(self) -> f64 {
        match self {
            Bound::Closed(v) | Bound::Open(v) => v,
        }
    }

    /// The last allowed value at this end, as a closed bound: the end itself, or for an open
    /// end the nearest `f64` inside it. FMI's `min` and `max` are inclusive: this is what an FMU
    /// declares, so that a host's range check and the binary's agree to the last bit.
    pub fn inclusive(self, lower: bool) -> f64 {
        match (self, lower) {
            (Bound::Closed(v), _) => v,
            (Bound::Open(v), true) => v.next_up(),
            (Bound::Open(v), false) => v.next_down(),
        }
    }
}

/// The values a quantity may take: finite, between its bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub lower: Option<Bound>,
    pub upper: Option<Bound>,
}

impl Range {
    /// Any finite number.
    pub const FINITE: Range = Range {
        lower: None,
        upper: None,
    };
    /// `> 0`.
    pub const POSITIVE: Range = Range::above(Bound::Open(0.0));
    /// `>= 0`.
    pub const NON_NEGATIVE: Range = Range::above(Bound::Closed(0.0));

    pub const fn above(lower: Bound) -> Range {
        Range {
            lower: Some(lower),
            upper: None,
        }
    }

    pub const fn between(lower: Bound, upper: Bound) -> Range {
        Range {
            lower: Some(lower),
            upper: Some(upper),
        }
    }

    pub fn contains(&self, v: f64) -> bool {
        let above = match self.lower {
            None => true,
            Some(Bound::Closed(lo)) => v >= lo,
            Some(Bound::Open(lo)) => v > lo,
        };
        let below = match self.upper {
            None => true,
            Some(Bound::Closed(hi)) => v <= hi,
            Some(Bound::Open(hi)) => v < hi,
        };
        v.is_finite() && above && below
    }

    /// The range in mathematical notation: `(0, 90)`, `[0, inf)`, `(-inf, inf)`.
    pub fn interval(&self) -> String {
        let lo = match self.lower {
            None => "(-inf".to_string(),
            Some(Bound::Closed(v)) => format!("[{}", number(v)),
            Some(Bound::Open(v)) => format!("({}", number(v)),
        };
        let hi = match self.upper {
            None => "inf)".to_string(),
            Some(Bound::Closed(v)) => format!("{}]", number(v)),
            Some(Bound::Open(v)) => format!("{})", number(v)),
        };
        format!("{lo}, {hi}")
    }
}

impl fmt::Display for Range {
    /// In words, for error messages: `a finite number > 0`, `a number in (0, 90)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let side = |b: Bound, lower: bool| match (b, lower) {
            (Bound::Closed(v), true) => format!(">= {}", number(v)),
            (Bound::Open(v), true) => format!("> {}", number(v)),
            (Bound::Closed(v), false) => format!("<= {}", number(v)),
            (Bound::Open(v), false) => format!("< {}", number(v)),
        };
        match (self.lower, self.upper) {
            (None, None) => write!(f, "a finite number"),
            (Some(lo), None) => write!(f, "a finite number {}", side(lo, true)),
            (None, Some(hi)) => write!(f, "a finite number {}", side(hi, false)),
            (Some(_), Some(_)) => write!(f, "a number in {}", self.interval()),
        }
    }
}

/// A named quantity of the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// Where a scenario file sets it (`nose.beta_deg`); for an output, where a result holds it.
    pub key: &'static str,
    /// Its one short name: the FMU variable, the CSV column, the JSON key (`beta_deg`). An
    /// indexed quantity (one per segment or link) adds `[i]`, counted from 1.
    pub name: &'static str,
    /// The paper's symbol, in plain text (`beta`, `L_p`, `C_body`).
    pub symbol: &'static str,
    /// SI unit as FMI writes it (`m`, `kg/m3`, `N.s/m`); `1` for a pure number.
    pub unit: &'static str,
    pub description: &'static str,
    /// Allowed values (inputs); outputs are finite.
    pub range: Range,
    /// The default, where there is one.
    pub default: Option<f64>,
}

impl Quantity {
    /// An output: any finite value, no default.
    pub const fn output(
        key: &'static str,
        name: &'static str,
        symbol: &'static str,
        unit: &'static str,
        description: &'static str,
    ) -> Quantity {
        Quantity {
            key,
            name,
            symbol,
            unit,
            description,
            range: Range::FINITE,
            default: None,
        }
    }

    /// The default value; a declaration without one is a bug caught by the tests.
    pub fn default_value(&self) -> f64 {
        self.default.unwrap_or(f64::NAN)
    }

    /// The allowed range in words, with the unit.
    pub fn allowed(&self) -> String {
        match self.unit {
            "1" | "" => self.range.to_string(),
            u => format!("{} {u}", self.range),
        }
    }

    /// The name of element `index` (from 0): `m[1]` for the first of `m`.
    pub fn indexed_name(&self, index: usize) -> String {
        format!("{}[{}]", self.name, index + 1)
    }
}

/// A named option of the model that takes one of a few words (`run.solver`), declared like a
/// [`Quantity`]: where it is set, its name, meaning, the words allowed and the default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Choice {
    /// Where a scenario file sets it (`run.solver`).
    pub key: &'static str,
    pub name: &'static str,
    pub description: &'static str,
    /// The words allowed, lower case.
    pub values: &'static [&'static str],
    /// The default, one of `values`.
    pub default: &'static str,
}

impl Choice {
    /// The allowed words in words, for error messages: `one of auto, explicit, implicit`.
    pub fn allowed(&self) -> String {
        format!("one of {}", self.values.join(", "))
    }
}

/// An on/off option of an interface (an FMU's Boolean parameter), declared once like a
/// quantity: its name, what each setting means and its default.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Switch {
    pub name: &'static str,
    pub description: &'static str,
    pub default: bool,
}

/// What is wrong with a list of declarations, if anything: a default outside its range, or a
/// name or key given twice. The declaring crates' tests assert that this is empty.
pub fn declaration_problems<'a>(quantities: impl IntoIterator<Item = &'a Quantity>) -> Vec<String> {
    let all: Vec<&Quantity> = quantities.into_iter().collect();
    let mut problems = vec![];
    for (i, q) in all.iter().enumerate() {
        if let Some(d) = q.default.filter(|&d| !q.range.contains(d)) {
            problems.push(format!(
                "{}: default {d} is outside {}",
                q.key,
                q.range.interval()
            ));
        }
        for other in &all[..i] {
            if other.name == q.name || other.key == q.key {
                problems.push(format!("{} / {}: declared twice", q.key, q.name));
            }
        }
    }
    problems
}

/// A Markdown table of quantities: where each is set or found, its name, symbol, unit, range,
/// default and meaning. The documentation's tables are made by this from the declarations.
pub fn markdown_table<'a>(quantities: impl IntoIterator<Item = &'a Quantity>) -> String {
    let mut t = String::from(
        "| key | name | symbol | unit | allowed | default | meaning |\n|---|---|---|---|---|---|---|\n",
    );
    for q in quantities {
        let allowed = if q.range == Range::FINITE {
            "finite".to_string()
        } else {
            q.range.interval()
        };
        let default = q.default.map_or(String::new(), number);
        // A `|` inside a cell ends it: the descriptions write |v|.
        let cell = |s: &str| s.replace('|', "\\|");
        t += &format!(
            "| `{}` | `{}` | {} | {} | {allowed} | {default} | {} |\n",
            q.key,
            q.name,
            cell(q.symbol),
            q.unit,
            cell(q.description)
        );
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::declare::parameters::BETA;

    #[test]
    fn an_interval_is_two_finite_increasing_numbers() {
        assert_eq!(interval(" -0.002 .. 0.03"), Some((-0.002, 0.03)));
        assert_eq!(interval("2000..30000"), Some((2000.0, 30000.0)));
        for bad in [
            "1..1", "2..1", "1..", "..1", "1-2", "nan..1", "1..inf", "a..b",
        ] {
            assert_eq!(interval(bad), None, "{bad}");
        }
    }

    #[test]
    fn open_and_closed_ends() {
        let r = Range::between(Bound::Closed(0.0), Bound::Open(1.0));
        assert!(
            r.contains(0.0) && r.contains(0.5) && !r.contains(1.0) && !r.contains(-0.0 - 1e-300)
        );
        assert!(!r.contains(f64::NAN) && !Range::FINITE.contains(f64::INFINITY));
        assert_eq!(r.interval(), "[0, 1)");
        assert_eq!(Range::POSITIVE.to_string(), "a finite number > 0");
    }

    #[test]
    fn the_inclusive_end_of_an_open_bound_is_the_nearest_allowed_value() {
        let r = BETA.range;
        let (lo, hi) = (
            r.lower.unwrap().inclusive(true),
            r.upper.unwrap().inclusive(false),
        );
        assert!(r.contains(lo) && r.contains(hi));
        assert!(!r.contains(lo.next_down()) && !r.contains(hi.next_up()));
    }

    #[test]
    fn a_bad_declaration_is_found() {
        let mut twice = BETA;
        twice.default = Some(95.0);
        let p = declaration_problems([&BETA, &twice]);
        assert_eq!(p.len(), 2, "{p:?}");
    }
}
