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

/// The runs of `spec` in `range` (clipped to its runs) built and checked in slices of
/// [`CHECK_SLICE`], so that memory stays that of a slice: how many there are, or the error of
/// the first bad one (in the sweep's order, as [`SweepSpec::expand`] names it). What a cluster's client does while its workers run the batches, so that
/// a bad sweep is refused early; on one thread, to take one core at most beside workers on
/// the same machine.
pub fn check_range(spec: &SweepSpec, range: std::ops::Range<usize>) -> Result<usize> {
    let n = spec.run_count();
    if n > gannet_core::scenario::MAX_SWEEP_RUNS as f64 {
        return Ok(spec.expand()?.len());
    }
    let end = range.end.min(n as usize);
    let mut total = 0;
    for at in (range.start..end).step_by(CHECK_SLICE) {
        total += spec.expand_range(at..(at + CHECK_SLICE).min(end))?.len();
    }
    Ok(total)
}

/// The runs [`check_range`] holds at once: a few hundred kB of scenarios.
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

/// [`write_csv`]'s rows into `sink` (`what` names it in an error: a file's path).
pub fn write_csv_to(
    results: &[RunResult],
    keys: &[String],
    sink: impl Write,
    what: &str,
) -> Result<()> {
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(sink));
    let mut head = text_head(keys);
    head.extend(metric_heads());
    let fail = |e: csv::Error| anyhow!("writing {what}: {e}");
    w.write_record(&head).map_err(fail)?;
    for r in results {
        let mut row = text_cells(r, keys);
        row.extend(metrics::ALL.iter().map(|q| cell(r, q).unwrap_or_default()));
        w.write_record(&row).map_err(fail)?;
    }
    w.flush().with_context(|| format!("writing {what}"))?;
    Ok(())
}

/// The sweep's results.csv split by kind, for a program that reads it into typed columns
/// without parsing every number (the Python package, a cluster's batches): its text columns
/// as CSV (the swept fields and the peak's kind, headed), and each metric column as the
/// numbers results.csv's text reads back to, not-available ones NaN.
#[derive(Debug, Clone, PartialEq)]
pub struct Columns {
    /// The text columns' CSV: a header, then a row per run.
    pub text: Vec<u8>,
    /// The metric columns' names, as results.csv heads them.
    pub names: Vec<String>,
    /// The metric columns one after another, each a value per run.
    pub values: Vec<f64>,
}

/// [`write_csv`]'s table as [`Columns`]: the same cells, the numbers read back from the text
/// results.csv holds (10 significant digits), so that a reader of either gets the same floats.
pub fn columns(results: &[RunResult], keys: &[String]) -> Result<Columns> {
    let mut w = csv::Writer::from_writer(vec![]);
    let fail = |e: csv::Error| anyhow!("writing the sweep's columns: {e}");
    w.write_record(text_head(keys)).map_err(fail)?;
    for r in results {
        w.write_record(text_cells(r, keys)).map_err(fail)?;
    }
    let text = w
        .into_inner()
        .map_err(|e| anyhow!("writing the sweep's columns: {e}"))?;
    let mut values = Vec::with_capacity(metrics::ALL.len() * results.len());
    for q in metrics::ALL {
        values.extend(results.iter().map(|r| {
            cell(r, q)
                .and_then(|s| s.parse::<f64>().ok())
                .unwrap_or(f64::NAN)
        }));
    }
    Ok(Columns {
        text,
        names: metric_heads().collect(),
        values,
    })
}

/// The heads of the columns of text: the swept fields, then the kind of the body's peak.
fn text_head(keys: &[String]) -> Vec<String> {
    let mut head = keys.to_vec();
    head.push("peak_kind_body".into());
    head
}

/// Run `r`'s cells under [`text_head`]: each swept field's value as text (empty where the
/// run does not set it), then its body's kind of peak.
fn text_cells(r: &RunResult, keys: &[String]) -> Vec<String> {
    let mut row: Vec<String> = keys
        .iter()
        .map(|k| r.setting(k).unwrap_or("").trim_matches('"').to_string())
        .collect();
    row.push(r.metrics.peak_kind_body.name().into());
    row
}

/// Each metric's column head: its name and unit.
fn metric_heads() -> impl Iterator<Item = String> {
    metrics::ALL
        .iter()
        .map(|m| format!("{} [{}]", m.quantity.name, m.quantity.unit))
}

/// Run `r`'s value of `q` as results.csv writes it (10 significant digits), or none where it
/// is not available: not measured, not given by the run's engine, or not finite.
fn cell(r: &RunResult, q: &Metric) -> Option<String> {
    (q.value)(&r.metrics)
        .filter(|x| x.is_finite() && gives(r.engine, q))
        .map(|x| format!("{x:.9e}"))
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

    #[test]
    fn the_columns_hold_what_results_csv_reads_back_to() {
        // A rigid and a sprung run, each with two cases that leave each other's field empty.
        let one_d = "[base]\nnose.beta_deg = 45\nentry.speed = 3.1\nrun.duration = 0.05\n\
                     [grid]\n\"projectile.spring\" = [\"rigid\", \"firm\"]\n\
                     [[cases]]\n\"entry.speed\" = 2.2\n[[cases]]\n\"nose.h_body\" = 0.3\n";
        let text = same_cells(one_d, 0);
        assert_eq!(
            (&*text[0][2], &*text[1][1]),
            ("", ""),
            "each case leaves the other's empty"
        );
        // The rapier scene leaves the energy ledger's metrics empty: NaN in the columns.
        same_cells(
            &format!("engine = \"rapier\"\n{}", one_d.replace("0.05", "0.002")),
            4,
        );
    }

    /// The sweep `toml`'s [`columns`] hold the cells of its results.csv: the same text, each
    /// number the float its text reads back to, NaN where it is empty (at least
    /// `empty_at_least` cells). Its rows of text.
    fn same_cells(toml: &str, empty_at_least: usize) -> Vec<Vec<String>> {
        let spec = SweepSpec::from_toml(toml).unwrap();
        let runs = run_all(spec.expand().unwrap()).unwrap();
        let keys = spec.keys();
        let mut csv = vec![];
        write_csv_to(&runs, &keys, &mut csv, "a test").unwrap();
        let c = columns(&runs, &keys).unwrap();
        let table = |text: &[u8]| -> (Vec<String>, Vec<Vec<String>>) {
            let mut r = csv::Reader::from_reader(text);
            let head = r.headers().unwrap().iter().map(String::from).collect();
            let rows = r
                .records()
                .map(|r| r.unwrap().iter().map(String::from).collect());
            (head, rows.collect())
        };
        let ((head, rows), (text_head, text)) = (table(&csv), table(&c.text));
        let width = keys.len() + 1;
        assert_eq!((rows.len(), text.len(), width), (4, 4, 4));
        assert_eq!(text_head[..], head[..width]);
        assert_eq!(c.names[..], head[width..]);
        assert_eq!(c.values.len(), c.names.len() * rows.len());
        let mut empty = 0;
        for (i, row) in rows.iter().enumerate() {
            assert_eq!(row[..width], text[i][..], "row {i}'s text columns");
            for (j, cell) in row[width..].iter().enumerate() {
                let value = c.values[j * rows.len() + i];
                if cell.is_empty() {
                    empty += 1;
                    assert!(
                        value.is_nan(),
                        "{}: empty in the CSV, {value} here",
                        c.names[j]
                    );
                } else {
                    let read: f64 = cell.parse().unwrap();
                    assert_eq!(read.to_bits(), value.to_bits(), "{} of row {i}", c.names[j]);
                }
            }
        }
        assert!(empty >= empty_at_least, "{empty} empty cells");
        text
    }
}
