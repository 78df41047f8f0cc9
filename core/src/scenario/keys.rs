//! Which dotted keys a scenario file takes and which it must give, found by asking the reader
//! itself: docs/quantities.md is generated from these, so that it says what the reader does.

use serde::Deserialize;

use crate::scenario::spec::ScenarioSpec;
use crate::scenario::sweep::set_path;

/// Whether a scenario file may set the dotted `key` (`entry.speed`): the reader knows the field.
/// A value of the wrong type or a missing neighbour (a neck without its stiffness) is still a
/// known field; only an unknown one says no.
pub fn accepts(key: &str) -> bool {
    let mut t = toml::Table::new();
    if set_path(&mut t, key, toml::Value::Float(1.0)).is_err() {
        return false;
    }
    match ScenarioSpec::deserialize(toml::Value::Table(t)) {
        Ok(_) => true,
        Err(e) => !e.to_string().contains("unknown field"),
    }
}

/// Whether a scenario must give `key`: the CLI's default scenario without it is refused, by a
/// message that names it (`nose.beta_deg`; `entry.speed`, which `entry.height` may replace).
pub fn required(key: &str) -> bool {
    let Ok(mut t) = toml::Table::try_from(ScenarioSpec::paper_default()) else {
        return false;
    };
    let mut parts: Vec<&str> = key.split('.').collect();
    let Some(last) = parts.pop() else {
        return false;
    };
    let mut section = &mut t;
    for p in parts {
        match section.get_mut(p) {
            Some(toml::Value::Table(s)) => section = s,
            _ => return false,
        }
    }
    if section.remove(last).is_none() {
        return false;
    }
    match ScenarioSpec::from_table(t).and_then(|s| s.build()) {
        Ok(_) => false,
        Err(e) => e.to_string().contains(key),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reader_decides() {
        assert!(accepts("entry.speed") && accepts("projectile.neck.mass_profile"));
        assert!(accepts("projectile.spring") && accepts("run.solver"));
        assert!(!accepts("projectile.segments") && !accepts("nose.colour"));
        assert!(required("nose.beta_deg") && required("entry.speed"));
        assert!(!required("water.rho") && !required("entry.height"));
    }
}
