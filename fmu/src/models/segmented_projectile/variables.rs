//! The variables of `SegmentedProjectile` for N segments, declared once.

use gannet_core::nose::{DEFAULT_BODY_LENGTH, PAPER_DIAMETER};
use gannet_core::presets::{self, PAPER_DAMPING, Spring};

use crate::model::{DefaultExperiment, ModelInfo};
use crate::variables::Variable;

/// Where each group of variables sits in the value vector (value references).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub segments: usize,
    pub masses: usize,
    pub stiffness: usize,
    pub damping: usize,
    /// The core's state vector `[x_1..x_N, v_1..v_N, W_drag, W_buoyancy, W_dampers, D_unsteady]`.
    pub states: usize,
    pub derivatives: usize,
    pub outputs: usize,
}

pub const BETA: usize = 0;
pub const U0: usize = 1;
pub const D: usize = 2;
pub const H_BODY: usize = 3;
pub const RHO: usize = 4;
pub const G: usize = 5;

/// Offsets of the outputs from `Layout::outputs`; `F` is followed by `f[1..N]`.
pub mod out {
    pub const S: usize = 0;
    pub const C_BODY: usize = 1;
    pub const C_NOSE: usize = 2;
    pub const F_HYDRO: usize = 3;
    pub const F_UNSTEADY: usize = 4;
    pub const F_DRAG: usize = 5;
    pub const F_BUOYANCY: usize = 6;
    pub const ADDED_MASS: usize = 7;
    pub const E_KINETIC: usize = 8;
    pub const E_SPRING: usize = 9;
    pub const E_WATER: usize = 10;
    pub const W_GRAVITY: usize = 11;
    pub const LEDGER: usize = 12;
    pub const F: usize = 13;
}

impl Layout {
    pub fn new(n: usize) -> Self {
        let masses = G + 1;
        let stiffness = masses + n;
        let damping = stiffness + n - 1;
        let states = damping + n - 1;
        let len = 2 * n + gannet_core::projectile::QUADRATURES;
        let derivatives = states + len;
        Layout {
            segments: n,
            masses,
            stiffness,
            damping,
            states,
            derivatives,
            outputs: derivatives + len,
        }
    }

    pub fn state_len(&self) -> usize {
        2 * self.segments + gannet_core::projectile::QUADRATURES
    }
}

/// Start values: the paper's 60 deg firm prototype for N = 2 (rigid for N = 1). For N > 2 the
/// rear body and the nose are the prototype's, with N - 2 neck segments of 10 g between them
/// and the firm spring and damper shared out in series (each link N - 1 times stiffer).
fn start_chain(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let spring = if n == 1 { Spring::Rigid } else { Spring::Firm };
    let proto =
        presets::prototype(60.0, spring, PAPER_DAMPING).expect("the 60 deg prototype exists");
    if n <= 2 {
        return (proto.masses, proto.stiffness, proto.damping);
    }
    let mut m = vec![proto.masses[0]];
    m.extend(std::iter::repeat_n(0.010, n - 2));
    m.push(proto.masses[1]);
    let links = (n - 1) as f64;
    (
        m,
        vec![proto.stiffness[0] * links; n - 1],
        vec![proto.damping[0] * links; n - 1],
    )
}

pub fn info(n: usize) -> ModelInfo {
    let l = Layout::new(n);
    let (m0, k0, c0) = start_chain(n);
    let mut v = vec![
        Variable::parameter("beta_deg", 60.0)
            .unit("deg")
            .open_range(0.0, 90.0)
            .describe("cone half-angle"),
        Variable::parameter("U0", 3.1)
            .unit("m/s")
            .range(Some(0.0), None)
            .describe(
                "impact speed (> 0); every segment at x = 0 moving down at U0 at the start time",
            ),
        Variable::parameter("d", PAPER_DIAMETER)
            .unit("m")
            .range(Some(0.0), None)
            .describe("nose base diameter (> 0)"),
        Variable::parameter("h_body", DEFAULT_BODY_LENGTH)
            .unit("m")
            .range(Some(0.0), None)
            .describe("cylindrical body behind the cone"),
        Variable::parameter("rho", 1000.0)
            .unit("kg/m3")
            .range(Some(0.0), None)
            .describe("water density (> 0)"),
        Variable::parameter("g", 9.81)
            .unit("m/s2")
            .range(Some(0.0), None)
            .describe("gravity"),
    ];
    for (i, m) in m0.iter().enumerate() {
        let what = if i == 0 {
            "rear body (carries the accelerometer)"
        } else if i == n - 1 {
            "nose"
        } else {
            "neck segment"
        };
        v.push(
            Variable::parameter(format!("m[{}]", i + 1), *m)
                .unit("kg")
                .range(Some(0.0), None)
                .describe(format!("mass of segment {}, {what} (> 0)", i + 1)),
        );
    }
    for (j, k) in k0.iter().enumerate() {
        v.push(
            Variable::parameter(format!("k[{}]", j + 1), *k)
                .unit("N/m")
                .range(Some(0.0), None)
                .describe(format!(
                    "stiffness of link {} (segments {} and {})",
                    j + 1,
                    j + 1,
                    j + 2
                )),
        );
    }
    for (j, c) in c0.iter().enumerate() {
        v.push(
            Variable::parameter(format!("c[{}]", j + 1), *c)
                .unit("N.s/m")
                .range(Some(0.0), None)
                .describe(format!("damping of link {}", j + 1)),
        );
    }
    let mut states = vec![];
    for i in 1..=n {
        v.push(
            Variable::state(format!("x[{i}]"))
                .unit("m")
                .describe(format!(
                    "displacement of segment {i} since impact, down positive"
                )),
        );
    }
    for i in 1..=n {
        v.push(
            Variable::state(format!("v[{i}]"))
                .unit("m/s")
                .describe(format!("velocity of segment {i}, down positive")),
        );
    }
    for (name, d) in [
        ("W_drag", "work against the steady drag"),
        ("W_buoyancy", "work against buoyancy"),
        ("W_dampers", "energy dissipated in the dampers"),
        (
            "D_unsteady",
            "energy dissipated by the unsteady term, int 0.5 dm/dS v^2 |v| dt",
        ),
    ] {
        v.push(Variable::state(name).unit("J").describe(d));
    }
    for k in 0..l.state_len() {
        let s = l.states + k;
        let name = format!("der({})", v[s].name);
        let unit = match v[s].unit {
            Some("m") => "m/s",
            Some("m/s") => "m/s2",
            _ => "W",
        };
        v.push(Variable::derivative(name, s).unit(unit));
        states.push(s);
    }
    let derivatives: Vec<usize> = (0..l.state_len()).map(|k| l.derivatives + k).collect();
    for (name, unit, d) in [
        ("S", "m", "nose depth x[N]"),
        ("C_body", "1", "m_1 f_1 / (0.5 rho A U0^2)"),
        ("C_nose", "1", "(m_N f_N - L_(N-1)) / (0.5 rho A U0^2)"),
        (
            "F_hydro",
            "N",
            "hydrodynamic force on the nose, up positive",
        ),
        ("F_unsteady", "N", "unsteady force dm/dS v max(v, 0)"),
        ("F_drag", "N", "steady drag"),
        ("F_buoyancy", "N", "buoyancy"),
        ("added_mass", "kg", "added mass m_a(S)"),
        ("E_kinetic", "J", "sum 0.5 m_i v_i^2"),
        ("E_spring", "J", "sum 0.5 k_j e_j^2"),
        ("E_water", "J", "0.5 m_a v_N^2"),
        ("W_gravity", "J", "work of gravity sum m_i g x_i"),
        (
            "E_ledger_residual",
            "J",
            "kinetic + spring + water + work and dissipation - E0 - W_gravity (0 for an exact solution)",
        ),
    ] {
        v.push(Variable::output(name).unit(unit).describe(d));
    }
    for i in 1..=n {
        v.push(
            Variable::output(format!("f[{i}]"))
                .unit("m/s2")
                .describe(format!(
                    "specific force g - a of segment {i}, what an accelerometer reads"
                )),
        );
    }
    ModelInfo {
        identifier: "SegmentedProjectile",
        description: format!(
            "A {n}-segment projectile with a conical nose entering water (Boom et al., Appendix B): spring-damper chain, added mass, drag and buoyancy on the nose"
        ),
        variables: v,
        states,
        derivatives,
        event_indicators: 3,
        experiment: DefaultExperiment {
            start: 0.0,
            stop: 0.1,
            tolerance: 1e-7,
            step: 1e-5,
        },
        documentation: format!(
            "<p>Segments are numbered from the rear: m[1] is the rear body, m[{n}] the nose, the only wetted segment. \
             Impact is at the start time with every segment at x = 0 moving down at U0 and the springs unloaded. \
             Event indicators: S - L_p, S - h, S - (h + h_body), where the law changes form. \
             Co-simulation steps with the core's error-controlled Dormand-Prince solver at the tolerance given to fmi2SetupExperiment, \
             stopping on those events inside a step.</p>"
        ),
    }
}
