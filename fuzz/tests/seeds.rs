//! The generated seeds of the corpora (`corpus/`): FMU states serialised by the FMUs
//! themselves, FMI call sequences, MAT-files, CSV records and command lines. Each is checked
//! against its file, so that a change in the FMUs' state format or in a harness's decoding
//! shows here; `GANNET_UPDATE_SEEDS=1 cargo test -p gannet-fuzz --release --test seeds`
//! writes them again.

use std::path::Path;

use gannet_fmu::exports::*;
use gannet_fuzz::fmi2_host::Host2;
use gannet_fuzz::fmi3_host::{Host3, Kind};
use gannet_fuzz::fmu::model;
use gannet_fuzz::state_calls;

// The fit crate's MAT-file writer, shared rather than written again.
#[path = "../../fit/tests/common/mod.rs"]
mod fit_common;

/// Bytes of the hostile reals of `gannet_fuzz::bytes` by index: 0, 1e-4, 1e-3, 1, 3.1.
const ZERO: u8 = 0;
const E4: u8 = 7;
const E3: u8 = 8;
const ONE: u8 = 12;
const SPEED: u8 = 15;

/// FMI 2.0 call sequences: [model, kind, logging, calls with their argument bytes...] (the
/// calls as `fmi2_calls::CALLS` numbers them).
const FMI2_CALLS: [(&str, &[u8]); 3] = [
    // The 1-segment projectile in co-simulation: set up, initialise, two steps of 1 ms, every
    // value, a state got and round-tripped, terminate.
    (
        "cs-projectile-steps",
        &[
            1, 1, 1, 0, 0, 0, 0, 0, 0, 1, 2, 5, ZERO, E3, 1, 4, 1, 5, E3, E3, 1, 4, 1, 16, 0, 16,
            2, 0, 4, 1, 18,
        ],
    ),
    // The 2-segment projectile in model exchange: initialise, event then continuous mode, a
    // time, states, derivatives, indicators, a completed step, a directional derivative.
    (
        "me-projectile-derivatives",
        &[
            2, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 14, 15, 6, E4, 10, 3, 8, 3, 9, 3, 12, 0, 17, 2, 0, 1,
            1, 2, ONE, 4, 1,
        ],
    ),
    // The force law in co-simulation: two inputs set before initialisation, every value.
    (
        "cs-force-inputs",
        &[
            0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 3, 2, 0, 1, E3, SPEED, 2, 4, 1, 5, ZERO, E3, 0, 4, 1,
        ],
    ),
];

/// FMI 3.0 call sequences: [model, flags (1 CS, 2 event mode, 4 logging), calls...].
const FMI3_CALLS: [(&str, &[u8]); 3] = [
    (
        "cs-projectile-steps",
        &[
            1, 5, 0, 0, 0, 0, 0, 0, 1, 4, ZERO, E3, 1, 3, 1, 3, 4, E3, E3, 1, 16, 0, 16, 2, 0, 3,
            1, 3, 19,
        ],
    ),
    (
        "me-projectile-derivatives",
        &[
            3, 0, 0, 0, 0, 0, 0, 0, 1, 14, 5, E4, 9, 3, 7, 3, 8, 3, 11, 0, 17, 1, 0, 1, 1, ONE, 18,
            1, 0, 1, 1, ONE,
        ],
    ),
    (
        "cs-force-inputs",
        &[
            0, 1, 0, 0, 0, 0, 0, 0, 2, 2, 0, 1, 3, E3, SPEED, 1, 3, 1, 3, 4, ZERO, E3, 0,
        ],
    ),
];

/// Command lines (the harness reads their arguments apart by NUL bytes).
const COMMAND_LINES: [(&str, &[&str]); 8] = [
    (
        "simulate",
        &[
            "simulate", "--cone", "45", "--spring", "firm", "--speed", "3.1",
        ],
    ),
    (
        "simulate-height",
        &[
            "simulate",
            "--height",
            "1",
            "--duration",
            "0.05",
            "--csv",
            "drop.csv",
        ],
    ),
    (
        "sweep",
        &[
            "sweep",
            "--cone",
            "45,60",
            "--speed",
            "2.2,3.1",
            "--set",
            "nose.h_body=0.1,0.25",
            "--no-plots",
        ],
    ),
    (
        "law",
        &[
            "law",
            "--cone",
            "60",
            "--depth",
            "0,0.01,0.02",
            "--velocity",
            "3.1",
            "--json",
        ],
    ),
    ("table", &["table"]),
    (
        "fmu",
        &[
            "fmu",
            "--segments",
            "2",
            "--fmi-version",
            "3",
            "--out",
            "fmus",
        ],
    ),
    ("optimize", &["optimize", "--help"]),
    ("fit", &["fit", "experiment.toml", "--out", "fit"]),
];

/// Records: [layout, bytes of the file...] (`record_csv::format`'s layouts).
const CSV_RECORDS: [(&str, &[u8]); 2] = [
    (
        "authors-layout",
        b"\x01t_s,axial_g\n0,1\n0.000248,1\n0.000496,0.5\n0.000744,-2.5\n0.000992,-1\n",
    ),
    (
        "index-layout",
        b"\x00 0, 1\n1e-3, 0.9\n2e-3, -3\n3e-3, -1.5\n",
    ),
];

/// Every generated seed: (target, file name, bytes).
fn seeds() -> Vec<(&'static str, String, Vec<u8>)> {
    let mut all = vec![];
    for (name, bytes) in FMI2_CALLS {
        all.push(("fmi2_calls", name.to_string(), bytes.to_vec()));
    }
    for (name, bytes) in FMI3_CALLS {
        all.push(("fmi3_calls", name.to_string(), bytes.to_vec()));
    }
    for (name, line) in COMMAND_LINES {
        all.push(("cli", name.to_string(), line.join("\0").into_bytes()));
    }
    for (name, bytes) in CSV_RECORDS {
        all.push(("record_csv", name.to_string(), bytes.to_vec()));
    }
    all.extend(mat_seeds());
    all.extend(state_seeds());
    all
}

/// MAT-files of the authors' layout (time and force columns of one matrix `x`), compressed
/// and not: [layout 0, variable 0 (`x`), the file...].
fn mat_seeds() -> Vec<(&'static str, String, Vec<u8>)> {
    let data = vec![0.0, 2.5e-4, 5e-4, 7.5e-4, 1.0, 1.0, -2.0, -1.0];
    [
        ("authors-layout-x", true),
        ("authors-layout-x-plain", false),
    ]
    .into_iter()
    .map(|(name, compressed)| {
        let mut bytes = vec![0, 0];
        bytes.extend(fit_common::mat_file(
            &[("x", 4, 2, data.clone())],
            compressed,
        ));
        ("record_mat", name.to_string(), bytes)
    })
    .collect()
}

/// States the FMUs serialise: each model, FMI 2.0 and 3.0, after initialisation and a step
/// (co-simulation): [how, model, the state...] (`fmu_state::run`'s layout).
fn state_seeds() -> Vec<(&'static str, String, Vec<u8>)> {
    let mut all = vec![];
    for m in [0u8, 2] {
        let model = model(m as usize);
        let h = Host2::new(&model, 1, false).expect("an FMI 2.0 instance");
        h.ok("setup", fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0));
        h.ok("enter", fmi2EnterInitializationMode(h.c));
        h.ok("exit", fmi2ExitInitializationMode(h.c));
        assert!(h.ok("step", fmi2DoStep(h.c, 0.0, 1e-3, 1)));
        let mut st = std::ptr::null_mut();
        assert!(h.ok("get", unsafe { fmi2GetFMUstate(h.c, &mut st) }));
        let mut bytes = vec![1 | 16, m];
        bytes.extend(unsafe { state_calls::serialize(&h, st) }.expect("a serialised state"));
        unsafe { fmi2FreeFMUstate(h.c, &mut st) };
        all.push(("fmu_state", format!("fmi2-cs-model{m}"), bytes));
        let h = Host3::new(
            &model,
            Kind {
                co_simulation: true,
                event_mode: false,
                logging: false,
            },
        )
        .expect("an FMI 3.0 instance");
        h.ok(
            "enter",
            fmi3::fmi3EnterInitializationMode(h.c, 0, 0.0, 0.0, 0, 0.0),
        );
        h.ok("exit", fmi3::fmi3ExitInitializationMode(h.c));
        let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
        let s = unsafe { fmi3::fmi3DoStep(h.c, 0.0, 1e-3, 1, &mut a, &mut b, &mut c, &mut t) };
        assert!(h.ok("step", s));
        let mut st = std::ptr::null_mut();
        assert!(h.ok("get", unsafe { fmi3::fmi3GetFMUState(h.c, &mut st) }));
        let mut bytes = vec![3 | 16, m];
        bytes.extend(unsafe { state_calls::serialize(&h, st) }.expect("a serialised state"));
        unsafe { fmi3::fmi3FreeFMUState(h.c, &mut st) };
        all.push(("fmu_state", format!("fmi3-cs-model{m}"), bytes));
    }
    all
}

#[test]
fn generated_seeds_are_checked_in() {
    let corpus = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let update = std::env::var_os("GANNET_UPDATE_SEEDS").is_some();
    for (target, name, bytes) in seeds() {
        let path = corpus.join(target).join(&name);
        if update {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &bytes).unwrap();
        }
        let have = std::fs::read(&path).unwrap_or_default();
        assert!(
            have == bytes,
            "{} differs from its generated seed: GANNET_UPDATE_SEEDS=1 cargo test -p gannet-fuzz --release --test seeds",
            path.display()
        );
    }
}

/// The bytes the call seeds use for reals decode to the reals they are meant to be.
#[test]
fn the_seeds_reals_are_the_ones_meant() {
    use gannet_fuzz::bytes::HOSTILE;
    for (byte, meant) in [
        (ZERO, 0.0),
        (E4, 1e-4),
        (E3, 1e-3),
        (ONE, 1.0),
        (SPEED, 3.1),
    ] {
        assert_eq!(
            HOSTILE[byte as usize].to_bits(),
            f64::to_bits(meant),
            "byte {byte}"
        );
    }
}
