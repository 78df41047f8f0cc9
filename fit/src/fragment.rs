//! `fit.toml`: the fitted law as a scenario fragment that the core's scenario reader accepts.
//!
//! It is the experiment's base scenario with the fitted and fixed fields set, and all four of
//! the law's fit values written in `[nose.fit]`: a scenario that gives them no longer uses the
//! paper's polynomials. Its `[entry]` is the first trial's (the base's trials differ in it, and
//! a scenario needs one to run or to be packaged as an FMU): each use overrides it with its own
//! (`gannet simulate --height`).

use gannet_core::scenario::Scenario;

use crate::error::Result;
use crate::parameters::{
    added_mass_coefficient, decay, drag_coefficient, peak_depth_ratio, set_field,
};

/// The fragment's TOML text: `base` with the first trial's `entry`, `fields` set and the law's
/// fit values of the fitted `scenario`; `header` becomes comment lines on top.
pub fn fragment(
    base: &toml::Table,
    entry: Option<&toml::Value>,
    fields: &[(String, f64)],
    scenario: &Scenario,
    header: &[String],
) -> Result<String> {
    let mut t = base.clone();
    if let Some(e) = entry {
        t.insert("entry".into(), e.clone());
    }
    for (f, v) in fields {
        set_field(&mut t, f, *v)?;
    }
    let fits = scenario.projectile.law().fits();
    for (f, v) in [
        (drag_coefficient(), fits.drag_coefficient),
        (peak_depth_ratio(), fits.peak_depth_ratio),
        (added_mass_coefficient(), fits.added_mass_coefficient),
        (decay(), fits.decay),
    ] {
        set_field(&mut t, f, v)?;
    }
    let mut text: String = header.iter().map(|h| format!("# {h}\n")).collect();
    text.push_str(&toml::to_string(&t).expect("a scenario table serialises"));
    Ok(text)
}
