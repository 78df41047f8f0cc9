//! Packaging the FMUs: modelDescription.xml, the shared library renamed to the model's
//! identifier, and documentation/index.html, zipped.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use gannet_fmu::models::{Package, packages};

use crate::portable::{Problem, Requirements};

/// Where `scripts/portable-fmu.sh` (`cargo zigbuild --target x86_64-unknown-linux-gnu.2.17`)
/// puts the portable library, inside the cargo target dir.
pub const PORTABLE_LIBRARY: &str = "x86_64-unknown-linux-gnu/release/libgannet_fmu.so";

/// How a user gets the portable library, for the messages.
pub const HOW_TO_GET_PORTABLE: &str = "to ship the portable library (glibc >= 2.17), run \
     `bash scripts/portable-fmu.sh` in gannet's source tree (it runs `cargo zigbuild --release \
     -p gannet-fmu --target x86_64-unknown-linux-gnu.2.17`, installing cargo-zigbuild and zig \
     from PyPI if needed); `gannet fmu` then takes target/x86_64-unknown-linux-gnu/release/\
     libgannet_fmu.so, or give it --library PATH";

/// The library to ship when none is given: the portable one built in the same target dir as
/// this executable (`target/x86_64-unknown-linux-gnu/release/`), else the one cargo built beside
/// it (`deps/libgannet_fmu.so`: the CLI depends on the fmu crate, whose `cdylib` is built with
/// it). A portable library older than one of its sources (as cargo's dep-info file beside it
/// lists them) is stale: its FMUs could behave as older sources did, or not match this
/// gannet's modelDescription, so the native one is taken then, with a warning.
pub fn default_library() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("locating the gannet executable")?;
    let dir = exe.parent().context("the executable has no folder")?;
    let native = [
        dir.join("deps/libgannet_fmu.so"),
        dir.join("libgannet_fmu.so"),
        dir.join("../libgannet_fmu.so"),
    ]
    .into_iter()
    .find(|p| p.exists());
    let portable = dir
        .parent()
        .map(|target| target.join(PORTABLE_LIBRARY))
        .filter(|p| p.exists());
    match (portable, native) {
        (Some(p), native) => {
            let newer = newer_sources(&p);
            let Some(first) = newer.first() else {
                return Ok(p);
            };
            let more = match newer.len() {
                1 => String::new(),
                n => format!(" and {} more", n - 1),
            };
            let shipped = native.unwrap_or_else(|| p.clone());
            eprintln!(
                "warning: {} is older than its sources ({}{more} changed since): rebuild it with \
                 `bash scripts/portable-fmu.sh`; shipping {} now",
                p.display(),
                first.display(),
                shipped.display()
            );
            Ok(shipped)
        }
        (None, Some(n)) => Ok(n),
        (None, None) => bail!(
            "libgannet_fmu.so not found beside {} (run through `cargo run --release -- fmu ...`, \
             or give --library PATH; {HOW_TO_GET_PORTABLE})",
            exe.display()
        ),
    }
}

/// The sources of a library that changed after it was built, from cargo's dep-info file
/// beside it (`libgannet_fmu.d`: `OUTPUT: SOURCE SOURCE ...`, spaces escaped as `\ `); none
/// when that file or the sources are not there (gannet run without its source tree).
pub fn newer_sources(library: &Path) -> Vec<PathBuf> {
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let (Some(built), Ok(info)) = (
        modified(library),
        std::fs::read_to_string(library.with_extension("d")),
    ) else {
        return vec![];
    };
    let mut sources = vec![];
    for line in info.lines() {
        let Some((_, deps)) = line.split_once(": ") else {
            continue;
        };
        let mut word = String::new();
        let mut chars = deps.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                '\\' if chars.peek() == Some(&' ') => word.push(chars.next().unwrap()),
                ' ' => sources.push(PathBuf::from(std::mem::take(&mut word))),
                c => word.push(c),
            }
        }
        sources.push(PathBuf::from(word));
    }
    sources.retain(|s| !s.as_os_str().is_empty() && modified(s).is_some_and(|m| m > built));
    sources.sort();
    sources.dedup();
    sources
}

/// Check a library before it is shipped: refuse what is no x86_64 shared object or needs a
/// library outside [`crate::portable::ALLOWED_LIBRARIES`]; otherwise, when it is not portable, refuse
/// it if `require_portable`, else warn on stderr.
pub fn check_library(library: &Path, so: &[u8], require_portable: bool) -> Result<Requirements> {
    let r = Requirements::read(so).with_context(|| {
        format!(
            "{} cannot be shipped in binaries/linux64",
            library.display()
        )
    })?;
    let problems = r.problems();
    if problems.is_empty() {
        return Ok(r);
    }
    let list: String = problems.iter().map(|p| format!("\n  - it {p}")).collect();
    if problems.iter().any(Problem::is_fatal) {
        bail!(
            "refusing to ship {}: an FMU with it would not load where a library it needs is \
             missing:{list}",
            library.display()
        );
    }
    let loads_on = match r.newest_glibc() {
        Some(v) if problems.iter().all(|p| matches!(p, Problem::TooNew(_))) => format!(
            "the FMUs load only on Linux with glibc >= {}",
            v.trim_start_matches("GLIBC_")
        ),
        _ => "the FMUs may not load on other Linux systems".to_string(),
    };
    let message = format!(
        "{} is not portable ({loads_on}):{list}\n{HOW_TO_GET_PORTABLE}",
        library.display()
    );
    if require_portable {
        bail!("{message}");
    }
    eprintln!("warning: {message}");
    Ok(r)
}

/// What `gannet fmu --check` prints for each linux64 binary of each FMU (or for a shared
/// library given directly); an error naming how many are not portable.
pub fn check_fmus(paths: &[PathBuf]) -> Result<()> {
    let (mut total, mut bad) = (0, 0);
    for path in paths {
        let data = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
        let binaries = if data.starts_with(b"\x7fELF") {
            vec![(path.display().to_string(), data)]
        } else {
            linux64_binaries(&data)
                .with_context(|| format!("reading {}", path.display()))?
                .into_iter()
                .map(|(entry, so)| (format!("{}!{entry}", path.display()), so))
                .collect()
        };
        if binaries.is_empty() {
            println!(
                "{}: NOT PORTABLE: no binaries/linux64/*.so or binaries/x86_64-linux/*.so",
                path.display()
            );
            total += 1;
            bad += 1;
        }
        for (name, so) in binaries {
            total += 1;
            let problems = match Requirements::read(&so) {
                Ok(r) => {
                    let p = r.problems();
                    let verdict = if p.is_empty() {
                        "portable"
                    } else {
                        "NOT PORTABLE"
                    };
                    println!("{name}: {verdict}: {}", r.summary());
                    p.iter().map(|p| format!("it {p}")).collect()
                }
                Err(e) => {
                    println!("{name}: NOT PORTABLE");
                    vec![format!("it is {e:#}")]
                }
            };
            for p in &problems {
                println!("  - {p}");
            }
            bad += usize::from(!problems.is_empty());
        }
    }
    if bad > 0 {
        bail!("{bad} of {total} linux64 binaries are not portable");
    }
    Ok(())
}

/// The Linux x86_64 binaries of an FMU, `binaries/linux64/*.so` (FMI 2.0) or
/// `binaries/x86_64-linux/*.so` (FMI 3.0): (entry name, bytes).
fn linux64_binaries(fmu: &[u8]) -> Result<Vec<(String, Vec<u8>)>> {
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(fmu)).context("not a zip file")?;
    let mut out = vec![];
    for i in 0..z.len() {
        let mut f = z.by_index(i)?;
        let name = f.name().to_string();
        let linux = ["binaries/linux64/", "binaries/x86_64-linux/"];
        if linux.iter().any(|d| name.starts_with(d)) && name.ends_with(".so") {
            let mut so = vec![];
            std::io::Read::read_to_end(&mut f, &mut so)?;
            out.push((name, so));
        }
    }
    Ok(out)
}

/// What differs between the FMI versions' archives: the folder of the binary and how the
/// description and the documentation are written from a model's declaration.
pub struct Layout {
    /// The folder of `<id>.so` inside the archive.
    pub binaries: &'static str,
    /// Where the checked-in descriptions of this version go below the descriptions folder.
    pub descriptions: &'static str,
    pub description: fn(&Package) -> String,
    pub documentation: fn(&Package) -> String,
}

/// FMI 2.0: `binaries/linux64`, [`Package::model_description`].
pub const FMI2: Layout = Layout {
    binaries: "binaries/linux64",
    descriptions: "",
    description: Package::model_description,
    documentation: Package::documentation,
};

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

/// Write `DIR/<id>.fmu` for every packaged model; returns the paths. Warns when the library is not portable, and refuses one that needs a library beyond glibc's.
pub fn package(out: &Path, segments: usize, library: &Path) -> Result<Vec<PathBuf>> {
    package_with(out, segments, library, false)
}

/// [`package`], refusing a library that is not portable when `require_portable`.
pub fn package_with(
    out: &Path,
    segments: usize,
    library: &Path,
    require_portable: bool,
) -> Result<Vec<PathBuf>> {
    package_version(out, segments, &FMI2, library, require_portable)
}

/// The FMUs of `segments` segments in the `layout` of an FMI version.
pub fn package_version(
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
