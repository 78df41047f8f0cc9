//! `gannet fmu --check`: whether the Linux binaries of built FMUs (x86_64 and ARM; or x86_64
//! shared libraries given directly) are portable.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};

use super::portable::Requirements;

/// The most bytes `--check` reads of a file, or inflates of one library in an FMU: far above
/// any FMU's (a few MB; tens with every platform), so that a device (`/dev/zero`) or a zip bomb
/// is refused instead of read until memory runs out.
const MAX_CHECK_BYTES: u64 = 256 << 20;

/// All of `r`, if it holds at most `limit` bytes; else the error naming `what` and the bound
/// ([`MAX_CHECK_BYTES`], for a file and for all the libraries inflated from one FMU).
fn read_capped(r: impl std::io::Read, what: &str, limit: u64) -> Result<Vec<u8>> {
    let mut bytes = vec![];
    std::io::Read::read_to_end(&mut r.take(limit + 1), &mut bytes)
        .with_context(|| format!("reading {what}"))?;
    if bytes.len() as u64 > limit {
        bail!(
            "{what}: past {} MiB (a file, or the libraries of one FMU together), more than any FMU holds: not checked",
            MAX_CHECK_BYTES >> 20
        );
    }
    Ok(bytes)
}

/// What `gannet fmu --check` prints for each linux64 binary of each FMU (or for a shared
/// library given directly); an error naming how many are not portable.
pub fn check_fmus(paths: &[PathBuf]) -> Result<()> {
    let (mut total, mut bad) = (0, 0);
    for path in paths {
        let file =
            std::fs::File::open(path).with_context(|| format!("reading {}", path.display()))?;
        let data = read_capped(file, &path.display().to_string(), MAX_CHECK_BYTES)?;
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
            crate::out!(
                "{}: NOT PORTABLE: no binaries/linux64/*.so or binaries/x86_64-linux/*.so",
                path.display()
            );
            total += 1;
            bad += 1;
        }
        for (name, so) in binaries {
            total += 1;
            // The ARM Linux folder holds an aarch64 library, the others x86_64 ones.
            let machine = if name.contains("binaries/aarch64-linux/") {
                object::elf::EM_AARCH64
            } else {
                object::elf::EM_X86_64
            };
            let problems = match Requirements::read_for(&so, machine) {
                Ok(r) => {
                    let p = r.problems();
                    let verdict = if p.is_empty() {
                        "portable"
                    } else {
                        "NOT PORTABLE"
                    };
                    crate::out!("{name}: {verdict}: {}", r.summary());
                    p.iter().map(|p| format!("it {p}")).collect()
                }
                Err(e) => {
                    crate::out!("{name}: NOT PORTABLE");
                    vec![format!("it is {e:#}")]
                }
            };
            for p in &problems {
                crate::out!("  - {p}");
            }
            bad += usize::from(!problems.is_empty());
        }
    }
    if bad > 0 {
        bail!("{bad} of {total} linux64 binaries are not portable");
    }
    Ok(())
}

/// The Linux binaries of an FMU, `binaries/linux64/*.so` (FMI 2.0) or
/// `binaries/x86_64-linux/*.so` (FMI 3.0), and `binaries/aarch64-linux/*.so` (both): (entry
/// name, bytes).
fn linux64_binaries(fmu: &[u8]) -> Result<Vec<(String, Vec<u8>)>> {
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(fmu)).context("not a zip file")?;
    let mut out = vec![];
    // The bound is on all the libraries together, which are held until checked.
    let mut left = MAX_CHECK_BYTES;
    for i in 0..z.len() {
        let mut f = z.by_index(i)?;
        let name = f.name().to_string();
        let linux = [
            "binaries/linux64/",
            "binaries/x86_64-linux/",
            "binaries/aarch64-linux/",
        ];
        if linux.iter().any(|d| name.starts_with(d)) && name.ends_with(".so") {
            let so = read_capped(&mut f, &name, left)?;
            left -= so.len() as u64;
            out.push((name, so));
        }
    }
    Ok(out)
}
