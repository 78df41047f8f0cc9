//! The model of one trial: the core's scenario, run, read as the trial's accelerometer reads.
//!
//! The record's sample `k` is the sensor's specific force `f = g - a` averaged over its
//! interval `[t_k, t_{k+1}]` (a 45 degree peak lasts a few samples, so reading the model at
//! instants would miss it). The average is exact from the sensor's velocity at the interval's
//! ends: `mean f = g - (v_{k+1} - v_k) / (t_{k+1} - t_k)`. Before contact the body falls
//! freely and reads 0.

use gannet_core::scenario::{Scenario, ScenarioSpec};
use gannet_core::simulate::{Entry, RunOptions, Simulation};

use crate::error::{Result, input, model};
use crate::experiment::core_message;
use crate::parameters::set_field;

/// One trial's scenario table with everything but the free parameters set.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialModel {
    /// The base with the trial's settings and the fixed fields.
    pub table: toml::Table,
    /// The sensor's segment, 0-based (0 = rear body).
    pub sensor: usize,
    /// The trial's name, for messages.
    pub name: String,
}

/// The model's reading over a record's sample intervals, in g.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct IntervalForces {
    /// `mean f / g` over each interval.
    pub mean_g: Vec<f64>,
    /// Its derivative with respect to the contact time `t0` (1/s): with `tau = t - t0`,
    /// `d(mean)/d t0 = -(f(tau_{k+1}) - f(tau_k)) / (g (tau_{k+1} - tau_k))`.
    pub slope_t0: Vec<f64>,
}

impl TrialModel {
    /// The trial's scenario with the free `fields` at `values`, checked by the core.
    pub fn scenario(&self, fields: &[String], values: &[f64]) -> Result<Scenario> {
        let mut t = self.table.clone();
        for (f, v) in fields.iter().zip(values) {
            set_field(&mut t, f, *v).map_err(|e| input(format!("{}: {e}", self.name)))?;
        }
        ScenarioSpec::from_table(t)
            .and_then(|s| s.build())
            .map_err(|e| input(format!("{}: {}", self.name, core_message(&e))))
    }

    /// The interval means over the intervals between consecutive `ends` (model time, s, 0 at
    /// contact, increasing): one run of the core from contact to the last end.
    pub fn interval_forces(&self, scenario: &Scenario, ends: &[f64]) -> Result<IntervalForces> {
        let g = scenario.projectile.law().water().g;
        let points = self.impulse_and_force(scenario, ends)?;
        let mut out = IntervalForces::default();
        for (k, w) in points.windows(2).enumerate() {
            let dt = ends[k + 1] - ends[k];
            out.mean_g.push((w[1].0 - w[0].0) / (g * dt));
            out.slope_t0.push(-(w[1].1 - w[0].1) / (g * dt));
        }
        Ok(out)
    }

    /// The sensor's specific force `f / g` at each of `times` (model time, increasing).
    pub fn specific_force_g(&self, scenario: &Scenario, times: &[f64]) -> Result<Vec<f64>> {
        let g = scenario.projectile.law().water().g;
        let points = self.impulse_and_force(scenario, times)?;
        Ok(points.iter().map(|p| p.1 / g).collect())
    }

    /// At each of `times` (increasing): the impulse per unit mass `I = int_0^t f dt = g t -
    /// (v(t) - U0)` of the sensor's segment since contact, and its specific force `f`; both 0
    /// before contact.
    fn impulse_and_force(&self, scenario: &Scenario, times: &[f64]) -> Result<Vec<(f64, f64)>> {
        let p = &scenario.projectile;
        if self.sensor >= p.segments() {
            let allowed = match p.segments() {
                1 => "1, its only segment (a rigid body)".to_string(),
                n => format!("1 (the rear body) to {n} (the nose)"),
            };
            return Err(input(format!(
                "{}: record.sensor = {}: the projectile has {} segment{}; allowed: {allowed}",
                self.name,
                self.sensor + 1,
                p.segments(),
                if p.segments() == 1 { "" } else { "s" }
            )));
        }
        let g = p.law().water().g;
        let u0 = scenario.entry.impact_speed(g);
        let last = times.last().copied().unwrap_or(0.0);
        let run = RunOptions {
            duration: last.max(1e-6),
            ..scenario.run
        };
        let mut sim = Simulation::for_run(p, Entry::Speed(u0), &run)
            .map_err(|e| model(self.name.clone(), e))?;
        // Before contact the body falls freely: no impulse, no reading.
        let after = times.partition_point(|&t| t <= 0.0);
        let mut out = vec![(0.0, 0.0); after];
        out.reserve(times.len() - after);
        sim.advance_through(&times[after..], &mut |s| {
            let v = p.segment_velocity(s.y, self.sensor);
            out.push((g * s.t - (v - u0), p.specific_force(s.dy, self.sensor)));
        })
        .map_err(|e| model(self.name.clone(), e))?;
        Ok(out)
    }
}
