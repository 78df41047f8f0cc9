//! `gannet fmu --platforms`: the FMU library cross-built for each platform, from gannet's source
//! tree, by cargo (`cargo zigbuild` where zig links, `cargo build` with mingw-w64 for
//! Windows). What it needs beyond Rust is installed by one command, [`INSTALL`].

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};

use super::platform::{Linker, Platform};

/// The command that installs what cross-building needs (the Rust targets, cargo-zigbuild and
/// zig, mingw-w64), run in gannet's source tree.
pub const INSTALL: &str = "bash scripts/install-cross.sh";

/// The source tree gannet was built from, which holds the FMU crate.
fn source_tree() -> Result<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    if !root.join("fmu/Cargo.toml").is_file() {
        bail!(
            "--platforms builds the FMU library from gannet's source tree, which is not at {} \
             any more: run gannet from its source tree (`cargo run --release -- fmu ...`)",
            root.display()
        );
    }
    Ok(root)
}

/// The cargo target dir this executable was built in (the folder above `release/` that cargo
/// marks with CACHEDIR.TAG), else the source tree's `target/`.
fn target_dir(root: &Path) -> PathBuf {
    std::env::current_exe()
        .ok()
        .and_then(|exe| Some(exe.parent()?.parent()?.to_path_buf()))
        .filter(|t| t.join("CACHEDIR.TAG").is_file())
        .unwrap_or_else(|| root.join("target"))
}

/// `PATH` with the source tree's `.venv-zig/bin` (where [`INSTALL`] puts cargo-zigbuild and
/// zig) first.
fn search_path(root: &Path) -> std::ffi::OsString {
    let mut dirs = vec![root.join(".venv-zig/bin")];
    if let Some(p) = std::env::var_os("PATH") {
        dirs.extend(std::env::split_paths(&p));
    }
    std::env::join_paths(dirs).unwrap_or_default()
}

fn on_path(path: &std::ffi::OsStr, program: &str) -> bool {
    std::env::split_paths(path).any(|d| d.join(program).is_file())
}

/// Whether rustup installed the standard library of `target`.
fn has_target(target: &str) -> bool {
    let out = Command::new("rustc")
        .args(["--print", "target-libdir", "--target", target])
        .output();
    out.ok().filter(|o| o.status.success()).is_some_and(|o| {
        let dir = PathBuf::from(String::from_utf8_lossy(&o.stdout).trim());
        std::fs::read_dir(dir).is_ok_and(|mut d| d.next().is_some())
    })
}

/// What building `platforms` needs and this machine lacks.
fn missing_tools(platforms: &[&Platform], path: &std::ffi::OsStr) -> Vec<String> {
    let mut missing = vec![];
    let mut need = |what: String| {
        if !missing.contains(&what) {
            missing.push(what);
        }
    };
    for p in platforms {
        if !has_target(p.target) {
            need(format!("the Rust target {}", p.target));
        }
        match p.linker {
            Linker::Zig(_) if !on_path(path, "cargo-zigbuild") => {
                need("cargo-zigbuild and zig".into())
            }
            Linker::Cargo if !on_path(path, "x86_64-w64-mingw32-gcc") => {
                need("x86_64-w64-mingw32-gcc (mingw-w64)".into())
            }
            _ => {}
        }
    }
    missing
}

/// The cargo command that builds the library of `p` into `target_dir`.
fn cargo_command(p: &Platform, root: &Path, target_dir: &Path, path: &std::ffi::OsStr) -> Command {
    let mut c = Command::new("cargo");
    let target = match p.linker {
        Linker::Zig(t) => {
            c.arg("zigbuild");
            t
        }
        Linker::Cargo => {
            c.arg("build");
            p.target
        }
    };
    c.args([
        "--release",
        "--locked",
        "-p",
        "gannet-fmu",
        "--lib",
        "--target",
        target,
    ]);
    c.arg("--target-dir")
        .arg(target_dir)
        .current_dir(root)
        .env("PATH", path);
    if let Some(v) = p.macos {
        c.env("MACOSX_DEPLOYMENT_TARGET", v);
    }
    c
}

/// Build the FMU library of each of `platforms` (cargo does nothing for one that is up to
/// date); each platform with its library's path. An error names the tools missing and
/// [`INSTALL`], or the platform whose build failed.
pub fn build(platforms: &[&'static Platform]) -> Result<Vec<(&'static Platform, PathBuf)>> {
    let root = source_tree()?;
    let target_dir = target_dir(&root);
    let path = search_path(&root);
    let missing = missing_tools(platforms, &path);
    if !missing.is_empty() {
        bail!(
            "--platforms needs {}, which this machine lacks: run `{INSTALL}` in {}",
            missing.join(", "),
            root.display()
        );
    }
    let mut built = vec![];
    for p in platforms {
        eprintln!("building the {} library (Rust target {})", p.fmi3, p.target);
        let status = cargo_command(p, &root, &target_dir, &path)
            .status()
            .context("running cargo")?;
        if !status.success() {
            bail!(
                "building the {} library failed ({status}); cargo said why above",
                p.fmi3
            );
        }
        let file = target_dir.join(p.target).join("release").join(p.cargo_file);
        built.push((*p, file));
    }
    Ok(built)
}
