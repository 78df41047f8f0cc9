//! Whether the shared library inside an FMU loads on other Linux machines: what it asks of the
//! dynamic loader, read from the ELF file itself (the `object` crate), and the policy the
//! shipped binary must meet.
//!
//! The loader refuses a library that requires a symbol version its libraries do not define
//! (`version 'GLIBC_2.34' not found`), a library it cannot find, and, since glibc 2.41, a
//! library whose `PT_GNU_STACK` asks for an executable stack. Portable here means: an x86_64 (for
//! ARM Linux, aarch64) ELF shared object that needs no `GLIBC_*` version newer than 2.17 (RHEL 7,
//! Ubuntu 16.04 and later; aarch64's first glibc), no `GCC_*` version (libgcc_s) newer than 4.8.0
//! (RHEL 7's GCC), no other versioned interface, only the libraries of [`ALLOWED_LIBRARIES`], and no executable stack.

use std::collections::BTreeMap;
use std::fmt;

use anyhow::{Context, Result, bail};
use object::read::elf::{FileHeader, ProgramHeader, SectionHeader, Sym};
use object::{Endianness, FileKind, SymbolIndex, elf};

/// The newest glibc symbol version a portable library may need.
pub const MAX_GLIBC: &str = "GLIBC_2.17";
/// The newest libgcc_s symbol version a portable library may need.
pub const MAX_GCC: &str = "GCC_4.8.0";
/// The shared libraries a portable library may need: glibc's own and libgcc_s, which every
/// glibc system has.
pub const ALLOWED_LIBRARIES: &[&str] = &[
    "libc.so.6",
    "libm.so.6",
    "libdl.so.2",
    "libpthread.so.0",
    "librt.so.1",
    "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
    "ld-linux-aarch64.so.1",
];

/// One symbol version the library requires of one of its libraries (an `SHT_GNU_VERNEED`
/// entry, which the loader checks), with the undefined symbols bound to it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VersionNeed {
    /// The library that must define the version (`libc.so.6`).
    pub library: String,
    /// The version (`GLIBC_2.14`).
    pub version: String,
    /// The symbols that need it (`memcpy`), sorted.
    pub symbols: Vec<String>,
}

/// What a shared library asks of the dynamic loader.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Requirements {
    /// The `DT_NEEDED` libraries, in the file's order.
    pub needed: Vec<String>,
    /// The symbol versions required, in the file's order.
    pub versions: Vec<VersionNeed>,
    /// `PT_GNU_STACK` asks for an executable stack (or is missing, which means the same).
    pub executable_stack: bool,
}

/// Why a library is not portable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Problem {
    /// A needed library outside [`ALLOWED_LIBRARIES`]: the FMU would not load where it is
    /// missing. `gannet fmu` refuses such a library.
    ForeignLibrary(String),
    /// A symbol version newer than [`MAX_GLIBC`] or [`MAX_GCC`].
    TooNew(VersionNeed),
    /// A symbol version that is neither `GLIBC_x.y` nor `GCC_x.y` (`GLIBC_PRIVATE`,
    /// `GLIBC_ABI_DT_RELR`): not something old systems are known to define.
    Unknown(VersionNeed),
    /// The library asks for an executable stack, which glibc 2.41 and later refuse to load.
    ExecutableStack,
}

impl Problem {
    /// A library with this problem must not be shipped at all (the others make it load on
    /// fewer systems than it should, but it still loads on the host).
    pub fn is_fatal(&self) -> bool {
        matches!(self, Problem::ForeignLibrary(_))
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::ForeignLibrary(l) => write!(
                f,
                "needs {l}, which is not one of {}",
                ALLOWED_LIBRARIES.join(", ")
            ),
            Problem::TooNew(n) => {
                let max = if n.version.starts_with("GCC_") {
                    MAX_GCC
                } else {
                    MAX_GLIBC
                };
                write!(
                    f,
                    "needs {} of {} (newer than {max}){}",
                    n.version,
                    n.library,
                    for_symbols(&n.symbols)
                )
            }
            Problem::Unknown(n) => write!(
                f,
                "needs {} of {}, a version old systems are not known to define{}",
                n.version,
                n.library,
                for_symbols(&n.symbols)
            ),
            Problem::ExecutableStack => write!(
                f,
                "asks for an executable stack (PT_GNU_STACK), which glibc 2.41 and later refuse"
            ),
        }
    }
}

fn for_symbols(symbols: &[String]) -> String {
    const SHOWN: usize = 4;
    match symbols.len() {
        0 => String::new(),
        n if n <= SHOWN => format!(" for {}", symbols.join(", ")),
        n => format!(
            " for {} and {} more",
            symbols[..SHOWN].join(", "),
            n - SHOWN
        ),
    }
}

/// `GLIBC_2.2.5` -> ("GLIBC", [2, 2, 5]); None for a name that is not PREFIX_NUMBERS.
fn parse_version(name: &str) -> Option<(&str, Vec<u32>)> {
    let (prefix, numbers) = name.rsplit_once('_')?;
    let numbers = numbers
        .split('.')
        .map(|n| n.parse().ok())
        .collect::<Option<Vec<u32>>>()?;
    Some((prefix, numbers))
}

/// The ELF header of a shared object for `machine` (`EM_X86_64`, `EM_AARCH64`), and its byte
/// order; an error naming what the file is otherwise.
fn shared_object_header(data: &[u8], machine: elf::Machine) -> Result<(&Header, Endianness)> {
    let name = machine_name(machine);
    match FileKind::parse(data) {
        Ok(FileKind::Elf64) => {}
        Ok(FileKind::Elf32) => bail!("a 32-bit ELF file, not an {name} one"),
        _ => bail!("not an ELF file"),
    }
    let header = Header::parse(data)?;
    let endian = header.endian()?;
    if header.e_machine(endian) != machine {
        bail!(
            "an ELF file for machine {:#x}, not {name}",
            header.e_machine(endian).0
        );
    }
    if header.e_type(endian) != elf::ET_DYN {
        bail!("an ELF file that is not a shared object");
    }
    Ok((header, endian))
}

/// The name of an ELF `e_machine` the FMUs carry.
fn machine_name(machine: elf::Machine) -> &'static str {
    match machine {
        elf::EM_AARCH64 => "aarch64",
        _ => "x86_64",
    }
}

/// Whether the library asks for an executable stack (no PT_GNU_STACK header asks for one too).
fn executable_stack(header: &Header, endian: Endianness, data: &[u8]) -> Result<bool> {
    Ok(header
        .program_headers(endian, data)?
        .iter()
        .find(|p| p.p_type(endian) == elf::PT_GNU_STACK)
        .is_none_or(|p| p.p_flags(endian).0 & elf::PF_X.0 != 0))
}

/// The libraries the dynamic section names (DT_NEEDED).
fn needed_libraries(sections: &Sections, endian: Endianness, data: &[u8]) -> Result<Vec<String>> {
    if !sections
        .iter()
        .any(|s| s.sh_type(endian) == elf::SHT_DYNAMIC)
    {
        bail!("a shared object without a dynamic section (stripped section headers?)");
    }
    let dynamic = sections
        .dynamic_table(endian, data)
        .context("reading the dynamic section")?;
    let mut needed = vec![];
    for d in &dynamic {
        if d.tag == elf::DT_NEEDED {
            needed.push(text(dynamic.string(d)?));
        }
    }
    Ok(needed)
}

/// Which undefined symbols are bound to which required version (SHT_GNU_VERSYM), keyed by
/// (library, version).
fn symbols_by_version(
    sections: &Sections,
    endian: Endianness,
    data: &[u8],
) -> Result<BTreeMap<(String, String), Vec<String>>> {
    let mut users: BTreeMap<(String, String), Vec<String>> = BTreeMap::new();
    let Some(table) = sections.versions(endian, data)? else {
        return Ok(users);
    };
    let symbols = sections.symbols(endian, data, elf::SHT_DYNSYM)?;
    for (i, s) in symbols.iter().enumerate() {
        if !s.is_undefined(endian) {
            continue;
        }
        let index = table.version_index(endian, SymbolIndex(i));
        let Some(v) = table.version(index.index())? else {
            continue;
        };
        if let Some(file) = v.file() {
            users
                .entry((text(file), text(v.name())))
                .or_default()
                .push(text(s.name(endian, symbols.strings())?));
        }
    }
    Ok(users)
}

/// Every version the library requires (SHT_GNU_VERNEED), with the symbols of `users` bound to
/// it, sorted.
fn version_needs(
    sections: &Sections,
    endian: Endianness,
    data: &[u8],
    mut users: BTreeMap<(String, String), Vec<String>>,
) -> Result<Vec<VersionNeed>> {
    let mut versions = vec![];
    let Some((mut files, link)) = sections.gnu_verneed(endian, data)? else {
        return Ok(versions);
    };
    let strings = sections.strings(endian, data, link)?;
    while let Some((need, mut auxes)) = files.next()? {
        let library = text(need.file(endian, strings)?);
        while let Some(aux) = auxes.next()? {
            let version = text(aux.name(endian, strings)?);
            let mut symbols = users
                .remove(&(library.clone(), version.clone()))
                .unwrap_or_default();
            symbols.sort();
            versions.push(VersionNeed {
                library: library.clone(),
                version,
                symbols,
            });
        }
    }
    Ok(versions)
}

/// The 64-bit ELF header `binaries/linux64` must hold, and its section table.
type Header = elf::FileHeader64<Endianness>;
type Sections<'data> = object::read::elf::SectionTable<'data, Header>;

impl Requirements {
    /// Read the requirements of an ELF file; an error unless it is a 64-bit little-endian
    /// x86_64 shared object (what `binaries/linux64` must hold).
    pub fn read(data: &[u8]) -> Result<Requirements> {
        Self::read_for(data, elf::EM_X86_64)
    }

    /// Read the requirements of an ELF file; an error unless it is a 64-bit shared object for
    /// `machine` (`EM_X86_64`, or `EM_AARCH64` for `binaries/aarch64-linux`).
    pub fn read_for(data: &[u8], machine: elf::Machine) -> Result<Requirements> {
        let (header, endian) = shared_object_header(data, machine)?;
        let executable_stack = executable_stack(header, endian, data)?;
        let sections = header.sections(endian, data)?;
        let needed = needed_libraries(&sections, endian, data)?;
        let users = symbols_by_version(&sections, endian, data)?;
        let versions = version_needs(&sections, endian, data, users)?;
        Ok(Requirements {
            needed,
            versions,
            executable_stack,
        })
    }

    /// Everything that keeps the library from being portable; empty when it is.
    pub fn problems(&self) -> Vec<Problem> {
        let mut problems: Vec<Problem> = self
            .needed
            .iter()
            .filter(|l| !ALLOWED_LIBRARIES.contains(&l.as_str()))
            .map(|l| Problem::ForeignLibrary(l.clone()))
            .collect();
        let limits = [MAX_GLIBC, MAX_GCC].map(|m| parse_version(m).unwrap());
        let (mut too_new, mut unknown) = (vec![], vec![]);
        for n in &self.versions {
            match parse_version(&n.version) {
                Some((prefix, numbers)) => match limits.iter().find(|(p, _)| *p == prefix) {
                    Some((_, max)) if numbers <= *max => {}
                    Some(_) => too_new.push(n),
                    None => unknown.push(n),
                },
                None => unknown.push(n),
            }
        }
        // Oldest first, so that the last line names the version the library needs most.
        too_new.sort_by_key(|n| parse_version(&n.version));
        problems.extend(too_new.into_iter().cloned().map(Problem::TooNew));
        problems.extend(unknown.into_iter().cloned().map(Problem::Unknown));
        if self.executable_stack {
            problems.push(Problem::ExecutableStack);
        }
        problems
    }

    /// The newest `GLIBC_*` version required (`GLIBC_2.14`), if any.
    pub fn newest_glibc(&self) -> Option<&str> {
        self.versions
            .iter()
            .filter_map(|n| match parse_version(&n.version) {
                Some(("GLIBC", numbers)) => Some((numbers, n.version.as_str())),
                _ => None,
            })
            .max()
            .map(|(_, name)| name)
    }

    /// One line: the newest glibc version, every version, every needed library.
    pub fn summary(&self) -> String {
        let mut names: Vec<&str> = self.versions.iter().map(|n| n.version.as_str()).collect();
        names.sort_by_key(|n| parse_version(n));
        names.dedup();
        format!(
            "newest glibc version {}; versions {}; needs {}",
            self.newest_glibc().unwrap_or("none"),
            if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            },
            if self.needed.is_empty() {
                "no library".to_string()
            } else {
                self.needed.join(", ")
            }
        )
    }
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn need(library: &str, version: &str) -> VersionNeed {
        VersionNeed {
            library: library.into(),
            version: version.into(),
            symbols: vec!["f".into()],
        }
    }

    fn requirements(needed: &[&str], versions: &[(&str, &str)]) -> Requirements {
        Requirements {
            needed: needed.iter().map(|s| s.to_string()).collect(),
            versions: versions.iter().map(|(l, v)| need(l, v)).collect(),
            executable_stack: false,
        }
    }

    #[test]
    fn versions_compare_by_number_not_by_text() {
        // As text, "GLIBC_2.3" > "GLIBC_2.17" and "GLIBC_2.2.5" > "GLIBC_2.17".
        let r = requirements(
            &["libc.so.6"],
            &[
                ("libc.so.6", "GLIBC_2.3"),
                ("libc.so.6", "GLIBC_2.2.5"),
                ("libc.so.6", "GLIBC_2.17"),
                ("libc.so.6", "GLIBC_2.3.4"),
            ],
        );
        assert_eq!(r.problems(), vec![]);
        assert_eq!(r.newest_glibc(), Some("GLIBC_2.17"));
        assert!(
            r.summary()
                .contains("versions GLIBC_2.2.5, GLIBC_2.3, GLIBC_2.3.4, GLIBC_2.17;"),
            "{}",
            r.summary()
        );
    }

    #[test]
    fn a_version_past_the_limit_is_a_problem() {
        let r = requirements(
            &["libc.so.6", "libgcc_s.so.1"],
            &[
                ("libc.so.6", "GLIBC_2.34"),
                ("libc.so.6", "GLIBC_2.18"),
                ("libgcc_s.so.1", "GCC_4.8.0"),
                ("libgcc_s.so.1", "GCC_7.0.0"),
                ("libc.so.6", "GLIBC_PRIVATE"),
                ("libc.so.6", "GLIBC_ABI_DT_RELR"),
            ],
        );
        let p = r.problems();
        assert_eq!(
            p,
            vec![
                Problem::TooNew(need("libgcc_s.so.1", "GCC_7.0.0")),
                Problem::TooNew(need("libc.so.6", "GLIBC_2.18")),
                Problem::TooNew(need("libc.so.6", "GLIBC_2.34")),
                Problem::Unknown(need("libc.so.6", "GLIBC_PRIVATE")),
                Problem::Unknown(need("libc.so.6", "GLIBC_ABI_DT_RELR")),
            ]
        );
        assert!(!p.iter().any(Problem::is_fatal));
        assert_eq!(r.newest_glibc(), Some("GLIBC_2.34"));
        assert_eq!(
            p[2].to_string(),
            "needs GLIBC_2.34 of libc.so.6 (newer than GLIBC_2.17) for f"
        );
        assert_eq!(
            p[0].to_string(),
            "needs GCC_7.0.0 of libgcc_s.so.1 (newer than GCC_4.8.0) for f"
        );
    }

    #[test]
    fn only_the_listed_libraries_are_allowed() {
        let r = requirements(
            &[
                "libm.so.6",
                "libstdc++.so.6",
                "libc.so.6",
                "libz.so.1",
                "libc.so.7",
            ],
            &[],
        );
        let p = r.problems();
        assert_eq!(
            p,
            ["libstdc++.so.6", "libz.so.1", "libc.so.7"].map(|l| Problem::ForeignLibrary(l.into()))
        );
        assert!(p.iter().all(Problem::is_fatal));
        let mut r = requirements(ALLOWED_LIBRARIES, &[]);
        assert_eq!(r.problems(), vec![]);
        r.executable_stack = true;
        assert_eq!(r.problems(), vec![Problem::ExecutableStack]);
    }

    #[test]
    fn long_symbol_lists_are_cut() {
        let mut n = need("libc.so.6", "GLIBC_2.34");
        n.symbols = (1..=6).map(|i| format!("s{i}")).collect();
        assert!(
            Problem::TooNew(n)
                .to_string()
                .ends_with("for s1, s2, s3, s4 and 2 more")
        );
    }

    #[test]
    fn what_is_not_an_x86_64_shared_object_is_refused() {
        let e = Requirements::read(b"PK\x03\x04 a zip").unwrap_err();
        assert_eq!(e.to_string(), "not an ELF file");
        let e = Requirements::read(&[]).unwrap_err();
        assert_eq!(e.to_string(), "not an ELF file");
        // A bare ELF header: an x86_64 shared object, with nothing to tell what it needs.
        let mut h = vec![0u8; 64];
        h[..7].copy_from_slice(b"\x7fELF\x02\x01\x01");
        let put =
            |h: &mut Vec<u8>, at: usize, v: u16| h[at..at + 2].copy_from_slice(&v.to_le_bytes());
        put(&mut h, 16, 3); // e_type ET_DYN
        put(&mut h, 18, 62); // e_machine EM_X86_64
        put(&mut h, 20, 1); // e_version
        put(&mut h, 52, 64); // e_ehsize
        put(&mut h, 54, 56); // e_phentsize
        put(&mut h, 58, 64); // e_shentsize
        let e = Requirements::read(&h).unwrap_err();
        assert!(e.to_string().contains("without a dynamic section"), "{e}");
        put(&mut h, 18, 183); // EM_AARCH64
        let e = Requirements::read(&h).unwrap_err();
        assert_eq!(e.to_string(), "an ELF file for machine 0xb7, not x86_64");
        put(&mut h, 18, 62);
        put(&mut h, 16, 2); // ET_EXEC
        let e = Requirements::read(&h).unwrap_err();
        assert_eq!(e.to_string(), "an ELF file that is not a shared object");
    }
}
