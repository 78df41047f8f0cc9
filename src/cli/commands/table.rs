//! `gannet table`: the paper's Table 3 reproduced.

use std::fmt::Write;

use anyhow::Result;
use clap::Args;
use gannet_core::metrics::PeakKind;
use gannet_core::paper::{self, PaperValue, Table3Result};

/// `gannet table`'s flags.
#[derive(Debug, Args)]
pub struct TableArgs {
    /// Print a JSON array of objects (beta_deg, c_max, t_star_max, the paper's values, deviations).
    #[arg(long)]
    pub json: bool,
}

/// Compute Table 3 and print it, as text or JSON.
pub fn run(a: &TableArgs) -> Result<()> {
    let rows = paper::table3()?;
    if a.json {
        crate::out!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        crate::output::stdout::print(&text(&rows))?;
    }
    Ok(())
}

/// Table 3 as aligned text: each row's numbers, what our value is (`peak_kind_body`, as
/// `simulate --json` and the study's CSV name it, with the depth of the peak over `L_p`), what the
/// paper's value is, and whether the project checks it; then what the names mean.
pub fn text(rows: &[Table3Result]) -> String {
    let mut s = header();
    for r in rows {
        s += &row(r);
    }
    s + &key()
}

/// The title and the column heads.
fn header() -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Table 3 reproduced: rigid projectiles at {} m/s (C_max, t*_max)",
        paper::TABLE3_SPEED
    );
    let _ = writeln!(
        s,
        "{:>6} | {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>8} | {:>5} | {:<29} | {:<10} | checked",
        "beta",
        "C_max",
        "paper",
        "dev",
        "exp.",
        "t*_max",
        "paper",
        "dev",
        "exp.",
        "S/L_p",
        "ours (peak_kind_body)",
        "paper's"
    );
    s
}

/// One row: our values and the paper's, their deviations, and what each value is.
fn row(r: &Table3Result) -> String {
    let e = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.3}"));
    let ours = if r.exceeded_later {
        format!("{}, exceeded later", r.peak_kind.name())
    } else {
        r.peak_kind.name().to_string()
    };
    format!(
        "{:>6} | {:>8.4} {:>8.3} {:>7.2}% {:>8} | {:>8.4} {:>8.3} {:>7.2}% {:>8} | {:>5.3} | {:<29} | {:<10} | {}\n",
        r.beta_deg,
        r.c_max,
        r.c_max_paper_model,
        100.0 * r.c_max_deviation,
        e(r.c_max_paper_experiment),
        r.t_star_max,
        r.t_star_max_paper_model,
        100.0 * r.t_star_max_deviation,
        e(r.t_star_max_paper_experiment),
        r.depth_over_peak_depth,
        ours,
        r.paper_value.name(),
        if r.checked {
            "within 2 %"
        } else {
            "informational"
        }
    )
}

/// What the names of the last columns mean.
fn key() -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "ours (peak_kind_body, as simulate --json and study.csv name it):"
    );
    for k in [PeakKind::LocalMaximum, PeakKind::AtPeakDepth] {
        let _ = writeln!(s, "  {:<15} {}", k.name(), k.meaning());
    }
    let _ = writeln!(
        s,
        "  {:<15} the run's largest C_body (c_global_max_body) comes later: the buoyancy of the entering body",
        "exceeded later"
    );
    let _ = writeln!(
        s,
        "S/L_p: the nose depth at our value over L_p; 1 = on the kink of the added mass at S = L_p"
    );
    let transition: Vec<String> = paper::TABLE3_TRANSITION
        .iter()
        .map(|b| b.to_string())
        .collect();
    let _ = writeln!(
        s,
        "paper's: {} = the value at the transition S = L_p, not a slamming peak ({} deg);",
        PaperValue::Transition.name(),
        transition.join(", ")
    );
    let _ = writeln!(s, "  {} = the slamming peak", PaperValue::Peak.name());
    s
}
