//! A vertical drop of the paper's prototype in rapier, with the water-entry hook, beside the
//! core's 1-D model of the same prototype.
//!
//!     cargo run --release --example rapier_drop -- --cone 60 --spring firm --speed 3.1 --json
//!     cargo run --release --example rapier_drop -- --cone 45 --spring soft --speed 2.2 --buoyancy paper
//!
//! `--buoyancy per-segment` (the default) floats each segment by its own geometry, `paper` puts
//! the buoyancy of cone and body on the nose as the paper's model does (docs/rapier.md). With
//! `--json` it prints the keys of `gannet simulate --json` that a rapier drop measures, the core's
//! body peak and the relative differences.

use clap::Parser;
use gannet_core::presets::Spring;
use gannet_rapier::compare;
use gannet_rapier::prelude::Buoyancy;

#[derive(Parser)]
#[command(
    name = "rapier_drop",
    about = "Vertical water entry of the paper's prototype in rapier3d"
)]
struct Args {
    /// Cone half-angle, degrees (a paper prototype: 10..80).
    #[arg(long, default_value_t = 60.0, allow_negative_numbers = true)]
    cone: f64,
    /// rigid, firm, soft or a stiffness in N/m.
    #[arg(long, default_value = "firm", allow_negative_numbers = true)]
    spring: String,
    /// Impact speed, m/s.
    #[arg(long, default_value_t = 3.1, allow_negative_numbers = true)]
    speed: f64,
    /// Time step, s.
    #[arg(long, default_value_t = 1e-5, allow_negative_numbers = true)]
    dt: f64,
    /// Simulated time after impact, s.
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    duration: f64,
    /// Buoyancy: per-segment (each segment floats by its own geometry) or paper (the law's
    /// buoyancy of cone and body on the nose, as the paper's 1-D model).
    #[arg(long, default_value = "per-segment")]
    buoyancy: String,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// An error as one line, exit code 2, as the `gannet` CLI does.
fn main() -> std::process::ExitCode {
    gannet::report::main(run)
}

/// The flag that sets a field of the drop: an error about the field names it.
const FLAGS: [(&str, &str); 5] = [
    ("nose.beta_deg", "--cone"),
    ("projectile.spring", "--spring"),
    ("entry.speed", "--speed"),
    ("run.rapier_dt", "--dt"),
    ("run.duration", "--duration"),
];

/// `e`, starting with the flag that set its field when one did.
fn flagged(e: gannet_rapier::error::PluginError) -> anyhow::Error {
    use gannet_rapier::error::PluginError;
    let field = match &e {
        PluginError::Invalid(gannet_core::Error::Invalid(p)) => {
            p.field.split('[').next().unwrap_or("").to_string()
        }
        _ => String::new(),
    };
    match FLAGS.iter().find(|(k, _)| *k == field) {
        Some((_, flag)) => anyhow::anyhow!("{flag}: {e}"),
        None => e.into(),
    }
}

fn run(a: Args) -> anyhow::Result<()> {
    let spring = Spring::parse("--spring", &a.spring)?;
    let buoyancy = Buoyancy::parse("--buoyancy", &a.buoyancy)?;
    let c = compare::paper_prototype(a.cone, spring, a.speed, a.dt, a.duration, buoyancy)
        .map_err(flagged)?;
    if a.json {
        println!("{}", drop_json(&a, spring, buoyancy, &c));
    } else {
        print_drop(&a, spring, buoyancy, &c);
    }
    Ok(())
}

/// `--json`: the keys of `gannet simulate --json` the drop measures, the core's body peak and
/// the relative differences.
fn drop_json(
    a: &Args,
    spring: Spring,
    buoyancy: Buoyancy,
    c: &compare::Comparison,
) -> serde_json::Value {
    let r = &c.scene;
    serde_json::json!({
        "c_max_body": c.c_max_body,
        "t_star_max_body": c.t_star_max_body,
        "peak_kind_body": c.core.peak_kind_body,
        "c_max_nose": r.c_max_nose,
        "t_star_max_nose": r.t_star_max_nose,
        "u0": a.speed,
        "beta_deg": a.cone,
        "spring": spring.label(),
        "dt": a.dt,
        "buoyancy": buoyancy.label(),
        "core": {
            "c_max_body": c.core.c_max_body,
            "t_star_max_body": c.core.t_star_max_body,
        },
        "relative_difference": {
            "c_max_body": c.c_max_body_difference(),
            "t_star_max_body": c.t_star_max_body_difference(),
        },
        "warnings": r.warnings,
    })
}

/// The drop in lines: rapier's body and nose peaks, the core's body peak, their difference and
/// the hook's warnings.
fn print_drop(a: &Args, spring: Spring, buoyancy: Buoyancy, c: &compare::Comparison) {
    let r = &c.scene;
    let f = |x: Option<f64>| x.map_or("-".into(), |v| format!("{v:.5}"));
    let pct = |x: Option<f64>| x.map_or("-".into(), |v| format!("{:+.2} %", 100.0 * v));
    println!(
        "rapier drop: beta = {} deg, {}, U0 = {} m/s, dt = {} s",
        a.cone,
        spring.label(),
        a.speed,
        a.dt
    );
    println!(
        "  buoyancy {}: {}",
        buoyancy.label(),
        buoyancy.description()
    );
    println!(
        "  C_max body {} at t* = {}",
        f(c.c_max_body),
        f(c.t_star_max_body)
    );
    println!(
        "  C_max nose {} at t* = {}",
        f(r.c_max_nose),
        f(r.t_star_max_nose)
    );
    println!(
        "core (the 1-D model, its buoyancy on the nose): C_max body {} at t* = {}",
        f(c.core.c_max_body),
        f(c.core.t_star_max_body)
    );
    println!(
        "rapier ({} buoyancy) - core, relative: C_max body {}, t* {}",
        buoyancy.label(),
        pct(c.c_max_body_difference()),
        pct(c.t_star_max_body_difference())
    );
    for w in &r.warnings {
        println!("warning: {w}");
    }
}
