//! Messages a model's equations write in the model's own names: the core's errors, and the
//! parameters set but not used.

use super::info::ModelInfo;

/// The core's error in the model's own names: a field the core names by its quantity (and
/// element) is named by the variable declared from that quantity, `projectile.masses[0]`
/// becoming `m[1]`.
pub fn core_error(info: &ModelInfo, e: &gannet_core::Error) -> String {
    match e {
        gannet_core::Error::Invalid(p) => {
            let own = p.quantity.and_then(|q| {
                info.variables
                    .iter()
                    .find(|v| v.is(q, p.index))
                    .map(|v| v.name.as_str())
            });
            format!(
                "{} = {} is out of range: allowed {}",
                own.unwrap_or(&p.field),
                p.value,
                p.allowed
            )
        }
        other => other.to_string(),
    }
}

/// The warnings for the parameters `refs` that were set away from their start values although
/// a switch makes the model ignore them (`why`: which switch, and what the model takes instead).
/// A value equal to `used(vr)`, what the model takes instead, is no surprise and not warned of.
pub fn ignored(
    info: &ModelInfo,
    values: &[f64],
    refs: impl IntoIterator<Item = usize>,
    used: impl Fn(usize) -> Option<f64>,
    why: &str,
) -> Vec<String> {
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    refs.into_iter()
        .filter(|&vr| {
            let v = values[vr];
            info.variables[vr].start.is_some_and(|s| !same(v, s))
                && used(vr).is_none_or(|u| !same(v, u))
        })
        .map(|vr| {
            format!(
                "{} = {} is not used: {why}",
                info.variables[vr].name,
                gannet_core::quantity::number(values[vr])
            )
        })
        .collect()
}
