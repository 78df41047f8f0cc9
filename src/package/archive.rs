//! The FMU archive, written the same way for every FMI version: modelDescription.xml, the
//! shared library of each platform renamed to the model's identifier, documentation/index.html
//! and the model's resources, zipped; what differs between the versions is the [`Layout`] it is
//! given.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use gannet_fmu::models::{Package, packages};

use super::binary::universal;
use super::layout::Layout;
use super::library::check_library;
use super::platform::{LINUX64, Platform};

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

/// A library to ship: its platform and its file.
pub type Library = (&'static Platform, PathBuf);

/// The host's library alone (x86_64 Linux), as `gannet fmu` ships it by default.
pub fn host_only(library: &Path) -> Vec<Library> {
    vec![(&LINUX64, library.to_path_buf())]
}

/// One file of `binaries/`: its folder, the extension of `<id>.EXT`, its bytes.
struct Binary {
    folder: &'static str,
    extension: &'static str,
    bytes: Vec<u8>,
}

/// The files of `binaries/` in `layout` for `libraries`, each read and checked first (refused
/// if its platform would not load it, or a Linux one that is not portable when
/// `require_portable`): one a folder, the macOS libraries that share FMI 2.0's `darwin64` as
/// one universal file.
fn binaries(layout: &Layout, libraries: &[Library], require_portable: bool) -> Result<Vec<Binary>> {
    let mut out: Vec<(Binary, Vec<Vec<u8>>)> = vec![];
    for (platform, path) in libraries {
        let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
        check_library(platform, path, &bytes, require_portable)?;
        let folder = (layout.folder)(platform);
        match out.iter_mut().find(|(b, _)| b.folder == folder) {
            Some((_, slices)) => slices.push(bytes),
            None => out.push((
                Binary {
                    folder,
                    extension: platform.extension,
                    bytes: vec![],
                },
                vec![bytes],
            )),
        }
    }
    out.into_iter()
        .map(|(mut b, slices)| {
            let slices: Vec<&[u8]> = slices.iter().map(Vec::as_slice).collect();
            b.bytes = match slices[..] {
                [one] => one.to_vec(),
                _ if b.extension == "dylib" => universal(&slices)?,
                _ => bail!("two libraries for binaries/{}", b.folder),
            };
            Ok(b)
        })
        .collect()
}

/// Write `DIR/<id>.fmu` for every model of `models` in the `layout` of its FMI version, with
/// the `libraries` of its platforms (checked first: refused if a platform would not load one,
/// or a Linux one is not portable and `require_portable`); the paths.
pub fn package_models(
    out: &Path,
    models: &[Package],
    layout: &Layout,
    libraries: &[Library],
    require_portable: bool,
) -> Result<Vec<PathBuf>> {
    let binaries = binaries(layout, libraries, require_portable)?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut written = vec![];
    for m in models {
        let id = m.identifier();
        let text = |path: &str, s: String| Entry {
            path: path.to_string(),
            bytes: s.into_bytes().into(),
            executable: false,
        };
        let mut entries = vec![text("modelDescription.xml", (layout.description)(m))];
        entries.extend(binaries.iter().map(|b| Entry {
            path: format!("binaries/{}/{id}.{}", b.folder, b.extension),
            bytes: b.bytes.as_slice().into(),
            executable: true,
        }));
        entries.push(text("documentation/index.html", (layout.documentation)(m)));
        for (name, contents) in m.resources() {
            entries.push(text(&format!("resources/{name}"), contents));
        }
        written.push(write_archive(out, id, &entries)?);
    }
    Ok(written)
}

/// Write `DIR/<id>.fmu` for every packaged model of `segments` segments in the `layout` of an
/// FMI version, with the `libraries` of its platforms; the paths. Warns when a Linux library is
/// not portable (refuses it when `require_portable`), and refuses one that needs a library
/// beyond glibc's or that its platform would not load.
pub fn package(
    out: &Path,
    segments: usize,
    layout: &Layout,
    libraries: &[Library],
    require_portable: bool,
) -> Result<Vec<PathBuf>> {
    let models = packages(segments).map_err(|e| anyhow::anyhow!("--{e}"))?;
    package_models(out, &models, layout, libraries, require_portable)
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
