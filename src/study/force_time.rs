//! The runs of the paper's force-time figures (Figs. 4 and 6): C_body and C_nose against `t*`
//! for each spring at each cone and impact speed, every run as long as the figure's `t*` range.

use anyhow::Result;
use gannet_core::nose::Nose;
use gannet_core::observe::projectile::{C_BODY, C_NOSE, T_STAR};
use gannet_core::presets::Spring;
use gannet_core::scenario::ScenarioSpec;
use rayon::prelude::*;

use super::series::{self, Traces};

/// One panel's runs: the paper's prototype of cone `beta` at impact speed `u0`, once per spring.
pub struct ForceTimeCase {
    /// The cone half-angle (deg).
    pub beta: f64,
    /// The impact speed (m/s).
    pub u0: f64,
    /// Each spring's run: `t*`, `C_body` and `C_nose`, every two-hundredth of `h / U0`.
    pub runs: Vec<(Spring, Traces)>,
}

/// The runs of every cone of `cones` at every speed of `speeds` (cone by cone, then speed by
/// speed), each with every spring of `springs`, up to `t* = t_end`; in parallel.
pub fn force_time_cases(
    cones: &[f64],
    speeds: &[f64],
    springs: &[Spring],
    t_end: f64,
) -> Result<Vec<ForceTimeCase>> {
    let cases: Vec<(f64, f64)> = cones
        .iter()
        .flat_map(|&b| speeds.iter().map(move |&u| (b, u)))
        .collect();
    cases
        .par_iter()
        .map(|&(beta, u0)| {
            let runs = springs
                .iter()
                .map(|&spring| Ok((spring, force_time_run(beta, spring, u0, t_end)?)))
                .collect::<Result<_>>()?;
            Ok(ForceTimeCase { beta, u0, runs })
        })
        .collect()
}

/// One prototype's run up to `t* = t_end`: `t*`, `C_body` and `C_nose` every `h / U0 / 200`.
fn force_time_run(beta: f64, spring: Spring, u0: f64, t_end: f64) -> Result<Traces> {
    let h = Nose::paper(beta).cone_height();
    let mut spec = ScenarioSpec::prototype(beta, spring, u0);
    spec.run.duration = t_end * h / u0;
    let sc = spec.build()?;
    let names = [
        T_STAR.quantity.name,
        C_BODY.quantity.name,
        C_NOSE.quantity.name,
    ];
    series::record(&sc, h / u0 / 200.0, &names)
}
