//! The text summary of a fit: the parameters beside the paper's, the correlations, the RMS
//! overall and per setting, the evaluations and the warnings.

use std::path::PathBuf;

use gannet_fit::FitReport;
use gannet_fit::report::Correlation;

use super::output::setting_name;

/// The text summary: the parameters beside the paper's, the correlations, the RMS overall and
/// per setting, the evaluations, the warnings, and what was written.
pub fn summary(r: &FitReport, written: &[PathBuf]) -> String {
    let mut lines = vec![format!(
        "{} of {}: {} trials, {} samples, RMS {:.4} g ({})",
        if r.fitted { "fit" } else { "score (--no-fit)" },
        r.experiment,
        r.trials.len(),
        r.samples,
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
    for g in r.settings_groups() {
        lines.push(format!(
            "  {:<28} {:.4} g over {} samples of {} trials",
            setting_name(&g.key),
            g.rms_g,
            g.samples,
            g.trials.len()
        ));
    }
    lines.push(format!(
        "{} evaluations ({} runs of the core), {}converged: {}; {:.2} s",
        r.evaluations,
        r.runs,
        if r.converged { "" } else { "not " },
        r.termination,
        r.wall_time_s
    ));
    lines.extend(r.warnings.iter().map(|w| format!("warning: {w}")));
    lines.extend(written.iter().map(|w| format!("wrote {}", w.display())));
    lines.join("\n") + "\n"
}

/// A number or `-` for none.
fn number(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |v| format!("{v:.digits$}"))
}

/// The parameter table: value, classical and cluster-robust standard errors, the 95 % interval
/// and the paper's value (appendix A) where the field has one.
pub fn parameters(r: &FitReport) -> Vec<String> {
    if r.params.is_empty() {
        let fixed = r.fixed.iter().map(|(f, v)| format!("{f} = {v:.5}"));
        return vec![format!(
            "no free parameter (the law's values: {})",
            fixed.collect::<Vec<_>>().join(", ")
        )];
    }
    let width = r.params.keys().map(String::len).max().unwrap_or(0);
    let mut lines = vec![format!(
        "  {:<width$}  {:>11} {:>10} {:>10}  {:<23} {:>9}",
        "parameter", "value", "stderr", "cluster", "ci95", "paper"
    )];
    for (f, p) in &r.params {
        let ci = format!("[{}, {}]", number(p.ci95[0], 5), number(p.ci95[1], 5));
        lines.push(format!(
            "  {f:<width$}  {:>11.5} {:>10} {:>10}  {ci:<23} {:>9}{}",
            p.value,
            number(p.stderr, 5),
            number(p.stderr_cluster, 5),
            number(p.paper, 4),
            if p.at_bound { "  (on a bound)" } else { "" }
        ));
    }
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
            .map(|v| format!(" {:>7}", number(*v, 3)))
            .collect();
        lines.push(format!("  {f:<width$} [{}]{cells}", i + 1));
    }
    lines
}
