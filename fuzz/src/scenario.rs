//! Target `scenario`: a scenario file's text through the core's reader, checked and built, then
//! a short drop of it. Accepted: every metric the drop reports finite, a time series' sample
//! count within the scenario's own limit. Refused: one line.

use gannet_core::metrics::{ALL, Metrics};
use gannet_core::scenario::ScenarioSpec;
use gannet_core::simulate::simulate;

use crate::check;

/// The most time after impact a fuzzed drop runs (s): past the first slam peak of a paper
/// prototype, so that the peak trackers run, yet a few milliseconds of work per input.
pub const SHORT_RUN: f64 = 0.02;

/// The largest drop a fuzzed scenario runs, in state variables and in steps asked for
/// (`run.duration / run.max_step`, after [`SHORT_RUN`]): a scenario that asks for more is
/// built and checked, not run. The core allows far more (10^6 segments, 10^7 steps), work a
/// user asks for and gets, which would only slow the fuzzer to a few inputs a second.
pub const MOST_STATES: usize = 64;
pub const MOST_STEPS: f64 = 1e5;

pub fn run(data: &[u8]) {
    let Some(text) = check::text(data) else {
        return;
    };
    match drop(text) {
        Ok(Some(m)) => finite_metrics("scenario", &m),
        Ok(None) => {}
        Err(e) => check::one_line("scenario", &e.to_string()),
    }
}

/// The scenario `text` read, built and dropped for at most [`SHORT_RUN`] (`None`: too large a
/// drop to run here).
fn drop(text: &str) -> gannet_core::Result<Option<Metrics>> {
    let sc = ScenarioSpec::from_toml(text)?.build()?;
    if let Ok(n) = sc.sample_count(sc.output_interval) {
        assert!(
            n as f64 <= sc.max_samples,
            "{n} samples allowed above run.max_samples = {}",
            sc.max_samples
        );
    }
    let mut run = sc.run;
    run.duration = run.duration.min(SHORT_RUN);
    if sc.projectile.state_len() > MOST_STATES
        || run.duration / run.tolerances.max_step > MOST_STEPS
    {
        return Ok(None);
    }
    simulate(&sc.projectile, sc.entry, &run).map(Some)
}

/// Every metric of `m` that is reported at all is finite (one not available is `None`).
pub fn finite_metrics(what: &str, m: &Metrics) {
    for metric in ALL {
        if let Some(v) = (metric.value)(m) {
            assert!(v.is_finite(), "{what}: {} = {v}", metric.quantity.name);
        }
    }
}
