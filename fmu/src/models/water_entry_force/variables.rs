//! The variables of `WaterEntryForce`, declared once from the core's quantities.

use gannet_core::fits::Fits;
use gannet_core::metrics::PEAK_DEPTH;
use gannet_core::observe::{LawOutput, law};
use gannet_core::parameters::{
    ACCELERATION, BETA, BODY_LENGTH, DENSITY, DEPTH, DIAMETER, GRAVITY, VELOCITY,
};

use crate::model::ModelInfo;
use crate::model::variables::{Declaration, Variable};
use crate::models::fits::FitVars;

/// The value references of the variables the equations read or write.
pub struct Vars {
    pub beta: usize,
    pub diameter: usize,
    pub body_length: usize,
    pub density: usize,
    pub gravity: usize,
    /// `use_paper_fit` and the four fit values.
    pub fit: FitVars,
    pub depth: usize,
    pub velocity: usize,
    pub acceleration: usize,
    /// The law's outputs, each with its value reference.
    pub law: Vec<(usize, &'static LawOutput)>,
    pub added_inertia: usize,
    pub total: usize,
    pub peak_depth: usize,
}

/// The law's variables: the nose and water as parameters, the fits, the depth, velocity and
/// acceleration as inputs, the forces as outputs.
pub fn declare() -> (ModelInfo, Vars) {
    let f = Fits::paper(BETA.default_value());
    let mut d = Declaration::default();
    let beta = d.add(Variable::parameter(&BETA));
    let diameter = d.add(Variable::parameter(&DIAMETER));
    let body_length = d.add(Variable::parameter(&BODY_LENGTH));
    let density = d.add(Variable::parameter(&DENSITY));
    let gravity = d.add(Variable::parameter(&GRAVITY));
    // The fits' start values: the paper's at the default cone, used when use_paper_fit = false.
    let fit = FitVars::declare(&mut d, true, &f);
    let depth = d.add(Variable::input(&DEPTH, 0.0));
    let velocity = d.add(Variable::input(&VELOCITY, 0.0));
    let acceleration = d.add(Variable::input(&ACCELERATION, 0.0));
    let mut output = |o: &'static LawOutput| (d.add(Variable::output(&o.quantity)), o);
    let mut outs = vec![
        output(&law::ADDED_MASS),
        output(&law::DM_DS),
        output(&law::F_UNSTEADY),
        output(&law::F_DRAG),
        output(&law::F_BUOYANCY),
        output(&law::F_HYDRO),
    ];
    let added_inertia = d.add(Variable::output(&law::F_ADDED_INERTIA));
    let total = d.add(Variable::output(&law::F_TOTAL));
    let mut output = |o: &'static LawOutput| (d.add(Variable::output(&o.quantity)), o);
    outs.extend([
        output(&law::WETTED_AREA),
        output(&law::SUBMERGED_VOLUME),
        output(&law::DRAG_COEFFICIENT),
    ]);
    // L_p depends on the parameters alone: fixed once initialised.
    let peak_depth = d.add(Variable::calculated_parameter(&PEAK_DEPTH.quantity));
    let vars = Vars {
        beta,
        diameter,
        body_length,
        density,
        gravity,
        fit,
        depth,
        velocity,
        acceleration,
        law: outs,
        added_inertia,
        total,
        peak_depth,
    };
    (info(d.variables), vars)
}

/// The law's description and documentation around its `variables`.
fn info(variables: Vec<Variable>) -> ModelInfo {
    ModelInfo {
        identifier: "WaterEntryForce",
        description: "Water-entry force law of a conical nose (Boom et al.): added mass, unsteady drag, steady drag and buoyancy at a given depth and velocity".into(),
        variables,
        states: vec![],
        derivatives: vec![],
        event_indicators: 0,
        experiment: crate::models::experiment::DEFAULT_EXPERIMENT,
        documentation: "<p>Give the nose depth, velocity and acceleration as inputs (SI units, down positive); read the forces (up positive). \
            The recommended coupling is to add <code>added_mass</code> to the nose body's mass and apply <code>F_hydro</code>; \
            <code>F_total</code> includes the added-mass inertia as an explicit force, which diverges once the added mass exceeds the body's mass. \
            Out of the water (depth &lt;= 0) every force is zero. \
            <code>peak_depth</code> (L_p) depends on the parameters alone: a calculated parameter. \
            Inputs whose forces are too large for a number (a velocity of 1e200 m/s, say) answer fmi2Error, naming the inputs.</p>".into(),
    }
}
