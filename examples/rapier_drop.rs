//! A vertical drop of the paper's prototype in rapier, with the water-entry hook.
//!
//!     cargo run --release --example rapier_drop -- --cone 60 --spring firm --speed 3.1 --json
//!
//! With `--json` it prints the keys of `gannet simulate --json` that a rapier drop measures.

use clap::Parser;
use gannet_core::presets::{self, Spring};
use gannet_rapier::drop::vertical_drop;
use gannet_rapier::prelude::SegmentedProjectileBuilder;

#[derive(Parser)]
#[command(about = "Vertical water entry of the paper's prototype in rapier3d")]
struct Args {
    /// Cone half-angle, degrees (a paper prototype: 10..80).
    #[arg(long, default_value_t = 60.0)]
    cone: f64,
    /// rigid, firm, soft or a stiffness in N/m.
    #[arg(long, default_value = "firm")]
    spring: String,
    /// Impact speed, m/s.
    #[arg(long, default_value_t = 3.1)]
    speed: f64,
    /// Time step, s.
    #[arg(long, default_value_t = 1e-5)]
    dt: f64,
    /// Simulated time after impact, s.
    #[arg(long, default_value_t = 0.1)]
    duration: f64,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// An error as one line, exit code 2, as the `gannet` CLI does.
fn main() -> std::process::ExitCode {
    match run(Args::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

fn run(a: Args) -> anyhow::Result<()> {
    let spring = Spring::parse("--spring", &a.spring)?;
    let chain = presets::prototype(a.cone, spring, presets::PAPER_DAMPING)?;
    let r = vertical_drop(
        SegmentedProjectileBuilder::paper(a.cone, spring)?,
        a.cone,
        &chain.masses,
        a.speed,
        a.dt,
        a.duration,
    )?;
    if a.json {
        let v = serde_json::json!({
            "c_max_body": r.c_max_body,
            "t_star_max_body": r.t_star_max_body,
            "c_max_nose": r.c_max_nose,
            "t_star_max_nose": r.t_star_max_nose,
            "u0": a.speed,
            "beta_deg": a.cone,
            "spring": spring.label(),
            "dt": a.dt,
            "warnings": r.warnings,
        });
        println!("{v}");
    } else {
        let f = |x: Option<f64>| x.map_or("-".into(), |v| format!("{v:.5}"));
        println!(
            "rapier drop: beta = {} deg, {}, U0 = {} m/s, dt = {} s",
            a.cone,
            spring.label(),
            a.speed,
            a.dt
        );
        println!(
            "  C_max body {} at t* = {}",
            f(r.c_max_body),
            f(r.t_star_max_body)
        );
        println!(
            "  C_max nose {} at t* = {}",
            f(r.c_max_nose),
            f(r.t_star_max_nose)
        );
    }
    Ok(())
}
