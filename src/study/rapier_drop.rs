//! One drop in rapier3d with the water-entry hook beside the core's run of the same design:
//! the paper's 60 deg firm prototype at 3.1 m/s (`gannet paper`'s check of the plugin).

use anyhow::Result;
use gannet_core::observe::projectile::{C_BODY, T_STAR};
use gannet_core::presets::{self, Spring};
use gannet_core::scenario::ScenarioSpec;
use gannet_rapier::drop::{DropResult, vertical_drop};
use gannet_rapier::prelude::SegmentedProjectileBuilder;

use super::series::{self, Traces};

/// The cone (deg) and the impact speed (m/s) of the drop.
const BETA: f64 = 60.0;
const U0: f64 = 3.1;
/// rapier's time step and the length of both runs (s).
const DT: f64 = 1e-5;
const DURATION: f64 = 0.05;

/// Both runs of the drop.
pub struct RapierDrop {
    /// rapier3d's `(t*, C_body)`.
    pub rapier: Vec<(f64, f64)>,
    /// The core's `t*` and `C_body` every 10 us, and its metrics.
    pub core: Traces,
    /// The `t*` both runs end at.
    pub t_star_end: f64,
    /// One line: rapier's peak and its time, each with its deviation from the core's.
    pub summary: String,
}

/// Run the drop in rapier3d and in the core.
pub fn rapier_drop() -> Result<RapierDrop> {
    let chain = presets::prototype(BETA, Spring::Firm, presets::PAPER_DAMPING)?;
    let builder = SegmentedProjectileBuilder::paper(BETA, Spring::Firm)?;
    let r = vertical_drop(builder, BETA, &chain.masses, U0, DT, DURATION)?;
    let h = gannet_core::nose::Nose::paper(BETA).cone_height();
    let mut spec = ScenarioSpec::prototype(BETA, Spring::Firm, U0);
    spec.run.duration = DURATION;
    let sc = spec.build()?;
    let core = series::record(&sc, DT, &[T_STAR.quantity.name, C_BODY.quantity.name])?;
    let summary = summary(&r, &core);
    Ok(RapierDrop {
        rapier: r.samples.iter().map(|s| (s.t * U0 / h, s.c_body)).collect(),
        core,
        t_star_end: DURATION * U0 / h,
        summary,
    })
}

/// rapier's body peak and its `t*`, each with its deviation from the core's.
fn summary(r: &DropResult, core: &Traces) -> String {
    let m = &core.metrics;
    let dev = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) => format!("{:+.2} %", 100.0 * (a - b) / b),
        _ => "-".into(),
    };
    format!(
        "C_max body {:.4} ({} from the core), t*_max {:.4} ({})",
        r.c_max_body.unwrap_or(f64::NAN),
        dev(r.c_max_body, m.c_max_body),
        r.t_star_max_body.unwrap_or(f64::NAN),
        dev(r.t_star_max_body, m.t_star_max_body)
    )
}
