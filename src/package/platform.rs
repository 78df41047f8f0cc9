//! The platforms an FMU can carry a library for, as data: the folder each FMI version puts it
//! in, the Rust target that builds it and how it is linked, and what the file must be.
//!
//! FMI 2.0 names `win64`, `linux64` and `darwin64` (64-bit x86); for other platforms FMI 2.0.5
//! defers to FMI 3.0's platform tuples, so ARM Linux goes to `binaries/aarch64-linux`. FMI 2.0
//! hosts on either kind of Mac (fmpy included) load `binaries/darwin64`, so both macOS
//! libraries go there as one universal Mach-O file; FMI 3.0 gives each its own tuple.

use anyhow::{Result, bail};

/// How a platform's library is linked from this Linux machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Linker {
    /// `cargo zigbuild --target TARGET`: zig links against the given glibc or macOS stubs.
    Zig(&'static str),
    /// `cargo build`, with rustc's default linker for the target (for Windows, mingw-w64's
    /// `x86_64-w64-mingw32-gcc`, which exports only the FMI functions).
    Cargo,
}

/// The file format and machine a platform's library must be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// An ELF shared object for this `e_machine`.
    Elf(object::elf::Machine),
    /// A PE32+ DLL for x86_64.
    Pe,
    /// A Mach-O dynamic library for this CPU type.
    MachO(object::macho::CpuType),
}

/// One platform an FMU can carry a library for.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The FMI 2.0 folder below `binaries/`.
    pub fmi2: &'static str,
    /// The FMI 3.0 platform tuple, its folder below `binaries/`.
    pub fmi3: &'static str,
    /// The Rust target that builds it.
    pub target: &'static str,
    /// How it is linked.
    pub linker: Linker,
    /// The file cargo writes in `target/TARGET/release/`.
    pub cargo_file: &'static str,
    /// The extension of `<modelIdentifier>.EXT` in the FMU.
    pub extension: &'static str,
    /// What the file must be.
    pub format: Format,
    /// The oldest macOS it loads on (`MACOSX_DEPLOYMENT_TARGET`, written into the library's
    /// load commands): rustc's own default for the target, stated so that zig does not put its
    /// own (the newest macOS) there.
    pub macos: Option<&'static str>,
}

/// x86_64 Linux, glibc >= 2.17: the host's platform, and the default.
pub const LINUX64: Platform = Platform {
    fmi2: "linux64",
    fmi3: "x86_64-linux",
    target: "x86_64-unknown-linux-gnu",
    linker: Linker::Zig("x86_64-unknown-linux-gnu.2.17"),
    cargo_file: "libgannet_fmu.so",
    extension: "so",
    format: Format::Elf(object::elf::EM_X86_64),
    macos: None,
};

/// Every platform, in the order of their folders in an FMU.
pub const ALL: [Platform; 5] = [
    LINUX64,
    Platform {
        fmi2: "aarch64-linux",
        fmi3: "aarch64-linux",
        target: "aarch64-unknown-linux-gnu",
        linker: Linker::Zig("aarch64-unknown-linux-gnu.2.17"),
        cargo_file: "libgannet_fmu.so",
        extension: "so",
        format: Format::Elf(object::elf::EM_AARCH64),
        macos: None,
    },
    Platform {
        fmi2: "win64",
        fmi3: "x86_64-windows",
        target: "x86_64-pc-windows-gnu",
        linker: Linker::Cargo,
        cargo_file: "gannet_fmu.dll",
        extension: "dll",
        format: Format::Pe,
        macos: None,
    },
    Platform {
        fmi2: "darwin64",
        fmi3: "x86_64-darwin",
        target: "x86_64-apple-darwin",
        linker: Linker::Zig("x86_64-apple-darwin"),
        cargo_file: "libgannet_fmu.dylib",
        extension: "dylib",
        format: Format::MachO(object::macho::CPU_TYPE_X86_64),
        macos: Some("10.12"),
    },
    Platform {
        fmi2: "darwin64",
        fmi3: "aarch64-darwin",
        target: "aarch64-apple-darwin",
        linker: Linker::Zig("aarch64-apple-darwin"),
        cargo_file: "libgannet_fmu.dylib",
        extension: "dylib",
        format: Format::MachO(object::macho::CPU_TYPE_ARM64),
        macos: Some("11.0"),
    },
];

/// The names `--platforms` takes: `all`, an FMI 2.0 folder (`darwin64` is both Macs) or an FMI
/// 3.0 tuple.
pub const NAMES: &str = "all, linux64, aarch64-linux, win64, darwin64 (both Macs), or a tuple: \
     x86_64-linux, x86_64-windows, x86_64-darwin, aarch64-darwin";

/// The platforms of a `--platforms` list (`all`, or names separated by commas), in the order of
/// [`ALL`], each once; an error naming a name that is none.
pub fn parse(list: &str) -> Result<Vec<&'static Platform>> {
    let mut chosen = [false; ALL.len()];
    for name in list.split(',').map(str::trim) {
        let matches: Vec<usize> = (0..ALL.len())
            .filter(|&i| name == "all" || ALL[i].fmi2 == name || ALL[i].fmi3 == name)
            .collect();
        if matches.is_empty() {
            bail!("--platforms: `{name}` is not a platform: allowed {NAMES}");
        }
        matches.into_iter().for_each(|i| chosen[i] = true);
    }
    Ok((0..ALL.len())
        .filter(|&i| chosen[i])
        .map(|i| &ALL[i])
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_name_folders_or_tuples_and_darwin64_is_both_macs() {
        let tuples = |l: &str| parse(l).unwrap().iter().map(|p| p.fmi3).collect::<Vec<_>>();
        assert_eq!(tuples("all").len(), 5);
        assert_eq!(
            tuples("darwin64, linux64,win64,linux64"),
            [
                "x86_64-linux",
                "x86_64-windows",
                "x86_64-darwin",
                "aarch64-darwin"
            ]
        );
        assert_eq!(tuples("aarch64-darwin"), ["aarch64-darwin"]);
        let e = parse("linux64,win32").unwrap_err().to_string();
        assert!(
            e.starts_with("--platforms: `win32` is not a platform: allowed all,"),
            "{e}"
        );
        assert!(parse("").is_err());
    }
}
