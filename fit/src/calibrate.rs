//! A whole calibration: prepare the trials, solve, refit once the windows settle, and report.

use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

use crate::bootstrap::{Bootstrap, bootstrap, bootstrap_with_progress};
use crate::error::{FitError, Result, input};
use crate::experiment::Experiment;
use crate::fields::check_fields;
use crate::options::FitOptions;
use crate::prepare::{Preparation, initial_globals, prepare_trials, trial_models};
use crate::problem::{Point, Problem};
use crate::report::FitReport;
use crate::solve::{Progress, ProgressSink, Solution, solve};
use crate::summary::{Summary, summarise};

/// How many times the windows may be re-chosen around the fitted contact times and refitted.
const RESELECTIONS: usize = 3;

/// A finished calibration: the report and what made it.
#[derive(Debug, Clone)]
pub struct Calibration {
    /// `fit.json`.
    pub report: FitReport,
    /// The problem at the solution (its trials and windows).
    pub problem: Problem,
    /// The solution.
    pub point: Point,
    /// The experiment's base scenario table.
    pub base: toml::Table,
    /// The fixed fields.
    pub fixed: Vec<(String, f64)>,
}

/// Calibrate `exp` as `options` say.
pub fn calibrate(exp: &Experiment, options: &FitOptions) -> Result<Calibration> {
    calibrate_with_progress(exp, options, &|_: &Progress| {})
}

/// [`calibrate`], reporting progress to `progress` after every evaluation.
pub fn calibrate_with_progress(
    exp: &Experiment,
    options: &FitOptions,
    progress: ProgressSink<'_>,
) -> Result<Calibration> {
    let clock = Instant::now();
    let free = options.free_parameters();
    check_fields(exp, &free, &options.fixed)?;
    check_options(exp, options)?;
    let models = trial_models(exp, &options.fixed)?;
    let globals = initial_globals(&models[0], &free)?;
    let prep = Preparation {
        free: &free,
        fixed: &options.fixed,
        window: options.window,
        free_fall: options.free_fall,
        fit_bias: options.fit_bias,
    };
    let (trials, start) = prepare_trials(exp, models, &globals, &prep)?;
    let fields = free.iter().map(|p| p.field.clone()).collect();
    let bounds = free.iter().map(|p| (p.lower, p.upper)).collect();
    let problem = Problem::new(fields, bounds, trials, options.fit_bias);
    let (problem, solution, evaluations) = solve_settled(problem, start, progress)?;
    let summary: Summary = summarise(&problem, &solution.point)?;
    let boot = (options.bootstrap > 0).then(|| {
        let rms_g = crate::summary::rms(&summary.residuals);
        resample(
            &problem,
            &solution.point,
            options,
            (evaluations, rms_g),
            progress,
        )
    });
    let report = crate::summary::report(&crate::summary::ReportInputs {
        experiment: exp.path.display().to_string(),
        free: &free,
        initial: &globals,
        options,
        problem: &problem,
        solution: &solution,
        evaluations,
        summary: &summary,
        bootstrap: boot.as_ref(),
        wall_time_s: clock.elapsed().as_secs_f64(),
    });
    Ok(Calibration {
        report,
        problem,
        point: solution.point,
        base: exp.base.clone(),
        fixed: options.fixed.clone(),
    })
}

/// The bootstrap of `options` around `best`, reporting each resample refitted to `progress`
/// beside the fit's `(evaluations, rms_g)`.
fn resample(
    problem: &Problem,
    best: &Point,
    options: &FitOptions,
    (evaluations, rms_g): (usize, f64),
    progress: ProgressSink<'_>,
) -> Bootstrap {
    let done = |k: usize| {
        progress(&Progress {
            evaluations,
            runs: problem.runs(),
            rms_g,
            bootstrap: Some((k, options.bootstrap)),
        })
    };
    bootstrap_with_progress(problem, best, options.bootstrap, options.seed, &done)
}

/// Refuse a window that ends before contact (nothing of the slam in it), and a bootstrap with
/// nothing to resample.
fn check_options(exp: &Experiment, options: &FitOptions) -> Result<()> {
    if let Some((a, b)) = options.window {
        if b <= 0.0 {
            return Err(input(format!(
                "--window {a}..{b}: ends before contact (0 s), with nothing of the slam in it; allowed: FROM..TO with TO > 0, e.g. -0.002..0.03"
            )));
        }
    }
    if options.bootstrap > 0 {
        if !options.fit_law {
            return Err(input(format!(
                "--bootstrap {} with --no-fit: nothing is fitted to resample; allowed: no --bootstrap with --no-fit",
                options.bootstrap
            )));
        }
        if exp.trials.len() < 2 {
            return Err(input(format!(
                "--bootstrap {}: {} lists one trial, and resampling one trial gives it back each time; allowed: a bootstrap over 2 or more trials",
                options.bootstrap,
                exp.path.display()
            )));
        }
        if options.bootstrap > MAX_BOOTSTRAP {
            return Err(input(format!(
                "--bootstrap {}: more resamples than a fit needs; allowed: 0 (none) or {MIN_BOOTSTRAP} to {MAX_BOOTSTRAP}",
                options.bootstrap
            )));
        }
        if options.bootstrap < MIN_BOOTSTRAP {
            return Err(input(format!(
                "--bootstrap {}: too few resamples for a 95 % interval; allowed: 0 (none) or {MIN_BOOTSTRAP} and more",
                options.bootstrap
            )));
        }
    }
    Ok(())
}

/// The fewest bootstrap resamples: the 95 % interval's ends are the 2.5 and 97.5 percentiles
/// of the refits, and below 40 resamples the 2.5 percentile lies below the second smallest
/// refit (it is then an extrapolation of the smallest one or two, not a percentile).
pub const MIN_BOOTSTRAP: usize = 40;

/// The most bootstrap resamples: the interval's ends settle to about a hundredth of its width
/// by then, and each resample is a whole refit, so the bound keeps the work what a user meant.
pub const MAX_BOOTSTRAP: usize = 10_000;

/// Solve, re-choose the window of each trial whose fitted contact moved by more than a sample,
/// and refit until the windows stay put (at most [`RESELECTIONS`] times). Returns the whole-model evaluations too.
fn solve_settled(
    mut problem: Problem,
    start: Point,
    progress: ProgressSink<'_>,
) -> Result<(Problem, Solution, usize)> {
    let mut solution = solve(&problem, &start, progress)?;
    let mut evaluations = solution.evaluations;
    for _ in 0..RESELECTIONS {
        let mut changed = false;
        for (t, t0) in problem.trials.iter_mut().zip(&solution.point.t0) {
            changed |= t.follow(*t0);
        }
        if !changed {
            break;
        }
        let runs = problem.runs();
        let trials = std::mem::take(&mut problem.trials);
        let next = Problem::new(
            problem.fields.clone(),
            problem.bounds.clone(),
            trials,
            problem.fit_bias,
        );
        next.add_runs(runs);
        problem = next;
        solution = solve(&problem, &solution.point, progress)?;
        evaluations += solution.evaluations;
    }
    Ok((problem, solution, evaluations))
}

impl Calibration {
    /// `fit.toml`'s text (see [`crate::fragment`]).
    pub fn fragment(&self) -> Result<String> {
        let trial = &self.problem.trials[0];
        let scenario = trial
            .model
            .scenario(&self.problem.fields, &self.point.globals)?;
        let mut fields: Vec<(String, f64)> = self
            .problem
            .fields
            .iter()
            .cloned()
            .zip(self.point.globals.iter().copied())
            .collect();
        fields.extend(self.fixed.iter().cloned());
        let header = vec![
            format!("gannet fit of {}", self.report.experiment),
            format!(
                "RMS residual {:.4} g over {} samples of {} trials",
                self.report.rms_g,
                self.report.samples,
                self.report.trials.len()
            ),
            "all four [nose.fit] values are given: the paper's polynomials are not used".into(),
            format!(
                "[entry] is the first trial's ({}): give your own drop's (simulate --height)",
                trial.file
            ),
        ];
        let entry = trial.model.table.get("entry");
        crate::fragment::fragment(&self.base, entry, &fields, &scenario, &header)
    }

    /// Write `fit.toml` and `fit.json` into `dir` (created if needed); nothing is written if
    /// either cannot be made.
    pub fn write(&self, dir: &Path) -> Result<()> {
        let toml_text = self.fragment()?;
        let json = self.report.to_json();
        let io = |e: std::io::Error| FitError::Input(format!("{}: {e}", dir.display()));
        std::fs::create_dir_all(dir).map_err(io)?;
        std::fs::write(dir.join("fit.toml"), toml_text).map_err(io)?;
        std::fs::write(dir.join("fit.json"), json + "\n").map_err(io)?;
        Ok(())
    }

    /// The fixed fields as a map.
    pub fn fixed_map(&self) -> BTreeMap<String, f64> {
        self.fixed.iter().cloned().collect()
    }

    /// The bootstrap cannot be rerun from the report: this reruns it on the solution.
    pub fn bootstrap(&self, resamples: usize, seed: u64) -> Bootstrap {
        bootstrap(&self.problem, &self.point, resamples, seed)
    }
}
