//! One fit's run and outputs: the calibration with its progress line, and what it writes.

use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::Result;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use gannet_fit::solve::Progress;
use gannet_fit::{Calibration, Experiment, FitOptions, calibrate_with_progress};

use crate::figures::fit::{SettingTraces, record_against_model};

/// Points of the model's instantaneous curve in a figure.
const FINE_POINTS: usize = 2000;

/// Calibrate `exp` with a progress line on stderr (when it is a terminal).
pub fn calibrate(exp: &Experiment, options: &FitOptions) -> Result<Calibration> {
    let bar = progress_line(&exp.path);
    let show = |p: &Progress| {
        bar.set_message(match p.bootstrap {
            None => format!(
                "evaluation {}, {} runs, RMS {:.4} g",
                p.evaluations, p.runs, p.rms_g
            ),
            Some((done, of)) => format!(
                "fitted, RMS {:.4} g; bootstrap: {done} of {of} resamples refitted",
                p.rms_g
            ),
        });
    };
    let fit = calibrate_with_progress(exp, options, &show);
    bar.finish_and_clear();
    Ok(fit?)
}

/// A spinner with the fit's latest evaluation, drawn on stderr when it is a terminal.
fn progress_line(experiment: &Path) -> ProgressBar {
    let bar = ProgressBar::new_spinner();
    if std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
        let template = format!(
            "{{spinner}} fitting {}: {{msg}} ({{elapsed}})",
            experiment.display()
        );
        bar.set_style(ProgressStyle::with_template(&template).expect("a valid template"));
        bar.enable_steady_tick(std::time::Duration::from_millis(120));
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar
}

/// Everything a fit writes into `dir`, made only now: fit.toml, fit.json and one figure per
/// setting of the trials. The traces are computed before anything is written.
pub fn write_fit(fit: &Calibration, dir: &Path) -> Result<Vec<PathBuf>> {
    let groups = fit.report.settings_groups();
    let mut figures = vec![];
    for g in &groups {
        let traces = g
            .trials
            .iter()
            .map(|&i| fit.trace(i, FINE_POINTS))
            .collect::<gannet_fit::Result<Vec<_>>>()?;
        let file = dir.join(format!("fit_{}.png", file_name(&g.key)));
        figures.push((
            SettingTraces {
                title: figure_title(fit, g.trials[0], &g.key)?,
                traces,
                rms_g: g.rms_g,
            },
            file,
        ));
    }
    fit.write(dir)?;
    let mut written = vec![dir.join("fit.toml"), dir.join("fit.json")];
    for (s, file) in figures {
        record_against_model(&s, &file)?;
        written.push(file);
    }
    Ok(written)
}

/// A figure's title: the cone, the setting and how the model was made, `45 deg cone, drop
/// height 1 m: fitted model` (`: the scenario's law, scored (--no-fit)`, `, biases fitted
/// (--fit-bias)`).
fn figure_title(
    fit: &Calibration,
    trial: usize,
    settings: &BTreeMap<String, serde_json::Value>,
) -> Result<String> {
    let t = &fit.problem.trials[trial];
    let scenario = t.model.scenario(&fit.problem.fields, &fit.point.globals)?;
    let beta = scenario.projectile.law().nose().beta_deg;
    let mut parts = vec![format!("{beta} deg cone")];
    parts.extend(
        settings
            .iter()
            .filter(|(k, _)| k.as_str() != gannet_core::parameters::BETA.key)
            .map(|(k, v)| setting(k, v)),
    );
    let model = match (fit.report.fitted, fit.report.bias == "fitted") {
        (true, false) => "fitted model",
        (true, true) => "fitted model, biases fitted (--fit-bias)",
        (false, false) => "the scenario's law, scored (--no-fit)",
        (false, true) => "the scenario's law, scored (--no-fit), biases fitted (--fit-bias)",
    };
    Ok(format!("{}: {model}", parts.join(", ")))
}

/// The settings a group of trials shares as a reader says them, `drop height 0.25 m`; `all
/// trials` for none.
pub fn setting_name(settings: &BTreeMap<String, serde_json::Value>) -> String {
    if settings.is_empty() {
        return "all trials".into();
    }
    settings
        .iter()
        .map(|(k, v)| setting(k, v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// One setting in words: the quantity's name (`drop height` for `entry.height`; the dotted
/// key for a field without a short name), its value and its unit.
fn setting(key: &str, value: &serde_json::Value) -> String {
    let name = READER_NAMES
        .iter()
        .find(|(k, _)| *k == key)
        .map_or(key, |(_, n)| n);
    let value = value
        .as_f64()
        .map_or_else(|| value.to_string(), |v| v.to_string());
    format!("{name} {value}{}", unit_of(key))
}

/// The settings a trial most often has, by the names a reader knows them by.
const READER_NAMES: [(&str, &str); 5] = [
    ("entry.height", "drop height"),
    ("entry.speed", "entry speed"),
    ("nose.beta_deg", "cone half-angle"),
    ("water.rho", "water density"),
    ("projectile.spring", "spring"),
];

/// ` m` for a field declared in metres (`entry.height`), nothing for a field undeclared or
/// without a unit.
fn unit_of(field: &str) -> String {
    gannet_core::parameters::ALL
        .iter()
        .find(|q| q.key == field && !q.unit.is_empty() && q.unit != "-")
        .map_or(String::new(), |q| format!(" {}", q.unit))
}

/// The settings as a file name: `entry.height = 0.25` gives `entry.height-0.25`, `all` for
/// none.
fn file_name(settings: &BTreeMap<String, serde_json::Value>) -> String {
    let mut name = String::new();
    for (k, v) in settings {
        for c in format!("-{k}-{v}").chars() {
            let c = if c.is_ascii_alphanumeric() || c == '.' {
                c
            } else {
                '-'
            };
            if !(c == '-' && name.ends_with('-')) {
                name.push(c);
            }
        }
    }
    match name.trim_matches('-') {
        "" => "all".into(),
        n => n.to_string(),
    }
}
