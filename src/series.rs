//! Time series of a run: every state, the specific forces, the coefficients, the law's forces
//! and the energy terms, sampled on a regular grid from the dense solution. The columns are the
//! core's declared outputs ([`gannet_core::observe::columns`]), headed with their units.

use std::path::Path;

use anyhow::{Context, Result};
use gannet_core::metrics::Metrics;
use gannet_core::observe::{self, Instant};
use gannet_core::scenario::Scenario;
use gannet_core::simulate::{Sample, simulate_sampled};

/// The sampled run: column names, their CSV headers (with units) and rows.
pub struct TimeSeries {
    pub columns: Vec<String>,
    pub headers: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    pub metrics: Metrics,
}

impl TimeSeries {
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// `(x, y)` pairs of two columns.
    pub fn xy(&self, x: &str, y: &str) -> Vec<(f64, f64)> {
        match (self.column(x), self.column(y)) {
            (Some(i), Some(j)) => self.rows.iter().map(|r| (r[i], r[j])).collect(),
            _ => vec![],
        }
    }

    pub fn write_csv(&self, path: &Path) -> Result<()> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        let mut w =
            csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
        w.write_record(&self.headers)?;
        for r in &self.rows {
            w.write_record(r.iter().map(|v| format!("{v:.12e}")))?;
        }
        w.flush()?;
        Ok(())
    }
}

/// Run `sc` and sample it every `every` seconds.
pub fn record(sc: &Scenario, every: f64) -> Result<TimeSeries> {
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let columns = observe::columns(p.segments());
    let mut rows = vec![];
    let sim = simulate_sampled(p, sc.entry, &sc.run, every, &mut |s: &Sample| {
        let at = Instant::new(p, u0, s.t, s.y, s.dy);
        rows.push(columns.iter().map(|c| c.value(&at)).collect())
    })?;
    Ok(TimeSeries {
        columns: columns.iter().map(|c| c.name()).collect(),
        headers: columns.iter().map(|c| c.header()).collect(),
        rows,
        metrics: sim.metrics(),
    })
}
