//! The variables of `WaterEntryForce`, declared once.

use gannet_core::fits::Fits;
use gannet_core::nose::{DEFAULT_BODY_LENGTH, PAPER_DIAMETER};

use crate::model::{DefaultExperiment, ModelInfo};
use crate::variables::Variable;

/// Value references, in declaration order.
pub mod vr {
    pub const BETA: usize = 0;
    pub const D: usize = 1;
    pub const H_BODY: usize = 2;
    pub const RHO: usize = 3;
    pub const G: usize = 4;
    pub const USE_PAPER_FIT: usize = 5;
    pub const C_DS: usize = 6;
    pub const LP_OVER_H: usize = 7;
    pub const K: usize = 8;
    pub const TAU: usize = 9;
    pub const DEPTH: usize = 10;
    pub const VELOCITY: usize = 11;
    pub const ACCELERATION: usize = 12;
    pub const ADDED_MASS: usize = 13;
    pub const DM_DS: usize = 14;
    pub const F_UNSTEADY: usize = 15;
    pub const F_DRAG: usize = 16;
    pub const F_BUOYANCY: usize = 17;
    pub const F_HYDRO: usize = 18;
    pub const F_ADDED_INERTIA: usize = 19;
    pub const F_TOTAL: usize = 20;
    pub const WETTED_AREA: usize = 21;
    pub const SUBMERGED_VOLUME: usize = 22;
    pub const CD: usize = 23;
    pub const PEAK_DEPTH: usize = 24;
}

pub fn info() -> ModelInfo {
    let f = Fits::paper(60.0);
    let variables = vec![
        Variable::parameter("beta_deg", 60.0).unit("deg").open_range(0.0, 90.0).describe("cone half-angle"),
        Variable::parameter("d", PAPER_DIAMETER).unit("m").range(Some(0.0), None).describe("base diameter (> 0)"),
        Variable::parameter("h_body", DEFAULT_BODY_LENGTH).unit("m").range(Some(0.0), None).describe("length of the cylindrical body behind the cone"),
        Variable::parameter("rho", 1000.0).unit("kg/m3").range(Some(0.0), None).describe("water density (> 0)"),
        Variable::parameter("g", 9.81).unit("m/s2").range(Some(0.0), None).describe("gravity"),
        Variable::boolean_parameter("use_paper_fit", true).describe("true: the paper's polynomial fits at beta_deg; false: C_ds, Lp_over_h, k_added_mass and tau below"),
        Variable::parameter("C_ds", f.drag_coefficient).unit("1").range(Some(0.0), None).describe("steady drag coefficient (used when use_paper_fit = false)"),
        Variable::parameter("Lp_over_h", f.peak_depth_ratio).unit("1").range(Some(0.0), None).describe("peak depth over cone height, > 0 (used when use_paper_fit = false)"),
        Variable::parameter("k_added_mass", f.added_mass_coefficient).unit("1").range(Some(0.0), None).describe("added-mass coefficient k, kappa = k tan^3(beta) (used when use_paper_fit = false)"),
        Variable::parameter("tau", f.decay).unit("1").range(Some(1e-6), None).describe("decay rate of dm/dS past the peak (used when use_paper_fit = false)"),
        Variable::input("depth", 0.0).unit("m").describe("depth S of the nose tip below the free surface, down positive"),
        Variable::input("velocity", 0.0).unit("m/s").describe("dS/dt, down positive"),
        Variable::input("acceleration", 0.0).unit("m/s2").describe("d2S/dt2, down positive (for F_added_inertia only)"),
        Variable::output("added_mass").unit("kg").describe("added mass m_a(S)"),
        Variable::output("dm_dS").unit("kg/m").describe("slope of the added mass"),
        Variable::output("F_unsteady").unit("N").describe("dm/dS v max(v, 0), up positive"),
        Variable::output("F_drag").unit("N").describe("0.5 rho C_ds A_b v |v|, up positive"),
        Variable::output("F_buoyancy").unit("N").describe("rho g V_s, up positive"),
        Variable::output("F_hydro").unit("N").describe("F_unsteady + F_drag + F_buoyancy, up positive: apply it with added_mass added to the body's mass"),
        Variable::output("F_added_inertia").unit("N").describe("added_mass * acceleration, up positive"),
        Variable::output("F_total").unit("N").describe("F_hydro + F_added_inertia: the whole water force as an explicit force (unstable once added_mass exceeds the body's mass)"),
        Variable::output("wetted_area").unit("m2").describe("projected wetted area A_b(S)"),
        Variable::output("submerged_volume").unit("m3").describe("submerged volume V_s(S)"),
        Variable::output("Cd").unit("1").describe("total drag coefficient 2 dm/dS / (rho A_b) + C_ds, 0 out of the water"),
        Variable::output("peak_depth").unit("m").describe("depth L_p of the added-mass peak"),
    ];
    ModelInfo {
        identifier: "WaterEntryForce",
        description: "Water-entry force law of a conical nose (Boom et al.): added mass, unsteady drag, steady drag and buoyancy at a given depth and velocity".into(),
        variables,
        states: vec![],
        derivatives: vec![],
        event_indicators: 0,
        experiment: DefaultExperiment { start: 0.0, stop: 0.1, tolerance: 1e-7, step: 1e-5 },
        documentation: "<p>Give the nose depth, velocity and acceleration as inputs (SI units, down positive); read the forces (up positive). \
            The recommended coupling is to add <code>added_mass</code> to the nose body's mass and apply <code>F_hydro</code>; \
            <code>F_total</code> includes the added-mass inertia as an explicit force, which diverges once the added mass exceeds the body's mass. \
            Out of the water (depth &lt;= 0) every force is zero.</p>".into(),
    }
}
