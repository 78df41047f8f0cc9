//! `gannet fit`: calibrate the entry law on measured drops (the paper's appendix A), or with
//! `--family` fit several cones and the paper's polynomials in the cone angle through them.
//!
//! A thin command over `gannet_fit`: it parses and checks the flags, shows a progress line,
//! writes the report, the scenario fragment and the figures, and prints a summary.

mod family;
mod output;
mod text;

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use clap::Args;

use gannet_fit::parameters::{FreeParameter, parse_fixed};
use gannet_fit::{Experiment, FitOptions, MAX_BOOTSTRAP};

/// `gannet fit`'s flags.
#[derive(Debug, Args)]
#[command(after_long_help = AFTER_HELP)]
pub struct FitArgs {
    /// The experiment file: `[base]` (a scenario), `[record]` (how to read the records) and
    /// `[[trials]]` (each record and the scenario keys that differ for it); with --family, one
    /// file per cone angle.
    #[arg(value_name = "EXPERIMENT.toml", required = true)]
    pub experiments: Vec<PathBuf>,
    /// Free a numeric scenario field within bounds, FIELD=LO..HI (repeatable).
    #[arg(
        long,
        value_name = "FIELD=LO..HI",
        value_parser = vary,
        allow_hyphen_values = true,
        long_help = vary_help()
    )]
    pub vary: Vec<FreeParameter>,
    /// Hold a numeric scenario field at a value, FIELD=VALUE (repeatable).
    #[arg(long, value_name = "FIELD=VALUE", value_parser = fix, allow_hyphen_values = true)]
    pub fix: Vec<(String, f64)>,
    /// Folder for fit.toml, fit.json and the figures (made if missing, in an existing folder).
    /// Not `fit`: in the repository that is the gannet-fit crate's folder.
    #[arg(long, value_name = "DIR", default_value = "fit-report")]
    pub out: PathBuf,
    /// Print fit.json (with --family, family.json) instead of the text summary.
    #[arg(long)]
    pub json: bool,
    /// Bootstrap the trials N times (in parallel) for the 95 % intervals; 0: none, the
    /// intervals are then +- 1.96 cluster-robust standard errors.
    #[arg(
        long,
        value_name = "N",
        default_value_t = FitOptions::default().bootstrap,
        value_parser = resamples,
        allow_hyphen_values = true
    )]
    pub bootstrap: usize,
    /// The bootstrap's seed.
    #[arg(long, value_name = "SEED", default_value_t = FitOptions::default().seed)]
    pub seed: u64,
    /// Score the base scenario (with any --fix) on the records: only the nuisances (contact
    /// times, and biases with --fit-bias) are fitted; the same report is written.
    #[arg(long)]
    pub no_fit: bool,
    /// Fit each trial's accelerometer bias instead of measuring it on the free fall before
    /// contact (a warning: a free bias soaks up the model's misfit after the peak).
    #[arg(long)]
    pub fit_bias: bool,
    /// The fit window FROM..TO in seconds from contact, e.g. -0.002..0.03.
    #[arg(
        long,
        value_name = "FROM..TO",
        value_parser = window,
        allow_hyphen_values = true,
        long_help = window_help()
    )]
    pub window: Option<(f64, f64)>,
    /// Fit every experiment file (one per cone angle), then the paper's polynomials in the cone
    /// angle through them: DIR/fit_table.toml (a table a scenario names with nose.fit_table),
    /// DIR/family.json, and each angle's own report in DIR/<experiment file's stem>/.
    #[arg(long)]
    pub family: bool,
}

/// What `--help` adds after the flags: how the outputs are used.
const AFTER_HELP: &str = "\
An experiment file (see examples/fit45.toml):
  [base]                        # an ordinary scenario: the body, the cone, the spring, the water
  projectile.spring = \"rigid\"
  nose.beta_deg = 45
  [record]
  folder = \"drops\"              # optional: the records' folder, relative to this file
  time = \"t_s\"                  # column header, or 0-based index (MAT-files: index)
  force = \"axial_g\"             # the sensor's specific force (g - a), down positive
  unit = \"g\"                    # or \"m/s2\"
  sensor = 1                    # the segment carrying the sensor: 1 = rear body, N = nose
  [[trials]]
  file = \"SR45100_1.csv\"        # CSV, or a MATLAB 5 MAT-file with variable = \"SR451001\"
  \"entry.height\" = 1.0          # the scenario keys that differ for this trial, dotted
Without a [record] table (or a key of it) the authors' layout is read: time = 0, force = 1,
unit = \"g\", sensor = 1, the records beside the experiment file.
Per trial the contact time is fitted (within 3 ms of the slam detected on its record) and the
accelerometer's bias measured on the free fall before contact (see --fit-bias); the model is
compared with each sample interval's mean.

Outputs in DIR:
  fit.toml   the experiment's [base] scenario with the fitted fields and all four [nose.fit]
             values (the paper's polynomials are then not used), and the first trial's [entry].
             Run it as is, with a drop of your own: `gannet simulate --scenario DIR/fit.toml
             --height 1.0`; sweep or optimise from it; package it with `gannet fmu --scenario
             DIR/fit.toml`; or copy its [nose.fit] table into your own scenario (or the rapier
             plugin's) of the same body and cone.
  fit.json   params (value, stderr, stderr_cluster, ci95, the paper's value), correlation,
             rms_g, evaluations, trials (file, variable, rms_g, t0_s, bias_g, peak_data_g,
             peak_model_g, ...), warnings.
  fit_<setting>.png  for each setting of the trials (each drop height): every record against
             the model, t in ms from the fitted contact, specific force in g, residuals under it.
With --family: fit_table.toml ([nose.fit_polynomials], coefficients highest power first, beta in
degrees, C_ds in radians as the paper's A 1) and family.json.

The authors' measured drops (Boom, Truscott, Fish & Habtour 2025, \"Dataset: Tuning body shape
and stiffness to reduce water slamming forces\", v1.0.0, github.com/Illimited-Lab/TwoBodyConeImpactData)
fit with examples/fit45.toml once its [record] folder holds the 45 degree records.";

/// `--vary`'s help, with the default free set.
fn vary_help() -> String {
    let set: Vec<String> = gannet_fit::parameters::appendix_a()
        .iter()
        .map(|p| format!("{}={}..{}", p.field, p.lower, p.upper))
        .collect();
    format!(
        "Free a numeric scenario field within bounds, FIELD=LO..HI (repeatable), e.g. the \
         stiffness of a sprung body, projectile.stiffness=2000..30000. The fields given replace the \
         default free set, the paper's appendix A: {} (the drag coefficient held at the paper's \
         cubic, A 1).",
        set.join(", ")
    )
}

/// `--window`'s help, with the fit crate's defaults.
fn window_help() -> String {
    use gannet_fit::nuisance::{FREE_FALL, SPRUNG_WINDOW_END, WINDOW_START, WINDOW_TRANSITS};
    let ms = |s: f64| format!("{} ms", 1e3 * s);
    format!(
        "The fit window FROM..TO in seconds from contact, e.g. -0.002..0.03 [default: {} to \
         {WINDOW_TRANSITS} h/U0 for a rigid body, to at least {} for a sprung one, whose rear \
         body peaks later]. The bias is measured on the free fall from {} to {}.",
        ms(WINDOW_START),
        ms(SPRUNG_WINDOW_END),
        ms(FREE_FALL.0),
        ms(FREE_FALL.1)
    )
}

/// `--vary FIELD=LO..HI`.
fn vary(s: &str) -> Result<FreeParameter, String> {
    FreeParameter::parse(s).map_err(|e| e.to_string())
}

/// `--fix FIELD=VALUE`.
fn fix(s: &str) -> Result<(String, f64), String> {
    parse_fixed(s).map_err(|e| e.to_string())
}

/// `--bootstrap N`.
fn resamples(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) if n <= MAX_BOOTSTRAP => Ok(n),
        _ => Err(format!(
            "allowed: a whole number of resamples, 0 (none) to {MAX_BOOTSTRAP}"
        )),
    }
}

/// `--window FROM..TO` (s).
fn window(s: &str) -> Result<(f64, f64), String> {
    gannet_core::quantity::interval(s).ok_or_else(|| {
        "allowed: FROM..TO in seconds from contact, FROM < TO, e.g. -0.002..0.03".into()
    })
}

impl FitArgs {
    /// The calibration's options.
    fn options(&self) -> FitOptions {
        FitOptions {
            free: (!self.vary.is_empty()).then(|| self.vary.clone()),
            fixed: self.fix.clone(),
            window: self.window,
            fit_bias: self.fit_bias,
            fit_law: !self.no_fit,
            bootstrap: self.bootstrap,
            seed: self.seed,
            ..FitOptions::default()
        }
    }
}

/// Read every experiment, fit, write DIR, print the summary (or the JSON).
pub fn run(a: &FitArgs) -> Result<()> {
    // Every refusal before any work, and nothing written until the fits are done.
    if a.experiments.len() > 1 && !a.family {
        bail!(
            "{} experiment files: fit one at a time, or several cones with --family",
            a.experiments.len()
        );
    }
    if a.family && a.no_fit {
        bail!(
            "--family with --no-fit: the family fits polynomials in the cone angle through each cone's fitted values, and --no-fit fits none; allowed: --family alone, or --no-fit on one experiment file at a time"
        );
    }
    if a.no_fit && !a.vary.is_empty() {
        bail!("--no-fit scores the scenario as it is: give its values with --fix, not --vary");
    }
    crate::output::paths::check_output_folder("--out", &a.out)?;
    let experiments = a
        .experiments
        .iter()
        .map(|f| read_experiment(f))
        .collect::<Result<Vec<_>>>()?;
    for e in &experiments {
        gannet_fit::check_fields(e, &a.options().free_parameters(), &a.fix)?;
    }
    if a.family {
        return family::run(&experiments, &a.options(), &a.out, a.json);
    }
    let fit = output::calibrate(&experiments[0], &a.options())?;
    let written = output::write_fit(&fit, &a.out)?;
    if a.json {
        return crate::output::stdout::print(&(fit.report.to_json() + "\n"));
    }
    crate::output::stdout::print(&text::summary(&fit.report, &written))
}

/// Read and check the experiment file `f`; an error names it.
fn read_experiment(f: &Path) -> Result<Experiment> {
    crate::output::paths::read_input("EXPERIMENT.toml", f)?;
    Ok(Experiment::from_file(f)?)
}
