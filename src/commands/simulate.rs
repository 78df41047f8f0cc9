//! `gannet simulate`: one drop, its metrics, and optionally its time series and plot.

use std::path::{Path, PathBuf};

use anyhow::Result;
use clap::Args;

use crate::args::DropArgs;
use crate::series;
use gannet::plot::{self, Colour, Dash, Look, Panel, Series};
use gannet_core::metrics::Metrics;
use gannet_core::observe::law::{F_BUOYANCY, F_DRAG, F_UNSTEADY};
use gannet_core::observe::projectile::{C_BODY, C_NOSE, T_STAR};
use gannet_core::scenario::Scenario;
use gannet_core::simulate::simulate;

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

pub fn run(a: &SimulateArgs) -> Result<()> {
    // Every refusal before any work: the paths, the scenario, the size of the time series.
    if let Some(f) = &a.csv {
        gannet::paths::output_file("--csv", f, None)?;
    }
    if let Some(f) = &a.plot {
        gannet::paths::output_file("--plot", f, Some("png"))?;
    }
    let sc = a.drop.scenario()?;
    if a.csv.is_some() {
        sc.sample_count(sc.output_interval)?;
    }
    // The metrics come from the solver's own trackers: nothing is sampled unless asked.
    let m = match &a.csv {
        Some(f) => series::write_csv(&sc, f)?,
        None => simulate(&sc.projectile, sc.entry, &sc.run)?,
    };
    if let Some(f) = &a.plot {
        draw(&sc, &m, f)?;
        for written in gannet::neck_plots::for_scenario(&sc, f, &title(&sc))? {
            eprintln!("wrote {}", written.display());
        }
    }
    if a.json {
        let mut v = serde_json::to_value(&m)?;
        v["spring"] = sc.spring.map(|s| s.label()).into();
        crate::out!("{}", serde_json::to_string(&v)?);
        return Ok(());
    }
    crate::stdout::print(&text(&sc, &m))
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
    crate::study::spring_colour(sc.spring.as_ref(), &[])
}

fn draw(sc: &Scenario, m: &Metrics, path: &Path) -> Result<()> {
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let h = p.law().cone_height();
    // Fine enough for the slam: a hundredth of h/U0 (or the CSV's interval if finer).
    let every = sc.output_interval.min(h / u0 / 100.0);
    let names = [
        T_STAR.quantity.name,
        C_BODY.quantity.name,
        C_NOSE.quantity.name,
        F_UNSTEADY.quantity.name,
        F_DRAG.quantity.name,
        F_BUOYANCY.quantity.name,
    ];
    let tr = series::record(sc, every, &names)?;
    let c = colour(sc);
    // C against t* around the slam: three times the later of the two first peaks.
    let end = sc.run.duration * u0 / h;
    let peak = m
        .t_star_max_body
        .into_iter()
        .chain(m.t_star_max_nose)
        .fold(0.0, f64::max);
    let zoom = (3.0 * peak).max(2.0).min(end);
    let coefficients = Panel {
        title: format!("Force coefficients, {}", title(sc)),
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "C = F / (0.5 rho A U0^2) (-)".into(),
        series: vec![
            Series::new(
                "C_body",
                tr.xy(T_STAR.quantity.name, C_BODY.quantity.name),
                Look::line(c),
            ),
            Series::new(
                "C_nose",
                tr.xy(T_STAR.quantity.name, C_NOSE.quantity.name),
                Look::dashed(c, Dash::Dashed),
            ),
        ],
        x_range: Some((0.0, zoom)),
        ..Default::default()
    };
    // Both panels on the same t* range.
    let ts = T_STAR.quantity.name;
    let forces = Panel {
        title: "Hydrodynamic forces on the nose".into(),
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "force (N)".into(),
        series: vec![
            Series::new(
                "F_u (unsteady)",
                tr.xy(ts, F_UNSTEADY.quantity.name),
                Look::line(c),
            ),
            Series::new(
                "F_d (steady drag)",
                tr.xy(ts, F_DRAG.quantity.name),
                Look::dashed(c, Dash::Dashed),
            ),
            Series::new(
                "F_b (buoyancy)",
                tr.xy(ts, F_BUOYANCY.quantity.name),
                Look::dashed(c, Dash::Dotted),
            ),
        ],
        x_range: Some((0.0, zoom)),
        ..Default::default()
    };
    plot::draw(path, &[coefficients, forces], 1, 2)
}
