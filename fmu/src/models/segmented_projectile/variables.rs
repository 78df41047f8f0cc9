//! The variables of `SegmentedProjectile` for N segments, declared once from the core's
//! quantities.

use std::ops::Range;

use gannet_core::chain::Chain;
use gannet_core::observe::{Column, law, projectile};
use gannet_core::parameters::{
    BETA, BODY_LENGTH, DAMPING, DENSITY, DIAMETER, GRAVITY, MASS, SPEED, STIFFNESS,
    USE_PROTOTYPE_MASSES,
};
use gannet_core::presets::{self, NECK_SEGMENT_MASS, PAPER_DAMPING, Spring};
use gannet_core::projectile::QUADRATURES;

use crate::model::ModelInfo;
use crate::variables::{Declaration, Variable};

/// The value references of the variables the equations read or write.
pub struct Vars {
    pub segments: usize,
    pub beta: usize,
    pub speed: usize,
    pub diameter: usize,
    pub body_length: usize,
    pub density: usize,
    pub gravity: usize,
    pub use_prototype_masses: usize,
    pub masses: Range<usize>,
    pub stiffness: Range<usize>,
    pub damping: Range<usize>,
    /// The core's state vector `[x_1..x_N, v_1..v_N, W_drag, W_buoyancy, W_dampers, D_unsteady]`.
    pub states: Range<usize>,
    /// Its derivative, in the same order.
    pub derivatives: Range<usize>,
    /// The outputs, each with its value reference.
    pub outputs: Vec<(usize, Column)>,
}

/// Start values: the paper's 60 deg firm prototype for N = 2 (rigid for N = 1). For N > 2 the
/// rear body and the nose are the prototype's, with N - 2 neck segments of 10 g between them
/// and the firm spring and damper shared out in series (each link N - 1 times stiffer).
fn start_chain(n: usize) -> Chain {
    let beta = BETA.default_value();
    let chain = if n == 1 {
        presets::prototype(beta, Spring::Rigid, PAPER_DAMPING)
    } else {
        let neck = NECK_SEGMENT_MASS * (n - 2) as f64;
        presets::neck(beta, Spring::Firm, PAPER_DAMPING, n, neck)
    };
    chain.expect("the default cone has a prototype")
}

fn segment_role(i: usize, n: usize) -> &'static str {
    if i == 0 {
        "the rear body, which carries the accelerometer"
    } else if i == n - 1 {
        "the nose"
    } else {
        "a neck segment"
    }
}

pub fn declare(n: usize) -> (ModelInfo, Vars) {
    let chain = start_chain(n);
    let mut d = Declaration::default();
    let beta = d.add(Variable::parameter(&BETA));
    let speed = d.add(Variable::parameter(&SPEED));
    let diameter = d.add(Variable::parameter(&DIAMETER));
    let body_length = d.add(Variable::parameter(&BODY_LENGTH));
    let density = d.add(Variable::parameter(&DENSITY));
    let gravity = d.add(Variable::parameter(&GRAVITY));
    let masses = d.add_each(n, |i| {
        Variable::parameter(&MASS)
            .element(i)
            .start(chain.masses[i])
            .describe(format!(
                "mass of segment {}, {}; used when use_prototype_masses = false (starts as the 60 deg prototype's)",
                i + 1,
                segment_role(i, n)
            ))
    });
    let link = |j: usize| format!("link {} (segments {} and {})", j + 1, j + 1, j + 2);
    let stiffness = d.add_each(n - 1, |j| {
        Variable::parameter(&STIFFNESS)
            .element(j)
            .start(chain.stiffness[j])
            .describe(format!("stiffness of {}", link(j)))
    });
    let damping = d.add_each(n - 1, |j| {
        Variable::parameter(&DAMPING)
            .element(j)
            .start(chain.damping[j])
            .describe(format!("damping of link {}", j + 1))
    });
    let mut states = d.add_each(n, |i| {
        Variable::state(&projectile::POSITION.quantity).element(i)
    });
    states.end = d
        .add_each(n, |i| {
            Variable::state(&projectile::VELOCITY.quantity).element(i)
        })
        .end;
    let work = [
        &projectile::W_DRAG,
        &projectile::W_BUOYANCY,
        &projectile::W_DAMPERS,
        &projectile::D_UNSTEADY,
    ];
    debug_assert_eq!(work.len(), QUADRATURES);
    states.end = d
        .add_each(work.len(), |k| Variable::state(&work[k].quantity))
        .end;
    let derivatives = d.variables.len()..d.variables.len() + states.len();
    for s in states.clone() {
        let state = d.variables[s].clone();
        // x' = v (m/s), v' = a (m/s2), the work integrals' rates are powers (W).
        let unit = match state.unit {
            Some("m") => "m/s",
            Some("m/s") => "m/s2",
            _ => "W",
        };
        d.add(Variable::derivative(&state, s, unit));
    }
    let mut outputs = vec![];
    let mut output = |c: Column| {
        let v = match c {
            Column::Element(_, i) => Variable::output(c.quantity()).element(i),
            _ => Variable::output(c.quantity()),
        };
        outputs.push((d.add(v), c));
    };
    output(Column::Scalar(&projectile::DEPTH));
    output(Column::Scalar(&projectile::C_BODY));
    output(Column::Scalar(&projectile::C_NOSE));
    output(Column::Law(&law::F_HYDRO));
    output(Column::Law(&law::F_UNSTEADY));
    output(Column::Law(&law::F_DRAG));
    output(Column::Law(&law::F_BUOYANCY));
    output(Column::Law(&law::ADDED_MASS));
    output(Column::Scalar(&projectile::E_KINETIC));
    output(Column::Scalar(&projectile::E_SPRING));
    output(Column::Scalar(&projectile::E_WATER));
    output(Column::Scalar(&projectile::W_GRAVITY));
    output(Column::Scalar(&projectile::LEDGER_RESIDUAL));
    for i in 0..n {
        output(Column::Element(&projectile::SPECIFIC_FORCE, i));
    }
    // Declared last, so that the value references of the variables before it stay those of
    // the FMUs without it.
    let use_prototype_masses = d.add(Variable::switch(&USE_PROTOTYPE_MASSES));
    let info = ModelInfo {
        identifier: "SegmentedProjectile",
        description: format!(
            "A {n}-segment projectile with a conical nose entering water (Boom et al., Appendix B): spring-damper chain, added mass, drag and buoyancy on the nose"
        ),
        states: states.clone().collect(),
        derivatives: derivatives.clone().collect(),
        variables: d.variables,
        event_indicators: 3,
        experiment: super::super::DEFAULT_EXPERIMENT,
        documentation: format!(
            "<p>Segments are numbered from the rear: m[1] is the rear body, m[{n}] the nose, the only wetted segment. \
             Impact is at the start time with every segment at x = 0 moving down at U0 and the springs unloaded.</p>\
             <p>The masses: with <code>use_prototype_masses = true</code> (the default) they are the paper's prototype's \
             for <code>beta_deg</code> (10 to 80 deg, the cone mass interpolated between the paper's angles) and the spring that \
             the stiffness names: k = 8160 N/m the firm spring (4.0 g, on the rear body), 1740 N/m the soft one (1.5 g), any other \
             a custom spring of 4.0 g; N = 1 is the rigid prototype; for N &gt; 2 the links in series give that stiffness and \
             N - 2 neck segments of 10 g sit between the prototype's body and nose. So setting beta_deg (and k) gives that cone's \
             prototype, as <code>gannet simulate --cone</code> does. With <code>use_prototype_masses = false</code> the masses are \
             m[1]..m[{n}] as given; m[i] set while the switch is true is not used (fmi2ExitInitializationMode warns).</p><p>\
             Event indicators: S - L_p, S - h, S - (h + h_body), where the law changes form. \
             Co-simulation steps with the core's error-controlled Dormand-Prince solver at the tolerance given to fmi2SetupExperiment, \
             stopping on those events inside a step.</p>"
        ),
    };
    let vars = Vars {
        segments: n,
        beta,
        speed,
        diameter,
        body_length,
        density,
        gravity,
        use_prototype_masses,
        masses,
        stiffness,
        damping,
        states,
        derivatives,
        outputs,
    };
    (info, vars)
}
