//! From a solution to its report: final residuals, covariances, per-trial figures, warnings.

use std::collections::BTreeMap;

use gannet_core::fits::Fits;

use crate::bootstrap::Bootstrap;
use crate::bounded::Bounded;
use crate::error::Result;
use crate::model::IntervalForces;
use crate::options::FitOptions;
use crate::parameters::{FreeParameter, law_fit_value};
use crate::problem::{Point, Problem};
use crate::report::{BootstrapReport, Correlation, FitReport, ParamReport, TrialReport, finite};
use crate::solve::Solution;
use crate::uncertainty::{Covariances, correlation, standard_errors};

/// The solution's residuals and covariances.
#[derive(Debug, Clone)]
pub struct Summary {
    /// Each trial's interval means at the solution.
    pub forces: Vec<IntervalForces>,
    /// All residuals (g).
    pub residuals: Vec<f64>,
    /// The first residual of each trial, the count last.
    pub offsets: Vec<usize>,
    /// Both covariances over all unknowns.
    pub covariances: Covariances,
}

/// Evaluate the solution once more, with its Jacobian, for the report.
pub fn summarise(problem: &Problem, point: &Point) -> Result<Summary> {
    let forces = problem.evaluate(point)?;
    let residuals = problem.residuals(point, &forces);
    let j = problem.jacobian(point, &forces)?;
    let offsets = problem.offsets();
    let covariances = Covariances::new(&j, &residuals, &offsets);
    Ok(Summary {
        forces,
        residuals,
        offsets,
        covariances,
    })
}

/// Everything the report is made of.
#[derive(Debug)]
pub struct ReportInputs<'a> {
    /// The experiment file.
    pub experiment: String,
    /// The free parameters.
    pub free: &'a [FreeParameter],
    /// Their starting values.
    pub initial: &'a [f64],
    /// The options.
    pub options: &'a FitOptions,
    /// The problem at the solution.
    pub problem: &'a Problem,
    /// The solution.
    pub solution: &'a Solution,
    /// Residual evaluations of the optimiser.
    pub evaluations: usize,
    /// The final residuals and covariances.
    pub summary: &'a Summary,
    /// The bootstrap, if one ran.
    pub bootstrap: Option<&'a Bootstrap>,
    /// Wall time so far (s).
    pub wall_time_s: f64,
}

/// The report of a calibration.
pub fn report(x: &ReportInputs<'_>) -> FitReport {
    let s = x.summary;
    let m = s.residuals.len();
    let rms = rms(&s.residuals);
    let params = params(x);
    let fields: Vec<String> = x.free.iter().map(|p| p.field.clone()).collect();
    let runs = x.problem.runs();
    let n = x.problem.trials.len().max(1);
    let clustered = x.problem.trials.len() >= 2;
    let mut warnings = warnings(x, &params);
    if !x.solution.converged {
        warnings.push(format!(
            "the optimiser did not converge: {}",
            x.solution.termination
        ));
    }
    FitReport {
        experiment: x.experiment.clone(),
        fitted: x.options.fit_law,
        params,
        fixed: fixed(x),
        paper: paper_values(x.problem),
        correlation: correlation_report(&fields, &s.covariances.classical),
        correlation_cluster: if clustered {
            correlation_report(&fields, &s.covariances.cluster)
        } else {
            Correlation::default()
        },
        rms_g: rms,
        samples: m,
        evaluations: runs.div_ceil(n),
        runs,
        residual_evaluations: x.evaluations,
        termination: x.solution.termination.clone(),
        converged: x.solution.converged,
        bias: if x.options.fit_bias {
            "fitted"
        } else {
            "measured on the free fall"
        }
        .into(),
        ci95_method: match (x.bootstrap, clustered) {
            (Some(_), _) => "bootstrap over trials, 2.5 and 97.5 percentiles".into(),
            (None, true) => "value +- 1.96 cluster-robust standard errors".into(),
            (None, false) => NO_CI95.into(),
        },
        bootstrap: x.bootstrap.map(|b| BootstrapReport {
            resamples: b.samples.len() + b.failed,
            failed: b.failed,
        }),
        warnings,
        wall_time_s: x.wall_time_s,
        trials: trials(x),
    }
}

/// `ci95_method` of a fit of one trial.
pub const NO_CI95: &str = "n/a: one trial, and cluster-robust errors and the bootstrap both need 2 or more (trials are their clusters and what they resample)";

/// The RMS of `r` (NaN if empty).
pub fn rms(r: &[f64]) -> f64 {
    (r.iter().map(|v| v * v).sum::<f64>() / r.len() as f64).sqrt()
}

/// Each free parameter's report.
fn params(x: &ReportInputs<'_>) -> BTreeMap<String, ParamReport> {
    let se = standard_errors(&x.summary.covariances.classical);
    let cr = standard_errors(&x.summary.covariances.cluster);
    let paper = paper_fits(x.problem);
    let clustered = x.problem.trials.len() >= 2;
    x.free
        .iter()
        .enumerate()
        .map(|(c, p)| {
            let value = x.solution.point.globals[c];
            let ci95 = match (x.bootstrap, clustered) {
                (Some(b), _) => [finite(b.ci95[c][0]), finite(b.ci95[c][1])],
                (None, true) => [finite(value - 1.96 * cr[c]), finite(value + 1.96 * cr[c])],
                (None, false) => [None, None],
            };
            let bounded = Bounded {
                lo: p.lower,
                hi: p.upper,
            };
            let report = ParamReport {
                value,
                stderr: finite(se[c]),
                stderr_cluster: if clustered { finite(cr[c]) } else { None },
                ci95,
                initial: x.initial[c],
                lower: p.lower,
                upper: p.upper,
                at_bound: bounded.on_bound(value),
                paper: paper.as_ref().and_then(|f| paper_value(&p.field, f)),
            };
            (p.field.clone(), report)
        })
        .collect()
}

/// The paper's values of the law's four fit fields at the first trial's cone angle.
fn paper_values(problem: &Problem) -> BTreeMap<String, f64> {
    let Some(f) = paper_fits(problem) else {
        return BTreeMap::new();
    };
    [
        crate::parameters::added_mass_coefficient(),
        crate::parameters::peak_depth_ratio(),
        crate::parameters::decay(),
        crate::parameters::drag_coefficient(),
    ]
    .into_iter()
    .filter_map(|k| Some((k.to_string(), paper_value(k, &f)?)))
    .collect()
}

/// The paper's polynomial fits at the first trial's cone angle.
fn paper_fits(problem: &Problem) -> Option<Fits> {
    let s = problem.trials.first()?.model.scenario(&[], &[]).ok()?;
    Some(Fits::paper(s.projectile.law().nose().beta_deg))
}

/// The paper's value of one of the law's fit fields.
fn paper_value(field: &str, f: &Fits) -> Option<f64> {
    [
        (
            crate::parameters::added_mass_coefficient(),
            f.added_mass_coefficient,
        ),
        (crate::parameters::peak_depth_ratio(), f.peak_depth_ratio),
        (crate::parameters::decay(), f.decay),
        (crate::parameters::drag_coefficient(), f.drag_coefficient),
    ]
    .into_iter()
    .find(|(k, _)| *k == field)
    .map(|(_, v)| v)
}

/// The fixed fields: `--fix` and the law's fit values that were not free.
fn fixed(x: &ReportInputs<'_>) -> BTreeMap<String, f64> {
    let mut out: BTreeMap<String, f64> = x.options.fixed.iter().cloned().collect();
    let Some(trial) = x.problem.trials.first() else {
        return out;
    };
    if let Ok(s) = trial
        .model
        .scenario(&x.problem.fields, &x.solution.point.globals)
    {
        for f in [
            crate::parameters::added_mass_coefficient(),
            crate::parameters::peak_depth_ratio(),
            crate::parameters::decay(),
            crate::parameters::drag_coefficient(),
        ] {
            if !x.problem.fields.iter().any(|g| g == f) {
                if let Some(v) = law_fit_value(f, &s) {
                    out.insert(f.to_string(), v);
                }
            }
        }
    }
    out
}

/// A correlation over the first `fields.len()` unknowns.
fn correlation_report(fields: &[String], cov: &nalgebra::DMatrix<f64>) -> Correlation {
    let c = correlation(cov, fields.len());
    Correlation {
        fields: fields.to_vec(),
        matrix: c
            .into_iter()
            .map(|row| row.into_iter().map(finite).collect())
            .collect(),
    }
}

/// What a reader of the report should know.
fn warnings(x: &ReportInputs<'_>, params: &BTreeMap<String, ParamReport>) -> Vec<String> {
    let mut w = vec![];
    if x.options.fit_bias {
        w.push("the bias is fitted: inside the slam window a free bias soaks up the model's misfit of the plateau after the peak; compare bias_g with the records' free fall".into());
    }
    for (f, p) in params {
        if p.at_bound {
            w.push(format!(
                "{f} = {} is on a bound [{}, {}]: its errors mean little; widen the bounds",
                p.value, p.lower, p.upper
            ));
        }
    }
    if x.problem.trials.len() < 2 {
        w.push("one trial: no cluster-robust errors and no bootstrap (both resample trials): the ci95 is not given".into());
    }
    w.extend(window_warnings(x));
    w.extend(rigid_made_sprung(x));
    w
}

/// A rigid base whose spring is freed is a different body: a nose and a rear body on a spring.
fn rigid_made_sprung(x: &ReportInputs<'_>) -> Option<String> {
    let key = gannet_core::scenario::SPRING_KEY;
    if !x.problem.fields.iter().any(|f| f == key) {
        return None;
    }
    let projectile = x.problem.trials.first()?.model.table.get("projectile");
    let spring = projectile
        .and_then(|p| p.get("spring"))
        .and_then(|s| s.as_str());
    let chain = projectile.is_some_and(|p| p.get("masses").is_some());
    (!chain && spring.is_none_or(|s| s == "rigid")).then(|| format!(
        "{key} is varied on a rigid base: the fitted body is a nose and a rear body on a spring of that stiffness (two segments, with a sprung body's window), not the base's rigid body"
    ))
}

/// A window over the free fall the bias is measured on, and contact times on their bounds.
fn window_warnings(x: &ReportInputs<'_>) -> Vec<String> {
    let mut w = vec![];
    let ff = x.options.free_fall;
    if let Some(t) = x.problem.trials.first() {
        if !x.options.fit_bias && t.window.0 < ff.1 {
            w.push(format!(
                "the fit window starts {} s from contact, inside the free fall the bias is measured on ({}..{} s): those samples are fitted by the measured bias alone and lower the RMS without testing the law; start the window after {} s",
                t.window.0, ff.0, ff.1, ff.1
            ));
        }
    }
    if x.options.window.is_none() {
        w.extend(shortened_windows(x));
    }
    let bound: Vec<String> = x
        .problem
        .trials
        .iter()
        .zip(&x.solution.point.t0)
        .filter(|(t, t0)| {
            let (lo, hi) = t.contact_bounds();
            Bounded { lo, hi }.on_bound(**t0)
        })
        .map(|(t, _)| t.file.clone())
        .collect();
    if !bound.is_empty() {
        w.push(format!(
            "{} of {} trials have their contact time on its bound, {} ms from the slam detected on the record (t0_detected_s): the model cannot follow their slam in this window (check the records and --window): {}",
            bound.len(),
            x.problem.trials.len(),
            1e3 * crate::nuisance::CONTACT_SLACK,
            bound.join(", ")
        ));
    }
    w
}

/// Trials whose record ends before the default window does: their window ends with the record.
fn shortened_windows(x: &ReportInputs<'_>) -> Option<String> {
    let short: Vec<String> = x
        .problem
        .trials
        .iter()
        .filter(|t| t.window.1 == t.clock[t.clock.len() - 1] - t.detected_t0)
        .map(|t| format!("{} (to {:.4} s)", t.file, t.window.1))
        .collect();
    (!short.is_empty()).then(|| {
        format!(
            "{} of {} records end before the default fit window does: their windows end with the record: {}",
            short.len(),
            x.problem.trials.len(),
            short.join(", ")
        )
    })
}

/// Each trial's report.
fn trials(x: &ReportInputs<'_>) -> Vec<TrialReport> {
    let s = x.summary;
    let g = x.problem.fields.len();
    let se = standard_errors(&s.covariances.classical);
    let p = &x.solution.point;
    x.problem
        .trials
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let r = &s.residuals[s.offsets[i]..s.offsets[i + 1]];
            let peak_data = t
                .data()
                .iter()
                .fold(f64::NEG_INFINITY, |a, d| a.max(d - p.bias[i]));
            let peak_model = s.forces[i]
                .mean_g
                .iter()
                .fold(f64::NEG_INFINITY, |a, v| a.max(*v));
            TrialReport {
                file: t.file.clone(),
                variable: t.variable.clone(),
                settings: t
                    .settings
                    .iter()
                    .map(|(k, v)| (k.clone(), serde_json::to_value(v).unwrap_or_default()))
                    .collect(),
                rms_g: rms(r),
                t0_s: p.t0[i],
                t0_detected_s: t.detected_t0,
                t0_stderr_s: finite(se[g + i]),
                bias_g: p.bias[i],
                bias_fitted: x.problem.fit_bias,
                peak_data_g: peak_data,
                peak_model_g: peak_model,
                samples: t.samples.1,
                window_s: [p.t0[i] + t.window.0, p.t0[i] + t.window.1],
            }
        })
        .collect()
}
