//! The paper's reported numbers and the study that reproduces them (docs/model.md section 8).

use serde::Serialize;

use crate::declare::error::Result;
use crate::declare::metrics::{Metrics, PeakKind};
use crate::model::law::{Water, WaterEntryLaw};
use crate::model::nose::Nose;
use crate::model::projectile::Projectile;
use crate::paper::presets::{self, PAPER_DAMPING, Spring};
use crate::simulate::entry::{Entry, RunOptions};
use crate::simulate::simulation::simulate;

/// What the paper's model column of Table 3 holds for a cone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PaperValue {
    /// The value at the transition `S = L_p` of the added mass, not a slamming peak: the sharp
    /// cones, 10 to 30 deg (docs/model.md section 8; the experiments show no slam below 30 deg).
    Transition,
    /// The slamming peak, measured too.
    Peak,
}

impl PaperValue {
    /// The name the JSON and the text output use.
    pub fn name(self) -> &'static str {
        match self {
            PaperValue::Transition => "transition",
            PaperValue::Peak => "peak",
        }
    }
}

/// One row of the paper's Table 3: `(beta_deg, experiment C_max +- sd, model C_max,
/// experiment t*_max +- sd, model t*_max)`; `None` where the paper gives no experiment.
pub struct Table3Row {
    pub beta_deg: f64,
    pub c_max_experiment: Option<(f64, f64)>,
    pub c_max_model: f64,
    pub t_star_experiment: Option<(f64, f64)>,
    pub t_star_model: f64,
}

/// Table 3 of the paper (rigid projectiles at 2.2 m/s).
pub const TABLE3: [Table3Row; 10] = [
    row(10.0, None, 0.207, None, 0.833),
    row(12.0, None, 0.375, None, 0.829),
    row(25.0, None, 0.584, None, 0.818),
    row(
        30.0,
        Some((0.534, 0.022)),
        0.680,
        Some((0.853, 0.014)),
        0.812,
    ),
    row(
        40.0,
        Some((0.915, 0.022)),
        1.071,
        Some((0.927, 0.024)),
        0.831,
    ),
    row(
        45.0,
        Some((1.263, 0.033)),
        1.364,
        Some((0.847, 0.045)),
        0.847,
    ),
    row(
        50.0,
        Some((1.585, 0.118)),
        1.755,
        Some((0.889, 0.024)),
        0.866,
    ),
    row(
        60.0,
        Some((2.934, 0.340)),
        3.049,
        Some((0.893, 0.045)),
        0.917,
    ),
    row(
        70.0,
        Some((4.251, 0.522)),
        5.906,
        Some((0.773, 0.109)),
        0.984,
    ),
    row(
        80.0,
        Some((7.926, 0.823)),
        14.919,
        Some((1.040, 0.078)),
        1.068,
    ),
];

const fn row(
    beta_deg: f64,
    c_max_experiment: Option<(f64, f64)>,
    c_max_model: f64,
    t_star_experiment: Option<(f64, f64)>,
    t_star_model: f64,
) -> Table3Row {
    Table3Row {
        beta_deg,
        c_max_experiment,
        c_max_model,
        t_star_experiment,
        t_star_model,
    }
}

/// The cone angles whose Table 3 model values are slamming peaks that the project requires to
/// match within 2 %. The rows of 10 to 40 degrees are informational: for 10 to 25 degrees the
/// paper's model column gives the value at the transition `S = L_p`, not a peak.
pub const TABLE3_CHECKED: [f64; 5] = [45.0, 50.0, 60.0, 70.0, 80.0];

/// The cone angles whose Table 3 model value is the transition value at `S = L_p` (docs/model.md section 8);
/// the paper's value for the others is a slamming peak.
pub const TABLE3_TRANSITION: [f64; 4] = [10.0, 12.0, 25.0, 30.0];

/// What the paper's model column holds for `beta_deg`.
pub fn paper_value(beta_deg: f64) -> PaperValue {
    if TABLE3_TRANSITION.contains(&beta_deg) {
        PaperValue::Transition
    } else {
        PaperValue::Peak
    }
}

/// The impact speed of Table 3 (m/s).
pub const TABLE3_SPEED: f64 = 2.2;

/// A paper prototype: the cone `beta_deg` with the paper's nose, water and masses.
pub fn prototype(beta_deg: f64, spring: Spring) -> Result<Projectile> {
    let law = WaterEntryLaw::paper(Nose::paper(beta_deg), Water::default())?;
    Projectile::new(presets::prototype(beta_deg, spring, PAPER_DAMPING)?, law)
}

/// Run a paper prototype for 0.1 s at `u0`.
pub fn run_prototype(beta_deg: f64, spring: Spring, u0: f64) -> Result<Metrics> {
    simulate(
        &prototype(beta_deg, spring)?,
        Entry::Speed(u0),
        &RunOptions::default(),
    )
}

/// One row of Table 3 reproduced.
#[derive(Debug, Clone, Serialize)]
pub struct Table3Result {
    pub beta_deg: f64,
    pub c_max: f64,
    pub t_star_max: f64,
    pub c_max_paper_model: f64,
    pub t_star_max_paper_model: f64,
    pub c_max_paper_experiment: Option<f64>,
    pub t_star_max_paper_experiment: Option<f64>,
    /// `(ours - paper model) / paper model`.
    pub c_max_deviation: f64,
    pub t_star_max_deviation: f64,
    /// What our `c_max` is: the run's `peak_kind_body`, named as in `simulate --json` and the
    /// study's CSV.
    pub peak_kind: PeakKind,
    /// The nose depth at our `c_max` over `L_p`: 1 where it sits on the added mass's kink (the
    /// paper's transition), which every rigid prototype's does.
    pub depth_over_peak_depth: f64,
    /// The run's largest `C_body` (0.1 s) and its `t*`: above `c_max` where the buoyancy of the
    /// entering body later exceeds the slam.
    pub c_global_max: f64,
    pub t_star_global_max: f64,
    /// Whether `c_global_max` exceeds `c_max`.
    pub exceeded_later: bool,
    /// What the paper's model column holds for this cone.
    pub paper_value: PaperValue,
    /// Whether the project checks this row within 2 % (45 to 80 deg) or it is informational.
    pub checked: bool,
}

/// Table 3: every cone of the paper, rigid, at 2.2 m/s.
pub fn table3() -> Result<Vec<Table3Result>> {
    TABLE3
        .iter()
        .map(|r| {
            let m = run_prototype(r.beta_deg, Spring::Rigid, TABLE3_SPEED)?;
            let c = m.c_max_body.unwrap_or(f64::NAN);
            let t = m.t_star_max_body.unwrap_or(f64::NAN);
            let global = m.c_global_max_body.unwrap_or(f64::NAN);
            Ok(Table3Result {
                beta_deg: r.beta_deg,
                c_max: c,
                t_star_max: t,
                c_max_paper_model: r.c_max_model,
                t_star_max_paper_model: r.t_star_model,
                c_max_paper_experiment: r.c_max_experiment.map(|e| e.0),
                t_star_max_paper_experiment: r.t_star_experiment.map(|e| e.0),
                c_max_deviation: (c - r.c_max_model) / r.c_max_model,
                t_star_max_deviation: (t - r.t_star_model) / r.t_star_model,
                peak_kind: m.peak_kind_body,
                depth_over_peak_depth: m.depth_max_body.unwrap_or(f64::NAN) / m.peak_depth,
                c_global_max: global,
                t_star_global_max: m.t_star_global_max_body.unwrap_or(f64::NAN),
                exceeded_later: global > c,
                paper_value: paper_value(r.beta_deg),
                checked: TABLE3_CHECKED.contains(&r.beta_deg),
            })
        })
        .collect()
}

/// The claims of the paper's sections 5.3 and 6 at 5.4 m/s, recomputed (docs/model.md section 8).
#[derive(Debug, Clone, Serialize)]
pub struct Claims {
    /// Body jerk reduction of a 45 deg rigid nose against the 80 deg rigid one (paper: ~98 %).
    pub jerk_reduction_45_rigid: f64,
    /// ... of the soft spring on the 80 deg nose (paper: ~99 %).
    pub jerk_reduction_80_soft: f64,
    /// ... of the firm spring on the 80 deg nose (paper: ~97 %).
    pub jerk_reduction_80_firm: f64,
    /// Body peak force reduction of the 80 deg nose by the firm spring (paper: ~90 %).
    pub peak_reduction_80_firm: f64,
    /// ... by the soft spring.
    pub peak_reduction_80_soft: f64,
    /// Largest relative difference of impulse per unit mass, sprung vs rigid, over 45, 60 and
    /// 80 deg (paper: within ~1.5 %).
    pub impulse_per_mass_max_difference: f64,
}

/// Recompute [`Claims`].
pub fn claims() -> Result<Claims> {
    let u = 5.4;
    let r80 = run_prototype(80.0, Spring::Rigid, u)?;
    let r45 = run_prototype(45.0, Spring::Rigid, u)?;
    let f80 = run_prototype(80.0, Spring::Firm, u)?;
    let s80 = run_prototype(80.0, Spring::Soft, u)?;
    let j = |m: &Metrics| m.jerk_body.unwrap_or(f64::NAN);
    let c = |m: &Metrics| m.c_max_body.unwrap_or(f64::NAN);
    let mut worst: f64 = 0.0;
    for beta in [45.0, 60.0, 80.0] {
        let rigid = run_prototype(beta, Spring::Rigid, u)?
            .impulse_per_mass
            .unwrap_or(f64::NAN);
        for s in [Spring::Firm, Spring::Soft] {
            let sprung = run_prototype(beta, s, u)?
                .impulse_per_mass
                .unwrap_or(f64::NAN);
            worst = worst.max(((sprung - rigid) / rigid).abs());
        }
    }
    Ok(Claims {
        jerk_reduction_45_rigid: 1.0 - j(&r45) / j(&r80),
        jerk_reduction_80_soft: 1.0 - j(&s80) / j(&r80),
        jerk_reduction_80_firm: 1.0 - j(&f80) / j(&r80),
        peak_reduction_80_firm: 1.0 - c(&f80) / c(&r80),
        peak_reduction_80_soft: 1.0 - c(&s80) / c(&r80),
        impulse_per_mass_max_difference: worst,
    })
}
