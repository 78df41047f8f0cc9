//! The energy of a run against the nose depth (the paper's Fig. 8): kinetic and spring energy
//! over `E0`, and a sprung run's difference from its rigid counterpart, each run until the nose
//! reaches a depth.

use anyhow::Result;
use gannet_core::chain::Chain;
use gannet_core::projectile::Projectile;
use gannet_core::scenario::Scenario;
use gannet_core::simulate::{Sample, Simulation};
use rayon::prelude::*;

use super::sweep::RunResult;

/// The energy terms of a run against the nose depth, over `E0` (docs/model.md section 5), up to `depth_max`.
pub struct EnergyTrace {
    /// `(S, value)` of `(E_kinetic + E_spring) / E0`.
    pub total: Vec<(f64, f64)>,
    pub kinetic: Vec<(f64, f64)>,
    pub spring: Vec<(f64, f64)>,
    /// `spring` for a sprung run; empty for a rigid one (whose spring energy is 0).
    pub spring_if_sprung: Vec<(f64, f64)>,
    /// `dE / E0 = (E_sprung - E_rigid) / E0`, the rigid run being the same nose on one body of
    /// the same total mass (empty for a rigid run).
    pub difference: Vec<(f64, f64)>,
    /// The deepest nose depth reached (m).
    pub reached: f64,
}

/// How long an energy run may take to reach its depth (s).
const ENERGY_RUN_LIMIT: f64 = 2.0;
/// The most points an energy trace keeps.
const ENERGY_POINTS: usize = 20_000;

/// `(S, kinetic, spring)` (m, J, J) at one instant.
type EnergyAt = (f64, f64, f64);

/// [`EnergyAt`] from impact until the nose passes `depth_max`, every 10 us, and the deepest
/// depth reached.
fn energy_samples(p: &Projectile, sc: &Scenario, depth_max: f64) -> Result<(Vec<EnergyAt>, f64)> {
    let every = 1e-5;
    // At most ENERGY_POINTS points, however slow the descent.
    let step = depth_max / ENERGY_POINTS as f64;
    let mut sim = Simulation::new(p.clone(), sc.entry, sc.run.tolerances)?;
    let mut v: Vec<EnergyAt> = vec![];
    let mut deepest: f64 = 0.0;
    let mut t = 0.0;
    while deepest < depth_max && t < ENERGY_RUN_LIMIT {
        t += 0.01;
        sim.advance_to(
            t,
            Some((every, &mut |s: &Sample| {
                let d = p.depth(s.y);
                let next = v.last().map_or(0.0, |l| l.0 + step);
                if s.t >= 0.0 && d <= depth_max && d >= deepest && d >= next {
                    let e = p.energy(s.y);
                    v.push((d, e.kinetic, e.spring));
                }
                deepest = deepest.max(d);
            })),
        )?;
    }
    Ok((v, deepest.min(depth_max)))
}

/// The run's [`EnergyTrace`].
pub fn energy_trace(sc: &Scenario, depth_max: f64) -> Result<EnergyTrace> {
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let e0 = p.initial_energy(u0);
    let (s, reached) = energy_samples(p, sc, depth_max)?;
    let over = |f: fn(&EnergyAt) -> f64| -> Vec<(f64, f64)> {
        s.iter().map(|x| (x.0, f(x) / e0)).collect()
    };
    let mut trace = EnergyTrace {
        total: over(|x| x.1 + x.2),
        kinetic: over(|x| x.1),
        spring: over(|x| x.2),
        spring_if_sprung: vec![],
        difference: vec![],
        reached,
    };
    if p.segments() > 1 {
        trace.spring_if_sprung = trace.spring.clone();
        let rigid = Projectile::new(Chain::rigid(p.chain().total_mass()), *p.law())?;
        let (r, r_reached) = energy_samples(&rigid, sc, depth_max)?;
        // The rigid run's energy where it reached depth `d` (its depth only grows).
        let at = |d: f64| -> Option<f64> {
            let i = r.partition_point(|x| x.0 < d);
            let (a, b) = (r.get(i.checked_sub(1)?)?, r.get(i)?);
            let w = if b.0 > a.0 {
                (d - a.0) / (b.0 - a.0)
            } else {
                0.0
            };
            Some(a.1 + w * (b.1 - a.1))
        };
        trace.difference = s
            .iter()
            .filter_map(|x| Some((x.0, (x.1 + x.2 - at(x.0)?) / e0)))
            .collect();
        trace.reached = reached.min(r_reached);
    }
    Ok(trace)
}

/// The [`EnergyTrace`] of every run down to `depth_max`, in parallel, in the order of `runs`.
pub fn energy_traces(runs: &[&RunResult], depth_max: f64) -> Result<Vec<EnergyTrace>> {
    runs.par_iter()
        .map(|r| energy_trace(&r.scenario, depth_max))
        .collect()
}
