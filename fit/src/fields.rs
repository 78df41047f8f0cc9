//! The free and fixed fields of a fit, checked against an experiment before anything is fitted.

use crate::error::{Result, input};
use crate::experiment::{Experiment, core_message};
use crate::parameters::{FreeParameter, set_field};

/// Refuse a field both free and fixed or free twice, a field the trials each set their own way,
/// and a value the core refuses: each field is set on the first trial's scenario (a free one at
/// the middle of its bounds), which must build. Errors name the flag as `gannet fit` spells it.
pub fn check_fields(
    exp: &Experiment,
    free: &[FreeParameter],
    fixed: &[(String, f64)],
) -> Result<()> {
    check_distinct(free, fixed)?;
    let given = free.iter().map(|p| {
        let shown = format!("--vary {}={}..{}", p.field, p.lower, p.upper);
        (shown, &p.field, p.middle())
    });
    let held = fixed.iter().map(|(f, v)| (format!("--fix {f}={v}"), f, *v));
    for (flag, field, value) in given.chain(held) {
        let per_trial = exp.trials.iter().any(|t| {
            t.settings
                .iter()
                .any(|(k, _)| k == field || k.starts_with(&format!("{field}.")))
        });
        if per_trial {
            return Err(input(format!(
                "{flag}: {} sets {field} for each trial (allowed: a field the trials share)",
                exp.path.display()
            )));
        }
        let mut table = exp.trial_table(0)?;
        set_field(&mut table, field, value).map_err(|e| input(format!("{flag}: {e}")))?;
        gannet_core::scenario::ScenarioSpec::from_table(table)
            .and_then(|s| s.build())
            .map_err(|e| input(format!("{flag}: {}", core_message(&e))))?;
    }
    Ok(())
}

/// Refuse a field both free and fixed, or free twice.
fn check_distinct(free: &[FreeParameter], fixed: &[(String, f64)]) -> Result<()> {
    for (i, p) in free.iter().enumerate() {
        if free[..i].iter().any(|q| q.field == p.field) {
            return Err(input(format!("--vary {}: given twice", p.field)));
        }
        if fixed.iter().any(|(f, _)| *f == p.field) {
            return Err(input(format!(
                "{}: both free (--vary or the default set) and fixed (--fix)",
                p.field
            )));
        }
    }
    Ok(())
}
