//! The quantities the plugin adds to the core's, declared once as the core declares its own
//! ([`gannet_core::parameters`], [`gannet_core::observe`]): the inputs of a rapier scene that
//! the core's model does not have, and the outputs only the hook computes.
//!
//! A field that is a model quantity is checked with the core's declaration instead: a segment's
//! or the nose's mass with [`MASS`](gannet_core::parameters::MASS), a link's stiffness and
//! damping with [`STIFFNESS`](gannet_core::parameters::STIFFNESS) and
//! [`DAMPING`](gannet_core::parameters::DAMPING), the water's density with
//! [`DENSITY`](gannet_core::parameters::DENSITY).

use gannet_core::quantity::{Bound, Quantity, Range};

/// The inputs of a scene that a scenario also sets (its 3-D fields, `engine = "rapier"`),
/// declared with the core's other inputs and named here as the plugin always named them:
/// rapier's time step of a drop is the core's `run.rapier_dt`.
pub use gannet_core::parameters::{
    BENDING_DAMPING, BENDING_STIFFNESS, CROSS_FLOW_DRAG, RAPIER_TIME_STEP as TIME_STEP,
};

/// Length of a segment behind the nose (a cylinder of the nose's diameter), rear body first.
pub static SEGMENT_LENGTH: Quantity = Quantity {
    key: "projectile.segment_lengths",
    name: "segment_length",
    symbol: "l_i",
    unit: "m",
    description: "length of a segment behind the nose (a cylinder of the nose's diameter), rear body first",
    range: Range::POSITIVE,
    default: None,
};

/// Length of each neck segment of a projectile built from a scenario (the 1-D model has no
/// lengths; the segments' buoyancy in a scene does).
pub static NECK_SEGMENT_LENGTH: Quantity = Quantity {
    key: "projectile.neck_segment_length",
    name: "neck_segment_length",
    symbol: "l_neck",
    unit: "m",
    description: "length of each neck segment of a projectile built from a scenario",
    range: Range::POSITIVE,
    default: Some(0.02),
};

/// The default of [`WaterEntryHook::set_added_mass_tolerance`](crate::hook::WaterEntryHook::set_added_mass_tolerance),
/// declared in [`ADDED_MASS_TOLERANCE`] (also `gannet_rapier::hook::DEFAULT_ADDED_MASS_TOLERANCE`).
pub const DEFAULT_ADDED_MASS_TOLERANCE: f64 = 1e-3;

/// How far the added mass rapier holds may lag the law's `m_a(S)`, as a fraction of the body's
/// total mass `m + m_a`, set by
/// [`set_added_mass_tolerance`](crate::hook::WaterEntryHook::set_added_mass_tolerance).
pub static ADDED_MASS_TOLERANCE: Quantity = Quantity {
    key: "hook.added_mass_tolerance",
    name: "added_mass_tolerance",
    symbol: "eps_m",
    unit: "1",
    description: "lag allowed between the added mass rapier holds and the law's, as a fraction of m + m_a (0: updated every step)",
    range: Range::between(Bound::Closed(0.0), Bound::Closed(0.01)),
    default: Some(DEFAULT_ADDED_MASS_TOLERANCE),
};

/// The nose tip's velocity along the nose axis, `dS/dt`.
pub static AXIAL_VELOCITY: Quantity = Quantity::output(
    "axial_velocity",
    "axial_velocity",
    "dS/dt",
    "m/s",
    "velocity of the nose tip along the nose axis, into the water positive",
);

/// The magnitude of the cross-flow drag on a wetted nose.
pub static CROSS_FLOW_FORCE: Quantity = Quantity::output(
    "F_cross_flow",
    "F_cross_flow",
    "F_n",
    "N",
    "magnitude of the cross-flow drag on the wetted nose, against the velocity normal to its axis (0 unless enabled)",
);

/// Every input the plugin adds (beside the core's it re-exports above).
pub static INPUTS: [&Quantity; 3] = [&SEGMENT_LENGTH, &NECK_SEGMENT_LENGTH, &ADDED_MASS_TOLERANCE];

/// Every output the plugin adds.
pub static OUTPUTS: [&Quantity; 2] = [&AXIAL_VELOCITY, &CROSS_FLOW_FORCE];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_allowed_and_names_are_the_plugins_own() {
        // Declared once with the core's: no name or key of the core's again.
        let core = gannet_core::parameters::ALL
            .iter()
            .copied()
            .chain(gannet_core::observe::law::ALL.iter().map(|o| &o.quantity));
        let all = INPUTS.iter().chain(&OUTPUTS).copied().chain(core);
        let p = gannet_core::quantity::declaration_problems(all);
        assert!(p.is_empty(), "{p:?}");
    }

    #[test]
    fn errors_name_the_field_the_value_and_the_range() {
        let e = ADDED_MASS_TOLERANCE.check(0.5).unwrap_err().to_string();
        assert_eq!(
            e,
            "invalid hook.added_mass_tolerance: 0.5 (allowed: a number in [0, 0.01])"
        );
        let e = SEGMENT_LENGTH
            .check_at(Some(2), -1.0)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "invalid projectile.segment_lengths[2]: -1 (allowed: a finite number > 0 m)"
        );
    }
}
