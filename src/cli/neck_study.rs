//! A neck study beside a command's own plot (`simulate --plot`, `optimize`): the run kept by
//! [`NeckHistory`], then its three figures ([`neck_study_plots`]).

use std::path::{Path, PathBuf};

use anyhow::Result;
use gannet_core::scenario::Scenario;

use crate::figures::neck::neck_study_plots;
use crate::study::neck::NeckHistory;

/// The neck-study plots of the drop `sc` describes, beside `base` (see [`crate::figures::neck::neck_plot_paths`]),
/// for a neck (N > 2; nothing for the paper's one- and two-segment projectiles). Sampled every
/// hundredth of `h / U0`, fine enough for the slam, or at the scenario's output interval if finer.
pub fn for_scenario(sc: &Scenario, base: &Path, title: &str) -> Result<Vec<PathBuf>> {
    let p = &sc.projectile;
    if p.segments() <= 2 {
        return Ok(vec![]);
    }
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let every = sc.output_interval.min(p.law().cone_height() / u0 / 100.0);
    let history = NeckHistory::run(p, sc.entry, &sc.run, every)?;
    neck_study_plots(p, &history, base, title)
}
