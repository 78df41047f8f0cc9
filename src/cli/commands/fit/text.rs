//! The text summary of a fit: the parameters beside the paper's (free and fixed, in the fit's
//! order), the correlations in the same order, the RMS overall and per setting, the
//! evaluations and the warnings.

use std::path::PathBuf;

use gannet_fit::FitReport;
use gannet_fit::report::Correlation;

use super::output::setting_name;

/// `n thing` or `n things`.
fn count(n: usize, thing: &str) -> String {
    format!("{n} {thing}{}", if n == 1 { "" } else { "s" })
}

/// The text summary: the parameters beside the paper's, the correlations, the RMS overall and
/// per setting, the evaluations, the warnings, and what was written.
pub fn summary(r: &FitReport, written: &[PathBuf]) -> String {
    let mut lines = vec![format!(
        "{} of {}: {}, {}, RMS {:.4} g ({})",
        if r.fitted { "fit" } else { "score (--no-fit)" },
        r.experiment,
        count(r.trials.len(), "trial"),
        count(r.samples, "sample"),
        r.rms_g,
        if r.bias == "fitted" {
            "biases fitted"
        } else {
            "biases measured on the free fall"
        },
    )];
    lines.extend(parameters(r));
    lines.extend(correlation(&r.correlation, "classical"));
    lines.extend(correlation(&r.correlation_cluster, "cluster-robust"));
    lines.push("RMS residual by setting:".into());
    let groups = r.settings_groups();
    let width = groups
        .iter()
        .map(|g| setting_name(&g.key).len())
        .max()
        .unwrap_or(0);
    for g in groups {
        lines.push(format!(
            "  {:<width$}  {:.4} g over {} of {}",
            setting_name(&g.key),
            g.rms_g,
            count(g.samples, "sample"),
            count(g.trials.len(), "trial"),
        ));
    }
    lines.push(format!(
        "{} ({} of the core), {}: {}; {:.2} s",
        count(r.evaluations, "evaluation"),
        count(r.runs, "run"),
        if r.converged {
            "converged"
        } else {
            "did not converge"
        },
        r.termination,
        r.wall_time_s
    ));
    lines.extend(r.warnings.iter().map(|w| format!("warning: {w}")));
    lines.extend(written.iter().map(|w| format!("wrote {}", w.display())));
    lines.join("\n") + "\n"
}

/// A number to five significant digits (at least four decimals below 1e4), or `-` for none.
fn number(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| {
        let digits = (4 - v.abs().log10().floor().max(0.0) as i32).max(0) as usize;
        format!("{v:.digits$}")
    })
}

/// The free fields in the fit's order (that of the correlation matrices), then any the report
/// holds beyond them.
fn free_in_order(r: &FitReport) -> Vec<&String> {
    let mut order: Vec<&String> = r
        .correlation
        .fields
        .iter()
        .filter(|f| r.params.contains_key(*f))
        .collect();
    let rest: Vec<&String> = r.params.keys().filter(|k| !order.contains(k)).collect();
    order.extend(rest);
    order
}

/// The parameter table: the free parameters in the fit's order (value, classical and
/// cluster-robust standard errors, the 95 % interval, the paper's value where the field has
/// one), then the fixed ones (`fixed`, the paper's value), columns as wide as their widest
/// cell.
pub fn parameters(r: &FitReport) -> Vec<String> {
    let one_trial = r.trials.len() < 2;
    let mut rows: Vec<[String; 6]> =
        vec![["parameter", "value", "stderr", "cluster", "ci95", "paper"].map(String::from)];
    for f in free_in_order(r) {
        let p = &r.params[f];
        let ci = if one_trial {
            "n/a".to_string()
        } else {
            format!("[{}, {}]", number(p.ci95[0]), number(p.ci95[1]))
        };
        let name = if p.at_bound {
            format!("{f} (on a bound)")
        } else {
            f.clone()
        };
        rows.push([
            name,
            number(Some(p.value)),
            number(p.stderr),
            number(p.stderr_cluster),
            ci,
            number(p.paper),
        ]);
    }
    for (f, v) in &r.fixed {
        let paper = r.paper.get(f).copied();
        rows.push([
            f.clone(),
            number(Some(*v)),
            "fixed".into(),
            String::new(),
            String::new(),
            number(paper),
        ]);
    }
    let widths: Vec<usize> = (0..6)
        .map(|c| rows.iter().map(|row| row[c].len()).max().unwrap_or(0))
        .collect();
    let mut lines: Vec<String> = rows
        .iter()
        .map(|row| {
            let cells: Vec<String> = row
                .iter()
                .zip(&widths)
                .enumerate()
                .map(|(c, (cell, w))| match c {
                    0 | 4 => format!("{cell:<w$}"),
                    _ => format!("{cell:>w$}"),
                })
                .collect();
            format!("  {}", cells.join("  ").trim_end())
        })
        .collect();
    lines.push(format!("  ci95: {}", r.ci95_method));
    lines
}

/// The correlation matrix `c` (`kind`: classical or cluster-robust), rows named, columns
/// numbered after the rows.
pub fn correlation(c: &Correlation, kind: &str) -> Vec<String> {
    if c.fields.len() < 2 {
        return vec![];
    }
    let width = c.fields.iter().map(String::len).max().unwrap_or(0);
    let head: String = (1..=c.fields.len())
        .map(|j| format!(" {:>7}", format!("[{j}]")))
        .collect();
    let mut lines = vec![
        format!("correlation ({kind}):"),
        format!("  {:width$}    {head}", ""),
    ];
    for (i, (f, row)) in c.fields.iter().zip(&c.matrix).enumerate() {
        let cells: String = row
            .iter()
            .map(|v| format!(" {:>7}", v.map_or("-".into(), |v| format!("{v:.3}"))))
            .collect();
        lines.push(format!("  {f:<width$} [{}]{cells}", i + 1));
    }
    lines
}
