//! The paths a user names, checked before anything runs: a file written goes into a folder that
//! exists (nothing is created for it), an output folder is created but not its parents, a file
//! read must exist. Every refusal is one line naming the flag, the path and what is allowed.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};

/// The folder `path` would be written in (`.` for a bare file name).
fn parent(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Check a file the user named with `flag` for writing: its folder must exist, it must not be a
/// folder itself, and its name must end in `.{ext}` when `ext` is given.
pub fn output_file(flag: &str, path: &Path, ext: Option<&str>) -> Result<()> {
    let shown = path.display();
    if let Some(ext) = ext {
        let ok = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case(ext));
        if !ok {
            bail!("invalid {flag}: {shown} (allowed: a file name ending in .{ext})");
        }
    }
    if path.is_dir() {
        bail!("invalid {flag}: {shown} (allowed: a file; this is a folder)");
    }
    let dir = parent(path);
    if !dir.is_dir() {
        bail!(
            "invalid {flag}: {shown} (allowed: a file in an existing folder; {} {})",
            dir.display(),
            if dir.exists() {
                "is not a folder"
            } else {
                "does not exist: create it first"
            }
        );
    }
    Ok(())
}

/// Make the output folder the user named with `flag`: created if missing, in a folder that
/// exists (its parents are not created).
pub fn output_folder(flag: &str, path: &Path) -> Result<()> {
    if path.is_dir() {
        return Ok(());
    }
    check_output_folder(flag, path)?;
    std::fs::create_dir(path).map_err(|e| anyhow::anyhow!("creating {}: {e}", path.display()))
}

/// Check, without creating anything, that [`output_folder`] could make the folder the user named
/// with `flag`: a command that must write nothing when it fails checks first and makes the
/// folder only once it has something to write.
pub fn check_output_folder(flag: &str, path: &Path) -> Result<()> {
    let shown = path.display();
    if path.is_dir() {
        return Ok(());
    }
    if path.exists() {
        bail!("invalid {flag}: {shown} (allowed: a folder; this is a file)");
    }
    if path.symlink_metadata().is_ok() {
        bail!(
            "invalid {flag}: {shown} (allowed: a folder; this is a symbolic link that leads to no folder: a loop or a missing target)"
        );
    }
    let dir = parent(path);
    if !dir.is_dir() {
        bail!(
            "invalid {flag}: {shown} (allowed: a folder, made if it is new, in an existing one; {} does not exist: create it first)",
            dir.display()
        );
    }
    Ok(())
}

/// The output folder of a program with a default: the one the user named with `flag`, made in a
/// folder that exists ([`output_folder`]), else `default`, made with its parents (a program run
/// without flags in a fresh checkout just works).
pub fn output_folder_or(flag: &str, given: Option<&Path>, default: &str) -> Result<PathBuf> {
    match given {
        Some(out) => {
            output_folder(flag, out)?;
            Ok(out.to_path_buf())
        }
        None => {
            let out = PathBuf::from(default);
            std::fs::create_dir_all(&out)
                .map_err(|e| anyhow::anyhow!("creating {}: {e}", out.display()))?;
            Ok(out)
        }
    }
}

/// Read the text file the user named with `flag` (a flag, or a positional argument's name such
/// as `FILE`): a missing file, a folder or an unreadable file is one line naming both.
pub fn read_input(flag: &str, path: &Path) -> Result<String> {
    let shown = path.display();
    if path.is_dir() {
        bail!("invalid {flag}: {shown} (allowed: a file; this is a folder)");
    }
    let cap = gannet_core::scenario::spec::MAX_FILE_BYTES;
    // The size is checked before reading (and the read stops one byte past the cap, for a file
    // that grows or a device that reports no size), so that a huge file costs no memory.
    let too_big = |n: u64| {
        anyhow::anyhow!(
            "invalid {flag}: {shown} (allowed: a text file of at most {} MiB, which the TOML reader holds in memory several times over; this one has {n} bytes or more)",
            cap >> 20
        )
    };
    if let Ok(m) = std::fs::metadata(path)
        && m.len() > cap as u64
    {
        return Err(too_big(m.len()));
    }
    let text = read_capped(path, cap as u64 + 1).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => {
            anyhow::anyhow!("invalid {flag}: {shown} (allowed: an existing file; no such file)")
        }
        std::io::ErrorKind::InvalidData => {
            anyhow::anyhow!("invalid {flag}: {shown} (allowed: a UTF-8 text file)")
        }
        // The kind, without the OS's error number.
        kind => anyhow::anyhow!("invalid {flag}: {shown} (allowed: a readable file; {kind})"),
    })?;
    if text.len() > cap {
        return Err(too_big(text.len() as u64));
    }
    Ok(text)
}

/// At most `limit` bytes of the file at `path`, as UTF-8 text.
fn read_capped(path: &Path, limit: u64) -> std::io::Result<String> {
    use std::io::Read;
    let mut text = String::new();
    std::fs::File::open(path)?
        .take(limit)
        .read_to_string(&mut text)?;
    Ok(text)
}

/// Create (or truncate) the file at `path` for writing, the error naming the path.
pub fn create(path: &Path) -> Result<std::fs::File> {
    std::fs::File::create(path).map_err(|e| anyhow::anyhow!("writing {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("gannet-paths-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_file_goes_into_an_existing_folder_and_nothing_is_created() {
        let d = tmp("file");
        assert!(output_file("--csv", &d.join("a.csv"), None).is_ok());
        let missing = d.join("no/such/a.png");
        let e = output_file("--plot", &missing, Some("png")).unwrap_err();
        let e = e.to_string();
        assert!(
            e.starts_with("invalid --plot: ") && e.contains(&missing.display().to_string()),
            "{e}"
        );
        assert!(e.contains("does not exist"), "{e}");
        assert!(!d.join("no").exists(), "no folder was created");
        let e = output_file("--plot", &d.join("x"), Some("png")).unwrap_err();
        assert!(e.to_string().contains("ending in .png"), "{e}");
        let e = output_file("--csv", &d, None).unwrap_err();
        assert!(e.to_string().contains("this is a folder"), "{e}");
        assert!(output_file("--plot", Path::new("run.PNG"), Some("png")).is_ok());
    }

    #[test]
    fn a_file_read_must_exist() {
        let d = tmp("read");
        let f = d.join("a.toml");
        std::fs::write(&f, "x = 1\n").unwrap();
        assert_eq!(read_input("--scenario", &f).unwrap(), "x = 1\n");
        let e = read_input("--scenario", &d.join("no.toml"))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("invalid --scenario: ") && e.contains("no.toml") && e.contains("no such"),
            "{e}"
        );
        assert!(!e.contains("os error"), "{e}");
        let e = read_input("FILE", &d).unwrap_err().to_string();
        assert!(e.contains("FILE") && e.contains("this is a folder"), "{e}");
    }

    #[test]
    fn an_output_folder_is_made_but_not_its_parents() {
        let d = tmp("folder");
        let out = d.join("out");
        output_folder("--out", &out).unwrap();
        assert!(out.is_dir());
        output_folder("--out", &out).unwrap();
        let e = output_folder("--out", &d.join("a/b"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("a/b") && e.contains("create it first"), "{e}");
        assert!(!d.join("a").exists());
        std::fs::write(d.join("f"), "").unwrap();
        let e = output_folder("--out", &d.join("f"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("this is a file"), "{e}");
    }
}
