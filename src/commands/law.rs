//! `gannet law`: the force law evaluated on a grid of depths and velocities.

use anyhow::Result;
use clap::Args;
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::observe::law::ALL as OUTPUTS;
use gannet_core::parameters::{BODY_LENGTH, DEPTH, DIAMETER, VELOCITY};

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
    #[arg(long, value_name = "m", default_value_t = DIAMETER.default_value(), allow_negative_numbers = true)]
    pub diameter: f64,
    /// Body length behind the cone, m.
    #[arg(long, value_name = "m", default_value_t = BODY_LENGTH.default_value(), allow_negative_numbers = true)]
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
    let points: Vec<(f64, f64)> = a
        .depth
        .iter()
        .flat_map(|&s| a.velocity.iter().map(move |&v| (s, v)))
        .collect();
    if a.json {
        // One object per point, keyed by the declared names (as the FMU's variables).
        let rows: Vec<serde_json::Value> = points
            .iter()
            .map(|&(s, v)| {
                let f = law.evaluate(s, v);
                let mut row = serde_json::Map::new();
                row.insert(DEPTH.name.into(), s.into());
                row.insert(VELOCITY.name.into(), v.into());
                for o in OUTPUTS {
                    row.insert(o.quantity.name.into(), (o.value)(&f).into());
                }
                row.into()
            })
            .collect();
        println!("{}", serde_json::to_string(&rows)?);
        return Ok(());
    }
    println!(
        "L_p = {:.6} m, h = {:.6} m",
        law.peak_depth(),
        law.cone_height()
    );
    let head = |name: &str, unit: &str| format!("{:>16}", format!("{name} [{unit}]"));
    let mut line = format!(
        "{}{}",
        head(DEPTH.name, DEPTH.unit),
        head(VELOCITY.name, VELOCITY.unit)
    );
    for o in OUTPUTS {
        line += &head(o.quantity.name, o.quantity.unit);
    }
    println!("{line}");
    for &(s, v) in &points {
        let f = law.evaluate(s, v);
        let mut line = format!("{s:>16.5}{v:>16.3}");
        for o in OUTPUTS {
            line += &format!("{:>16.5e}", (o.value)(&f));
        }
        println!("{line}");
    }
    Ok(())
}
