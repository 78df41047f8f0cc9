//! The models this binary carries, each in two small files: its variables and its equations.

pub mod segmented_projectile;
pub mod water_entry_force;

use crate::description;
use crate::model::{DefaultExperiment, Model};

/// The default experiment of both models: the paper's 0.1 s impulse window at the core's
/// tolerance, output every 100 us. fmpy samples at most 1000 points by default (it doubles a
/// co-simulation's stepSize until they fit, and gives model exchange 10^(round(log10 stop) - 3)
/// s), so 1e-4 s is what both of its interfaces use.
pub const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start: 0.0,
    stop: 0.1,
    tolerance: 1e-7,
    step: 1e-4,
};

/// The force law alone, for a host multibody code.
pub fn water_entry_force() -> Box<dyn Model> {
    Box::new(water_entry_force::WaterEntryForce::new())
}

/// The whole projectile of `segments` segments (1 = rigid).
pub fn segmented_projectile(segments: usize) -> Box<dyn Model> {
    Box::new(segmented_projectile::SegmentedProjectile::new(segments))
}

/// Largest segment count the packager accepts. The modelDescription lists some ten variables a
/// segment, each with its dependencies, which FMI tools read whole: some 7 kB a segment, 70 MB at
/// this limit. The core itself runs chains up to [`gannet_core::parameters::MAX_SEGMENTS`].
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

/// What goes into one .fmu archive: its model and, for the projectile, its segment count.
pub struct Package {
    pub model: Box<dyn Model>,
    pub segments: Option<usize>,
}

impl Package {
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

/// The FMUs gannet packages: the force law, and the projectile of `segments` segments.
pub fn packages(segments: usize) -> Result<Vec<Package>, String> {
    if segments == 0 || segments > MAX_SEGMENTS {
        return Err(format!(
            "segments = {segments} is out of range: allowed 1..={MAX_SEGMENTS} (an FMU's \
             modelDescription lists some 7 kB of variables a segment, which FMI tools read whole)"
        ));
    }
    Ok(vec![
        Package {
            model: water_entry_force(),
            segments: None,
        },
        Package {
            model: segmented_projectile(segments),
            segments: Some(segments),
        },
    ])
}
