//! `gannet fmu`: package WaterEntryForce.fmu and SegmentedProjectile.fmu, or the
//! SegmentedProjectile of a scenario file.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use clap::Args;
use gannet_core::quantity::number;
use gannet_fmu::models::{Design, Package, design_package};

use crate::package::{archive, check, cross, layout, library, platform};

#[derive(Debug, Args)]
pub struct FmuArgs {
    /// Output folder for WaterEntryForce.fmu and SegmentedProjectile.fmu.
    #[arg(long, value_name = "DIR", default_value = "out/fmu")]
    pub out: PathBuf,
    /// Segments of SegmentedProjectile (1 = rigid; 2 = the paper's nose and body).
    #[arg(long, value_name = "N", default_value_t = 2)]
    pub segments: usize,
    /// Instead, package SegmentedProjectile.fmu alone for this scenario file: its N, and every
    /// parameter starting as its design (the nose, the water, U0, the masses with
    /// use_prototype_masses = false, the links, the fits), its run.duration, run.rtol and
    /// run.output_interval as the default experiment. The design ships in resources/design.json.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["segments", "check", "descriptions"])]
    pub scenario: Option<PathBuf>,
    /// The shared library to ship [default: the portable build in
    /// target/x86_64-unknown-linux-gnu/release/ if there is one, else libgannet_fmu.so built
    /// beside gannet]. A library that needs a shared library beyond glibc's is refused; one that
    /// needs glibc newer than 2.17 is shipped with a warning.
    #[arg(long, value_name = "PATH")]
    pub library: Option<PathBuf>,
    /// Also carry the library of these platforms, each cross-built from gannet's source tree:
    /// `all`, or a list such as `linux64,win64,darwin64,aarch64-linux` (FMI 2.0 folders;
    /// `darwin64` is both Macs) or of FMI 3.0 platform tuples (`x86_64-windows`,
    /// `aarch64-darwin`, ...). What cross-building needs is installed by
    /// `bash scripts/install-cross.sh` [default: the x86_64 Linux library alone, not rebuilt].
    #[arg(long, value_name = "LIST", conflicts_with_all = ["library", "check", "descriptions"])]
    pub platforms: Option<String>,
    /// Refuse, instead of warning about, a library that is not portable (it needs a glibc symbol
    /// version newer than 2.17 or asks for an executable stack).
    #[arg(long)]
    pub require_portable: bool,
    /// Instead, check the binaries/linux64 libraries of these FMUs (or these shared libraries):
    /// print the symbol versions and libraries each needs; fail if one is not portable.
    #[arg(long, value_name = "FMU", num_args = 1.., conflicts_with_all = ["descriptions", "library", "require_portable"])]
    pub check: Vec<PathBuf>,
    /// Instead, write the N = 2 modelDescription.xml files into DIR/MODEL/ (the checked-in copies).
    #[arg(long, value_name = "DIR")]
    pub descriptions: Option<PathBuf>,
    /// FMI version of the FMUs: 2 (FMI 2.0) or 3 (FMI 3.0). With --descriptions both are written,
    /// 3.0 into DIR/fmi3/MODEL/.
    #[arg(long, value_name = "VERSION", default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub fmi_version: u8,
}

pub fn run(a: &FmuArgs) -> Result<()> {
    if !a.check.is_empty() {
        return check::check_fmus(&a.check);
    }
    if let Some(d) = &a.descriptions {
        for layout in layout::ALL {
            let written = archive::write_descriptions(d, layout).with_context(|| {
                format!(
                    "--descriptions {}: writing the model descriptions",
                    d.display()
                )
            })?;
            for f in written {
                crate::out!("wrote {}", f.display());
            }
        }
        return Ok(());
    }
    // The scenario is read and checked before anything else.
    let scenario = a.scenario.as_deref().map(scenario_package).transpose()?;
    // A wrong segment count is the user's to fix before anything about the library is said.
    gannet_fmu::models::packages(a.segments).map_err(anyhow::Error::msg)?;
    let libraries = match (&a.platforms, &a.library) {
        (Some(list), _) => cross::build(&platform::parse(list)?)?,
        (None, Some(l)) => archive::host_only(l),
        (None, None) => archive::host_only(&library::default_library()?),
    };
    // The cross-built Linux libraries are linked to be portable: one that is not is refused.
    let require_portable = a.require_portable || a.platforms.is_some();
    let layout = layout::for_version(a.fmi_version);
    let Some((package, notes)) = scenario else {
        let written = archive::package(&a.out, a.segments, layout, &libraries, require_portable)?;
        for f in written {
            crate::out!("wrote {}", f.display());
        }
        return Ok(());
    };
    let written =
        archive::package_models(&a.out, &[package], layout, &libraries, require_portable)?;
    for f in written {
        crate::out!("wrote {}", f.display());
    }
    for line in notes {
        crate::out!("{line}");
    }
    Ok(())
}

/// The SegmentedProjectile of the scenario `file` and what to say about it: the design packaged,
/// the default experiment, and a note for each field the FMU does not carry.
fn scenario_package(file: &Path) -> Result<(Package, Vec<String>)> {
    let spec = crate::cli::drop_args::read_scenario(file)?;
    let source = file.file_name().map_or_else(
        || file.display().to_string(),
        |f| f.to_string_lossy().into_owned(),
    );
    let (design, notes) =
        Design::from_scenario(&spec, &source).with_context(|| format!("in {}", file.display()))?;
    let e = design.experiment;
    let mut lines = vec![
        format!(
            "SegmentedProjectile of {} segment(s) from {}: every parameter starts as the scenario's (use_prototype_masses = {}, use_paper_fit = {})",
            design.segments(),
            file.display(),
            design.use_prototype_masses,
            design.fits.is_none()
        ),
        format!(
            "DefaultExperiment: stopTime {} s (run.duration), tolerance {} (run.rtol), stepSize {} s (run.output_interval)",
            number(e.stop),
            number(e.tolerance),
            number(e.step)
        ),
    ];
    lines.extend(notes.into_iter().map(|n| format!("note: {n}")));
    let package = design_package(design).map_err(|e| anyhow!("in {}: {e}", file.display()))?;
    Ok((package, lines))
}
