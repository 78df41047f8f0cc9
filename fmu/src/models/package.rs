//! What goes into one .fmu archive, for the packager.

use super::registry::{
    MAX_SEGMENTS, segmented_projectile, segmented_projectile_of, water_entry_force,
};
use super::segmented_projectile::Design;
use super::segmented_projectile::design::RESOURCE;
use crate::description::{self, FmiVersion};
use crate::model::Model;

/// What goes into one .fmu archive: its model and, for the projectile, its segment count and
/// the design it was packaged from, if not the default.
pub struct Package {
    /// The model, its parameters starting as the FMU declares them.
    pub model: Box<dyn Model>,
    /// The projectile's segment count; `None` for the force law.
    pub segments: Option<usize>,
    /// The design the projectile was packaged from, written to `resources/`.
    pub design: Option<Design>,
}

impl Package {
    /// Its FMI 2.0 modelDescription.xml.
    pub fn model_description(&self) -> String {
        self.model_description_of(FmiVersion::Fmi2)
    }

    /// Its modelDescription.xml for FMI `version`.
    pub fn model_description_of(&self, version: FmiVersion) -> String {
        description::write(version, self.model.info(), self.segments)
    }

    /// Its FMI 2.0 documentation/index.html.
    pub fn documentation(&self) -> String {
        self.documentation_of(FmiVersion::Fmi2)
    }

    /// Its documentation/index.html for FMI `version`.
    pub fn documentation_of(&self, version: FmiVersion) -> String {
        description::documentation_of(version, self.model.info(), self.segments)
    }

    /// Its `modelIdentifier`: the FMU's and the binary's name.
    pub fn identifier(&self) -> &'static str {
        self.model.info().identifier
    }
    /// The files of the FMU's `resources/` folder: (name, contents).
    pub fn resources(&self) -> Vec<(String, String)> {
        self.design
            .iter()
            .map(|d| (RESOURCE.to_string(), d.to_json()))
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
