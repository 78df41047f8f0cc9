//! The FMU archive, written the same way for every FMI version: modelDescription.xml, the
//! shared library renamed to the model's identifier, documentation/index.html and the model's
//! resources, zipped; what differs between the versions is the [`Layout`] it is given.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use gannet_fmu::models::{Package, packages};

use super::layout::Layout;
use super::library::check_library;

/// One file of an FMU archive: its path inside the archive and its bytes.
pub struct Entry<'a> {
    pub path: String,
    pub bytes: std::borrow::Cow<'a, [u8]>,
    /// Unix permissions 0755 (the shared library), else the default.
    pub executable: bool,
}

/// Write `DIR/<id>.fmu` holding `entries`, deflated; its path. Written beside and renamed
/// into place: a reader never sees half an FMU.
pub fn write_archive(out: &Path, id: &str, entries: &[Entry]) -> Result<PathBuf> {
    let path = out.join(format!("{id}.fmu"));
    let partial = out.join(format!(".{id}.fmu.partial"));
    let file = std::fs::File::create(&partial)
        .with_context(|| format!("writing {}", partial.display()))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for e in entries {
        let o = if e.executable {
            opts.unix_permissions(0o755)
        } else {
            opts
        };
        z.start_file(e.path.as_str(), o)?;
        z.write_all(&e.bytes)?;
    }
    z.finish()?;
    std::fs::rename(&partial, &path).with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

/// Write `DIR/<id>.fmu` for every model of `models` in the `layout` of its FMI version, with
/// the library at `library` (checked first: refused if it needs a library beyond glibc's, or
/// is not portable and `require_portable`); the paths.
pub fn package_models(
    out: &Path,
    models: &[Package],
    layout: &Layout,
    library: &Path,
    require_portable: bool,
) -> Result<Vec<PathBuf>> {
    let so = std::fs::read(library).with_context(|| format!("reading {}", library.display()))?;
    check_library(library, &so, require_portable)?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut written = vec![];
    for m in models {
        let id = m.identifier();
        let text = |path: &str, s: String| Entry {
            path: path.to_string(),
            bytes: s.into_bytes().into(),
            executable: false,
        };
        let mut entries = vec![
            text("modelDescription.xml", (layout.description)(m)),
            Entry {
                path: format!("{}/{id}.so", layout.binaries),
                bytes: so.as_slice().into(),
                executable: true,
            },
            text("documentation/index.html", (layout.documentation)(m)),
        ];
        for (name, contents) in m.resources() {
            entries.push(text(&format!("resources/{name}"), contents));
        }
        written.push(write_archive(out, id, &entries)?);
    }
    Ok(written)
}

/// Write `DIR/<id>.fmu` for every packaged model of `segments` segments in the `layout` of an
/// FMI version; the paths. Warns when the library is not portable (refuses it when
/// `require_portable`), and refuses one that needs a library beyond glibc's.
pub fn package(
    out: &Path,
    segments: usize,
    layout: &Layout,
    library: &Path,
    require_portable: bool,
) -> Result<Vec<PathBuf>> {
    let models = packages(segments).map_err(|e| anyhow::anyhow!("--{e}"))?;
    package_models(out, &models, layout, library, require_portable)
}

/// Write the checked-in `DIR/<layout.descriptions>/<id>/modelDescription.xml` files (N = 2).
pub fn write_descriptions(dir: &Path, layout: &Layout) -> Result<Vec<PathBuf>> {
    let mut written = vec![];
    for m in packages(2).map_err(anyhow::Error::msg)? {
        let d = dir.join(layout.descriptions).join(m.identifier());
        std::fs::create_dir_all(&d)?;
        let f = d.join("modelDescription.xml");
        std::fs::write(&f, (layout.description)(&m))?;
        written.push(f);
    }
    Ok(written)
}
