//! The directional derivatives of `WaterEntryForce`, exact: the core's partials of the law by
//! depth and velocity, and the acceleration's share of the added-mass inertia.

use gannet_core::law::{HydroForces, WaterEntryLaw};
use gannet_core::observe::{LawOutput, law};

use super::variables::Vars;
use crate::model::ModelInfo;

/// `a x + b y`, field by field.
pub(crate) fn combine(a: &HydroForces, x: f64, b: &HydroForces, y: f64) -> HydroForces {
    let f = |p: f64, q: f64| p * x + q * y;
    HydroForces {
        added_mass: f(a.added_mass, b.added_mass),
        dm_ds: f(a.dm_ds, b.dm_ds),
        unsteady: f(a.unsteady, b.unsteady),
        drag: f(a.drag, b.drag),
        buoyancy: f(a.buoyancy, b.buoyancy),
        hydro: f(a.hydro, b.hydro),
        drag_coefficient: f(a.drag_coefficient, b.drag_coefficient),
        wetted_area: f(a.wetted_area, b.wetted_area),
        submerged_volume: f(a.submerged_volume, b.submerged_volume),
    }
}

/// Whether a law output depends on the velocity (every one depends on the depth).
pub(crate) fn depends_on_velocity(o: &LawOutput) -> bool {
    [&law::F_UNSTEADY, &law::F_DRAG, &law::F_HYDRO]
        .iter()
        .any(|v| std::ptr::eq(*v, o))
}

/// Declare every output's dependencies on the inputs.
pub fn declare_dependencies(info: &mut ModelInfo, x: &Vars) {
    let (s, v, a) = (x.depth, x.velocity, x.acceleration);
    for &(vr, o) in &x.law {
        let d = if depends_on_velocity(o) {
            vec![s, v]
        } else {
            vec![s]
        };
        info.variables[vr].dependencies = Some(d);
    }
    info.variables[x.added_inertia].dependencies = Some(vec![s, a]);
    info.variables[x.total].dependencies = Some(vec![s, v, a]);
    info.variables[x.peak_depth].dependencies = Some(vec![]);
}

/// The outputs' changes for the inputs' changes in `seed`.
pub fn tangent(law: &WaterEntryLaw, x: &Vars, values: &[f64], seed: &[f64], out: &mut [f64]) {
    let (s, v, a) = (values[x.depth], values[x.velocity], values[x.acceleration]);
    let (ds, dv, da) = (seed[x.depth], seed[x.velocity], seed[x.acceleration]);
    let f = law.evaluate(s, v);
    let (by_s, by_v) = law.partials(s, v);
    let df = combine(&by_s, ds, &by_v, dv);
    for &(vr, o) in &x.law {
        out[vr] = (o.value)(&df);
    }
    let inertia = df.added_mass * a + f.added_mass * da;
    out[x.added_inertia] = inertia;
    out[x.total] = df.hydro + inertia;
    out[x.peak_depth] = 0.0;
}
