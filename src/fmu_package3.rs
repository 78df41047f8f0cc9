//! Packaging the FMI 3.0 FMUs: the 3.0 modelDescription.xml, the same shared library as the
//! FMI 2.0 FMUs in `binaries/x86_64-linux/`, and documentation/index.html, zipped. One archive
//! per model offers model exchange and co-simulation.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use gannet_fmu::description3;
use gannet_fmu::models::{Package, packages};

fn description(m: &Package) -> String {
    description3::model_description(m.model.info(), m.segments)
}

/// Write `DIR/<id>.fmu` (FMI 3.0) for every packaged model; returns the paths.
pub fn package(
    out: &Path,
    segments: usize,
    library: &Path,
    require_portable: bool,
) -> Result<Vec<PathBuf>> {
    let so = std::fs::read(library).with_context(|| format!("reading {}", library.display()))?;
    crate::fmu_package::check_library(library, &so, require_portable)?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut written = vec![];
    for m in packages(segments).map_err(|e| anyhow::anyhow!("--{e}"))? {
        let id = m.identifier();
        let path = out.join(format!("{id}.fmu"));
        // Written beside and renamed into place: a reader never sees half an FMU.
        let partial = out.join(format!(".{id}.fmu.partial"));
        let file = std::fs::File::create(&partial)
            .with_context(|| format!("writing {}", partial.display()))?;
        let mut z = zip::ZipWriter::new(file);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        z.start_file("modelDescription.xml", opts)?;
        z.write_all(description(&m).as_bytes())?;
        z.start_file(
            format!("binaries/x86_64-linux/{id}.so"),
            opts.unix_permissions(0o755),
        )?;
        z.write_all(&so)?;
        z.start_file("documentation/index.html", opts)?;
        let doc = m.documentation().replace(
            "FMI 2.0 model exchange and co-simulation",
            "FMI 3.0 model exchange and co-simulation (instantiation token as the GUID)",
        );
        z.write_all(doc.as_bytes())?;
        z.finish()?;
        std::fs::rename(&partial, &path).with_context(|| format!("writing {}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

/// Write the checked-in `DIR/fmi3/<id>/modelDescription.xml` files (N = 2).
pub fn write_descriptions(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut written = vec![];
    for m in packages(2).map_err(anyhow::Error::msg)? {
        let d = dir.join("fmi3").join(m.identifier());
        std::fs::create_dir_all(&d)?;
        let f = d.join("modelDescription.xml");
        std::fs::write(&f, description(&m))?;
        written.push(f);
    }
    Ok(written)
}
