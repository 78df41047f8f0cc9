//! Many runs at once: a sweep run in parallel, one [`RunResult`] per run, and its CSV. Its
//! figures are [`crate::figures::sweep`]'s. A run is dropped where its sweep asks
//! ([`Engine`]): in the core's 1-D model, or in the rapier scene
//! ([`gannet_rapier::scenario_drop`]), whose metrics fill the same columns.

use std::io::{IsTerminal, Write};
use std::path::Path;

use anyhow::{Context, Result, anyhow};
use gannet_core::metrics::{self, Metric, Metrics};
use gannet_core::parameters::{BETA, HEIGHT, SPEED};
use gannet_core::scenario::{Engine, SPRING_KEY, Scenario, SweepRun, SweepSpec};
use gannet_core::simulate::simulate;
use gannet_rapier::scenario_drop::NOT_AVAILABLE;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

/// One finished run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The swept fields and their values, as text.
    pub settings: Vec<(String, String)>,
    /// The run's scenario, checked.
    pub scenario: Scenario,
    /// What the run measured.
    pub metrics: Metrics,
    /// Where it was dropped.
    pub engine: Engine,
}

impl RunResult {
    /// The value of the swept field `key`, as text.
    pub fn setting(&self, key: &str) -> Option<&str> {
        self.settings
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The label of the design, without the impact speed or height (what a curve over U0
    /// shares). A 3-D entry's tilt and sideways speed stay in it: a curve is one way of entering.
    pub fn design(&self) -> String {
        self.label(|k| !is_impact(k))
    }

    /// The swept settings that `keep` keeps, as `symbol=value`.
    pub fn label(&self, keep: impl Fn(&str) -> bool) -> String {
        let s: Vec<String> = self
            .settings
            .iter()
            .filter(|(k, _)| keep(k))
            .map(|(k, v)| format!("{}={}", short(k), v.trim_matches('"')))
            .collect();
        if s.is_empty() {
            "base".into()
        } else {
            s.join(" ")
        }
    }

    /// Whether the projectile has more than one segment.
    pub fn is_sprung(&self) -> bool {
        self.scenario.projectile.segments() > 1
    }

    /// What the run's colour stands for: its spring (or its custom chain).
    pub fn spring(&self) -> String {
        spring_name(&self.scenario)
    }

    /// What else the design varies, beyond its spring, its cone and its impact speed or height.
    pub fn rest(&self) -> String {
        self.label(|k| !is_impact(k) && k != BETA.key && k != SPRING_KEY)
    }
}

/// Whether `key` sets the impact itself (its speed or the drop height), what the figures put
/// on their x axis or read from the metrics' `u0`.
fn is_impact(key: &str) -> bool {
    key == SPEED.key || key == HEIGHT.key
}

/// A swept field's short label: the declared symbol (`beta`), else the key's last part.
fn short(key: &str) -> &str {
    match gannet_core::parameters::ALL.iter().find(|q| q.key == key) {
        Some(q) => q.symbol,
        None => key.rsplit('.').next().unwrap_or(key),
    }
}

/// What a run's spring is called in a legend: the paper's spring with its stiffness, or the
/// custom chain.
fn spring_name(sc: &Scenario) -> String {
    match &sc.spring {
        Some(s) => s.describe(),
        None => format!(
            "custom chain, {} segment{}",
            sc.projectile.segments(),
            if sc.projectile.segments() == 1 {
                ""
            } else {
                "s"
            }
        ),
    }
}

/// Every run of `spec` built and checked, on every core, in slices of
/// [`CHECK_SLICE`] runs: how many runs it has, or the error of its first bad run (in the
/// sweep's order, as [`SweepSpec::expand`] names it). What a cluster's client does once before
/// it sends out batches, so that a bad sweep is refused before any of it runs.
pub fn check_all(spec: &SweepSpec) -> Result<usize> {
    let n = spec.run_count();
    if n > gannet_core::scenario::MAX_SWEEP_RUNS as f64 {
        return Ok(spec.expand()?.len());
    }
    let n = n as usize;
    let slices: Vec<Result<usize, gannet_core::Error>> = (0..n.div_ceil(CHECK_SLICE))
        .into_par_iter()
        .map(|k| {
            let at = k * CHECK_SLICE;
            spec.expand_range(at..at + CHECK_SLICE).map(|r| r.len())
        })
        .collect();
    let mut total = 0;
    for s in slices {
        total += s?;
    }
    Ok(total)
}

/// The runs [`check_all`] builds at once on a core: a few hundred kB of scenarios.
pub const CHECK_SLICE: usize = 256;

/// Run every scenario in parallel, with a progress bar on a terminal.
pub fn run_all(runs: Vec<SweepRun>) -> Result<Vec<RunResult>> {
    let bar = ProgressBar::new(runs.len() as u64);
    if std::io::stdout().is_terminal() && std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, eta {eta}")
                .expect("a valid template"),
        );
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    let out: Result<Vec<RunResult>> = runs
        .into_par_iter()
        .map(|r| {
            let m = drop(&r.scenario, r.engine);
            bar.inc(1);
            let settings = r
                .settings
                .iter()
                .map(|(k, v)| (k.clone(), v.to_string()))
                .collect::<Vec<_>>();
            let metrics = m.with_context(|| {
                format!(
                    "run {}",
                    settings
                        .iter()
                        .map(|(k, v)| format!("{k}={v}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })?;
            Ok(RunResult {
                settings,
                scenario: r.scenario,
                metrics,
                engine: r.engine,
            })
        })
        .collect();
    bar.finish_and_clear();
    out
}

/// The metrics of `sc`'s drop in `engine`.
fn drop(sc: &Scenario, engine: Engine) -> Result<Metrics> {
    match engine {
        Engine::OneD => Ok(simulate(&sc.projectile, sc.entry, &sc.run)?),
        Engine::Rapier => Ok(gannet_rapier::scenario_drop::scenario_drop(sc)?),
    }
}

/// Whether `engine` gives `metric` (the rapier scene not all: [`NOT_AVAILABLE`]).
fn gives(engine: Engine, metric: &Metric) -> bool {
    engine == Engine::OneD || !NOT_AVAILABLE.iter().any(|m| std::ptr::eq(*m, metric))
}

/// One CSV row of metrics per run: the swept fields `keys` (the sweep's,
/// [`gannet_core::scenario::SweepSpec::keys`]; a run that does not set one has it empty), then
/// every metric the core declares
/// ([`gannet_core::metrics::ALL`]), headed with its unit; a metric the run has not got (or its
/// engine cannot give, or that is not finite) is empty, "not available".
/// The folder of `path` must exist.
pub fn write_csv(results: &[RunResult], keys: &[String], path: &Path) -> Result<()> {
    let file = crate::output::paths::create(path)?;
    write_csv_to(results, keys, file, &path.display().to_string())
}

/// [`write_csv`]'s rows into `sink` (`what` names it in an error: a file's path). The Python
/// package's sweeps write through this one writer, so their frames hold the CLI's digits.
pub fn write_csv_to(
    results: &[RunResult],
    keys: &[String],
    sink: impl Write,
    what: &str,
) -> Result<()> {
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(sink));
    let mut head: Vec<String> = keys.to_vec();
    head.push("peak_kind_body".into());
    head.extend(
        metrics::ALL
            .iter()
            .map(|m| format!("{} [{}]", m.quantity.name, m.quantity.unit)),
    );
    let fail = |e: csv::Error| anyhow!("writing {what}: {e}");
    w.write_record(&head).map_err(fail)?;
    for r in results {
        let m = &r.metrics;
        let mut row: Vec<String> = keys
            .iter()
            .map(|k| r.setting(k).unwrap_or("").trim_matches('"').to_string())
            .collect();
        row.push(m.peak_kind_body.name().into());
        row.extend(metrics::ALL.iter().map(|q| {
            (q.value)(m)
                .filter(|x| x.is_finite() && gives(r.engine, q))
                .map_or(String::new(), |x| format!("{x:.9e}"))
        }));
        w.write_record(&row).map_err(fail)?;
    }
    w.flush().with_context(|| format!("writing {what}"))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_3d_entry_is_part_of_the_design_and_the_impact_is_not() {
        let spec = SweepSpec::from_toml(
            "engine = \"rapier\"\n[base]\nnose.beta_deg = 45\nentry.speed = 3.1\n\
             run.duration = 0.002\n[grid]\n\"entry.tilt_deg\" = [0, 10]\n\
             \"entry.speed\" = [2, 3]\n",
        )
        .unwrap();
        let runs = run_all(spec.expand().unwrap()).unwrap();
        let designs: Vec<String> = runs.iter().map(|r| r.design()).collect();
        // Two tilts, each a design (a curve over the speed), named by the tilt's symbol.
        assert_eq!(designs, ["theta=0", "theta=10", "theta=0", "theta=10"]);
        assert_eq!(runs[0].rest(), runs[0].design());
    }
}
