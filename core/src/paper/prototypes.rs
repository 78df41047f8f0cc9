//! The paper's prototypes as measured (Tables 1 and 2; docs/model.md section 6): numbers only,
//! so that the declarations ([`crate::declare::parameters`]) and the presets
//! ([`super::presets`]) both read them from here.

/// Cone half-angles of the paper's prototypes (degrees).
pub const CONE_ANGLES: [f64; 10] = [10.0, 12.0, 25.0, 30.0, 40.0, 45.0, 50.0, 60.0, 70.0, 80.0];
/// Cone masses (kg) for [`CONE_ANGLES`] (Table 1).
pub const CONE_MASSES: [f64; 10] = [
    0.0458, 0.0436, 0.0312, 0.0283, 0.0321, 0.0301, 0.0307, 0.0300, 0.0280, 0.0257,
];
/// Rear body (kg), Table 2.
pub const BODY_MASS: f64 = 0.5228;
/// Linear bearing, carried by the cone (kg).
pub const BEARING_MASS: f64 = 0.03428;
/// The rigid piece that replaces the spring (kg).
pub const RIGID_PIECE_MASS: f64 = 0.0025;
/// The paper's damper (N s/m), damping ratio about 0.2.
pub const PAPER_DAMPING: f64 = 10.0;
/// The mass of each segment of a neck between the paper's body and nose (kg), where a neck is
/// made up from a prototype ([`super::presets::prototype_masses`]).
pub const NECK_SEGMENT_MASS: f64 = 0.010;
/// The paper's impact speeds (m/s).
pub const IMPACT_SPEEDS: [f64; 3] = [2.2, 3.1, 5.4];
