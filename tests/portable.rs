//! `gannet fmu` and the portability of the library it ships: which library it takes, what it
//! refuses or warns about, and `gannet fmu --check` on packaged FMUs, over libraries written by
//! the tests (tests/common/elf.rs) and the one cargo built here.

mod common;

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, SystemTime};

use common::elf::Fake;
use common::scratch;
use object::elf;

/// Run `exe` (a copy of gannet the test just wrote, some of the time). Linux refuses to run a
/// file that a process holds open for writing: a child another test thread forks while the
/// copy's descriptor is open holds it until it execs, so the run is tried again a few times.
fn run(exe: &Path, args: &[&str]) -> Output {
    for _ in 0..50 {
        match Command::new(exe).args(args).output() {
            Err(e) if e.kind() == std::io::ErrorKind::ExecutableFileBusy => {
                std::thread::sleep(Duration::from_millis(20));
            }
            o => return o.expect("gannet runs"),
        }
    }
    panic!(
        "{} stayed busy (open for writing) for a second",
        exe.display()
    )
}

fn gannet(args: &[&str]) -> Output {
    run(Path::new(env!("CARGO_BIN_EXE_gannet")), args)
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn write(dir: &Path, name: &str, fake: &Fake) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, fake.write()).unwrap();
    p
}

/// The bytes of the one binaries/linux64/*.so inside an FMU.
fn shipped(fmu: &Path) -> Vec<u8> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let names: Vec<String> = z
        .file_names()
        .filter(|n| n.starts_with("binaries/linux64/"))
        .map(String::from)
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    let mut so = vec![];
    z.by_name(&names[0]).unwrap().read_to_end(&mut so).unwrap();
    so
}

fn fmus(dir: &Path) -> [String; 2] {
    ["WaterEntryForce.fmu", "SegmentedProjectile.fmu"].map(|f| dir.join(f).display().to_string())
}

/// glibc 2.34 moved libpthread and libdl into libc: what a library linked there needs.
const GLIBC_2_34: &[(&str, &str, &str)] = &[
    ("malloc", "libc.so.6", "GLIBC_2.2.5"),
    ("pthread_key_create", "libc.so.6", "GLIBC_2.34"),
    ("dlsym", "libc.so.6", "GLIBC_2.34"),
    ("__libc_start_main", "libc.so.6", "GLIBC_2.34"),
    ("memcpy", "libc.so.6", "GLIBC_2.14"),
];

fn needs_glibc_2_34() -> Fake<'static> {
    Fake {
        needed: &["libc.so.6"],
        imports: GLIBC_2_34,
        ..Fake::portable()
    }
}

#[test]
fn a_portable_library_is_shipped_silently_and_passes_the_check() {
    let d = scratch("portable-ok");
    let lib = write(&d, "lib.so", &Fake::portable());
    let out = d.join("fmu");
    let o = gannet(&[
        "fmu",
        "--out",
        out.to_str().unwrap(),
        "--library",
        lib.to_str().unwrap(),
        "--require-portable",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), "", "no warning");
    for f in fmus(&out) {
        assert_eq!(shipped(Path::new(&f)), std::fs::read(&lib).unwrap());
    }

    let [a, b] = fmus(&out);
    let o = gannet(&["fmu", "--check", &a, &b]);
    assert!(o.status.success(), "{}{}", stdout(&o), stderr(&o));
    let text = stdout(&o);
    assert_eq!(text.lines().count(), 2, "{text}");
    for line in text.lines() {
        assert!(line.contains(".fmu!binaries/linux64/"), "{line}");
        assert!(
            line.ends_with(
                ".so: portable: newest glibc version GLIBC_2.14; versions GLIBC_2.2.5, \
                 GLIBC_2.3, GLIBC_2.14; needs libm.so.6, libc.so.6, ld-linux-x86-64.so.2"
            ),
            "{line}"
        );
    }
}

#[test]
fn a_glibc_2_34_library_is_shipped_with_a_warning_refused_when_required_and_fails_the_check() {
    let d = scratch("portable-2.34");
    let lib = write(&d, "lib.so", &needs_glibc_2_34());
    let out = d.join("fmu");
    let o = gannet(&[
        "fmu",
        "--out",
        out.to_str().unwrap(),
        "--library",
        lib.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.starts_with("warning: "), "{e}");
    for want in [
        "is not portable (the FMUs load only on Linux with glibc >= 2.34)",
        "it needs GLIBC_2.34 of libc.so.6 (newer than GLIBC_2.17) for \
         __libc_start_main, dlsym, pthread_key_create",
        "scripts/portable-fmu.sh",
        "--target x86_64-unknown-linux-gnu.2.17",
    ] {
        assert!(e.contains(want), "{want:?} in {e}");
    }
    assert!(!e.contains("GLIBC_2.14 of"), "2.14 is fine: {e}");

    let [a, b] = fmus(&out);
    let o = gannet(&["fmu", "--check", &a, &b]);
    assert_eq!(o.status.code(), Some(2), "{}", stdout(&o));
    let text = stdout(&o);
    assert_eq!(
        text.matches(": NOT PORTABLE: newest glibc version GLIBC_2.34;")
            .count(),
        2,
        "{text}"
    );
    assert_eq!(
        text.matches("  - it needs GLIBC_2.34 of libc.so.6").count(),
        2,
        "{text}"
    );
    assert!(
        stderr(&o).contains("2 of 2 linux64 binaries are not portable"),
        "{}",
        stderr(&o)
    );
    // One bad FMU among good ones fails the check too.
    let good = write(&d, "good.so", &Fake::portable());
    let o = gannet(&["fmu", "--check", good.to_str().unwrap(), &a]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("1 of 2 linux64 binaries"),
        "{}",
        stderr(&o)
    );

    let strict = d.join("strict");
    let o = gannet(&[
        "fmu",
        "--out",
        strict.to_str().unwrap(),
        "--library",
        lib.to_str().unwrap(),
        "--require-portable",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("GLIBC_2.34"), "{}", stderr(&o));
    assert!(!strict.exists(), "nothing is written");
}

#[test]
fn a_library_beyond_glibc_or_not_for_x86_64_linux_is_refused() {
    let d = scratch("portable-refused");
    let cases = [
        (
            Fake {
                needed: &["libc.so.6", "libstdc++.so.6", "libm.so.6"],
                ..Fake::portable()
            },
            "refusing to ship",
            "it needs libstdc++.so.6, which is not one of libc.so.6, libm.so.6, libdl.so.2, \
             libpthread.so.0, librt.so.1, libgcc_s.so.1, ld-linux-x86-64.so.2",
        ),
        (
            Fake {
                machine: elf::EM_AARCH64,
                ..Fake::portable()
            },
            "cannot be shipped in binaries/linux64",
            "not x86_64",
        ),
    ];
    for (i, (fake, first, second)) in cases.iter().enumerate() {
        let lib = write(&d, &format!("lib{i}.so"), fake);
        let out = d.join(format!("fmu{i}"));
        let o = gannet(&[
            "fmu",
            "--out",
            out.to_str().unwrap(),
            "--library",
            lib.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains(first) && e.contains(second), "{e}");
        assert!(!out.exists(), "nothing is written");
        let o = gannet(&["fmu", "--check", lib.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2));
        assert!(stdout(&o).contains(second), "{}", stdout(&o));
    }
    let text = d.join("notes.txt");
    std::fs::write(&text, "not a library").unwrap();
    let o = gannet(&[
        "fmu",
        "--library",
        text.to_str().unwrap(),
        "--out",
        d.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not an ELF file"), "{}", stderr(&o));
    let o = gannet(&["fmu", "--check", text.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not a zip file"), "{}", stderr(&o));
}

#[test]
fn an_executable_stack_is_not_portable() {
    let d = scratch("portable-stack");
    let lib = write(
        &d,
        "lib.so",
        &Fake {
            executable_stack: true,
            ..Fake::portable()
        },
    );
    let o = gannet(&[
        "fmu",
        "--out",
        d.to_str().unwrap(),
        "--library",
        lib.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert!(
        stderr(&o).contains("(the FMUs may not load on other Linux systems)")
            && stderr(&o).contains("executable stack"),
        "{}",
        stderr(&o)
    );
    let o = gannet(&["fmu", "--check", lib.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
}

/// The library cargo built here, read by the checker, against binutils' reading of it.
#[test]
fn the_check_reads_what_the_linker_wrote() {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_gannet"));
    let native = exe.parent().unwrap().join("deps/libgannet_fmu.so");
    let o = gannet(&["fmu", "--check", native.to_str().unwrap()]);
    let text = stdout(&o);
    let versions: Vec<&str> = text
        .split("; versions ")
        .nth(1)
        .and_then(|s| s.split(';').next())
        .unwrap_or_else(|| panic!("{text}"))
        .split(", ")
        .collect();
    assert!(versions.contains(&"GLIBC_2.2.5"), "{text}");
    assert!(
        text.contains("needs ") && text.contains("libc.so.6"),
        "{text}"
    );
    let newest: Vec<u32> = text
        .split("newest glibc version GLIBC_")
        .nth(1)
        .and_then(|s| s.split(';').next())
        .unwrap()
        .split('.')
        .map(|n| n.parse().unwrap())
        .collect();
    // Portable exactly when it needs nothing past 2.17 (a native build on a glibc >= 2.34
    // system, such as this project's machines, needs GLIBC_2.34 and fails).
    assert_eq!(o.status.success(), newest <= vec![2, 17], "{text}");
    if !o.status.success() {
        assert!(
            text.contains(&format!("  - it needs GLIBC_2.{}", newest[1])),
            "{text}"
        );
    }

    // objdump -T lists each dynamic symbol with its version: the same set of versions.
    let Ok(dump) = Command::new("objdump").arg("-T").arg(&native).output() else {
        eprintln!("objdump not installed: the cross-check is skipped");
        return;
    };
    let dump = String::from_utf8_lossy(&dump.stdout);
    let mut theirs: Vec<&str> = dump
        .split_whitespace()
        .map(|w| w.trim_matches(|c| c == '(' || c == ')'))
        .filter(|w| w.starts_with("GLIBC_") || w.starts_with("GCC_"))
        .collect();
    theirs.sort();
    theirs.dedup();
    let mut ours = versions.clone();
    ours.sort();
    assert_eq!(ours, theirs, "{text}\n{dump}");
}

/// A `gannet` laid out as cargo lays it out, in a scratch target dir, with the libraries a
/// test puts beside it.
struct Layout {
    exe: PathBuf,
    native: PathBuf,
    portable: PathBuf,
}

fn layout(name: &str) -> Layout {
    let target = scratch(name).join("target");
    let release = target.join("release");
    std::fs::create_dir_all(release.join("deps")).unwrap();
    std::fs::create_dir_all(target.join("x86_64-unknown-linux-gnu/release")).unwrap();
    let exe = release.join("gannet");
    std::fs::copy(env!("CARGO_BIN_EXE_gannet"), &exe).unwrap();
    Layout {
        exe,
        native: release.join("deps/libgannet_fmu.so"),
        portable: target.join("x86_64-unknown-linux-gnu/release/libgannet_fmu.so"),
    }
}

fn set_age(p: &Path, seconds_ago: u64) {
    std::fs::File::options()
        .write(true)
        .open(p)
        .unwrap()
        .set_modified(SystemTime::now() - Duration::from_secs(seconds_ago))
        .unwrap();
}

#[test]
fn the_portable_build_is_taken_first_unless_its_sources_changed_since() {
    let l = layout("portable-choice");
    let portable = Fake::portable().write();
    let native = needs_glibc_2_34().write();
    std::fs::write(&l.portable, &portable).unwrap();
    std::fs::write(&l.native, &native).unwrap();
    // Cargo's dep-info beside the library: what it was built from.
    let src = l.exe.parent().unwrap().join("my src");
    std::fs::create_dir_all(&src).unwrap();
    let (law, lib) = (src.join("law.rs"), src.join("lib.rs"));
    std::fs::write(&law, "").unwrap();
    std::fs::write(&lib, "").unwrap();
    let escaped = |p: &Path| p.display().to_string().replace(' ', "\\ ");
    std::fs::write(
        l.portable.with_extension("d"),
        format!(
            "{}: {} {}\n",
            l.portable.display(),
            escaped(&law),
            escaped(&lib)
        ),
    )
    .unwrap();
    for f in [&law, &lib] {
        set_age(f, 600);
    }
    let out = l.exe.parent().unwrap().join("fmu");
    let args = ["fmu", "--out", out.to_str().unwrap()];
    let [fmu, _] = fmus(&out);

    // Newer than its sources, and than gannet's own (which comes later in a cargo build).
    set_age(&l.portable, 300);
    let o = run(&l.exe, &args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
    assert_eq!(shipped(Path::new(&fmu)), portable);

    // A source changed after the portable build: the native one goes, with both warnings.
    set_age(&law, 60);
    let o = run(&l.exe, &args);
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains(&format!(
            "libgannet_fmu.so is older than its sources ({} changed since",
            law.display()
        )) && e.contains("rebuild it with `bash scripts/portable-fmu.sh`"),
        "{e}"
    );
    assert!(
        e.contains("glibc >= 2.34"),
        "and the native one's warning: {e}"
    );
    assert_eq!(shipped(Path::new(&fmu)), native);
    set_age(&lib, 60);
    let e = stderr(&run(&l.exe, &args));
    assert!(e.contains(" and 1 more changed since"), "{e}");

    // Without its dep-info (gannet shipped without the source tree) it cannot be judged stale.
    std::fs::remove_file(l.portable.with_extension("d")).unwrap();
    let o = run(&l.exe, &args);
    assert!(o.status.success());
    assert_eq!(stderr(&o), "");
    assert_eq!(shipped(Path::new(&fmu)), portable);

    // No portable build: the native one, with the warning that says how to get one.
    std::fs::remove_file(&l.portable).unwrap();
    let o = run(&l.exe, &args);
    assert!(o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("glibc >= 2.34") && e.contains("scripts/portable-fmu.sh"),
        "{e}"
    );
    assert_eq!(shipped(Path::new(&fmu)), native);

    // Neither: an error that says how to build the portable one.
    std::fs::remove_file(&l.native).unwrap();
    let o = run(&l.exe, &args);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("scripts/portable-fmu.sh"),
        "{}",
        stderr(&o)
    );
}
