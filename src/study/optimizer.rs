//! Design optimisation: a metric of a drop minimised over scenario fields within bounds, subject
//! to bounds on other metrics, over one or several impact speeds (worst case or mean).
//!
//! Derivative-free (argmin's Nelder-Mead): a drop's metrics are piecewise smooth in the design
//! (a peak can move onto a kink), so gradients are unreliable where it matters. Each variable is
//! mapped from the unit interval to its bounds through `lo + (hi - lo) sin^2(u)`, so that every
//! point the simplex visits is a design within the bounds; a constraint is a quadratic penalty
//! on its relative violation, and the best design reports whether it holds.

use std::sync::Mutex;

use anyhow::{Context, Result, bail};
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use gannet_core::metrics::{self, Metric, Metrics};
use gannet_core::parameters::SPEED;
use gannet_core::scenario::{ScenarioSpec, set_path};
use gannet_core::simulate::simulate;
use rayon::prelude::*;

/// A scenario field varied within `[lo, hi]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub field: String,
    pub lo: f64,
    pub hi: f64,
}

impl Variable {
    /// `FIELD=LO..HI`, e.g. `projectile.stiffness=2000..30000`.
    pub fn parse(s: &str) -> Result<Self> {
        let bad = || {
            anyhow::anyhow!(
                "--vary {s:?}: expected FIELD=LO..HI with LO < HI, such as projectile.stiffness=2000..30000"
            )
        };
        let (field, range) = s.split_once('=').ok_or_else(bad)?;
        let (lo, hi) = gannet_core::quantity::interval(range).ok_or_else(bad)?;
        Ok(Variable {
            field: field.trim().to_string(),
            lo,
            hi,
        })
    }

    /// Whether the search runs on `ln x`: a stiffness or damping with a positive lower bound,
    /// whose effect goes with ratios (a frequency with its square root), not differences.
    pub fn log_scale(&self) -> bool {
        self.lo > 0.0 && (self.field.contains("stiffness") || self.field.contains("damping"))
    }

    /// The search's coordinate `u` to the field's value: `sin^2 u` across the bounds (or
    /// their logarithms), so that every `u` is a value inside them.
    fn value(&self, u: f64) -> f64 {
        let t = u.sin().powi(2);
        if self.log_scale() {
            (self.lo.ln() + (self.hi.ln() - self.lo.ln()) * t).exp()
        } else {
            self.lo + (self.hi - self.lo) * t
        }
    }

    /// The coordinate of `x` when it lies inside the bounds (the inverse of [`Self::value`]).
    fn coordinate(&self, x: f64) -> Option<f64> {
        if !(x >= self.lo && x <= self.hi) {
            return None;
        }
        let t = if self.log_scale() {
            (x.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())
        } else {
            (x - self.lo) / (self.hi - self.lo)
        };
        Some(t.clamp(0.0, 1.0).sqrt().asin())
    }
}

/// A bound on a metric: `METRIC<=VALUE` or `METRIC>=VALUE`.
#[derive(Clone, Copy)]
pub struct Constraint {
    pub metric: &'static Metric,
    pub at_most: bool,
    pub bound: f64,
}

/// The metric a name declares, or the error listing the names.
pub fn metric(name: &str) -> Result<&'static Metric> {
    metrics::ALL
        .iter()
        .copied()
        .find(|m| m.quantity.name == name)
        .ok_or_else(|| {
            let names: Vec<&str> = metrics::ALL.iter().map(|m| m.quantity.name).collect();
            anyhow::anyhow!("unknown metric {name:?}: one of {}", names.join(", "))
        })
}

impl Constraint {
    pub fn parse(s: &str) -> Result<Self> {
        let (name, at_most, bound) = if let Some((n, b)) = s.split_once("<=") {
            (n, true, b)
        } else if let Some((n, b)) = s.split_once(">=") {
            (n, false, b)
        } else {
            bail!(
                "--subject-to {s:?}: expected METRIC<=VALUE or METRIC>=VALUE, such as max_compression<=0.005"
            );
        };
        let bound: f64 = bound
            .trim()
            .parse()
            .ok()
            .filter(|b: &f64| b.is_finite())
            .with_context(|| {
                format!("--subject-to {s:?}: the bound {bound:?} is not a finite number")
            })?;
        Ok(Constraint {
            metric: metric(name.trim())?,
            at_most,
            bound,
        })
    }

    /// How far `v` is beyond the bound, relative to it (0 when it holds).
    fn violation(&self, v: f64) -> f64 {
        let excess = if self.at_most {
            v - self.bound
        } else {
            self.bound - v
        };
        (excess / self.bound.abs().max(1e-12)).max(0.0)
    }
}

/// How the speeds combine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Aggregate {
    /// The largest value over the speeds.
    Worst,
    /// The mean over the speeds.
    Mean,
}

/// One evaluated design.
#[derive(Debug, Clone)]
pub struct Evaluation {
    pub values: Vec<f64>,
    /// The objective over the speeds, `None` where a drop failed or had no value.
    pub objective: Option<f64>,
    /// Each constraint's metric over the speeds (worst case).
    pub constrained: Vec<Option<f64>>,
    pub feasible: bool,
    /// The metrics at each speed.
    pub metrics: Vec<Metrics>,
}

/// The problem: a base scenario, the variables, the objective, constraints and speeds.
pub struct Problem {
    pub base: toml::Table,
    pub variables: Vec<Variable>,
    pub objective: &'static Metric,
    pub constraints: Vec<Constraint>,
    /// Empty: the base scenario's own entry.
    pub speeds: Vec<f64>,
    pub aggregate: Aggregate,
    pub history: Mutex<Vec<Evaluation>>,
    /// Designs the search may run (each at every speed).
    pub max_evaluations: usize,
    pub on_evaluation: Box<dyn Fn() + Send + Sync>,
}

impl Problem {
    /// The scenario of a design (the variables' values, then each speed).
    pub fn scenario(&self, values: &[f64], speed: Option<f64>) -> Result<ScenarioSpec> {
        let mut t = self.base.clone();
        for (v, x) in self.variables.iter().zip(values) {
            set_path(&mut t, &v.field, (*x).into())?;
        }
        if let Some(u) = speed {
            t.remove("entry");
            set_path(&mut t, SPEED.key, u.into())?;
        }
        Ok(ScenarioSpec::from_table(t)?)
    }

    /// Check the variables and the base once, with a clear error, before any search.
    pub fn check(&self) -> Result<()> {
        let mid: Vec<f64> = self.variables.iter().map(|v| 0.5 * (v.lo + v.hi)).collect();
        for (i, v) in self.variables.iter().enumerate() {
            for x in [v.lo, v.hi] {
                let mut at = mid.clone();
                at[i] = x;
                // A field the scenario does not know is the flag's, not the file's.
                self.scenario(&at, self.speeds.first().copied())
                    .and_then(|s| Ok(s.build()?))
                    .map_err(|e| {
                        let e = format!("{e:#}");
                        let e = e.strip_prefix("scenario file: ").unwrap_or(&e);
                        anyhow::anyhow!("--vary {}={}..{}: {e}", v.field, v.lo, v.hi)
                    })?;
            }
        }
        Ok(())
    }

    /// Run the design at every speed, in parallel.
    pub fn evaluate(&self, values: &[f64]) -> Evaluation {
        let speeds: Vec<Option<f64>> = if self.speeds.is_empty() {
            vec![None]
        } else {
            self.speeds.iter().map(|&u| Some(u)).collect()
        };
        let runs: Vec<Option<Metrics>> = speeds
            .par_iter()
            .map(|&u| {
                let sc = self.scenario(values, u).ok()?.build().ok()?;
                simulate(&sc.projectile, sc.entry, &sc.run).ok()
            })
            .collect();
        (self.on_evaluation)();
        let metrics: Vec<Metrics> = runs.iter().flatten().cloned().collect();
        let complete = metrics.len() == runs.len();
        // Over the speeds: the worst (largest, or smallest for a lower bound) or the mean.
        let over = |m: &'static Metric, how: Option<Aggregate>, largest: bool| -> Option<f64> {
            let v: Option<Vec<f64>> = metrics.iter().map(|x| (m.value)(x)).collect();
            let v = v.filter(|v| complete && !v.is_empty())?;
            Some(match (how, largest) {
                (Some(Aggregate::Mean), _) => v.iter().sum::<f64>() / v.len() as f64,
                (_, true) => v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                (_, false) => v.iter().copied().fold(f64::INFINITY, f64::min),
            })
        };
        let objective = over(self.objective, Some(self.aggregate), true);
        // A constraint holds at every speed.
        let constrained: Vec<Option<f64>> = self
            .constraints
            .iter()
            .map(|c| over(c.metric, None, c.at_most))
            .collect();
        let feasible = objective.is_some()
            && self
                .constraints
                .iter()
                .zip(&constrained)
                .all(|(c, v)| v.is_some_and(|v| c.violation(v) == 0.0));
        let e = Evaluation {
            values: values.to_vec(),
            objective,
            constrained,
            feasible,
            metrics,
        };
        self.history
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(e.clone());
        e
    }

    /// The penalised objective the simplex minimises.
    fn penalised(&self, e: &Evaluation) -> f64 {
        let Some(f) = e.objective else {
            return f64::MAX;
        };
        let penalty: f64 = self
            .constraints
            .iter()
            .zip(&e.constrained)
            .map(|(c, v)| v.map_or(1e6, |v| c.violation(v).powi(2)))
            .sum();
        f + 1e3 * f.abs().max(1.0) * penalty
    }

    pub fn evaluations(&self) -> usize {
        self.history.lock().map_or(0, |h| h.len())
    }

    /// The best design: the feasible one of least objective (else the least violating).
    pub fn best(&self) -> Option<Evaluation> {
        let h = self.history.lock().unwrap_or_else(|e| e.into_inner());
        h.iter()
            .filter(|e| e.objective.is_some())
            .min_by(|a, b| {
                (!a.feasible, self.penalised(a))
                    .partial_cmp(&(!b.feasible, self.penalised(b)))
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
            .cloned()
    }
}

struct Cost<'a>(&'a Problem);

impl CostFunction for Cost<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        let p = self.0;
        if p.evaluations() >= p.max_evaluations {
            // Out of budget: the simplex winds down without running more drops.
            return Ok(f64::MAX);
        }
        let values: Vec<f64> = p
            .variables
            .iter()
            .zip(u)
            .map(|(v, &x)| v.value(x))
            .collect();
        Ok(p.penalised(&p.evaluate(&values)))
    }
}

/// Minimise with Nelder-Mead from the base scenario's values where they lie inside the
/// bounds (else the middle), restarted from the best point while a restart improves on it and
/// the budget lasts; the number of restarts made.
pub fn minimise(p: &Problem) -> Result<usize> {
    let n = p.variables.len();
    let mut start = start_point(p);
    // The first simplex spans about a third of each range; each restart a quarter of the last.
    let mut step = 0.4;
    let mut best = f64::INFINITY;
    let mut restarts = 0usize;
    while p.evaluations() + n + 1 < p.max_evaluations && step > 1e-4 {
        let mut simplex = vec![start.clone()];
        for i in 0..n {
            let mut v = start.clone();
            v[i] += step;
            simplex.push(v);
        }
        let solver = NelderMead::new(simplex).with_sd_tolerance(1e-9)?;
        let iters = (p.max_evaluations - p.evaluations()) as u64;
        let r = Executor::new(Cost(p), solver)
            .configure(|s| s.max_iters(iters))
            .run()?;
        let cost = r.state().get_best_cost();
        if let Some(b) = r.state().get_best_param() {
            start = b.clone();
        }
        // A restart that finds nothing better ends the search.
        if best.is_finite() && cost >= best {
            break;
        }
        best = best.min(cost);
        restarts += 1;
        step *= 0.25;
    }
    // A budget too small for a simplex (n + 1 designs or fewer) still tries the start.
    if p.evaluations() == 0 {
        Cost(p).cost(&start)?;
    }
    Ok(restarts.saturating_sub(1))
}

/// The search's first point: each variable at the base scenario's value when that lies inside
/// its bounds, else in the middle of them.
fn start_point(p: &Problem) -> Vec<f64> {
    p.variables
        .iter()
        .map(|v| {
            let mut at: Option<&toml::Value> = None;
            let mut table = Some(&p.base);
            for part in v.field.split('.') {
                at = table.and_then(|t| t.get(part));
                table = at.and_then(|x| x.as_table());
            }
            let x = at.and_then(|x| x.as_float().or(x.as_integer().map(|i| i as f64)));
            x.and_then(|x| v.coordinate(x))
                .unwrap_or(std::f64::consts::FRAC_PI_4)
        })
        .collect()
}
