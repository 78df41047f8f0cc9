//! `gannet law`: the force law evaluated on a grid of depths and velocities.

use anyhow::Result;
use clap::Args;
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::{DEFAULT_BODY_LENGTH, Nose, PAPER_DIAMETER};

#[derive(Debug, Args)]
pub struct LawArgs {
    /// Cone half-angle, degrees, in (0, 90).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 60.0,
        allow_negative_numbers = true
    )]
    pub cone: f64,
    /// Base diameter, m.
    #[arg(long, value_name = "m", default_value_t = PAPER_DIAMETER, allow_negative_numbers = true)]
    pub diameter: f64,
    /// Body length behind the cone, m.
    #[arg(long, value_name = "m", default_value_t = DEFAULT_BODY_LENGTH, allow_negative_numbers = true)]
    pub h_body: f64,
    /// Depths S, m, comma-separated.
    #[arg(
        long,
        value_name = "m,..",
        value_delimiter = ',',
        allow_negative_numbers = true,
        required = true
    )]
    pub depth: Vec<f64>,
    /// Velocities dS/dt, m/s, comma-separated.
    #[arg(
        long,
        value_name = "m/s,..",
        value_delimiter = ',',
        allow_negative_numbers = true,
        required = true
    )]
    pub velocity: Vec<f64>,
    /// Print a JSON array (every depth x velocity) instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: &LawArgs) -> Result<()> {
    let law = WaterEntryLaw::paper(Nose::new(a.cone, a.diameter, a.h_body), Water::default())?;
    let mut rows = vec![];
    for &s in &a.depth {
        for &v in &a.velocity {
            let f = law.evaluate(s, v);
            let mut j = serde_json::to_value(f)?;
            j["depth"] = s.into();
            j["velocity"] = v.into();
            rows.push(j);
        }
    }
    if a.json {
        println!("{}", serde_json::to_string(&rows)?);
        return Ok(());
    }
    println!(
        "L_p = {:.6} m, h = {:.6} m",
        law.peak_depth(),
        law.cone_height()
    );
    println!(
        "{:>10} {:>8} | {:>12} {:>12} {:>12} {:>12} {:>12} {:>8}",
        "S (m)", "v (m/s)", "m_a (kg)", "F_u (N)", "F_d (N)", "F_b (N)", "F_h (N)", "C_d"
    );
    for r in &rows {
        let g = |k: &str| r[k].as_f64().unwrap_or(f64::NAN);
        println!(
            "{:>10.5} {:>8.3} | {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>8.4}",
            g("depth"),
            g("velocity"),
            g("added_mass"),
            g("unsteady"),
            g("drag"),
            g("buoyancy"),
            g("hydro"),
            g("drag_coefficient")
        );
    }
    Ok(())
}
