//! Time series of a run: every state, the specific forces, the coefficients, the law's forces
//! and the energy terms, sampled on a regular grid from the dense solution. The columns are the
//! core's declared outputs ([`gannet_core::observe::columns`]), headed with their units.
//!
//! Nothing is held in memory that the request does not need: a CSV streams its rows to the
//! file, a plot keeps the columns it draws at a bounded number of points, and a request for
//! more samples than `run.max_samples`, or more numbers than `run.max_values`, is refused
//! before the run.

use std::io::Write;
use std::path::Path;

use anyhow::{Result, anyhow};
use gannet_core::metrics::Metrics;
use gannet_core::observe::{self, Instant};
use gannet_core::scenario::Scenario;
use gannet_core::simulate::{Sample, simulate_sampled};

/// The most points a plotted series keeps: far more than a panel has pixels.
pub const PLOT_POINTS: usize = 20_000;

/// Stream the time series of `sc`, every `sc.output_interval` seconds, to a CSV file at `path`
/// (its folder must exist); the run's metrics.
pub fn write_csv(sc: &Scenario, path: &Path) -> Result<Metrics> {
    sc.table_rows(
        sc.output_interval,
        observe::columns(sc.projectile.segments()).len(),
    )?;
    let file = crate::output::paths::create(path)?;
    write_csv_to(sc, file, &path.display().to_string())
}

/// Stream the time series of `sc`, every `sc.output_interval` seconds, as CSV into `sink`
/// (`what` names it in an error: a file's path); the run's metrics. [`write_csv`] and the
/// Python package's `simulate` write through this one writer, so their columns and digits are
/// the same.
pub fn write_csv_to(sc: &Scenario, sink: impl Write, what: &str) -> Result<Metrics> {
    let p = &sc.projectile;
    let columns = observe::columns(p.segments());
    sc.table_rows(sc.output_interval, columns.len())?;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(sink));
    // A closed pipe (`--csv /dev/stdout | head`) ends the command quietly.
    let io_fail = |e: std::io::Error| match e.kind() {
        std::io::ErrorKind::BrokenPipe => anyhow!(crate::output::stdout::ClosedPipe),
        _ => anyhow!("writing {what}: {e}"),
    };
    let fail = |e: csv::Error| match e.kind() {
        csv::ErrorKind::Io(io) if io.kind() == std::io::ErrorKind::BrokenPipe => {
            anyhow!(crate::output::stdout::ClosedPipe)
        }
        _ => anyhow!("writing {what}: {e}"),
    };
    w.write_record(columns.iter().map(|c| c.header()))
        .map_err(fail)?;
    // The sink cannot stop the run: keep the first write error and write nothing after it.
    let mut error: Option<csv::Error> = None;
    let mut row: Vec<String> = Vec::with_capacity(columns.len());
    let sim = simulate_sampled(
        p,
        sc.entry,
        &sc.run,
        sc.output_interval,
        &mut |s: &Sample| {
            if error.is_some() {
                return;
            }
            let at = Instant::new(p, u0, s.t, s.y, s.dy);
            row.clear();
            row.extend(columns.iter().map(|c| format!("{:.12e}", c.value(&at))));
            if let Err(e) = w.write_record(&row) {
                error = Some(e);
            }
        },
    )?;
    if let Some(e) = error {
        return Err(fail(e));
    }
    w.flush().map_err(io_fail)?;
    let mut inner = w.into_inner().map_err(|e| io_fail(e.into_error()))?;
    inner.flush().map_err(io_fail)?;
    Ok(sim.metrics())
}

/// Some columns of a run, sampled for a plot.
pub struct Traces {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
    pub metrics: Metrics,
}

impl Traces {
    /// `(x, y)` pairs of two of the recorded columns (empty if either was not recorded).
    pub fn xy(&self, x: &str, y: &str) -> Vec<(f64, f64)> {
        let at = |n: &str| self.names.iter().position(|c| c == n);
        match (at(x), at(y)) {
            (Some(i), Some(j)) => self.rows.iter().map(|r| (r[i], r[j])).collect(),
            _ => vec![],
        }
    }
}

/// Run `sc` and keep the columns named `names` (as [`observe::Column::name`]), every `every`
/// seconds, or coarser so that at most [`PLOT_POINTS`] samples are kept.
pub fn record(sc: &Scenario, every: f64, names: &[&str]) -> Result<Traces> {
    let every = every.max(sc.span() / (PLOT_POINTS - 1) as f64);
    sc.sample_count(every)?;
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let all = observe::columns(p.segments());
    let columns: Vec<&observe::Column> = names
        .iter()
        .map(|n| {
            all.iter()
                .find(|c| c.name() == *n)
                .ok_or_else(|| anyhow!("no column {n} in a time series"))
        })
        .collect::<Result<_>>()?;
    let mut rows = vec![];
    let sim = simulate_sampled(p, sc.entry, &sc.run, every, &mut |s: &Sample| {
        let at = Instant::new(p, u0, s.t, s.y, s.dy);
        rows.push(columns.iter().map(|c| c.value(&at)).collect())
    })?;
    Ok(Traces {
        names: names.iter().map(|n| n.to_string()).collect(),
        rows,
        metrics: sim.metrics(),
    })
}
