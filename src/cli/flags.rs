//! The one table of the command-line flags that set scenario fields, shared by every command:
//! `simulate`'s drop flags, `law`'s nose flags and `sweep`'s grid flags. An error about a field
//! names the flag that set it; a sweep's flag fills its field's grid.

use gannet_core::parameters::{BETA, BODY_LENGTH, DAMPING, DIAMETER, DURATION, HEIGHT, SPEED};
use gannet_core::quantity::Quantity;
use gannet_core::scenario::SPRING_KEY;

/// A command-line flag and the scenario field it sets.
pub struct ScenarioFlag {
    /// The flag, `--cone`.
    pub flag: &'static str,
    field: Field,
}

/// Where a flag's field is declared: a quantity of the core's declaration, or the spring (a
/// name or a stiffness, declared as its key).
enum Field {
    Declared(&'static Quantity),
    Spring,
}

impl ScenarioFlag {
    /// The scenario field's dotted key, `nose.beta_deg`.
    pub fn field(&self) -> &'static str {
        match self.field {
            Field::Declared(q) => q.key,
            Field::Spring => SPRING_KEY,
        }
    }
}

/// Every flag that sets a scenario field, and the field.
pub static SCENARIO_FLAGS: [ScenarioFlag; 8] = [
    flag("--cone", Field::Declared(&BETA)),
    flag("--spring", Field::Spring),
    flag("--damping", Field::Declared(&DAMPING)),
    flag("--speed", Field::Declared(&SPEED)),
    flag("--height", Field::Declared(&HEIGHT)),
    flag("--duration", Field::Declared(&DURATION)),
    flag("--diameter", Field::Declared(&DIAMETER)),
    flag("--h-body", Field::Declared(&BODY_LENGTH)),
];

const fn flag(flag: &'static str, field: Field) -> ScenarioFlag {
    ScenarioFlag { flag, field }
}

/// The field `flag` sets (`--cone` gives `nose.beta_deg`).
///
/// # Panics
/// When `flag` is not in [`SCENARIO_FLAGS`]: a command asks only for its own flags.
pub fn field_of(flag: &str) -> &'static str {
    SCENARIO_FLAGS
        .iter()
        .find(|f| f.flag == flag)
        .map(ScenarioFlag::field)
        .unwrap_or_else(|| panic!("{flag} sets no scenario field"))
}

/// The flag that set `field` (an element of a per-link field, `projectile.damping[2]`, counts
/// as the field), among the flags that `given` says the command line gave; none when no given
/// flag sets it.
pub fn flag_of(field: &str, given: impl Fn(&str) -> bool) -> Option<&'static str> {
    let field = field.split('[').next().unwrap_or("");
    SCENARIO_FLAGS
        .iter()
        .find(|f| f.field() == field && given(f.flag))
        .map(|f| f.flag)
}

/// The error `e` of building a scenario (or a nose) from the flags, starting with the flag that
/// set the field it is about, when `given` says the command line gave that flag.
pub fn name_the_flag(e: gannet_core::Error, given: impl Fn(&str) -> bool) -> anyhow::Error {
    let field = match &e {
        gannet_core::Error::Invalid(p) => p.field.as_str(),
        _ => "",
    };
    match flag_of(field, given) {
        Some(flag) => anyhow::anyhow!("{flag}: {e}"),
        None => e.into(),
    }
}

/// A number on the command line: what clap says when it is not one.
pub fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse()
        .map_err(|_| "not a number (allowed: a number such as 60, 2.5 or 1e-3)".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_flag_sets_its_declared_field() {
        assert_eq!(field_of("--cone"), "nose.beta_deg");
        assert_eq!(field_of("--spring"), "projectile.spring");
        assert_eq!(field_of("--speed"), "entry.speed");
        assert_eq!(
            flag_of("projectile.damping[1]", |_| true),
            Some("--damping")
        );
        assert_eq!(flag_of("nose.beta_deg", |f| f != "--cone"), None);
    }
}
