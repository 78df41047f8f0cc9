//! The variables of `SegmentedProjectile` for N segments, declared once from the core's
//! quantities.

use std::ops::Range;

use gannet_core::observe::{Column, law, projectile};
use gannet_core::parameters::{
    BETA, BODY_LENGTH, DAMPING, DENSITY, DIAMETER, GRAVITY, MASS, SPEED, STIFFNESS,
    USE_PROTOTYPE_MASSES,
};
use gannet_core::projectile::QUADRATURES;

use super::design::{Design, RESOURCE};
use crate::model::ModelInfo;
use crate::model::variables::{Declaration, Variable};
use crate::models::fits::FitVars;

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
    /// `use_paper_fit` and the four fit values.
    pub fit: FitVars,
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

fn segment_role(i: usize, n: usize) -> &'static str {
    if i == 0 {
        "the rear body, which carries the accelerometer"
    } else if i == n - 1 {
        "the nose"
    } else {
        "a neck segment"
    }
}

/// The variables of `design`'s projectile, every parameter starting at the design's value.
pub fn declare(design: &Design) -> (ModelInfo, Vars) {
    let n = design.segments();
    let mut d = Declaration::default();
    let beta = d.add(Variable::parameter(&BETA).start(design.nose.beta_deg));
    let speed = d.add(Variable::parameter(&SPEED).start(design.speed));
    let diameter = d.add(Variable::parameter(&DIAMETER).start(design.nose.diameter));
    let body_length = d.add(Variable::parameter(&BODY_LENGTH).start(design.nose.body_length));
    let density = d.add(Variable::parameter(&DENSITY).start(design.water.rho));
    let gravity = d.add(Variable::parameter(&GRAVITY).start(design.water.g));
    let (masses, stiffness, damping) = declare_chain(&mut d, design);
    let (states, derivatives) = declare_states(&mut d, n);
    let outputs = declare_outputs(&mut d, n);
    // Declared last, so that the value references of the variables before it stay those of
    // the FMUs without it.
    let use_prototype_masses = d
        .add(Variable::switch(&USE_PROTOTYPE_MASSES).start(f64::from(design.use_prototype_masses)));
    // The fits likewise after the variables of the FMUs without them.
    let fit = FitVars::declare(&mut d, design.fits.is_none(), &design.fit_values());
    let info = ModelInfo {
        identifier: "SegmentedProjectile",
        description: description(design),
        states: states.clone().collect(),
        derivatives: derivatives.clone().collect(),
        variables: d.variables,
        event_indicators: 3,
        experiment: design.experiment,
        documentation: documentation(design),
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
        fit,
        masses,
        stiffness,
        damping,
        states,
        derivatives,
        outputs,
    };
    (info, vars)
}

/// The chain's parameters: the segments' masses, the links' stiffness and damping.
fn declare_chain(
    d: &mut Declaration,
    design: &Design,
) -> (Range<usize>, Range<usize>, Range<usize>) {
    let n = design.segments();
    let chain = &design.chain;
    let origin = match &design.source {
        Some(file) => format!("{file}'s"),
        None => format!("the {} deg prototype's", design.nose.beta_deg),
    };
    let masses = d.add_each(n, |i| {
        Variable::parameter(&MASS)
            .element(i)
            .start(chain.masses[i])
            .describe(format!(
                "mass of segment {}, {}; used when use_prototype_masses = false (starts as {origin})",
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
    (masses, stiffness, damping)
}

/// The core's state vector (positions, velocities, the work integrals) and its derivatives.
fn declare_states(d: &mut Declaration, n: usize) -> (Range<usize>, Range<usize>) {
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
    (states, derivatives)
}

/// The outputs: the force coefficients, the law's forces, the energy ledger and every
/// segment's specific force, each with its value reference.
fn declare_outputs(d: &mut Declaration, n: usize) -> Vec<(usize, Column)> {
    let scalars = [
        Column::Scalar(&projectile::DEPTH),
        Column::Scalar(&projectile::C_BODY),
        Column::Scalar(&projectile::C_NOSE),
        Column::Law(&law::F_HYDRO),
        Column::Law(&law::F_UNSTEADY),
        Column::Law(&law::F_DRAG),
        Column::Law(&law::F_BUOYANCY),
        Column::Law(&law::ADDED_MASS),
        Column::Scalar(&projectile::E_KINETIC),
        Column::Scalar(&projectile::E_SPRING),
        Column::Scalar(&projectile::E_WATER),
        Column::Scalar(&projectile::W_GRAVITY),
        Column::Scalar(&projectile::LEDGER_RESIDUAL),
    ];
    let elements = (0..n).map(|i| Column::Element(&projectile::SPECIFIC_FORCE, i));
    scalars
        .into_iter()
        .chain(elements)
        .map(|c| {
            let v = match c {
                Column::Element(_, i) => Variable::output(c.quantity()).element(i),
                _ => Variable::output(c.quantity()),
            };
            (d.add(v), c)
        })
        .collect()
}

/// The model's one-line description.
fn description(design: &Design) -> String {
    let n = design.segments();
    let mut description = format!(
        "A {n}-segment projectile with a conical nose entering water (Boom et al., Appendix B): spring-damper chain, added mass, drag and buoyancy on the nose"
    );
    if let Some(file) = &design.source {
        description += &format!("; start values from the scenario {file}");
    }
    description
}

/// The documentation's text: where the design came from, then the segments, the masses, the
/// events and the stepping.
fn documentation(design: &Design) -> String {
    let n = design.segments();
    let mut documentation = String::new();
    if let Some(file) = &design.source {
        documentation = format!(
            "<p>Packaged by <code>gannet fmu --scenario</code> from the scenario <code>{}</code>: N = {n}, and every parameter starts \
             as that design: beta_deg, d, h_body, rho, g, U0, the masses m[i] (<code>use_prototype_masses = {}</code>), the links' k[j] and c[j], \
             the fits (<code>use_paper_fit = {}</code>), and the default experiment (stopTime its run.duration, tolerance its run.rtol, \
             stepSize its run.output_interval). The binary reads the design from <code>resources/{RESOURCE}</code> when it is instantiated; \
             a host sets any parameter over its start value.</p>",
            crate::description::xml::esc(file),
            design.use_prototype_masses,
            design.fits.is_none()
        );
    }
    let default = if design.use_prototype_masses {
        " (the default)"
    } else {
        ""
    };
    documentation
        + &format!(
            "<p>Segments are numbered from the rear: m[1] is the rear body, m[{n}] the nose, the only wetted segment. \
             Impact is at the start time with every segment at x = 0 moving down at U0 and the springs unloaded.</p>\
             <p>The masses: with <code>use_prototype_masses = true</code>{default} they are the paper's prototype's \
             for <code>beta_deg</code> (10 to 80 deg, the cone mass interpolated between the paper's angles) and the spring that \
             the stiffness names: k = 8160 N/m the firm spring (4.0 g, on the rear body), 1740 N/m the soft one (1.5 g), any other \
             a custom spring of 4.0 g; N = 1 is the rigid prototype; for N &gt; 2 the links in series give that stiffness and \
             N - 2 neck segments of 10 g sit between the prototype's body and nose. So setting beta_deg (and k) gives that cone's \
             prototype, as <code>gannet simulate --cone</code> does. With <code>use_prototype_masses = false</code> the masses are \
             m[1]..m[{n}] as given; m[i] set while the switch is true is not used (fmi2ExitInitializationMode warns).</p><p>\
             Event indicators: S - L_p, S - h, S - (h + h_body), where the law changes form. \
             Co-simulation steps with the core's error-controlled Dormand-Prince solver at the tolerance given to fmi2SetupExperiment, \
             stopping on those events inside a step.</p>"
        )
}
