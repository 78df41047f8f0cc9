//! Which shared library an FMU ships: the portable build when there is a fresh one, else the
//! one cargo built beside `gannet`; and the check a library passes before it is shipped.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use super::platform::Platform;
use super::portable::Problem;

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

/// Check a library before it is shipped in `binaries/` for `platform`: refuse what its platform
/// does not load ([`super::binary::check`]: the format, the machine) or, on Linux, needs a
/// library outside [`super::portable::ALLOWED_LIBRARIES`]; otherwise, when a Linux library is
/// not portable, refuse it if `require_portable`, else warn on stderr.
pub fn check_library(
    platform: &Platform,
    library: &Path,
    so: &[u8],
    require_portable: bool,
) -> Result<()> {
    let checked = super::binary::check(platform, so).with_context(|| {
        format!(
            "{} cannot be shipped in binaries/{}",
            library.display(),
            platform.fmi2
        )
    })?;
    let Some(r) = checked else {
        return Ok(());
    };
    let problems = r.problems();
    if problems.is_empty() {
        return Ok(());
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
    Ok(())
}
