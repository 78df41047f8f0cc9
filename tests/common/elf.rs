//! Small ELF shared objects written for the tests, with the needed libraries, symbol versions and
//! stack flags a test asks for (the `object` crate's ELF builder).

use object::build::elf::{Builder, Dynamic, SectionData, VersionData, VersionNeed};
use object::{Endianness, elf};

/// What the loader would see in the library.
pub struct Fake<'a> {
    pub machine: elf::Machine,
    /// `DT_NEEDED`, in order.
    pub needed: &'a [&'a str],
    /// Undefined symbols: (symbol, library, version).
    pub imports: &'a [(&'a str, &'a str, &'a str)],
    pub executable_stack: bool,
}

impl Fake<'_> {
    /// A portable library, as zig links libgannet_fmu.so for glibc 2.17.
    pub fn portable() -> Fake<'static> {
        Fake {
            machine: elf::EM_X86_64,
            needed: &["libm.so.6", "libc.so.6", "ld-linux-x86-64.so.2"],
            imports: &[
                ("memcpy", "libc.so.6", "GLIBC_2.14"),
                ("__tls_get_addr", "ld-linux-x86-64.so.2", "GLIBC_2.3"),
                ("malloc", "libc.so.6", "GLIBC_2.2.5"),
                ("free", "libc.so.6", "GLIBC_2.2.5"),
                ("fmod", "libm.so.6", "GLIBC_2.2.5"),
            ],
            executable_stack: false,
        }
    }

    pub fn write(&self) -> Vec<u8> {
        let mut b = Builder::new(Endianness::Little, true);
        b.header.e_type = elf::ET_DYN;
        b.header.e_machine = self.machine;
        b.header.e_phoff = 0x40;

        let section = b.sections.add();
        section.name = b".shstrtab"[..].into();
        section.sh_type = elf::SHT_STRTAB;
        section.data = SectionData::SectionString;

        let mut alloc = vec![];
        for (name, sh_type, align, data) in [
            (".dynsym", elf::SHT_DYNSYM, 8, SectionData::DynamicSymbol),
            (".dynstr", elf::SHT_STRTAB, 1, SectionData::DynamicString),
            (
                ".gnu.version",
                elf::SHT_GNU_VERSYM,
                2,
                SectionData::GnuVersym,
            ),
            (
                ".gnu.version_r",
                elf::SHT_GNU_VERNEED,
                8,
                SectionData::GnuVerneed,
            ),
        ] {
            let section = b.sections.add();
            section.name = name.as_bytes().into();
            section.sh_type = sh_type;
            section.sh_flags = elf::SHF_ALLOC;
            section.sh_addralign = align;
            section.data = data;
            alloc.push(section.id());
        }
        let dynstr = alloc[1];

        let mut dynamic: Vec<Dynamic> = self
            .needed
            .iter()
            .map(|l| Dynamic::String {
                tag: elf::DT_NEEDED,
                val: l.as_bytes().to_vec().into(),
            })
            .collect();
        for tag in [
            elf::DT_STRTAB,
            elf::DT_STRSZ,
            elf::DT_SYMTAB,
            elf::DT_VERSYM,
            elf::DT_VERNEED,
            elf::DT_VERNEEDNUM,
        ] {
            dynamic.push(Dynamic::Auto { tag });
        }
        dynamic.push(Dynamic::Integer {
            tag: elf::DT_NULL,
            val: 0,
        });
        let section = b.sections.add();
        section.name = b".dynamic"[..].into();
        section.sh_type = elf::SHT_DYNAMIC;
        section.sh_flags = elf::SHF_ALLOC | elf::SHF_WRITE;
        section.sh_addralign = 8;
        section.sh_entsize = 16;
        section.sh_link_section = Some(dynstr);
        section.data = SectionData::Dynamic(dynamic);
        let dynamic = section.id();
        alloc.push(dynamic);

        let mut files = vec![];
        let mut versions = vec![];
        for &(symbol, library, version) in self.imports {
            let file = match files.iter().find(|(l, _)| *l == library) {
                Some(&(_, id)) => id,
                None => {
                    let id = b.version_files.add(library.as_bytes().to_vec().into());
                    files.push((library, id));
                    id
                }
            };
            let id = match versions
                .iter()
                .find(|(l, v, _)| *l == library && *v == version)
            {
                Some(&(_, _, id)) => id,
                None => {
                    let id = b.versions.add(VersionData::Need(VersionNeed {
                        file,
                        name: version.as_bytes().to_vec().into(),
                        flags: elf::VersionFlags(0),
                    }));
                    versions.push((library, version, id));
                    id
                }
            };
            let s = b.dynamic_symbols.add();
            s.name = symbol.as_bytes().to_vec().into();
            s.set_st_info(elf::STB_GLOBAL, elf::STT_FUNC);
            s.version = id;
        }

        b.set_section_sizes();
        let segment = b.segments.add();
        segment.p_type = elf::PT_LOAD;
        segment.p_flags = elf::PF_R | elf::PF_W;
        segment.p_filesz = 0x1000;
        segment.p_memsz = 0x1000;
        segment.p_align = 0x1000;
        for id in &alloc {
            segment.append_section(b.sections.get_mut(*id));
        }
        let section = b.sections.get(dynamic);
        let segment = b.segments.add();
        segment.p_type = elf::PT_DYNAMIC;
        segment.p_flags = elf::PF_R | elf::PF_W;
        segment.p_align = 8;
        segment.append_section_range(section);
        let segment = b.segments.add();
        segment.p_type = elf::PT_GNU_STACK;
        segment.p_flags = if self.executable_stack {
            elf::PF_R | elf::PF_W | elf::PF_X
        } else {
            elf::PF_R | elf::PF_W
        };
        segment.p_align = 16;

        let mut out = vec![];
        b.write(&mut out).expect("the fake library is written");
        out
    }
}
