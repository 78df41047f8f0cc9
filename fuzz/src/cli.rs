//! Target `cli`: a command line for `gannet` (the bytes split at NUL bytes into arguments)
//! through the real clap parser and every check the command makes before any work
//! ([`gannet::cli::command_line::check`]: nothing is run or written). Refused: one line. The
//! working folder is the harness's scratch folder, so relative paths stay in it.

use std::ffi::OsString;

use crate::{check, scratch};

/// The most arguments one fuzzed command line has (a longer one is cut).
const MOST_ARGS: usize = 64;

pub fn run(data: &[u8]) {
    in_scratch_folder();
    let args: Vec<OsString> = data
        .split(|&b| b == 0)
        .take(MOST_ARGS)
        .map(|a| String::from_utf8_lossy(a).into_owned().into())
        .collect();
    if let Err(e) = gannet::cli::command_line::check(args) {
        check::one_line("gannet", &e);
    }
}

/// Change into the scratch folder (once).
fn in_scratch_folder() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::env::set_current_dir(scratch::folder()).expect("the scratch folder");
    });
}
