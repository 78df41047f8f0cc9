//! Target `sweep`: a sweep file's text through the core's reader and its expansion. Accepted:
//! the runs built are as many as it counts (at most [`MOST_RUNS_BUILT`] of them built here).
//! Refused: one line.

use gannet_core::scenario::SweepSpec;

use crate::check;

/// The most runs of one fuzzed sweep built and checked (a batch, as a worker builds them).
pub const MOST_RUNS_BUILT: usize = 64;

pub fn run(data: &[u8]) {
    let Some(text) = check::text(data) else {
        return;
    };
    if let Err(e) = expand(text) {
        check::one_line("sweep", &e.to_string());
    }
}

fn expand(text: &str) -> gannet_core::Result<()> {
    let spec = SweepSpec::from_toml(text)?;
    let count = spec.run_count();
    let runs = spec.expand_range(0..MOST_RUNS_BUILT)?;
    assert!(
        runs.len() as f64 == count.min(MOST_RUNS_BUILT as f64),
        "{} runs built of {count} counted",
        runs.len()
    );
    Ok(())
}
