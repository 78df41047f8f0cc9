//! `gannet simulate`: one drop, its metrics, and optionally its time series and plot.

use std::path::{Path, PathBuf};

use anyhow::Result;
use clap::Args;

use gannet_core::metrics::Metrics;
use gannet_core::scenario::Scenario;
use gannet_core::simulate::simulate;

use crate::cli::drop_args::DropArgs;
use crate::figures::drop::{coefficients_and_forces, drop_columns};
use crate::figures::plot::Colour;
use crate::figures::style::spring_colour;
use crate::study::series;

/// `gannet simulate`'s flags.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub drop: DropArgs,
    /// Write the time series (every state, f_i, C_body, C_nose, F_u, F_d, F_b, m_a, energies)
    /// every run.output_interval into FILE (its folder must exist).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Draw C_body and C_nose, and the law's forces, against t* around the slam (three times
    /// the first peaks' t*) into a PNG (its folder must exist).
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Print the metrics as one JSON object (SI units) instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Run the drop; print its metrics (text or JSON), and write the CSV and the plots asked for.
pub fn run(a: &SimulateArgs) -> Result<()> {
    let sc = check(a)?;
    // The metrics come from the solver's own trackers: nothing is sampled unless asked.
    let m = match &a.csv {
        Some(f) => series::write_csv(&sc, f)?,
        None => simulate(&sc.projectile, sc.entry, &sc.run)?,
    };
    if let Some(f) = &a.plot {
        draw(&sc, &m, f)?;
        for written in crate::cli::neck_study::for_scenario(&sc, f, &title(&sc))? {
            eprintln!("wrote {}", written.display());
        }
    }
    if a.json {
        crate::out!("{}", json(&sc, &m)?);
        return Ok(());
    }
    crate::output::stdout::print(&text(&sc, &m))
}

/// Every refusal before any work, nothing run or written: the paths, the scenario, the size of
/// the time series; the scenario to run.
pub fn check(a: &SimulateArgs) -> Result<Scenario> {
    if let Some(f) = &a.csv {
        crate::output::paths::output_file("--csv", f, None)?;
    }
    if let Some(f) = &a.plot {
        crate::output::paths::output_file("--plot", f, Some("png"))?;
    }
    let sc = a.drop.scenario()?;
    if a.csv.is_some() {
        let columns = gannet_core::observe::columns(sc.projectile.segments()).len();
        sc.table_rows(sc.output_interval, columns)?;
    }
    Ok(sc)
}

/// `--json`'s line: the metrics as one JSON object (SI units), with the scenario's spring (its
/// label, or null for a custom chain). The Python package's `simulate` reports this same text.
pub fn json(sc: &Scenario, m: &Metrics) -> Result<String> {
    let mut v = serde_json::to_value(m)?;
    v["spring"] = sc.spring.map(|s| s.label()).into();
    Ok(serde_json::to_string(&v)?)
}

/// The metrics as text, with the same names as the JSON.
fn text(sc: &Scenario, m: &Metrics) -> String {
    let f = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.5}"));
    let g = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.4e}"));
    let window = m
        .impulse_window
        .map_or("-".to_string(), gannet_core::quantity::number);
    [
        title(sc),
        format!(
            "  C_max body   {}  at t* = {} ({})",
            f(m.c_max_body),
            f(m.t_star_max_body),
            m.peak_kind_body.name()
        ),
        format!(
            "  C_max nose   {}  at t* = {} ({})",
            f(m.c_max_nose),
            f(m.t_star_max_nose),
            m.peak_kind_nose.name()
        ),
        format!(
            "  C global max {}  at t* = {}",
            f(m.c_global_max_body),
            f(m.t_star_global_max_body)
        ),
        format!(
            "  jerk body    {} m/s^3 (J* = {} s/m), nose {} m/s^3",
            g(m.jerk_body),
            g(m.jerk_star_body),
            g(m.jerk_nose)
        ),
        format!(
            "  impulse      {} N s over {window} s after impact ({} m/s per unit body mass)",
            f(m.impulse_body),
            f(m.impulse_per_mass)
        ),
        format!(
            "  omega0       {:.3} rad/s, omega0 h/U0 = {:.4}",
            m.omega0, m.omega0_h_over_u0
        ),
        format!(
            "  energy       {:.4} E0 at the end; ledger closes to {:.1e} E0; {} steps\n",
            m.energy_end_over_e0, m.ledger_max_residual, m.steps
        ),
    ]
    .join("\n")
}

/// `beta = 60 deg, firm spring (8160 N/m), U0 = 3.100 m/s`; a custom chain by its segments.
pub fn title(sc: &Scenario) -> String {
    let p = &sc.projectile;
    let n = p.segments();
    let spring = sc.spring.map_or_else(
        || match n {
            1 => "1 segment (rigid)".to_string(),
            _ => format!("{n} segments"),
        },
        |s| s.describe(),
    );
    format!(
        "beta = {} deg, {}, U0 = {:.3} m/s",
        p.law().nose().beta_deg,
        spring,
        sc.entry.impact_speed(p.law().water().g)
    )
}

/// The run's colour: its spring's, as in the paper's figures.
fn colour(sc: &Scenario) -> Colour {
    spring_colour(sc.spring.as_ref(), &[])
}

/// `--plot`: C_body, C_nose and the law's forces against t* around the slam, sampled a
/// hundredth of h/U0 apart (or the CSV's interval if finer), up to three times the later of the
/// two first peaks.
fn draw(sc: &Scenario, m: &Metrics, path: &Path) -> Result<()> {
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let h = p.law().cone_height();
    let every = sc.output_interval.min(h / u0 / 100.0);
    let tr = series::record(sc, every, &drop_columns())?;
    let end = sc.run.duration * u0 / h;
    let peak = m
        .t_star_max_body
        .into_iter()
        .chain(m.t_star_max_nose)
        .fold(0.0, f64::max);
    let zoom = (3.0 * peak).max(2.0).min(end);
    coefficients_and_forces(&tr, &title(sc), colour(sc), zoom, path)
}
