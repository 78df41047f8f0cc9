//! Packaging the FMUs: modelDescription.xml, the shared library renamed to the model's
//! identifier, and documentation/index.html, zipped.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use gannet_fmu::models::packages;

/// The shared library cargo built beside this executable (`deps/libgannet_fmu.so`): the CLI
/// depends on the fmu crate, whose `cdylib` is built with it.
pub fn default_library() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("locating the gannet executable")?;
    let dir = exe.parent().context("the executable has no folder")?;
    for cand in [
        dir.join("deps/libgannet_fmu.so"),
        dir.join("libgannet_fmu.so"),
        dir.join("../libgannet_fmu.so"),
    ] {
        if cand.exists() {
            return Ok(cand);
        }
    }
    bail!(
        "libgannet_fmu.so not found beside {} (run through `cargo run --release -- fmu ...`, or give --library PATH)",
        exe.display()
    )
}

/// Write `DIR/<id>.fmu` for every packaged model; returns the paths.
pub fn package(out: &Path, segments: usize, library: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let so = std::fs::read(library).with_context(|| format!("reading {}", library.display()))?;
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
        z.write_all(m.model_description().as_bytes())?;
        z.start_file(
            format!("binaries/linux64/{id}.so"),
            opts.unix_permissions(0o755),
        )?;
        z.write_all(&so)?;
        z.start_file("documentation/index.html", opts)?;
        z.write_all(m.documentation().as_bytes())?;
        z.finish()?;
        std::fs::rename(&partial, &path).with_context(|| format!("writing {}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

/// Write the checked-in `DIR/<id>/modelDescription.xml` files (N = 2).
pub fn write_descriptions(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut written = vec![];
    for m in packages(2).map_err(anyhow::Error::msg)? {
        let d = dir.join(m.identifier());
        std::fs::create_dir_all(&d)?;
        let f = d.join("modelDescription.xml");
        std::fs::write(&f, m.model_description())?;
        written.push(f);
    }
    Ok(written)
}
