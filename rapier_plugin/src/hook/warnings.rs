//! The hook's messages about the scene: a step too coarse for the impact, and rapier's velocity
//! cap raised for a fast body.

use rapier3d_f64::dynamics::{IntegrationParameters, RigidBody, RigidBodyHandle};

use super::tracked::TrackedNose;

/// A warning when the step `dt` cannot resolve the impact time `h / U0` of `nose` (of body
/// `handle`), at `depth` and approaching the water at `approach`.
pub(super) fn coarse_step(
    nose: &TrackedNose,
    depth: f64,
    approach: f64,
    dt: f64,
    handle: RigidBodyHandle,
) -> Option<String> {
    let h = nose.core.cone_height();
    if approach > 0.0 && depth > -3.0 * h {
        let t_impact = h / approach;
        if dt > t_impact / 20.0 {
            return Some(format!(
                "step dt = {dt:e} s is coarse for the impact time h/U0 = {t_impact:e} s of body {handle:?}: use dt <= {:e} s to resolve the slamming peak",
                t_impact / 50.0
            ));
        }
    }
    None
}

/// Rapier caps linear speed per substep: raise the cap well above `body` if it comes near it.
pub(super) fn raise_velocity_cap(
    body: &RigidBody,
    params: &mut IntegrationParameters,
) -> Option<String> {
    let speed = body.linvel().length();
    if speed > 0.5 * params.max_linear_velocity() {
        params.normalized_max_linear_velocity = 4.0 * speed / params.length_unit;
        return Some(format!(
            "raised rapier's linear velocity cap to {} m/s for a body at {speed} m/s",
            params.max_linear_velocity()
        ));
    }
    None
}
