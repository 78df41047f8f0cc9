//! `gannet law`: the force law evaluated on a grid of depths and velocities.

use anyhow::{Result, anyhow, bail};
use clap::Args;
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::observe::law::ALL as OUTPUTS;
use gannet_core::parameters::{BODY_LENGTH, DEPTH, DIAMETER, VELOCITY};
use gannet_core::quantity::number;

use crate::cli::flags::{self, name_the_flag};

/// The flags of `law` that set the nose's fields (see [`flags::SCENARIO_FLAGS`]).
const NOSE_FLAGS: [&str; 3] = ["--cone", "--diameter", "--h-body"];

/// `gannet law`'s flags.
#[derive(Debug, Args)]
pub struct LawArgs {
    /// Cone half-angle, degrees, in [5, 85].
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 60.0,
        allow_negative_numbers = true, value_parser = flags::number
    )]
    pub cone: f64,
    /// Base diameter, m.
    #[arg(long, value_name = "m", default_value_t = DIAMETER.default_value(), allow_negative_numbers = true, value_parser = flags::number)]
    pub diameter: f64,
    /// Body length behind the cone, m.
    #[arg(long, value_name = "m", default_value_t = BODY_LENGTH.default_value(), allow_negative_numbers = true, value_parser = flags::number)]
    pub h_body: f64,
    /// Depths S, m, comma-separated.
    #[arg(
        long,
        value_name = "m,..",
        value_delimiter = ',',
        allow_negative_numbers = true, value_parser = flags::number,
        required = true
    )]
    pub depth: Vec<f64>,
    /// Velocities dS/dt, m/s, comma-separated.
    #[arg(
        long,
        value_name = "m/s,..",
        value_delimiter = ',',
        allow_negative_numbers = true, value_parser = flags::number,
        required = true
    )]
    pub velocity: Vec<f64>,
    /// Print a JSON array (every depth x velocity) instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// The most grid points one call evaluates (each is a line of output).
const MAX_POINTS: usize = 1_000_000;

/// Evaluate the law on the grid `--depth` x `--velocity`; print a table, or JSON.
pub fn run(a: &LawArgs) -> Result<()> {
    let (law, points) = check(a)?;
    if a.json {
        crate::out!("{}", serde_json::to_string(&json_rows(&law, &points))?);
        return Ok(());
    }
    crate::output::stdout::print(&table(&law, &points))
}

/// Every refusal before anything is printed: the law of the nose and the grid's points, each
/// force on them finite.
pub fn check(a: &LawArgs) -> Result<(WaterEntryLaw, Vec<(f64, f64)>)> {
    // An error about the nose starts with the flag that set the field.
    let law = WaterEntryLaw::paper(Nose::new(a.cone, a.diameter, a.h_body), Water::default())
        .map_err(|e| name_the_flag(e, |flag| NOSE_FLAGS.contains(&flag)))?;
    let points = grid(a)?;
    finite_forces(&law, &points)?;
    Ok((law, points))
}

/// The grid's points `(depth, velocity)`, depth by depth, each value checked against its
/// declaration; at most [`MAX_POINTS`].
fn grid(a: &LawArgs) -> Result<Vec<(f64, f64)>> {
    check_inputs("--depth", &a.depth, "--velocity", &a.velocity)?;
    let n = a.depth.len() * a.velocity.len();
    if n > MAX_POINTS {
        bail!(
            "invalid --depth x --velocity: {n} points (allowed: at most {MAX_POINTS}; split the grid over several calls)"
        );
    }
    Ok(a.depth
        .iter()
        .flat_map(|&s| a.velocity.iter().map(move |&v| (s, v)))
        .collect())
}

/// Each depth and velocity checked against its declaration; an error starts with the name the
/// caller gave the values (`--depth`, or the Python package's `depth`).
pub fn check_inputs(
    depth_name: &str,
    depths: &[f64],
    velocity_name: &str,
    velocities: &[f64],
) -> Result<()> {
    for (name, q, values) in [
        (depth_name, &DEPTH, depths),
        (velocity_name, &VELOCITY, velocities),
    ] {
        for &v in values {
            q.check(v).map_err(|e| anyhow!("{name}: {e}"))?;
        }
    }
    Ok(())
}

/// The names of a point's values, in [`point`]'s order: the depth, the velocity, then every
/// output of the law as the core declares it (the keys of `--json`'s objects).
pub fn names() -> Vec<&'static str> {
    [DEPTH.name, VELOCITY.name]
        .into_iter()
        .chain(OUTPUTS.iter().map(|o| o.quantity.name))
        .collect()
}

/// The law at depth `s` and velocity `v`: `s`, `v`, then every output, in [`names`]' order.
pub fn point(law: &WaterEntryLaw, s: f64, v: f64) -> [f64; 2 + OUTPUTS.len()] {
    let f = law.evaluate(s, v);
    let mut values = [s; 2 + OUTPUTS.len()];
    values[1] = v;
    for (slot, o) in values[2..].iter_mut().zip(OUTPUTS) {
        *slot = (o.value)(&f);
    }
    values
}

/// A force too large for a number is refused, naming the input that gave it.
pub fn finite_forces(law: &WaterEntryLaw, points: &[(f64, f64)]) -> Result<()> {
    for &(s, v) in points {
        let f = law.evaluate(s, v);
        if let Some(o) = OUTPUTS.iter().find(|o| !(o.value)(&f).is_finite()) {
            bail!(
                "{} = {} at depth = {} m, velocity = {} m/s: not a finite number (allowed: inputs whose forces are finite)",
                o.quantity.name,
                (o.value)(&f),
                number(s),
                number(v)
            );
        }
    }
    Ok(())
}

/// One object per point, keyed by the declared names (as the FMU's variables).
fn json_rows(law: &WaterEntryLaw, points: &[(f64, f64)]) -> Vec<serde_json::Value> {
    points
        .iter()
        .map(|&(s, v)| {
            let row: serde_json::Map<String, serde_json::Value> = names()
                .into_iter()
                .zip(point(law, s, v))
                .map(|(name, x)| (name.to_string(), x.into()))
                .collect();
            row.into()
        })
        .collect()
}

/// `L_p` and `h`, then a header and a line per point. Each column as wide as its header
/// (`submerged_volume [m3]` is 21), at least 15, and a blank between columns.
fn table(law: &WaterEntryLaw, points: &[(f64, f64)]) -> String {
    let mut text = format!(
        "L_p = {:.6} m, h = {:.6} m\n",
        law.peak_depth(),
        law.cone_height()
    );
    let heads: Vec<String> = [(DEPTH.name, DEPTH.unit), (VELOCITY.name, VELOCITY.unit)]
        .into_iter()
        .chain(OUTPUTS.iter().map(|o| (o.quantity.name, o.quantity.unit)))
        .map(|(name, unit)| format!("{name} [{unit}]"))
        .collect();
    let widths: Vec<usize> = heads.iter().map(|h| h.len().max(15)).collect();
    let line: Vec<String> = heads
        .iter()
        .zip(&widths)
        .map(|(h, w)| format!("{h:>w$}"))
        .collect();
    text += &line.join(" ");
    text.push('\n');
    for &(s, v) in points {
        let f = law.evaluate(s, v);
        let mut line = format!("{s:>w0$.5} {v:>w1$.3}", w0 = widths[0], w1 = widths[1]);
        for (o, w) in OUTPUTS.iter().zip(&widths[2..]) {
            line += &format!(" {:>w$.5e}", (o.value)(&f));
        }
        text += &line;
        text.push('\n');
    }
    text
}
