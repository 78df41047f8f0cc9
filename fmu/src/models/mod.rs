//! The models this binary carries, each in two small files: its variables and its equations.

mod fits;
pub mod segmented_projectile;
pub mod water_entry_force;

use std::path::{Path, PathBuf};

use crate::description;
use crate::model::{DefaultExperiment, Model};
pub use segmented_projectile::Design;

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

/// The whole projectile, its parameters starting as `design`.
pub fn segmented_projectile_of(design: &Design) -> Box<dyn Model> {
    Box::new(segmented_projectile::SegmentedProjectile::with_design(
        design,
    ))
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
    let foreign = || {
        format!(
            "{guid} does not match this binary's models (is modelDescription.xml from another build?)"
        )
    };
    let rest = guid
        .strip_prefix("{gannet-")
        .and_then(|r| r.strip_suffix('}'))
        .ok_or_else(foreign)?;
    let (model, segments) = if let Some(r) = rest.strip_prefix("SegmentedProjectile-N") {
        let n: usize = r
            .split('-')
            .next()
            .and_then(|n| n.parse().ok())
            .filter(|n| (1..=MAX_SEGMENTS).contains(n))
            .ok_or_else(foreign)?;
        let design = match resources {
            Some(dir) => Design::read(dir)?,
            None => None,
        };
        match design {
            Some(d) if d.segments() != n => {
                return Err(format!(
                    "{guid} is an FMU of {n} segments, but resources/{} holds a design of {}",
                    segmented_projectile::design::RESOURCE,
                    d.segments()
                ));
            }
            Some(d) => {
                let m = segmented_projectile_of(&d);
                if description::guid(m.info(), Some(n)) != guid {
                    return Err(format!(
                        "{guid} is not the GUID of the design in resources/{} (was one of them edited, or is it from another build?)",
                        segmented_projectile::design::RESOURCE
                    ));
                }
                return Ok(m);
            }
            None => (segmented_projectile(n), Some(n)),
        }
    } else if rest.starts_with("WaterEntryForce-") {
        (water_entry_force(), None)
    } else {
        return Err(foreign());
    };
    if description::guid(model.info(), segments) == guid {
        return Ok(model);
    }
    let hint = match (segments, resources) {
        (Some(_), Some(dir)) => format!(
            "; an FMU packaged from a scenario holds its design in resources/{}, not found in {}",
            segmented_projectile::design::RESOURCE,
            dir.display()
        ),
        (Some(_), None) => format!(
            "; an FMU packaged from a scenario holds its design in resources/{}, and the host gave no resource location",
            segmented_projectile::design::RESOURCE
        ),
        (None, _) => String::new(),
    };
    Err(foreign() + &hint)
}

/// The local folder a host's resource location names: an FMI 2.0 `fmuResourceLocation` URI
/// (`file:///path`, `file://localhost/path`, `file:/path`, percent-encoded) or an FMI 3.0
/// `resourcePath` (a path); `None` for anything else (an empty string, another scheme).
pub fn resource_folder(location: &str) -> Option<PathBuf> {
    if location.is_empty() {
        return None;
    }
    let Some(rest) = location.strip_prefix("file:") else {
        return (!location.contains("://")).then(|| PathBuf::from(location));
    };
    let path = match rest.strip_prefix("//") {
        Some(r) => r.strip_prefix("localhost").unwrap_or(r),
        None => rest,
    };
    if !path.starts_with('/') {
        return None;
    }
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match (
            bytes[i],
            bytes.get(i + 1).copied().and_then(hex),
            bytes.get(i + 2).copied().and_then(hex),
        ) {
            (b'%', Some(h), Some(l)) => {
                out.push((h * 16 + l) as u8);
                i += 3;
            }
            (b, _, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    use std::os::unix::ffi::OsStringExt;
    Some(PathBuf::from(std::ffi::OsString::from_vec(out)))
}

/// What goes into one .fmu archive: its model and, for the projectile, its segment count and
/// the design it was packaged from, if not the default.
pub struct Package {
    pub model: Box<dyn Model>,
    pub segments: Option<usize>,
    pub design: Option<Design>,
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
    /// The files of the FMU's `resources/` folder: (name, contents).
    pub fn resources(&self) -> Vec<(String, String)> {
        self.design
            .iter()
            .map(|d| {
                (
                    segmented_projectile::design::RESOURCE.to_string(),
                    d.to_json(),
                )
            })
            .collect()
    }
}

/// The projectile FMU of `design`: its N, and its parameters starting as the design.
pub fn design_package(design: Design) -> Result<Package, String> {
    let n = design.segments();
    check_segments(n)?;
    Ok(Package {
        model: segmented_projectile_of(&design),
        segments: Some(n),
        design: Some(design),
    })
}

fn check_segments(segments: usize) -> Result<(), String> {
    if segments == 0 || segments > MAX_SEGMENTS {
        return Err(format!(
            "segments = {segments} is out of range: allowed 1..={MAX_SEGMENTS} (an FMU's \
             modelDescription lists some 7 kB of variables a segment, which FMI tools read whole)"
        ));
    }
    Ok(())
}

/// The FMUs gannet packages: the force law, and the projectile of `segments` segments.
pub fn packages(segments: usize) -> Result<Vec<Package>, String> {
    check_segments(segments)?;
    Ok(vec![
        Package {
            model: water_entry_force(),
            segments: None,
            design: None,
        },
        Package {
            model: segmented_projectile(segments),
            segments: Some(segments),
            design: None,
        },
    ])
}
