//! `gannet table`: the paper's Table 3 reproduced.

use std::fmt::Write;

use anyhow::Result;
use clap::Args;
use gannet_core::paper::{self, Table3Result};

#[derive(Debug, Args)]
pub struct TableArgs {
    /// Print a JSON array of objects (beta_deg, c_max, t_star_max, the paper's values, deviations).
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: &TableArgs) -> Result<()> {
    let rows = paper::table3()?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        print!("{}", text(&rows));
    }
    Ok(())
}

/// Table 3 as aligned text.
pub fn text(rows: &[Table3Result]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Table 3 reproduced: rigid projectiles at {} m/s (C_max, t*_max)",
        paper::TABLE3_SPEED
    );
    let _ = writeln!(
        s,
        "{:>6} | {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>8} | SPEC 6",
        "beta", "C_max", "paper", "dev", "exp.", "t*_max", "paper", "dev", "exp."
    );
    for r in rows {
        let e = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.3}"));
        let _ = writeln!(
            s,
            "{:>6} | {:>8.4} {:>8.3} {:>7.2}% {:>8} | {:>8.4} {:>8.3} {:>7.2}% {:>8} | {}",
            r.beta_deg,
            r.c_max,
            r.c_max_paper_model,
            100.0 * r.c_max_deviation,
            e(r.c_max_paper_experiment),
            r.t_star_max,
            r.t_star_max_paper_model,
            100.0 * r.t_star_max_deviation,
            e(r.t_star_max_paper_experiment),
            if r.checked {
                "within 2 %"
            } else {
                "informational (transition value)"
            }
        );
    }
    s
}
