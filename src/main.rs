//! `gannet`: the water-entry force law of the paper, reproduced and swept.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod args;
mod commands;
mod fmu_package;
mod fmu_package3;
mod optimizer;
mod portable;
mod series;
mod study;

/// Water-entry forces on conical noses and segmented projectiles (Boom et al.): reproduce the
/// paper, run one drop, or sweep designs.
#[derive(Debug, Parser)]
#[command(name = "gannet", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run one drop and print its metrics (C_max, t*_max, jerk, impulse, omega0, energy).
    Simulate(commands::simulate::SimulateArgs),
    /// Reproduce the paper's Table 3 (rigid, 2.2 m/s) beside the paper's columns.
    Table(commands::table::TableArgs),
    /// Run a design sweep in parallel: one CSV row per run, and the paper's figures.
    Sweep(commands::sweep::SweepArgs),
    /// Evaluate the force law on a grid of depths and velocities.
    Law(commands::law::LawArgs),
    /// Package the FMUs (WaterEntryForce, SegmentedProjectile), ME and CS: FMI 2.0, or 3.0 with --fmi-version 3.
    Fmu(commands::fmu::FmuArgs),
    /// The paper's study in one command: table, 90-run study, force-time plots, figures, summary.
    Paper(commands::paper::PaperArgs),
    /// Minimise a metric of a drop over design fields, subject to bounds on other metrics.
    Optimize(commands::optimize::OptimizeArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let r = match &cli.command {
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Table(a) => commands::table::run(a),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Fmu(a) => commands::fmu::run(a),
        Command::Law(a) => commands::law::run(a),
        Command::Paper(a) => commands::paper::run(a),
        Command::Optimize(a) => commands::optimize::run(a),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
