//! The models this binary carries, by name and by GUID: a host's GUID (or FMI 3.0 instantiation
//! token) names the model it instantiates.

use std::path::Path;

use super::segmented_projectile::design::RESOURCE;
use super::segmented_projectile::{Design, SegmentedProjectile};
use super::water_entry_force::WaterEntryForce;
use crate::description;
use crate::model::Model;

/// The force law alone, for a host multibody code.
pub fn water_entry_force() -> Box<dyn Model> {
    Box::new(WaterEntryForce::new())
}

/// The whole projectile of `segments` segments (1 = rigid).
pub fn segmented_projectile(segments: usize) -> Box<dyn Model> {
    Box::new(SegmentedProjectile::new(segments))
}

/// The whole projectile, its parameters starting as `design`.
pub fn segmented_projectile_of(design: &Design) -> Box<dyn Model> {
    Box::new(SegmentedProjectile::with_design(design))
}

/// Largest segment count the packager accepts. The modelDescription lists some ten variables a
/// segment, each with its dependencies, which FMI tools read whole: some 7 kB a segment, 70 MB at
/// this limit. The core itself runs chains up to [`gannet_core::parameters::MAX_SEGMENTS`].
pub const MAX_SEGMENTS: usize = 10_000;

/// The model a GUID names, if this binary generates the same GUID for it with its default
/// start values.
pub fn from_guid(guid: &str) -> Option<Box<dyn Model>> {
    from_token(guid, None).ok()
}

/// The model a GUID (or FMI 3.0 instantiation token) names, for an FMU whose `resources/` folder
/// is `resources`: the projectile's start values are the design there (`resources/design.json`,
/// [`Design::read`]) when the FMU holds one, else the default. Refused, saying why, unless this
/// binary generates the same GUID for that model.
pub fn from_token(guid: &str, resources: Option<&Path>) -> Result<Box<dyn Model>, String> {
    let rest = guid
        .strip_prefix("{gannet-")
        .and_then(|r| r.strip_suffix('}'))
        .ok_or_else(|| foreign(guid))?;
    let (model, segments) = if let Some(r) = rest.strip_prefix("SegmentedProjectile-N") {
        let n: usize = r
            .split('-')
            .next()
            .and_then(|n| n.parse().ok())
            .filter(|n| (1..=MAX_SEGMENTS).contains(n))
            .ok_or_else(|| foreign(guid))?;
        let design = match resources {
            Some(dir) => Design::read(dir)?,
            None => None,
        };
        match design {
            Some(d) => return designed_projectile(guid, n, &d),
            None => (segmented_projectile(n), Some(n)),
        }
    } else if rest.starts_with("WaterEntryForce-") {
        (water_entry_force(), None)
    } else {
        return Err(foreign(guid));
    };
    if description::guid(model.info(), segments) == guid {
        return Ok(model);
    }
    Err(foreign(guid) + &design_hint(segments, resources))
}

/// The refusal of a GUID that no model of this binary has.
fn foreign(guid: &str) -> String {
    format!(
        "{guid} does not match this binary's models (is modelDescription.xml from another build?)"
    )
}

/// The projectile of the design `d` found in the FMU's resources, if the `guid` of `n` segments
/// is its own.
fn designed_projectile(guid: &str, n: usize, d: &Design) -> Result<Box<dyn Model>, String> {
    if d.segments() != n {
        return Err(format!(
            "{guid} is an FMU of {n} segments, but resources/{} holds a design of {}",
            RESOURCE,
            d.segments()
        ));
    }
    let m = segmented_projectile_of(d);
    if description::guid(m.info(), Some(n)) != guid {
        return Err(format!(
            "{guid} is not the GUID of the design in resources/{} (was one of them edited, or is it from another build?)",
            RESOURCE
        ));
    }
    Ok(m)
}

/// Why a projectile's GUID may not match: its design was not found where the host pointed.
fn design_hint(segments: Option<usize>, resources: Option<&Path>) -> String {
    match (segments, resources) {
        (Some(_), Some(dir)) => format!(
            "; an FMU packaged from a scenario holds its design in resources/{}, not found in {}",
            RESOURCE,
            dir.display()
        ),
        (Some(_), None) => format!(
            "; an FMU packaged from a scenario holds its design in resources/{}, and the host gave no resource location",
            RESOURCE
        ),
        (None, _) => String::new(),
    }
}
