//! Every checked-in seed and regression input of every fuzz target through its harness, on the
//! stable toolchain in the workspace's test command: the harnesses run on every change, with
//! or without libFuzzer. A target's inputs are the files of `corpus/TARGET/` and
//! `regressions/TARGET/` (each input that ever failed, kept there once fixed), and for the
//! TOML readers the repository's example files too.

use std::path::{Path, PathBuf};

/// The inputs of `target`, sorted: its corpus and regression files, and `examples/*.toml` for
/// the TOML readers.
fn inputs(target: &str) -> Vec<PathBuf> {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut dirs = vec![
        here.join("corpus").join(target),
        here.join("regressions").join(target),
    ];
    if ["scenario", "sweep", "experiment"].contains(&target) {
        dirs.push(here.join("../examples"));
    }
    let mut files: Vec<PathBuf> = dirs
        .iter()
        .filter_map(|d| std::fs::read_dir(d).ok())
        .flatten()
        .map(|e| e.expect("a folder entry").path())
        .filter(|p| {
            p.is_file()
                && (p.extension().is_none_or(|e| e == "toml")
                    || !p.starts_with(here.join("../examples")))
        })
        .collect();
    files.sort();
    files
}

/// Replay every input of `target`; fails naming each input whose harness panicked.
fn replay(target: &str) {
    let (_, run) = gannet_fuzz::TARGETS
        .iter()
        .find(|(name, _)| *name == target)
        .expect("a target of that name");
    let files = inputs(target);
    assert!(
        !files.is_empty(),
        "target {target}: no seed in corpus/{target}"
    );
    let failed: Vec<String> = files
        .iter()
        .filter(|f| {
            let bytes = std::fs::read(f).expect("a readable input");
            std::panic::catch_unwind(|| run(&bytes)).is_err()
        })
        .map(|f| f.display().to_string())
        .collect();
    assert!(failed.is_empty(), "target {target}: findings on {failed:?}");
}

macro_rules! replay_tests {
    ($($target:ident),*) => {
        $(#[test]
        fn $target() {
            replay(stringify!($target));
        })*

        /// Every target of the harness crate has its replay test here.
        #[test]
        fn every_target_is_replayed() {
            let replayed = [$(stringify!($target)),*];
            for (name, _) in gannet_fuzz::TARGETS {
                assert!(replayed.contains(&name), "no replay test of target {name}");
            }
        }
    };
}

replay_tests!(
    scenario, sweep, cli, experiment, record_csv, record_mat, fmu_state, fmi2_calls, fmi3_calls
);

/// Every target has its one-line libFuzzer target calling its harness, built by cargo-fuzz.
#[test]
fn every_target_has_its_libfuzzer_target() {
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("libfuzzer");
    let manifest =
        std::fs::read_to_string(here.join("Cargo.toml")).expect("the cargo-fuzz manifest");
    for (name, _) in gannet_fuzz::TARGETS {
        let path = here.join(format!("fuzz_targets/{name}.rs"));
        let source = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            source.contains(&format!("gannet_fuzz::{name}::run(data)")),
            "{} does not call gannet_fuzz::{name}::run",
            path.display()
        );
        assert!(
            manifest.contains(&format!("name = \"{name}\"")),
            "no [[bin]] {name}"
        );
    }
}
