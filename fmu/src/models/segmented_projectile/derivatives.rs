//! The directional derivatives of `SegmentedProjectile`, exact: the state derivative's from the
//! core's Jacobian (`Projectile::jacobian`, `ChainJacobian::mul`), every output's composed from
//! the state's change and the derivative's (`C_body = m_1 (g - a_1) / q` changes by
//! `-m_1 da_1 / q`), with the law's partials on the nose.

use gannet_core::jacobian::ChainJacobian;
use gannet_core::observe::{Column, Output, projectile as out};
use gannet_core::projectile::{Projectile, work};

use super::variables::Vars;
use crate::model::ModelInfo;
use crate::models::water_entry_force::{combine, depends_on_velocity};

/// The state indices (from 0) that row `n + i` of the Jacobian (`a_i`) depends on: the
/// segment's and its neighbours' positions and velocities.
fn acceleration_deps(n: usize, i: usize) -> Vec<usize> {
    let near = i.saturating_sub(1)..(i + 2).min(n);
    near.clone().chain(near.map(|j| n + j)).collect()
}

/// Declare the dependencies of every derivative and output on the states (there are no inputs).
pub fn declare_dependencies(info: &mut ModelInfo, x: &Vars) {
    let n = x.segments;
    let state = |i: usize| x.states.start + i;
    let states = |d: Vec<usize>| Some(d.into_iter().map(state).collect::<Vec<_>>());
    let nose = vec![n - 1, 2 * n - 1];
    for (i, vr) in x.derivatives.clone().enumerate() {
        let d = if i < n {
            vec![n + i]
        } else if i < 2 * n {
            acceleration_deps(n, i - n)
        } else if i - 2 * n == work::DAMPERS {
            (n..2 * n).collect()
        } else {
            nose.clone()
        };
        info.variables[vr].dependencies = states(d);
    }
    let all_x: Vec<usize> = (0..n).collect();
    let all_v: Vec<usize> = (n..2 * n).collect();
    for (vr, c) in &x.outputs {
        let d = match c {
            Column::Law(o) if depends_on_velocity(o) => nose.clone(),
            Column::Law(_) => vec![n - 1],
            Column::Element(_, i) => acceleration_deps(n, *i),
            Column::Scalar(o) if std::ptr::eq(*o, &out::DEPTH) => vec![n - 1],
            Column::Scalar(o) if std::ptr::eq(*o, &out::C_BODY) => acceleration_deps(n, 0),
            Column::Scalar(o) if std::ptr::eq(*o, &out::C_NOSE) => acceleration_deps(n, n - 1),
            Column::Scalar(o) if std::ptr::eq(*o, &out::E_KINETIC) => all_v.clone(),
            Column::Scalar(o) if std::ptr::eq(*o, &out::E_SPRING) => {
                if n > 1 {
                    all_x.clone()
                } else {
                    vec![]
                }
            }
            Column::Scalar(o) if std::ptr::eq(*o, &out::E_WATER) => nose.clone(),
            Column::Scalar(o) if std::ptr::eq(*o, &out::W_GRAVITY) => all_x.clone(),
            // The ledger: every energy term, the four work integrals among them.
            _ => (0..x.states.len()).collect(),
        };
        info.variables[*vr].dependencies = states(d);
    }
}

/// The derivatives' and outputs' changes for the states' changes in `seed`; an error for an
/// output it does not know (none is declared without its derivative here).
pub fn tangent(
    p: &Projectile,
    x: &Vars,
    values: &[f64],
    seed: &[f64],
    result: &mut [f64],
) -> Result<(), String> {
    let n = x.segments;
    let y = &values[x.states.clone()];
    let dy_seed = &seed[x.states.clone()];
    let mut j = ChainJacobian::new(n);
    p.jacobian(y, &mut j);
    let mut ddy = vec![0.0; y.len()];
    j.mul(dy_seed, &mut ddy);
    result[x.derivatives.clone()].copy_from_slice(&ddy);

    let c = p.chain();
    let (m, k, damping) = (&c.masses, &c.stiffness, &c.damping);
    let g = p.law().water().g;
    let q = p.force_scale(values[x.speed]);
    let (s, v) = (p.depth(y), p.nose_velocity(y));
    let (ds, dv) = (dy_seed[n - 1], dy_seed[2 * n - 1]);
    let f = p.law().evaluate(s, v);
    let (by_s, by_v) = p.law().partials(s, v);
    let df = combine(&by_s, ds, &by_v, dv);
    let da = |i: usize| ddy[n + i];
    let dlink = |l: usize| {
        k[l] * (dy_seed[l + 1] - dy_seed[l]) + damping[l] * (dy_seed[n + l + 1] - dy_seed[n + l])
    };
    let d_kinetic: f64 = (0..n).map(|i| m[i] * y[n + i] * dy_seed[n + i]).sum();
    let d_spring: f64 = (0..n - 1)
        .map(|l| k[l] * (y[l + 1] - y[l]) * (dy_seed[l + 1] - dy_seed[l]))
        .sum();
    let d_water = 0.5 * df.added_mass * v * v + f.added_mass * v * dv;
    let d_gravity: f64 = (0..n).map(|i| m[i] * g * dy_seed[i]).sum();
    let d_work: f64 = dy_seed[2 * n..].iter().sum();
    for (vr, col) in &x.outputs {
        let is = |o: &Output| matches!(col, Column::Scalar(c) if std::ptr::eq(*c, o));
        result[*vr] = match col {
            Column::Law(o) => (o.value)(&df),
            Column::Element(o, i) if std::ptr::eq(*o, &out::SPECIFIC_FORCE) => -da(*i),
            _ if is(&out::DEPTH) => ds,
            _ if is(&out::C_BODY) => -m[0] * da(0) / q,
            _ if is(&out::C_NOSE) => {
                let link = if n > 1 { dlink(n - 2) } else { 0.0 };
                (-m[n - 1] * da(n - 1) - link) / q
            }
            _ if is(&out::E_KINETIC) => d_kinetic,
            _ if is(&out::E_SPRING) => d_spring,
            _ if is(&out::E_WATER) => d_water,
            _ if is(&out::W_GRAVITY) => d_gravity,
            _ if is(&out::LEDGER_RESIDUAL) => d_kinetic + d_spring + d_water + d_work - d_gravity,
            _ => return Err(format!("no derivative of the output {}", col.name())),
        };
    }
    Ok(())
}
