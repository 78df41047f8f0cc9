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
        bar.set_message(format!(
            "evaluation {}, {} runs, RMS {:.4} g",
            p.evaluations, p.runs, p.rms_g
        ));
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
        let name = setting_name(&g.key);
        let file = dir.join(format!("fit_{}.png", file_name(&g.key)));
        figures.push((
            SettingTraces {
                setting: name,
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

/// `entry.height = 0.25`, the settings a group of trials shares; `all trials` for none.
pub fn setting_name(settings: &BTreeMap<String, serde_json::Value>) -> String {
    if settings.is_empty() {
        return "all trials".into();
    }
    settings
        .iter()
        .map(|(k, v)| format!("{k} = {v}{}", unit_of(k)))
        .collect::<Vec<_>>()
        .join(", ")
}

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
