//! `gannet fit --family`: fit each cone's experiment, then the paper's polynomials in the cone
//! angle through their values (`gannet_fit::family`), written as a fit table.

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use serde::Serialize;

use gannet_fit::family::{Polynomial, family};
use gannet_fit::{Calibration, Experiment, FitOptions, FitReport};

use super::output::{calibrate, write_fit};

/// `family.json`: each angle's report and the polynomials through them.
#[derive(Debug, Serialize)]
struct FamilyReport<'a> {
    /// Each cone: its angle, its experiment file and its whole report.
    angles: Vec<AngleReport<'a>>,
    /// The polynomials, one per field fitted at every angle.
    polynomials: &'a [Polynomial],
    /// The experiment files whose fits carried warnings (a parameter on a bound, say): the
    /// polynomials went through their values all the same.
    cones_with_warnings: Vec<String>,
}

/// One cone of the family.
#[derive(Debug, Serialize)]
struct AngleReport<'a> {
    beta_deg: f64,
    experiment: String,
    report: &'a FitReport,
}

/// The cone half-angle (degrees) the fit of `fit` was made at.
fn beta_deg(fit: &Calibration) -> Result<f64> {
    let trial = &fit.problem.trials[0];
    let scenario = trial
        .model
        .scenario(&fit.problem.fields, &fit.point.globals)?;
    Ok(scenario.projectile.law().nose().beta_deg)
}

/// Each experiment's own folder in `out`: its file's stem, refused when two share one.
fn angle_folders(experiments: &[Experiment], out: &Path) -> Result<Vec<PathBuf>> {
    let mut dirs: Vec<PathBuf> = vec![];
    for e in experiments {
        let stem = e.path.file_stem().map(|s| s.to_string_lossy().to_string());
        let dir = out.join(stem.unwrap_or_else(|| "experiment".into()));
        if dirs.contains(&dir) {
            bail!(
                "--family: two experiment files named {}: their reports would share {} (rename one)",
                e.path.display(),
                dir.display()
            );
        }
        dirs.push(dir);
    }
    Ok(dirs)
}

/// Fit every experiment, the polynomials through them, and write it all into `out`.
pub fn run(experiments: &[Experiment], options: &FitOptions, out: &Path, json: bool) -> Result<()> {
    let dirs = angle_folders(experiments, out)?;
    let fits = experiments
        .iter()
        .map(|e| calibrate(e, options).map_err(|err| anyhow!("{}: {err:#}", e.path.display())))
        .collect::<Result<Vec<_>>>()?;
    let angles = fits.iter().map(beta_deg).collect::<Result<Vec<_>>>()?;
    let reports: Vec<(f64, &FitReport)> = angles
        .iter()
        .copied()
        .zip(fits.iter().map(|f| &f.report))
        .collect();
    let polynomials = family(&reports)?;
    let header: [String; 2] = [
        format!("gannet fit --family over the cones at {angles:?} degrees"),
        "coefficients highest power first; beta in degrees (C_ds: radians, as the paper's A 1)"
            .into(),
    ];
    // The table as the core reads it (checked there), with the header as comment lines.
    let typed = gannet_fit::family::fit_table(&polynomials)?;
    let mut table: String = header.iter().map(|h| format!("# {h}\n")).collect();
    table.push_str(&gannet_fit::family::fit_table_toml(&typed)?);
    let report = family_report(experiments, &reports, &polynomials);
    let text = serde_json::to_string_pretty(&report)?;
    std::fs::create_dir_all(out).map_err(|e| anyhow!("creating {}: {e}", out.display()))?;
    let mut written = vec![];
    for (fit, dir) in fits.iter().zip(&dirs) {
        written.extend(write_fit(fit, dir)?);
    }
    for (name, content) in [
        ("fit_table.toml", table),
        ("family.json", text.clone() + "\n"),
    ] {
        let file = out.join(name);
        std::fs::write(&file, content).map_err(|e| anyhow!("writing {}: {e}", file.display()))?;
        written.push(file);
    }
    if json {
        return crate::output::stdout::print(&(text + "\n"));
    }
    let files: Vec<String> = experiments
        .iter()
        .map(|e| e.path.display().to_string())
        .collect();
    crate::output::stdout::print(&summary(&files, &reports, &polynomials, &written))
}

/// `family.json`'s content: each cone's report, the polynomials, the cones with warnings.
fn family_report<'a>(
    experiments: &[Experiment],
    reports: &[(f64, &'a FitReport)],
    polynomials: &'a [Polynomial],
) -> FamilyReport<'a> {
    FamilyReport {
        angles: experiments
            .iter()
            .zip(reports)
            .map(|(e, (beta, r))| AngleReport {
                beta_deg: *beta,
                experiment: e.path.display().to_string(),
                report: r,
            })
            .collect(),
        polynomials,
        cones_with_warnings: experiments
            .iter()
            .zip(reports)
            .filter(|(_, (_, r))| !r.warnings.is_empty())
            .map(|(e, _)| e.path.display().to_string())
            .collect(),
    }
}

/// The family's text: each angle's RMS and values with its warnings, which cones carried
/// warnings, the polynomials, what was written.
fn summary(
    files: &[String],
    reports: &[(f64, &FitReport)],
    polynomials: &[Polynomial],
    written: &[PathBuf],
) -> String {
    let mut lines = vec![];
    let mut warned = vec![];
    for (file, (beta, r)) in files.iter().zip(reports) {
        let values: Vec<String> = r
            .params
            .iter()
            .map(|(f, p)| format!("{f} = {:.5}", p.value))
            .collect();
        lines.push(format!(
            "beta = {beta} deg ({file}): RMS {:.4} g; {}",
            r.rms_g,
            values.join(", ")
        ));
        lines.extend(r.warnings.iter().map(|w| format!("  warning: {file}: {w}")));
        if !r.warnings.is_empty() {
            warned.push(format!("{beta} deg ({file})"));
        }
    }
    if !warned.is_empty() {
        lines.push(format!(
            "warning: the polynomials go through the values of {} of {} cones that carried warnings (above): {}",
            warned.len(),
            reports.len(),
            warned.join(", ")
        ));
    }
    for p in polynomials {
        let c: Vec<String> = p.coefficients.iter().map(|c| format!("{c:.6e}")).collect();
        let unit = match p.unit {
            gannet_fit::family::AngleUnit::Degrees => "beta in degrees",
            gannet_fit::family::AngleUnit::Radians => "beta in radians",
        };
        lines.push(format!(
            "{}: [{}] ({unit}, highest power first)",
            p.field,
            c.join(", ")
        ));
    }
    lines.extend(written.iter().map(|w| format!("wrote {}", w.display())));
    lines.join("\n") + "\n"
}
