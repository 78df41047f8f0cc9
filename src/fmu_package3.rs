//! The FMI 3.0 FMUs' layout: the 3.0 modelDescription.xml, the same shared library as the FMI
//! 2.0 FMUs in `binaries/x86_64-linux/`, and documentation/index.html; one archive per model
//! offers model exchange and co-simulation. The archive is written by
//! [`crate::fmu_package::package_models`].

use gannet_fmu::description3;
use gannet_fmu::models::Package;

use crate::fmu_package::Layout;

fn description(m: &Package) -> String {
    description3::model_description(m.model.info(), m.segments)
}

fn documentation(m: &Package) -> String {
    m.documentation().replace(
        "FMI 2.0 model exchange and co-simulation",
        "FMI 3.0 model exchange and co-simulation (instantiation token as the GUID)",
    )
}

/// FMI 3.0: `binaries/x86_64-linux`, [`description3::model_description`]; the checked-in
/// descriptions in `fmi3/`.
pub const FMI3: Layout = Layout {
    binaries: "binaries/x86_64-linux",
    descriptions: "fmi3",
    description,
    documentation,
};
