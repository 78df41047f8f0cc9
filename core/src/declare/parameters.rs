//! Every input of the model, declared once: the nose, its fits, the water, the projectile, the
//! entry and the run. A scenario file sets each by its `key`; an FMU names it by its `name`.

use crate::declare::quantity::{Bound, Choice, Quantity, Range, Switch};

/// Cone half-angle `beta` (degrees at every interface), from 5 to 85 degrees. Past 85 degrees
/// (a deadrise below 5 degrees) the nose is nearly flat: the air trapped under it cushions the
/// impact and the water's compressibility caps the load, neither of which the law holds. Below
/// 5 degrees the cone is a needle (height over radius above 11) and the paper's drag fit (A 1)
/// turns negative at about 2.6 degrees.
pub static BETA: Quantity = Quantity {
    key: "nose.beta_deg",
    name: "beta_deg",
    symbol: "beta",
    unit: "deg",
    description: "cone half-angle",
    range: Range::between(Bound::Closed(5.0), Bound::Closed(85.0)),
    default: Some(60.0),
};

/// Base diameter `d`, the paper's 52 mm; from 1 mm to 10 m. Below a millimetre surface tension
/// (water's capillary length is 2.7 mm), which the law leaves out, holds the nose up; past 10 m
/// (a ship's bow) air cushioning and compressibility take over from the added mass the law is
/// fitted on.
pub static DIAMETER: Quantity = Quantity {
    key: "nose.diameter",
    name: "d",
    symbol: "d",
    unit: "m",
    description: "base diameter",
    range: Range::between(Bound::Closed(1e-3), Bound::Closed(10.0)),
    default: Some(0.052),
};

/// Length of the cylindrical body behind the cone: not given by the paper, 0.25 m by default.
pub static BODY_LENGTH: Quantity = Quantity {
    key: "nose.h_body",
    name: "h_body",
    symbol: "h_body",
    unit: "m",
    description: "length of the cylindrical body behind the cone",
    range: Range::NON_NEGATIVE,
    default: Some(0.25),
};

/// Steady drag coefficient `C_ds` (paper Table 4; the polynomial takes beta in radians).
pub static DRAG_COEFFICIENT: Quantity = Quantity {
    key: "nose.fit.drag_coefficient",
    name: "C_ds",
    symbol: "C_ds",
    unit: "1",
    description: "steady drag coefficient",
    range: Range::NON_NEGATIVE,
    default: None,
};

/// Peak depth over cone height `L_p / h`.
pub static PEAK_DEPTH_RATIO: Quantity = Quantity {
    key: "nose.fit.peak_depth_ratio",
    name: "Lp_over_h",
    symbol: "L_p/h",
    unit: "1",
    description: "peak depth over cone height",
    range: Range::POSITIVE,
    default: None,
};

/// Added-mass coefficient `k`, with `kappa = k tan^3(beta)` (Errata E1).
pub static ADDED_MASS_COEFFICIENT: Quantity = Quantity {
    key: "nose.fit.added_mass_coefficient",
    name: "k_added_mass",
    symbol: "k",
    unit: "1",
    description: "added-mass coefficient k, kappa = k tan^3(beta)",
    range: Range::NON_NEGATIVE,
    default: None,
};

/// Decay rate `tau` of `dm/dS` past the peak depth.
pub static DECAY: Quantity = Quantity {
    key: "nose.fit.decay",
    name: "tau",
    symbol: "tau",
    unit: "1",
    description: "decay rate of dm/dS past the peak",
    range: Range::above(Bound::Open(1e-6)),
    default: None,
};

/// A fit table's polynomial ([`crate::model::fits::FitPolynomials`]): its coefficients, each
/// finite (the range of [`Quantity::output`]), highest power first, in the variable the
/// paper's Table 4 uses for that value; no default.
const fn fit_polynomial(
    key: &'static str,
    name: &'static str,
    symbol: &'static str,
    description: &'static str,
) -> Quantity {
    Quantity::output(key, name, symbol, "1", description)
}

/// `C_ds` of a fit table as a polynomial of `b` in radians (paper's A 1, a cubic).
pub static FIT_POLY_DRAG_COEFFICIENT: Quantity = fit_polynomial(
    "nose.fit_polynomials.drag_coefficient",
    "C_ds_polynomial",
    "C_ds(b)",
    "coefficients of C_ds in the half-angle b in radians, highest power first (the paper's A 1 a cubic); optional, the paper's when absent",
);
/// `L_p/h` of a fit table as a polynomial of `B` in degrees (paper's A 2, a quadratic).
pub static FIT_POLY_PEAK_DEPTH_RATIO: Quantity = fit_polynomial(
    "nose.fit_polynomials.peak_depth_ratio",
    "Lp_over_h_polynomial",
    "L_p/h(B)",
    "coefficients of L_p/h in the half-angle B in degrees, highest power first (the paper's A 2 a quadratic)",
);
/// `k` of a fit table as a polynomial of `B` in degrees (paper's A 3, a quadratic).
pub static FIT_POLY_ADDED_MASS_COEFFICIENT: Quantity = fit_polynomial(
    "nose.fit_polynomials.added_mass_coefficient",
    "k_added_mass_polynomial",
    "k(B)",
    "coefficients of k in the half-angle B in degrees, highest power first (the paper's A 3 a quadratic)",
);
/// `tau` of a fit table as a polynomial of `B` in degrees (paper's A 4, a quadratic).
pub static FIT_POLY_DECAY: Quantity = fit_polynomial(
    "nose.fit_polynomials.decay",
    "tau_polynomial",
    "tau(B)",
    "coefficients of tau in the half-angle B in degrees, highest power first (the paper's A 4 a quadratic)",
);
/// The cone angles a fit table was fitted on, `[low, high]`: a scenario outside them is warned.
pub static FIT_POLY_BETA_RANGE: Quantity = Quantity {
    key: "nose.fit_polynomials.beta_range_deg",
    name: "fit_beta_range_deg",
    symbol: "[B_lo, B_hi]",
    unit: "deg",
    description: "optional: the cone half-angles the table was fitted on, low first; outside them a scenario is warned that the polynomials extrapolate",
    range: Range::between(Bound::Open(0.0), Bound::Open(90.0)),
    default: None,
};

/// Every field of a fit table (`[nose.fit_polynomials]`, inline or in the file that
/// `nose.fit_table` names), for docs/quantities.md.
pub static FIT_TABLE: [&Quantity; 5] = [
    &FIT_POLY_PEAK_DEPTH_RATIO,
    &FIT_POLY_ADDED_MASS_COEFFICIENT,
    &FIT_POLY_DECAY,
    &FIT_POLY_DRAG_COEFFICIENT,
    &FIT_POLY_BETA_RANGE,
];

/// Water density `rho`, from 500 to 15000 kg/m^3: the liquids there are, from light
/// hydrocarbons (about 600) to mercury (13 600). The law is incompressible flow of a liquid; a gas
/// is no water to enter.
pub static DENSITY: Quantity = Quantity {
    key: "water.rho",
    name: "rho",
    symbol: "rho",
    unit: "kg/m3",
    description: "water density",
    range: Range::between(Bound::Closed(500.0), Bound::Closed(15000.0)),
    default: Some(1000.0),
};

/// Gravity `g`, positive downward, from 0 (no gravity: the jerk scaled by `g`, `J*`, is then
/// not available) to 1000 m/s^2 (a hundred g, a centrifuge's).
pub static GRAVITY: Quantity = Quantity {
    key: "water.g",
    name: "g",
    symbol: "g",
    unit: "m/s2",
    description: "gravity",
    range: Range::between(Bound::Closed(0.0), Bound::Closed(1000.0)),
    default: Some(9.81),
};

/// Segment mass `m_i`, rear body first, nose last; from 1 mg to 1000 t. A lighter segment on a
/// spring oscillates faster than any water-entry time scale resolves (and the run's steps with
/// it); the upper end keeps the products of masses, speeds and gravity far from overflow.
pub static MASS: Quantity = Quantity {
    key: "projectile.masses",
    name: "m",
    symbol: "m_i",
    unit: "kg",
    description: "mass of a segment",
    range: Range::between(Bound::Closed(1e-6), Bound::Closed(1e6)),
    default: None,
};

/// The most segments a projectile may have. A run's memory grows linearly with N (the state,
/// the solver's stages and the chain's tridiagonal Jacobian: a few hundred bytes a segment), so
/// the bound only keeps a typo (an extra zero or three) from taking the machine's memory.
pub const MAX_SEGMENTS: usize = 1_000_000;

/// The number of segments `N` of a projectile: the length of `projectile.masses`.
pub static SEGMENTS: Quantity = Quantity {
    key: "projectile.segments",
    name: "segments",
    symbol: "N",
    unit: "1",
    description: "number of segments (1 = rigid), at most 10^6 (memory grows linearly with N)",
    range: Range::between(Bound::Closed(1.0), Bound::Closed(MAX_SEGMENTS as f64)),
    default: None,
};

/// Link stiffness `k_j` (link j joins segments j and j + 1), from 0 to 10^12 N/m: a steel rod
/// of 1 cm^2 and 1 cm length is 2 10^9 N/m, stiffer than any spring of a projectile, and a
/// neck's profile may make one of its links a few hundred times its whole; past 10^12 a link
/// is rigid for the slam and only multiplies the run's steps.
pub static STIFFNESS: Quantity = Quantity {
    key: "projectile.stiffness",
    name: "k",
    symbol: "k_j",
    unit: "N/m",
    description: "stiffness of a link",
    range: Range::between(Bound::Closed(0.0), Bound::Closed(1e12)),
    default: None,
};

/// Link damping `c_j`; the paper's damper is 10 N s/m (damping ratio about 0.2). From 0 to
/// 10^9 N s/m: a kilogram on a steel rod's link (10^10 N/m) is critically damped at 2 10^5 N s/m,
/// and a neck's profile may make one link a few hundred times its whole; beyond, a link is
/// locked for the slam.
pub static DAMPING: Quantity = Quantity {
    key: "projectile.damping",
    name: "c",
    symbol: "c_j",
    unit: "N.s/m",
    description: "damping of a link",
    range: Range::between(Bound::Closed(0.0), Bound::Closed(1e9)),
    default: Some(crate::paper::prototypes::PAPER_DAMPING),
};

/// Impact speed `U0`; the paper's are 2.2, 3.1 and 5.4 m/s. From 1 mm/s to 100 m/s: past
/// 100 m/s (a Mach number of 0.07 in water) the water's compressibility shapes the first load,
/// which the law leaves out; below 1 mm/s surface tension and buoyancy, not the slam, decide the
/// entry, and the coefficients, scaled by `U0^2`, lose their meaning.
pub static SPEED: Quantity = Quantity {
    key: "entry.speed",
    name: "U0",
    symbol: "U0",
    unit: "m/s",
    description: "impact speed; every segment at x = 0 moving down at U0 at the start time",
    range: Range::between(Bound::Closed(1e-3), Bound::Closed(100.0)),
    default: Some(3.1),
};

/// Drop height `H` of the nose tip above the surface, `U0 = sqrt(2 g H)`: from 1 um to 500 m,
/// and the speed it gives within `entry.speed`'s range. The fall is free of air drag, a fair
/// model over metres; 500 m at 9.81 m/s^2 is already 99 m/s.
pub static HEIGHT: Quantity = Quantity {
    key: "entry.height",
    name: "H",
    symbol: "H",
    unit: "m",
    description: "drop height of the nose tip above the surface, released at rest (U0 = sqrt(2 g H)); a scenario gives it instead of entry.speed",
    range: Range::between(Bound::Closed(1e-6), Bound::Closed(500.0)),
    default: None,
};

/// Tilt of the projectile's axis from vertical at impact, in the plane of the sideways speed,
/// for a drop in the rapier scene (`engine = "rapier"`; the 1-D model drops along its axis).
/// From 0 to 60 degrees: past 60 the entry is a skim (the cylinder's side lands on the water
/// within a cone height) that the axial law does not describe, and the tip must enter first,
/// below `90 - beta` (checked with the cone).
pub static TILT: Quantity = Quantity {
    key: "entry.tilt_deg",
    name: "tilt_deg",
    symbol: "theta",
    unit: "deg",
    description: "tilt of the axis from vertical at impact, below 90 - beta so that the tip enters first (rapier engine only)",
    range: Range::between(Bound::Closed(0.0), Bound::Closed(60.0)),
    default: Some(0.0),
};

/// Horizontal speed at impact, added to `entry.speed` along the axis, in the direction the
/// axis leans (rapier engine only). Bounded as `entry.speed` is: past 100 m/s the water's
/// compressibility shapes the first load.
pub static SIDEWAYS_SPEED: Quantity = Quantity {
    key: "entry.sideways_speed",
    name: "v_side",
    symbol: "v_side",
    unit: "m/s",
    description: "horizontal speed at impact, added to entry.speed along the axis, positive the way the axis leans (rapier engine only)",
    range: Range::between(Bound::Closed(-100.0), Bound::Closed(100.0)),
    default: Some(0.0),
};

/// Bending (and torsion) stiffness of a link between two segments, a 3-D neck in rapier. No
/// default: without it the links are locked in bending, the 1-D model's straight chain. At
/// most 10^6 N m/rad: a steel rod of 1 cm diameter and 1 cm length bends at `EI/L` = 10^4 N
/// m/rad, so beyond a link is straight for the slam and only stiffens the scene's steps.
pub static BENDING_STIFFNESS: Quantity = Quantity {
    key: "projectile.bending_stiffness",
    name: "k_bending",
    symbol: "k_b,j",
    unit: "N.m/rad",
    description: "bending (and torsion) stiffness of every link (rapier engine only; absent: links locked in bending, the 1-D chain)",
    range: Range::between(Bound::Closed(0.0), Bound::Closed(1e6)),
    default: None,
};

/// Bending (and torsion) damping of a link, with [`BENDING_STIFFNESS`]. At most 10^3 N m s/rad:
/// a 0.5 kg body 0.25 m long (10^-2 kg m^2) on the stiffest link is critically damped at
/// `2 sqrt(k I)` = 200 N m s/rad.
pub static BENDING_DAMPING: Quantity = Quantity {
    key: "projectile.bending_damping",
    name: "c_bending",
    symbol: "c_b,j",
    unit: "N.m.s/rad",
    description: "bending (and torsion) damping of every link, with projectile.bending_stiffness (rapier engine only)",
    range: Range::between(Bound::Closed(0.0), Bound::Closed(1e3)),
    default: Some(0.0),
};

/// Cross-flow drag coefficient `C_n` of the wetted nose, for velocity normal to its axis: an
/// extension beyond the paper, off when 0 (rapier engine only). At most 10: a cylinder across
/// a flow has 1.2, a flat plate 2.
pub static CROSS_FLOW_DRAG: Quantity = Quantity {
    key: "nose.cross_flow_drag",
    name: "C_n",
    symbol: "C_n",
    unit: "1",
    description: "cross-flow drag coefficient, F_n = 0.5 rho C_n A_lat |v_n| v_n with A_lat the wetted side area (beyond the paper; 0: off; rapier engine only)",
    range: Range::between(Bound::Closed(0.0), Bound::Closed(10.0)),
    default: Some(0.0),
};

/// rapier's time step of a drop in the scene. From 10^-7 s (a 0.1 s drop is then 10^6 steps)
/// to 10^-3 s (the slam of an 80 deg cone at 2.2 m/s lasts 2 ms: coarser steps miss it); the
/// rigid peaks converge below 2 10^-5 s (docs/rapier.md: -5.2 %, -1.8 %, -0.17 % at 8, 4 and
/// 2 10^-5 s), hence the default 10^-5 s.
pub static RAPIER_TIME_STEP: Quantity = Quantity {
    key: "run.rapier_dt",
    name: "dt",
    symbol: "dt",
    unit: "s",
    description: "rapier's time step of a drop in the scene (rapier engine only; a drop keeps one sample per step, at most run.max_samples)",
    range: Range::between(Bound::Closed(1e-7), Bound::Closed(1e-3)),
    default: Some(1e-5),
};

/// Simulated time after impact; the paper's impulse window is 0.1 s. At most 1000 s: the slam
/// is over in milliseconds, and a thousand seconds is a body sinking or floating long after
/// the law has anything to say; the run's work grows with it ([`crate::simulate::entry`]'s
/// step budget).
pub static DURATION: Quantity = Quantity {
    key: "run.duration",
    name: "duration",
    symbol: "t_end",
    unit: "s",
    description: "time simulated after impact",
    range: Range::between(Bound::Open(0.0), Bound::Closed(1000.0)),
    default: Some(0.1),
};

/// Relative tolerance of the solver's error control.
pub static RTOL: Quantity = Quantity {
    key: "run.rtol",
    name: "rtol",
    symbol: "rtol",
    unit: "1",
    description: "relative tolerance of the solver (1e-7 converges C_max to 1e-4)",
    range: Range::between(Bound::Open(0.0), Bound::Open(1.0)),
    default: Some(1e-7),
};

/// Absolute tolerance of the solver's error control, on positions (m) and velocities (m/s).
pub static ATOL: Quantity = Quantity {
    key: "run.atol",
    name: "atol",
    symbol: "atol",
    unit: "1",
    description: "absolute tolerance of the solver, on positions (m) and velocities (m/s)",
    range: Range::POSITIVE,
    default: Some(1e-10),
};

/// Largest solver step.
pub static MAX_STEP: Quantity = Quantity {
    key: "run.max_step",
    name: "max_step",
    symbol: "h_max",
    unit: "s",
    description: "largest solver step",
    range: Range::POSITIVE,
    default: Some(1e-2),
};

/// The integrator of a drop (docs/model.md section 4): `explicit` (Dormand-Prince 5(4)),
/// `implicit` (RODAS4, L-stable, for stiff chains) or `auto` (the one
/// [`crate::simulate::solver::estimate_cost`] finds cheaper over the run; the paper's prototypes stay
/// explicit).
pub static SOLVER: Choice = Choice {
    key: "run.solver",
    name: "solver",
    description: "integrator: explicit (Dormand-Prince 5(4)), implicit (RODAS4, L-stable) or auto (the one estimated cheaper over the run)",
    values: &["auto", "explicit", "implicit"],
    default: "auto",
};

/// Where each case of a sweep is dropped (a sweep file's `engine`, `gannet sweep --engine`):
/// the 1-D model of the core (`1d`) or the rapier3d scene of the plugin (`rapier`), which
/// also takes the fields that only a 3-D drop has (oblique entry, bending necks).
pub static ENGINE: Choice = Choice {
    key: "engine",
    name: "engine",
    description: "sweep files only: where each case is dropped, the 1-D model (1d) or the rapier3d scene (rapier), which alone takes entry.tilt_deg, entry.sideways_speed, projectile.bending_*, nose.cross_flow_drag and run.rapier_dt",
    values: &["1d", "rapier"],
    default: "1d",
};

/// Every option that takes a word.
pub static CHOICES: [&Choice; 2] = [&SOLVER, &ENGINE];

/// Interval of a sampled time series (CSV, plots).
pub static OUTPUT_INTERVAL: Quantity = Quantity {
    key: "run.output_interval",
    name: "output_interval",
    symbol: "dt_out",
    unit: "s",
    description: "interval of the sampled time series (CSV, plots)",
    range: Range::POSITIVE,
    default: Some(1e-4),
};

/// Segments of a neck design, the rear body and the head with them.
pub static NECK_SEGMENTS: Quantity = Quantity {
    key: "projectile.neck.segments",
    name: "N",
    symbol: "N",
    unit: "1",
    description: "segments of a neck design: the rear body, N - 2 neck segments, the head (nose)",
    range: Range::between(Bound::Closed(2.0), Bound::Closed(MAX_SEGMENTS as f64)),
    default: None,
};

/// A neck design's rear body (the accelerometer's).
pub static REAR_MASS: Quantity = Quantity {
    key: "projectile.neck.body_mass",
    name: "m_body",
    symbol: "m_1",
    unit: "kg",
    description: "mass of the rear body of a neck design (the paper's body and firm spring by default)",
    range: Range::POSITIVE,
    default: None,
};

/// A neck design's head, the wetted nose.
pub static HEAD_MASS: Quantity = Quantity {
    key: "projectile.neck.head_mass",
    name: "m_head",
    symbol: "m_N",
    unit: "kg",
    description: "mass of the head (the nose) of a neck design (the paper's cone and bearing by default)",
    range: Range::POSITIVE,
    default: None,
};

/// The neck's own mass, its N - 2 segments together.
pub static NECK_MASS: Quantity = Quantity {
    key: "projectile.neck.mass",
    name: "m_neck",
    symbol: "m_neck",
    unit: "kg",
    description: "mass of the N - 2 neck segments together",
    range: Range::NON_NEGATIVE,
    default: Some(0.0),
};

/// The whole neck's stiffness, its links in series (links in series).
pub static NECK_STIFFNESS: Quantity = Quantity {
    key: "projectile.neck.stiffness",
    name: "k_neck",
    symbol: "k_neck",
    unit: "N/m",
    description: "stiffness of the whole neck, its links in series (or one value per link)",
    range: Range::POSITIVE,
    default: None,
};

/// The whole neck's damping, its links in series.
pub static NECK_DAMPING: Quantity = Quantity {
    key: "projectile.neck.damping",
    name: "c_neck",
    symbol: "c_neck",
    unit: "N.s/m",
    description: "damping of the whole neck, its links in series (or one value per link)",
    range: Range::NON_NEGATIVE,
    default: Some(0.0),
};

/// A ratio or weight of a neck's profile.
pub static PROFILE_RATIO: Quantity = Quantity {
    key: "projectile.neck.profile",
    name: "profile_ratio",
    symbol: "r",
    unit: "1",
    description: "ratio of a linear or geometric profile along the neck, or a weight of a listed one",
    range: Range::POSITIVE,
    default: None,
};

/// The most samples a time series may hold: a CSV (one row per sample, some 30 columns of 20
/// bytes for N = 2: 6 GB at the limit) or a plot. A request for more is refused before the run.
pub static MAX_SAMPLES: Quantity = Quantity {
    key: "run.max_samples",
    name: "max_samples",
    symbol: "n_max",
    unit: "1",
    description: "most samples of a time series (CSV rows), (start to end) / output_interval; more is refused before the run",
    range: Range::above(Bound::Closed(1.0)),
    default: Some(1e7),
};

/// The most numbers a time series may hold, rows times columns: what bounds a CSV's size when a
/// long neck widens its rows (2 N states and N forces per row). The default is the size of a
/// two-segment CSV at `run.max_samples` (10^7 rows of 30 columns, some 6 GB), so that a long
/// neck's series is not let grow past what the short projectile's already may.
pub static MAX_VALUES: Quantity = Quantity {
    key: "run.max_values",
    name: "max_values",
    symbol: "v_max",
    unit: "1",
    description: "most numbers of a time series, CSV rows times columns; more is refused before the run",
    range: Range::above(Bound::Closed(1.0)),
    default: Some(3e8),
};

/// Depth `S` of the nose tip below the undisturbed surface, an input of the law (down positive).
pub static DEPTH: Quantity = Quantity {
    key: "depth",
    name: "depth",
    symbol: "S",
    unit: "m",
    description: "depth S of the nose tip below the free surface, down positive",
    range: Range::FINITE,
    default: Some(0.0),
};

/// Velocity `dS/dt` of the nose, an input of the law.
pub static VELOCITY: Quantity = Quantity {
    key: "velocity",
    name: "velocity",
    symbol: "dS/dt",
    unit: "m/s",
    description: "dS/dt, down positive",
    range: Range::FINITE,
    default: Some(0.0),
};

/// Acceleration `d2S/dt2` of the nose, an input of the law's added-mass inertia.
pub static ACCELERATION: Quantity = Quantity {
    key: "acceleration",
    name: "acceleration",
    symbol: "d2S/dt2",
    unit: "m/s2",
    description: "d2S/dt2, down positive (for F_added_inertia only)",
    range: Range::FINITE,
    default: Some(0.0),
};

/// Whether the law takes the paper's fits at `beta_deg` or the four fit values given
/// ([`DRAG_COEFFICIENT`], [`PEAK_DEPTH_RATIO`], [`ADDED_MASS_COEFFICIENT`], [`DECAY`]).
pub static USE_PAPER_FIT: Switch = Switch {
    name: "use_paper_fit",
    description: "true: the paper's polynomial fits at beta_deg; false: C_ds, Lp_over_h, k_added_mass and tau as given",
    default: true,
};

/// Whether a projectile's masses are the paper's prototype's for `beta_deg` and its springs
/// ([`crate::paper::presets::prototype_masses`]) or the masses given ([`MASS`]).
pub static USE_PROTOTYPE_MASSES: Switch = Switch {
    name: "use_prototype_masses",
    description: "true: the masses of the paper's prototype for beta_deg (10 to 80 deg) and the spring its stiffness k names (8160 N/m firm, 1740 N/m soft, any other a custom 4 g spring; N = 1 rigid; N > 2 a neck of 10 g segments between the prototype's body and nose, k being the links' in series); false: the masses m as given",
    default: true,
};

/// Every switch, in the order the documentation lists them.
pub static SWITCHES: [&Switch; 2] = [&USE_PAPER_FIT, &USE_PROTOTYPE_MASSES];

/// Every input, in the order the documentation lists them.
pub static ALL: [&Quantity; 38] = [
    &BETA,
    &DIAMETER,
    &BODY_LENGTH,
    &DRAG_COEFFICIENT,
    &PEAK_DEPTH_RATIO,
    &ADDED_MASS_COEFFICIENT,
    &DECAY,
    &DENSITY,
    &GRAVITY,
    &MASS,
    &SEGMENTS,
    &STIFFNESS,
    &DAMPING,
    &NECK_SEGMENTS,
    &REAR_MASS,
    &HEAD_MASS,
    &NECK_MASS,
    &NECK_STIFFNESS,
    &NECK_DAMPING,
    &PROFILE_RATIO,
    &SPEED,
    &HEIGHT,
    &TILT,
    &SIDEWAYS_SPEED,
    &BENDING_STIFFNESS,
    &BENDING_DAMPING,
    &CROSS_FLOW_DRAG,
    &DURATION,
    &RTOL,
    &ATOL,
    &MAX_STEP,
    &OUTPUT_INTERVAL,
    &MAX_SAMPLES,
    &MAX_VALUES,
    &RAPIER_TIME_STEP,
    &DEPTH,
    &VELOCITY,
    &ACCELERATION,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_allowed_and_names_unique() {
        let p =
            crate::declare::quantity::declaration_problems(ALL.iter().chain(&FIT_TABLE).copied());
        assert!(p.is_empty(), "{p:?}");
        for c in CHOICES {
            assert!(c.values.contains(&c.default), "{}", c.key);
            assert!(ALL.iter().all(|q| q.key != c.key && q.name != c.name));
        }
    }
}
