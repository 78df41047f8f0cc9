//! What the hook computed for one body at the last step, each value a declared quantity.

use crate::quantities::{AXIAL_VELOCITY, CROSS_FLOW_FORCE};
use gannet_core::observe;
use gannet_core::quantity::Quantity;

/// What the hook computed for one body at the last [`WaterEntryHook::apply`](crate::hook::WaterEntryHook::apply).
///
/// Each value is a declared quantity, the core's where the core has it:
/// [`Self::quantities`] pairs them with their declarations, for names and units.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Diagnostics {
    /// Penetration `S` of the nose along its axis (m), negative above the water: the core's
    /// nose depth [`DEPTH`](gannet_core::observe::projectile::DEPTH) (for a tilted nose the
    /// tip's depth over the cosine of the tilt, capped at 78 deg).
    pub depth: f64,
    /// Velocity of the tip along the nose axis `dS/dt` (m/s), [`AXIAL_VELOCITY`].
    pub axial_velocity: f64,
    /// Added mass `m_a(S)` (kg), the law's
    /// [`ADDED_MASS`](gannet_core::observe::law::ADDED_MASS); rapier's additional mass follows
    /// it within [`WaterEntryHook::set_added_mass_tolerance`](crate::hook::WaterEntryHook::set_added_mass_tolerance).
    pub added_mass: f64,
    /// Unsteady force `F_u` (N), the law's
    /// [`F_UNSTEADY`](gannet_core::observe::law::F_UNSTEADY), along the axis against the entry.
    pub unsteady: f64,
    /// Steady drag `F_d` (N), the law's [`F_DRAG`](gannet_core::observe::law::F_DRAG), along
    /// the axis against the entry.
    pub drag: f64,
    /// Cross-flow drag magnitude (N), [`CROSS_FLOW_FORCE`], 0 unless enabled.
    pub cross_flow: f64,
    /// Buoyancy `F_b = rho g V_s` (N), up: the core's
    /// [`F_BUOYANCY`](gannet_core::observe::law::F_BUOYANCY), from the submerged volume of the
    /// body's colliders and the scene's gravity.
    pub buoyancy: f64,
    /// Submerged volume `V_s` (m^3) of the body's colliders, the core's
    /// [`SUBMERGED_VOLUME`](gannet_core::observe::law::SUBMERGED_VOLUME).
    pub submerged_volume: f64,
    /// Projected wetted area `A_b` (m^2) of the nose, the law's
    /// [`WETTED_AREA`](gannet_core::observe::law::WETTED_AREA).
    pub wetted_area: f64,
    /// Whether the buoyancy came from clipping a collider's mesh (else: exact geometry).
    pub clipped: bool,
}

impl Diagnostics {
    /// Every value with the quantity it is (the core's declaration where the core has one), in
    /// the order of the fields: to print or tabulate them with their names and units.
    ///
    /// ```
    /// # let d = gannet_rapier::hook::Diagnostics::default();
    /// for (q, v) in d.quantities() {
    ///     println!("{} = {v} {}", q.name, q.unit);
    /// }
    /// ```
    pub fn quantities(&self) -> [(&'static Quantity, f64); 9] {
        use observe::{law, projectile};
        [
            (&projectile::DEPTH.quantity, self.depth),
            (&AXIAL_VELOCITY, self.axial_velocity),
            (&law::ADDED_MASS.quantity, self.added_mass),
            (&law::F_UNSTEADY.quantity, self.unsteady),
            (&law::F_DRAG.quantity, self.drag),
            (&CROSS_FLOW_FORCE, self.cross_flow),
            (&law::F_BUOYANCY.quantity, self.buoyancy),
            (&law::SUBMERGED_VOLUME.quantity, self.submerged_volume),
            (&law::WETTED_AREA.quantity, self.wetted_area),
        ]
    }
}
