//! The paper's quantities of one run (docs/model.md section 5), declared once: each metric's name, unit and
//! meaning with how to read it from [`Metrics`]. The CSV of a sweep, the JSON of `simulate` and
//! the documentation read the table [`ALL`].

use serde::Serialize;

use crate::declare::quantity::Quantity;

/// Where a first peak came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PeakKind {
    /// The first local maximum after impact that rises above the value at impact by more than
    /// [`crate::simulate::peaks::PEAK_PROMINENCE`] of the force scale (a ripple does not).
    LocalMaximum,
    /// No local maximum: the value where the nose reached `S = L_p`.
    AtPeakDepth,
    /// The run ended before either.
    NotReached,
}

/// The paper's outputs of one run (SI units; `None` where the run did not reach a peak).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metrics {
    pub segments: usize,
    pub beta_deg: f64,
    /// Impact speed `U0` (m/s).
    pub u0: f64,
    /// `h` (m).
    pub cone_height: f64,
    /// `L_p` (m).
    pub peak_depth: f64,
    /// How `c_max_body` was found.
    pub peak_kind_body: PeakKind,
    /// How `c_max_nose` was found.
    pub peak_kind_nose: PeakKind,
    /// First peak of `C_body = m_1 f_1 / q`: its first local maximum more than
    /// [`crate::simulate::peaks::PEAK_PROMINENCE`] above its value at impact; where it has no such maximum
    /// (a sharp cone behind a spring) its value at `S = L_p`, the paper's convention.
    pub c_max_body: Option<f64>,
    /// Its time after impact (s).
    pub t_max_body: Option<f64>,
    /// Its `t* = t U0 / h`.
    pub t_star_max_body: Option<f64>,
    /// The nose depth `S` there (m): `L_p` when the peak sits on the kink of the added mass (every
    /// rigid prototype), deeper for a body behind a spring.
    pub depth_max_body: Option<f64>,
    /// First peak of `C_nose = (m_N f_N - L_{N-1}) / q`.
    pub c_max_nose: Option<f64>,
    pub t_star_max_nose: Option<f64>,
    /// Largest `C_body` of the run.
    pub c_global_max_body: Option<f64>,
    pub t_star_global_max_body: Option<f64>,
    /// `J = (f_1(t_pk) - f_1(0+)) / t_pk` (m/s^3).
    pub jerk_body: Option<f64>,
    /// The same for the nose's `f_N` (m/s^3).
    pub jerk_nose: Option<f64>,
    /// `J* = J m_1 / (0.5 rho g A U0^2)`, as the paper writes it (units s/m, Errata E4).
    pub jerk_star_body: Option<f64>,
    pub jerk_star_nose: Option<f64>,
    /// `int m_1 f_1 dt` over `impulse_window` after impact (N s).
    pub impulse_body: Option<f64>,
    /// The impulse per unit mass of the body it acts on, `I / m_1` (m/s): the body's change
    /// of velocity less gravity's, comparable between rigid and sprung designs.
    pub impulse_per_mass: Option<f64>,
    /// The time after impact the impulse is integrated over (s): the paper's 0.1 s, or the
    /// run's duration when it is shorter.
    pub impulse_window: Option<f64>,
    /// Lowest eigenfrequency (rad/s), 0 when rigid.
    pub omega0: f64,
    pub omega0_h_over_u0: f64,
    /// The lowest non-zero eigenfrequencies (rad/s), ascending, up to
    /// [`crate::model::chain::REPORTED_MODES`] (all of a short chain's).
    pub eigenfrequencies: Vec<f64>,
    /// Nose depth at the end (m).
    pub depth_end: f64,
    /// `(E_kinetic + E_spring) / E0` at the end.
    pub energy_end_over_e0: f64,
    /// Largest `|ledger residual| / E0` over the step ends.
    pub ledger_max_residual: f64,
    /// The largest shortening `-e_j` of any link over the run (m), 0 if none shortens.
    pub max_compression: f64,
    /// The largest shortening `x_1 - x_N` of the whole chain, rear body to nose (m): the
    /// head's stroke towards the body; `max_compression` for N = 2, 0 if it never shortens.
    pub max_neck_compression: f64,
    pub steps: usize,
    pub rhs_evals: usize,
}

impl PeakKind {
    /// Every kind, in the order the documentation lists them.
    pub const ALL: [PeakKind; 3] = [
        PeakKind::LocalMaximum,
        PeakKind::AtPeakDepth,
        PeakKind::NotReached,
    ];

    /// The name the JSON, the CSV and the text output use.
    pub fn name(self) -> &'static str {
        match self {
            PeakKind::LocalMaximum => "local_maximum",
            PeakKind::AtPeakDepth => "at_peak_depth",
            PeakKind::NotReached => "not_reached",
        }
    }

    /// What the peak is, in words.
    pub fn meaning(self) -> &'static str {
        match self {
            PeakKind::LocalMaximum => "the first local maximum of C after impact",
            PeakKind::AtPeakDepth => {
                "C has no local maximum in the run: its value where the nose reached S = L_p"
            }
            PeakKind::NotReached => "the run ended before a local maximum and before S = L_p",
        }
    }
}

/// A number a run reports: its quantity and how to read it (`None` where the run has none).
pub struct Metric {
    pub quantity: Quantity,
    pub value: fn(&Metrics) -> Option<f64>,
}

const fn metric(
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    description: &'static str,
    value: fn(&Metrics) -> Option<f64>,
) -> Metric {
    Metric {
        quantity: Quantity::output(name, name, symbol, unit, description),
        value,
    }
}

pub static BETA: Metric = metric("beta_deg", "beta", "deg", "cone half-angle", |m| {
    Some(m.beta_deg)
});
pub static SEGMENTS: Metric = metric(
    "segments",
    "N",
    "1",
    "number of segments (1 = rigid)",
    |m| Some(m.segments as f64),
);
pub static U0: Metric = metric("u0", "U0", "m/s", "impact speed", |m| Some(m.u0));
pub static CONE_HEIGHT: Metric =
    metric("cone_height", "h", "m", "cone height R / tan(beta)", |m| {
        Some(m.cone_height)
    });
pub static PEAK_DEPTH: Metric = metric(
    "peak_depth",
    "L_p",
    "m",
    "depth L_p of the added-mass peak",
    |m| Some(m.peak_depth),
);
pub static C_MAX_BODY: Metric = metric(
    "c_max_body",
    "C_max",
    "1",
    "slamming peak of C_body: its first local maximum rising more than 1e-3 above its value at impact (or its value at S = L_p, see peak_kind_body)",
    |m| m.c_max_body,
);
pub static T_MAX_BODY: Metric = metric(
    "t_max_body",
    "t_max",
    "s",
    "time of c_max_body after impact",
    |m| m.t_max_body,
);
pub static T_STAR_MAX_BODY: Metric = metric(
    "t_star_max_body",
    "t*_max",
    "1",
    "t U0 / h of c_max_body",
    |m| m.t_star_max_body,
);
pub static DEPTH_MAX_BODY: Metric = metric(
    "depth_max_body",
    "S_max",
    "m",
    "nose depth S at c_max_body (peak_depth when the peak sits on the added mass's kink at S = L_p)",
    |m| m.depth_max_body,
);
pub static C_MAX_NOSE: Metric = metric(
    "c_max_nose",
    "C_max,nose",
    "1",
    "slamming peak of C_nose",
    |m| m.c_max_nose,
);
pub static T_STAR_MAX_NOSE: Metric = metric(
    "t_star_max_nose",
    "t*_max,nose",
    "1",
    "t U0 / h of c_max_nose",
    |m| m.t_star_max_nose,
);
pub static C_GLOBAL_MAX_BODY: Metric = metric(
    "c_global_max_body",
    "C_global",
    "1",
    "largest C_body of the run",
    |m| m.c_global_max_body,
);
pub static T_STAR_GLOBAL_MAX_BODY: Metric = metric(
    "t_star_global_max_body",
    "t*_global",
    "1",
    "t U0 / h of c_global_max_body",
    |m| m.t_star_global_max_body,
);
pub static JERK_BODY: Metric = metric(
    "jerk_body",
    "J",
    "m/s3",
    "body jerk (f_1(t_pk) - f_1(0+)) / t_pk to its slamming peak",
    |m| m.jerk_body,
);
pub static JERK_NOSE: Metric = metric(
    "jerk_nose",
    "J_nose",
    "m/s3",
    "the same for the nose's f_N",
    |m| m.jerk_nose,
);
pub static JERK_STAR_BODY: Metric = metric(
    "jerk_star_body",
    "J*",
    "s/m",
    "J m_1 / (0.5 rho g A U0^2), as the paper writes it (units s/m)",
    |m| m.jerk_star_body,
);
pub static JERK_STAR_NOSE: Metric = metric(
    "jerk_star_nose",
    "J*_nose",
    "s/m",
    "J_nose m_N / (0.5 rho g A U0^2)",
    |m| m.jerk_star_nose,
);
pub static IMPULSE_BODY: Metric = metric(
    "impulse_body",
    "I",
    "N.s",
    "impulse int m_1 f_1 dt over the impulse_window after impact",
    |m| m.impulse_body,
);
pub static IMPULSE_PER_MASS: Metric = metric(
    "impulse_per_mass",
    "I/m_1",
    "m/s",
    "impulse per unit mass of the body it acts on",
    |m| m.impulse_per_mass,
);
pub static IMPULSE_WINDOW: Metric = metric(
    "impulse_window",
    "t_s",
    "s",
    "time after impact the impulse is integrated over: 0.1 s, or the run's duration if shorter",
    |m| m.impulse_window,
);
pub static OMEGA0: Metric = metric(
    "omega0",
    "omega0",
    "rad/s",
    "lowest eigenfrequency of the chain, 0 when rigid",
    |m| Some(m.omega0),
);
pub static OMEGA0_H_OVER_U0: Metric = metric(
    "omega0_h_over_u0",
    "omega0 h/U0",
    "1",
    "normalised eigenfrequency",
    |m| Some(m.omega0_h_over_u0),
);
pub static DEPTH_END: Metric = metric(
    "depth_end",
    "S_end",
    "m",
    "nose depth at the end of the run",
    |m| Some(m.depth_end),
);
pub static ENERGY_END: Metric = metric(
    "energy_end_over_e0",
    "E/E0",
    "1",
    "(E_kinetic + E_spring) / E0 at the end of the run",
    |m| Some(m.energy_end_over_e0),
);
pub static LEDGER_MAX: Metric = metric(
    "ledger_max_residual",
    "max |R|/E0",
    "1",
    "largest energy-ledger residual over E0 at the solver's steps",
    |m| Some(m.ledger_max_residual),
);
pub static MAX_COMPRESSION: Metric = metric(
    "max_compression",
    "max(-e_j)",
    "m",
    "the largest shortening of any link over the run, 0 if no link shortens",
    |m| Some(m.max_compression),
);
pub static MAX_NECK_COMPRESSION: Metric = metric(
    "max_neck_compression",
    "max(x_1 - x_N)",
    "m",
    "the largest shortening of the whole chain (rear body to nose) over the run: the head's stroke towards the body, max_compression for N = 2",
    |m| Some(m.max_neck_compression),
);
pub static STEPS: Metric = metric("steps", "steps", "1", "accepted solver steps", |m| {
    Some(m.steps as f64)
});
pub static RHS_EVALS: Metric = metric(
    "rhs_evals",
    "evals",
    "1",
    "right-hand side evaluations",
    |m| Some(m.rhs_evals as f64),
);

/// Every numeric metric, in the order of a sweep's CSV.
pub static ALL: [&Metric; 29] = [
    &BETA,
    &SEGMENTS,
    &U0,
    &CONE_HEIGHT,
    &PEAK_DEPTH,
    &C_MAX_BODY,
    &T_MAX_BODY,
    &T_STAR_MAX_BODY,
    &DEPTH_MAX_BODY,
    &C_MAX_NOSE,
    &T_STAR_MAX_NOSE,
    &C_GLOBAL_MAX_BODY,
    &T_STAR_GLOBAL_MAX_BODY,
    &JERK_BODY,
    &JERK_NOSE,
    &JERK_STAR_BODY,
    &JERK_STAR_NOSE,
    &IMPULSE_BODY,
    &IMPULSE_PER_MASS,
    &IMPULSE_WINDOW,
    &OMEGA0,
    &OMEGA0_H_OVER_U0,
    &DEPTH_END,
    &ENERGY_END,
    &LEDGER_MAX,
    &MAX_COMPRESSION,
    &MAX_NECK_COMPRESSION,
    &STEPS,
    &RHS_EVALS,
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::numbers as paper;
    use crate::paper::presets::Spring;

    #[test]
    fn the_table_names_every_number_of_the_json_once() {
        let m = paper::run_prototype(60.0, Spring::Firm, 3.1).unwrap();
        let json = serde_json::to_value(&m).unwrap();
        let obj = json.as_object().unwrap();
        for metric in ALL {
            let key = metric.quantity.name;
            let v = (metric.value)(&m);
            assert_eq!(obj[key].as_f64(), v, "{key}");
            assert_eq!(ALL.iter().filter(|o| o.quantity.name == key).count(), 1);
        }
        // Every number of the JSON is in the table (the peak kinds and the eigenfrequencies are not
        // single numbers).
        for (k, v) in obj {
            if v.is_number() {
                assert!(
                    ALL.iter().any(|m| m.quantity.name == k),
                    "{k} is not declared"
                );
            }
        }
    }
}
