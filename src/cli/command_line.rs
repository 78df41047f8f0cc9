//! The `gannet` command line: its subcommands, how each is dispatched, and how a run ends (an
//! error in one line, a closed pipe quietly).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use super::{commands, report};
use crate::output::stdout;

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
    /// Calibrate the entry law on measured drops (the paper's appendix A): fit.toml, fit.json, plots.
    Fit(commands::fit::FitArgs),
}

/// The commands print through [`stdout::print`], which ends quietly on a closed pipe; anything
/// printed with `println!` elsewhere would panic there instead: end quietly too.
fn quiet_on_a_closed_pipe() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let p = info.payload();
        let msg = p
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| p.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if msg.starts_with("failed printing to stdout") && msg.contains("Broken pipe") {
            std::process::exit(0);
        }
        default(info)
    }));
}

/// The command line `args` (after the program's name) parsed and checked as `gannet` checks it
/// before any work, nothing run or written: `Ok` if it would run (or print help), else the one
/// line it would print as its error. Simulate, sweep and law are checked through every refusal
/// they make up front (their scenarios, runs, grids, output paths); the other commands as far
/// as their flags. The fuzz harness (fuzz/harness) drives the real parser through it.
pub fn check(args: impl IntoIterator<Item = std::ffi::OsString>) -> Result<(), String> {
    use clap::CommandFactory;
    let args: Vec<std::ffi::OsString> = args.into_iter().collect();
    let first = args.first().map(|a| a.to_string_lossy().into_owned());
    let cli = match Cli::try_parse_from(std::iter::once("gannet".into()).chain(args)) {
        Ok(c) => c,
        Err(e) => {
            return report::usage_line(&e, &Cli::command(), first.as_deref()).map_or(Ok(()), Err);
        }
    };
    match &cli.command {
        Command::Simulate(a) => commands::simulate::check(a).map(drop),
        Command::Sweep(a) => commands::sweep::runs(a).map(drop),
        Command::Law(a) => commands::law::check(a).map(drop),
        _ => Ok(()),
    }
    .map_err(|e| report::one_line(&format!("{e:#}")))
}

/// Parse the command line, run its subcommand, and say how it ended: exit code 0, or 2 with a
/// one-line error (a usage error, or a run's).
pub fn main() -> ExitCode {
    quiet_on_a_closed_pipe();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::CommandFactory;
            return report::usage_error(e, &Cli::command());
        }
    };
    let r = match &cli.command {
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Table(a) => commands::table::run(a),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Fmu(a) => commands::fmu::run(a),
        Command::Law(a) => commands::law::run(a),
        Command::Paper(a) => commands::paper::run(a),
        Command::Optimize(a) => commands::optimize::run(a),
        Command::Fit(a) => commands::fit::run(a),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        // The reader went away (`gannet paper | head`): what it read was all it wanted.
        Err(e) if e.downcast_ref::<stdout::ClosedPipe>().is_some() => ExitCode::SUCCESS,
        Err(e) => report::error(&format!("{e:#}")),
    }
}
