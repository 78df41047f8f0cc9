//! The models this binary carries, each in two small files: its variables and its equations.

pub mod segmented_projectile;
pub mod water_entry_force;

use crate::description;
use crate::model::Model;

/// The force law alone, for a host multibody code.
pub fn water_entry_force() -> Box<dyn Model> {
    Box::new(water_entry_force::WaterEntryForce::new())
}

/// The whole projectile of `segments` segments (1 = rigid).
pub fn segmented_projectile(segments: usize) -> Box<dyn Model> {
    Box::new(segmented_projectile::SegmentedProjectile::new(segments))
}

/// Largest segment count the packager accepts.
pub const MAX_SEGMENTS: usize = 10_000;

/// The model a GUID names, if this binary generates the same GUID for it.
pub fn from_guid(guid: &str) -> Option<Box<dyn Model>> {
    let rest = guid.strip_prefix("{gannet-")?.strip_suffix('}')?;
    let model = if let Some(r) = rest.strip_prefix("SegmentedProjectile-N") {
        let n: usize = r.split('-').next()?.parse().ok()?;
        if n == 0 || n > MAX_SEGMENTS {
            return None;
        }
        (segmented_projectile(n), Some(n))
    } else if rest.starts_with("WaterEntryForce-") {
        (water_entry_force(), None)
    } else {
        return None;
    };
    (description::guid(model.0.info(), model.1) == guid).then_some(model.0)
}

/// Map the core's field names (scenario paths) to the FMU's variable names.
pub(crate) fn fmu_field(core: &str) -> &str {
    match core {
        "nose.beta_deg" => "beta_deg",
        "nose.diameter" => "d",
        "nose.h_body" => "h_body",
        "water.rho" => "rho",
        "water.g" => "g",
        "nose.fit.drag_coefficient" => "C_ds",
        "nose.fit.peak_depth_ratio" => "Lp_over_h",
        "nose.fit.added_mass_coefficient" => "k_added_mass",
        "nose.fit.decay" => "tau",
        "entry.speed" => "U0",
        other => other,
    }
}

/// The core's error, in the FMU's names (`projectile.masses[0]` becomes `m[1]`).
pub(crate) fn fmu_error(e: &gannet_core::Error) -> String {
    match e {
        gannet_core::Error::Invalid(p) => {
            let field = if let Some(i) = p.field.strip_prefix("projectile.masses[") {
                format!(
                    "m[{}]",
                    i.trim_end_matches(']')
                        .parse::<usize>()
                        .map_or(0, |i| i + 1)
                )
            } else if let Some(i) = p.field.strip_prefix("projectile.stiffness[") {
                format!(
                    "k[{}]",
                    i.trim_end_matches(']')
                        .parse::<usize>()
                        .map_or(0, |i| i + 1)
                )
            } else if let Some(i) = p.field.strip_prefix("projectile.damping[") {
                format!(
                    "c[{}]",
                    i.trim_end_matches(']')
                        .parse::<usize>()
                        .map_or(0, |i| i + 1)
                )
            } else {
                fmu_field(&p.field).to_string()
            };
            format!(
                "{field} = {} is out of range: allowed {}",
                p.value, p.allowed
            )
        }
        other => other.to_string(),
    }
}

/// A model as shipped: the model and, for the projectile, its segment count.
pub struct Shipped {
    pub model: Box<dyn Model>,
    pub segments: Option<usize>,
}

impl Shipped {
    pub fn model_description(&self) -> String {
        description::model_description(self.model.info(), self.segments)
    }
    pub fn documentation(&self) -> String {
        description::documentation(self.model.info(), self.segments)
    }
    pub fn identifier(&self) -> &'static str {
        self.model.info().identifier
    }
}

/// The shipped FMUs: the force law, and the projectile of `segments` segments.
pub fn shipped(segments: usize) -> Result<Vec<Shipped>, String> {
    if segments == 0 || segments > MAX_SEGMENTS {
        return Err(format!(
            "segments = {segments} is out of range: allowed 1..={MAX_SEGMENTS}"
        ));
    }
    Ok(vec![
        Shipped {
            model: water_entry_force(),
            segments: None,
        },
        Shipped {
            model: segmented_projectile(segments),
            segments: Some(segments),
        },
    ])
}
