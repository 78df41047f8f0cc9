//! `gannet simulate`: one drop, its metrics, and optionally its time series and plot.

use std::path::{Path, PathBuf};

use anyhow::Result;
use clap::Args;

use crate::args::DropArgs;
use crate::series::{self, TimeSeries};
use gannet::plot::{self, Mark, Panel, Series};
use gannet_core::observe::law::{F_BUOYANCY, F_DRAG, F_UNSTEADY};
use gannet_core::observe::projectile::TIME;

#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub drop: DropArgs,
    /// Write the time series (every state, f_i, C_body, C_nose, F_u, F_d, F_b, m_a, energies).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Draw C_body and C_nose against t*, and the law's forces against t, into a PNG.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Print the metrics as one JSON object (SI units) instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: &SimulateArgs) -> Result<()> {
    let sc = a.drop.scenario()?;
    let ts = series::record(&sc, sc.output_interval)?;
    if let Some(f) = &a.csv {
        ts.write_csv(f)?;
    }
    if let Some(f) = &a.plot {
        draw(&ts, f, &title(&sc))?;
    }
    let m = &ts.metrics;
    if a.json {
        let mut v = serde_json::to_value(m)?;
        v["spring"] = sc.spring.map(|s| s.label()).into();
        println!("{}", serde_json::to_string(&v)?);
        return Ok(());
    }
    let f = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.5}"));
    let g = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.4e}"));
    println!("{}", title(&sc));
    println!(
        "  C_max body   {}  at t* = {} ({:?})",
        f(m.c_max_body),
        f(m.t_star_max_body),
        m.peak_kind_body
    );
    println!(
        "  C_max nose   {}  at t* = {}",
        f(m.c_max_nose),
        f(m.t_star_max_nose)
    );
    println!(
        "  C global max {}  at t* = {}",
        f(m.c_global_max_body),
        f(m.t_star_global_max_body)
    );
    println!(
        "  jerk body    {} m/s^3 (J* = {} s/m), nose {} m/s^3",
        g(m.jerk_body),
        g(m.jerk_star_body),
        g(m.jerk_nose)
    );
    println!(
        "  impulse      {} N s over 0.1 s ({} m/s per unit body mass)",
        f(m.impulse_body),
        f(m.impulse_per_mass)
    );
    println!(
        "  omega0       {:.3} rad/s, omega0 h/U0 = {:.4}",
        m.omega0, m.omega0_h_over_u0
    );
    println!(
        "  energy       {:.4} E0 at the end; ledger closes to {:.1e} E0; {} steps",
        m.energy_end_over_e0, m.ledger_max_residual, m.steps
    );
    Ok(())
}

pub fn title(sc: &gannet_core::scenario::Scenario) -> String {
    let p = &sc.projectile;
    let spring = sc
        .spring
        .map_or_else(|| format!("{} segments", p.segments()), |s| s.label());
    format!(
        "beta = {} deg, {}, U0 = {:.3} m/s",
        p.law().nose().beta_deg,
        spring,
        sc.entry.impact_speed(p.law().water().g)
    )
}

fn draw(ts: &TimeSeries, path: &Path, title: &str) -> Result<()> {
    let time = TIME.quantity.name;
    let c = Panel {
        title: format!("Force coefficients, {title}"),
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "C = F / (0.5 rho A U0^2) (-)".into(),
        series: vec![
            Series {
                label: "C_body".into(),
                points: ts.xy("t_star", "C_body"),
                mark: Mark::Line,
                colour: 0,
            },
            Series {
                label: "C_nose".into(),
                points: ts.xy("t_star", "C_nose"),
                mark: Mark::Line,
                colour: 1,
            },
        ],
        ..Default::default()
    };
    let ms = |v: Vec<(f64, f64)>| v.into_iter().map(|(t, y)| (t * 1e3, y)).collect::<Vec<_>>();
    let forces = Panel {
        title: "Hydrodynamic forces on the nose".into(),
        x_label: "t (ms)".into(),
        y_label: "force (N)".into(),
        series: vec![
            Series {
                label: "F_u (unsteady)".into(),
                points: ms(ts.xy(time, F_UNSTEADY.quantity.name)),
                mark: Mark::Line,
                colour: 0,
            },
            Series {
                label: "F_d (steady drag)".into(),
                points: ms(ts.xy(time, F_DRAG.quantity.name)),
                mark: Mark::Line,
                colour: 1,
            },
            Series {
                label: "F_b (buoyancy)".into(),
                points: ms(ts.xy(time, F_BUOYANCY.quantity.name)),
                mark: Mark::Line,
                colour: 2,
            },
        ],
        ..Default::default()
    };
    plot::draw(path, &[c, forces], 1, 2)
}
