//! The other platforms' libraries as files: whether one is what its platform loads (the file
//! format, the machine, a library rather than a program), and the universal Mach-O file that
//! FMI 2.0's `binaries/darwin64` holds for both kinds of Mac.

use anyhow::{Context, Result, bail};
use object::macho::{self, FatHeader, MachHeader64};
use object::read::macho::MachHeader;
use object::read::pe::{ImageNtHeaders, PeFile64};
use object::{Endianness, FileKind, pe};

use super::platform::{Format, Platform};
use super::portable::Requirements;

/// Check that `data` is a library `p` loads: for Linux, an ELF shared object for its machine
/// that needs only glibc's libraries ([`Requirements`]); for Windows, a PE32+ x86_64 DLL; for
/// macOS, a 64-bit Mach-O dynamic library for its CPU. Linux libraries come back with what
/// they need of the loader.
pub fn check(p: &Platform, data: &[u8]) -> Result<Option<Requirements>> {
    match p.format {
        Format::Elf(machine) => Requirements::read_for(data, machine).map(Some),
        Format::Pe => check_dll(data).map(|()| None),
        Format::MachO(cpu) => check_dylib(data, cpu).map(|()| None),
    }
}

fn check_dll(data: &[u8]) -> Result<()> {
    if FileKind::parse(data).ok() != Some(FileKind::Pe64) {
        bail!("not a 64-bit PE file (a Windows DLL)");
    }
    let file = PeFile64::parse(data).context("reading the PE file")?;
    let header = file.nt_headers().file_header();
    if header.machine.get(object::LittleEndian) != pe::IMAGE_FILE_MACHINE_AMD64 {
        bail!("a PE file that is not for x86_64");
    }
    if header.characteristics.get(object::LittleEndian) & pe::IMAGE_FILE_DLL == pe::FileFlags(0) {
        bail!("a PE file that is not a DLL");
    }
    Ok(())
}

fn check_dylib(data: &[u8], cpu: macho::CpuType) -> Result<()> {
    if FileKind::parse(data).ok() != Some(FileKind::MachO64) {
        bail!("not a 64-bit Mach-O file");
    }
    let header = MachHeader64::<Endianness>::parse(data, 0).context("reading the Mach-O file")?;
    let endian = header.endian()?;
    if header.cputype(endian) != cpu {
        bail!(
            "a Mach-O file for CPU type {:#x}, not {:#x}",
            header.cputype(endian).0,
            cpu.0
        );
    }
    if header.filetype(endian) != macho::MH_DYLIB {
        bail!("a Mach-O file that is not a dynamic library");
    }
    Ok(())
}

/// The slices of a universal file are aligned to 2^14 bytes, the page size of arm64 macOS (as
/// Apple's `lipo` aligns them).
const SLICE_ALIGN: u32 = 14;

/// One universal ("fat") Mach-O file holding the 64-bit Mach-O `slices`, each at an offset
/// aligned to 2^14 (mach-o/fat.h: a big-endian `fat_header`, one `fat_arch` a slice); a single
/// slice is returned as it is.
pub fn universal(slices: &[&[u8]]) -> Result<Vec<u8>> {
    if let [one] = slices {
        return Ok(one.to_vec());
    }
    let align = 1usize << SLICE_ALIGN;
    let header_size = size_of::<FatHeader>() + slices.len() * size_of::<macho::FatArch32>();
    let mut out = Vec::new();
    out.extend_from_slice(&macho::FAT_MAGIC.to_be_bytes());
    out.extend_from_slice(&(slices.len() as u32).to_be_bytes());
    let mut offset = header_size.next_multiple_of(align);
    for s in slices {
        let h = MachHeader64::<Endianness>::parse(*s, 0).context("a slice is no Mach-O file")?;
        let e = h.endian()?;
        let size = u32::try_from(s.len()).context("a slice of 4 GiB or more")?;
        let at = u32::try_from(offset).context("a universal file of 4 GiB or more")?;
        for word in [h.cputype(e).0, h.cpusubtype(e).0, at, size, SLICE_ALIGN] {
            out.extend_from_slice(&word.to_be_bytes());
        }
        offset = (offset + s.len()).next_multiple_of(align);
    }
    for s in slices {
        out.resize(out.len().next_multiple_of(align), 0);
        out.extend_from_slice(s);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bare 64-bit Mach-O header (no load commands) for `cpu`, then `tail` bytes.
    fn mach_o(cpu: macho::CpuType, tail: usize) -> Vec<u8> {
        let mut h = vec![];
        for word in [macho::MH_MAGIC_64, cpu.0, 3, macho::MH_DYLIB.0, 0, 0, 0, 0] {
            h.extend_from_slice(&word.to_le_bytes());
        }
        h.resize(h.len() + tail, 0xab);
        h
    }

    #[test]
    fn a_universal_file_holds_each_slice_aligned_and_named_by_its_cpu() {
        use object::read::macho::{FatArch, MachOFatFile32};
        let (intel, arm) = (
            mach_o(macho::CPU_TYPE_X86_64, 5000),
            mach_o(macho::CPU_TYPE_ARM64, 7),
        );
        let fat = universal(&[&intel, &arm]).unwrap();
        let file = MachOFatFile32::parse(&*fat).unwrap();
        let arches = file.arches();
        assert_eq!(arches.len(), 2);
        for (a, (slice, cpu)) in arches.iter().zip([
            (&intel, macho::CPU_TYPE_X86_64),
            (&arm, macho::CPU_TYPE_ARM64),
        ]) {
            assert_eq!(a.cputype(), cpu);
            assert_eq!(a.cpusubtype().0, 3);
            assert_eq!(a.offset() % (1 << SLICE_ALIGN), 0);
            assert_eq!(a.data(&*fat).unwrap(), slice.as_slice());
        }
        // One slice is the thin file itself; what is no Mach-O file is refused.
        assert_eq!(universal(&[&arm]).unwrap(), arm);
        assert!(universal(&[&arm, b"MZ"]).is_err());
    }

    #[test]
    fn what_is_no_windows_or_mac_library_is_named() {
        let win = &super::super::platform::ALL[2];
        let e = check(win, b"\x7fELF\x02\x01\x01").unwrap_err();
        assert_eq!(e.to_string(), "not a 64-bit PE file (a Windows DLL)");
        let mac = &super::super::platform::ALL[4];
        let e = check(mac, b"MZ").unwrap_err();
        assert_eq!(e.to_string(), "not a 64-bit Mach-O file");
    }
}
