//! The fuzz harnesses of Gannet: each takes the bytes a fuzzer (or a checked-in corpus file)
//! gives, drives the real code with them, and panics on a finding, that is, an invariant broken:
//!
//! - nothing panics (the harness catches nothing: a panic is the finding);
//! - a refusal is one line, not empty ([`check::one_line`]);
//! - a result that is accepted holds only finite numbers ([`check::finite`]);
//! - an FMI call answers a valid status, and never OK with a value that is not finite;
//! - memory and work stay bounded by what the input asked (libFuzzer's `-rss_limit_mb`,
//!   `-malloc_limit_mb` and `-timeout` enforce that; the harnesses only keep their own runs
//!   short, see [`scenario::SHORT_RUN`]).
//!
//! One module per target, named as the target in `fuzz/fuzz_targets/`: [`scenario`], [`sweep`],
//! [`cli`], [`experiment`], [`record_csv`], [`record_mat`], [`fmu_state`], [`fmi2_calls`],
//! [`fmi3_calls`]. Below them: the invariants ([`check`]), the decoding of bytes into values and
//! calls ([`bytes`]), a scratch folder for the readers that take paths ([`scratch`]), and the
//! FMU instances the FMI harnesses make ([`fmu`], [`fmi2_host`], [`fmi3_host`]). `tests/replay.rs` runs every checked-in
//! corpus and regression file through the same functions on stable.

pub mod bytes;
pub mod check;
pub mod cli;
pub mod experiment;
pub mod fmi2_calls;
pub mod fmi2_host;
pub mod fmi3_calls;
pub mod fmi3_host;
pub mod fmu;
pub mod fmu_state;
pub mod record_csv;
pub mod record_mat;
pub mod scenario;
pub mod scratch;
pub mod state_calls;
pub mod sweep;

/// A harness: the bytes of one input, a panic on a finding.
pub type Harness = fn(&[u8]);

/// Every target: its name (the folder of its corpus and regressions) and its harness.
pub const TARGETS: [(&str, Harness); 9] = [
    ("scenario", scenario::run),
    ("sweep", sweep::run),
    ("cli", cli::run),
    ("experiment", experiment::run),
    ("record_csv", record_csv::run),
    ("record_mat", record_mat::run),
    ("fmu_state", fmu_state::run),
    ("fmi2_calls", fmi2_calls::run),
    ("fmi3_calls", fmi3_calls::run),
];
