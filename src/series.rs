//! Time series of a run: every state, the specific forces, the coefficients, the law's forces
//! and the energy terms, sampled on a regular grid from the dense solution.

use std::path::Path;

use anyhow::{Context, Result};
use gannet_core::metrics::Metrics;
use gannet_core::projectile::Projectile;
use gannet_core::scenario::Scenario;
use gannet_core::simulate::{Sample, simulate_sampled};

/// The sampled run: column names and rows.
pub struct TimeSeries {
    pub columns: Vec<String>,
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
        w.write_record(&self.columns)?;
        for r in &self.rows {
            w.write_record(r.iter().map(|v| format!("{v:.12e}")))?;
        }
        w.flush()?;
        Ok(())
    }
}

fn columns(p: &Projectile) -> Vec<String> {
    let n = p.segments();
    let mut c = vec!["t".to_string(), "t_star".into(), "S".into()];
    for prefix in ["x", "v", "a", "f"] {
        c.extend((1..=n).map(|i| format!("{prefix}_{i}")));
    }
    c.extend((1..n).map(|j| format!("L_{j}")));
    for name in [
        "C_body",
        "C_nose",
        "F_u",
        "F_d",
        "F_b",
        "F_h",
        "m_a",
        "dm_dS",
        "C_d",
        "A_b",
        "V_s",
        "E_kinetic",
        "E_spring",
        "E_water",
        "W_drag",
        "W_buoyancy",
        "W_dampers",
        "D_unsteady",
        "W_gravity",
        "ledger_residual_over_E0",
    ] {
        c.push(name.into());
    }
    c
}

fn row(p: &Projectile, u0: f64, s: &Sample) -> Vec<f64> {
    let n = p.segments();
    let h = p.law().cone_height();
    let q = p.force_scale(u0);
    let mut r = vec![s.t, s.t * u0 / h, p.depth(s.y)];
    r.extend_from_slice(&s.y[..2 * n]);
    r.extend_from_slice(&s.dy[n..2 * n]);
    r.extend((0..n).map(|i| p.specific_force(s.dy, i)));
    r.extend((0..n.saturating_sub(1)).map(|j| p.link_force(s.y, j)));
    let f = p.hydro(s.y);
    let e = p.energy(s.y);
    let e0 = p.initial_energy(u0);
    r.extend([
        p.body_force(s.dy) / q,
        p.nose_force(s.y, s.dy) / q,
        f.unsteady,
        f.drag,
        f.buoyancy,
        f.hydro,
        f.added_mass,
        f.dm_ds,
        f.drag_coefficient,
        f.wetted_area,
        f.submerged_volume,
        e.kinetic,
        e.spring,
        e.water,
        e.work_drag,
        e.work_buoyancy,
        e.dissipated_dampers,
        e.dissipated_unsteady,
        e.work_gravity,
        e.ledger_residual(e0) / e0,
    ]);
    r
}

/// Run `sc` and sample it every `every` seconds.
pub fn record(sc: &Scenario, every: f64) -> Result<TimeSeries> {
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let mut rows = vec![];
    let sim = simulate_sampled(p, sc.entry, &sc.run, every, &mut |s: &Sample| {
        rows.push(row(p, u0, s))
    })?;
    Ok(TimeSeries {
        columns: columns(p),
        rows,
        metrics: sim.metrics(),
    })
}
