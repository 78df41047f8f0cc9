//! What differs between the FMI versions' archives, as data: the folder of the shared library,
//! where the checked-in descriptions go, and how the description and the documentation are
//! written from a model's declaration. FMI 2.0 ships `binaries/linux64` (and, for other
//! platforms, the folders of [`super::platform`]); FMI 3.0 the same shared library in
//! `binaries/x86_64-linux/` (and the other platform tuples), its own modelDescription.xml, and
//! one archive per model that offers model exchange and co-simulation. The archive is written
//! by [`super::archive::package_models`] for both.

use gannet_fmu::description3;
use gannet_fmu::models::Package;

use super::platform::Platform;

/// What differs between the FMI versions' archives: the folder of the binary and how the
/// description and the documentation are written from a model's declaration.
pub struct Layout {
    /// The folder below `binaries/` of a platform's `<id>.<ext>`.
    pub folder: fn(&Platform) -> &'static str,
    /// Where the checked-in descriptions of this version go below the descriptions folder.
    pub descriptions: &'static str,
    /// The modelDescription.xml of a model.
    pub description: fn(&Package) -> String,
    /// The documentation/index.html of a model.
    pub documentation: fn(&Package) -> String,
}

/// FMI 2.0: `binaries/linux64` (and the other FMI 2.0 folders of [`Platform`]),
/// [`Package::model_description`].
pub const FMI2: Layout = Layout {
    folder: |p| p.fmi2,
    descriptions: "",
    description: Package::model_description,
    documentation: Package::documentation,
};

fn description3(m: &Package) -> String {
    description3::model_description(m.model.info(), m.segments)
}

fn documentation3(m: &Package) -> String {
    m.documentation().replace(
        "FMI 2.0 model exchange and co-simulation",
        "FMI 3.0 model exchange and co-simulation (instantiation token as the GUID)",
    )
}

/// FMI 3.0: `binaries/x86_64-linux` (and the other platform tuples),
/// [`description3::model_description`]; the checked-in
/// descriptions in `fmi3/`.
pub const FMI3: Layout = Layout {
    folder: |p| p.fmi3,
    descriptions: "fmi3",
    description: description3,
    documentation: documentation3,
};

/// Every FMI version's layout, oldest first: `gannet fmu --descriptions` writes each.
pub const ALL: [&Layout; 2] = [&FMI2, &FMI3];

/// The layout of FMI version `major` (2 or 3; `gannet fmu --fmi-version` allows no other):
/// FMI 3.0 for 3, else FMI 2.0.
pub fn for_version(major: u8) -> &'static Layout {
    match major {
        3 => &FMI3,
        _ => &FMI2,
    }
}
