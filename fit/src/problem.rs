//! The least-squares problem over all trials: residuals and their block-sparse Jacobian.
//!
//! The unknowns are the free scenario fields (global, every trial's model depends on them) and,
//! per trial, the contact time `t0` (and the bias, when it is free). A trial's nuisances touch
//! only that trial's residuals, so the Jacobian is one dense block of global columns beside a
//! block diagonal of nuisance columns: a global column costs two runs per trial (central
//! differences), a trial's `t0` column none (the model's own derivative, [`IntervalForces`]),
//! its bias column is a column of ones. Trials run in parallel.

use std::sync::atomic::{AtomicUsize, Ordering};

use nalgebra::DMatrix;
use rayon::prelude::*;

use crate::error::Result;
use crate::model::{IntervalForces, TrialModel};
use crate::nuisance::{CONTACT_SLACK, window_samples};

/// The relative step of the central differences over the global parameters. Central
/// differences err by `h^2` (truncation: the law's kink at `S = L_p` makes the response
/// non-smooth at the scale of a per cent) plus the model's own noise over `h` (its interval
/// means are accurate to about 1e-6 g at the fit's tolerances,
/// [`crate::prepare::FIT_TOLERANCES`]). Measured at the 45 degree fit's solution: the columns
/// at `h = 1e-3` agree with those at `1e-4` to 0.5 % (the smaller step's noise) and with those
/// at `1e-2` to 0.1 %, but for `L_p/h`'s (7 %: the kink).
pub const DIFFERENCE_STEP: f64 = 1e-3;

/// A trial ready for the fit: its model, its record on the sample clock and its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedTrial {
    /// The trial's model (scenario without the free fields).
    pub model: TrialModel,
    /// The record's file, as the experiment names it.
    pub file: String,
    /// The MAT-file's matrix, if any.
    pub variable: Option<String>,
    /// The trial's dotted scenario settings.
    pub settings: Vec<(String, toml::Value)>,
    /// The record's sample clock (s).
    pub clock: Vec<f64>,
    /// The record's reading (g).
    pub reading_g: Vec<f64>,
    /// The fit window relative to contact (s).
    pub window: (f64, f64),
    /// The first sample compared and the number compared.
    pub samples: (usize, usize),
    /// The contact time the samples were chosen for (s).
    pub selected_for: f64,
    /// The contact time detected on the record's slam (s): the fitted one stays within
    /// [`CONTACT_SLACK`] of it.
    pub detected_t0: f64,
}

impl PreparedTrial {
    /// Choose the samples in the window for contact at `t0`; whether the choice changed.
    pub fn select(&mut self, t0: f64) -> bool {
        let s = window_samples(&self.clock, t0, self.window);
        let changed = s != self.samples;
        self.samples = s;
        self.selected_for = t0;
        changed
    }

    /// Re-choose the samples if contact at `t0` is more than a sample interval from the one
    /// they were chosen for (closer, the window's ends move by less than a sample); whether the
    /// choice changed.
    pub fn follow(&mut self, t0: f64) -> bool {
        let n = self.clock.len();
        let dt = (self.clock[n - 1] - self.clock[0]) / (n - 1) as f64;
        (t0 - self.selected_for).abs() > dt && self.select(t0)
    }

    /// The interval the fitted contact time may take (s): [`CONTACT_SLACK`] either side of
    /// the detected one.
    pub fn contact_bounds(&self) -> (f64, f64) {
        (
            self.detected_t0 - CONTACT_SLACK,
            self.detected_t0 + CONTACT_SLACK,
        )
    }

    /// The compared samples' readings (g).
    pub fn data(&self) -> &[f64] {
        let (a, n) = self.samples;
        &self.reading_g[a..a + n]
    }

    /// The compared samples' interval ends in model time (s, 0 at contact at `t0`).
    pub fn interval_ends(&self, t0: f64) -> Vec<f64> {
        let (a, n) = self.samples;
        (a..=a + n)
            .map(|k| {
                let t = match self.clock.get(k) {
                    Some(t) => *t,
                    None => 2.0 * self.clock[k - 1] - self.clock[k - 2],
                };
                t - t0
            })
            .collect()
    }
}

/// A point of the fit: the free fields' values and each trial's nuisances.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The free fields' values, in the problem's order.
    pub globals: Vec<f64>,
    /// Each trial's contact time on its record's clock (s).
    pub t0: Vec<f64>,
    /// Each trial's bias (g): the reading in free fall, subtracted.
    pub bias: Vec<f64>,
}

/// The whole least-squares problem.
#[derive(Debug)]
pub struct Problem {
    /// The free scenario fields.
    pub fields: Vec<String>,
    /// Their bounds.
    pub bounds: Vec<(f64, f64)>,
    /// The trials.
    pub trials: Vec<PreparedTrial>,
    /// Whether each trial's bias is a free parameter.
    pub fit_bias: bool,
    runs: AtomicUsize,
}

impl Clone for Problem {
    fn clone(&self) -> Self {
        Problem::new(
            self.fields.clone(),
            self.bounds.clone(),
            self.trials.clone(),
            self.fit_bias,
        )
    }
}

impl Problem {
    /// A problem over `trials` with `fields` free within `bounds`.
    pub fn new(
        fields: Vec<String>,
        bounds: Vec<(f64, f64)>,
        trials: Vec<PreparedTrial>,
        fit_bias: bool,
    ) -> Self {
        Problem {
            fields,
            bounds,
            trials,
            fit_bias,
            runs: AtomicUsize::new(0),
        }
    }

    /// The number of unknowns: globals, then a `t0` per trial, then a bias per trial if free.
    pub fn unknowns(&self) -> usize {
        let per = if self.fit_bias { 2 } else { 1 };
        self.fields.len() + per * self.trials.len()
    }

    /// The first residual of each trial, and the total count last.
    pub fn offsets(&self) -> Vec<usize> {
        let mut o = vec![0];
        for t in &self.trials {
            o.push(o.last().unwrap() + t.samples.1);
        }
        o
    }

    /// Count `n` runs made elsewhere (by an earlier problem over the same trials).
    pub fn add_runs(&self, n: usize) {
        self.runs.fetch_add(n, Ordering::Relaxed);
    }

    /// Runs of the core so far (one trial each).
    pub fn runs(&self) -> usize {
        self.runs.load(Ordering::Relaxed)
    }

    /// Trial `i`'s interval means at `globals` with contact at `t0`: one run.
    pub fn trial_forces(&self, i: usize, globals: &[f64], t0: f64) -> Result<IntervalForces> {
        let t = &self.trials[i];
        let scenario = t.model.scenario(&self.fields, globals)?;
        self.runs.fetch_add(1, Ordering::Relaxed);
        t.model.interval_forces(&scenario, &t.interval_ends(t0))
    }

    /// Every trial's interval means at `p`, in parallel.
    pub fn evaluate(&self, p: &Point) -> Result<Vec<IntervalForces>> {
        (0..self.trials.len())
            .into_par_iter()
            .map(|i| self.trial_forces(i, &p.globals, p.t0[i]))
            .collect()
    }

    /// The residuals `model + bias - data` (g), trial after trial.
    pub fn residuals(&self, p: &Point, forces: &[IntervalForces]) -> Vec<f64> {
        let mut r = Vec::with_capacity(*self.offsets().last().unwrap());
        for (i, (t, f)) in self.trials.iter().zip(forces).enumerate() {
            r.extend(
                f.mean_g
                    .iter()
                    .zip(t.data())
                    .map(|(m, d)| m + p.bias[i] - d),
            );
        }
        r
    }

    /// The Jacobian of [`Self::residuals`] at `p` in physical units (columns: globals, `t0`s,
    /// biases), from `forces` at `p` and central differences over the globals.
    pub fn jacobian(&self, p: &Point, forces: &[IntervalForces]) -> Result<DMatrix<f64>> {
        let offsets = self.offsets();
        let mut j = DMatrix::zeros(*offsets.last().unwrap(), self.unknowns());
        let columns = self.global_columns(p, forces)?;
        for (c, col) in columns.into_iter().enumerate() {
            for (i, block) in col.into_iter().enumerate() {
                for (k, v) in block.into_iter().enumerate() {
                    j[(offsets[i] + k, c)] = v;
                }
            }
        }
        let (g, n) = (self.fields.len(), self.trials.len());
        for (i, f) in forces.iter().enumerate() {
            for (k, s) in f.slope_t0.iter().enumerate() {
                j[(offsets[i] + k, g + i)] = *s;
                if self.fit_bias {
                    j[(offsets[i] + k, g + n + i)] = 1.0;
                }
            }
        }
        Ok(j)
    }

    /// For each global, each trial's block of its Jacobian column.
    fn global_columns(&self, p: &Point, forces: &[IntervalForces]) -> Result<Vec<Vec<Vec<f64>>>> {
        let tasks: Vec<(usize, usize)> = (0..self.fields.len())
            .flat_map(|c| (0..self.trials.len()).map(move |i| (c, i)))
            .collect();
        let blocks: Vec<Vec<f64>> = tasks
            .par_iter()
            .map(|&(c, i)| self.difference(p, &forces[i], c, i))
            .collect::<Result<_>>()?;
        let mut it = blocks.into_iter();
        Ok((0..self.fields.len())
            .map(|_| it.by_ref().take(self.trials.len()).collect())
            .collect())
    }

    /// Trial `i`'s derivative of its interval means by global `c`: central differences, or
    /// one-sided against `base` where a step would leave the bounds.
    fn difference(&self, p: &Point, base: &IntervalForces, c: usize, i: usize) -> Result<Vec<f64>> {
        let (lo, hi) = self.bounds[c];
        let x = p.globals[c];
        let h = DIFFERENCE_STEP * x.abs().max(1e-2 * (hi - lo));
        let at = |v: f64| -> Result<Vec<f64>> {
            let mut g = p.globals.clone();
            g[c] = v;
            Ok(self.trial_forces(i, &g, p.t0[i])?.mean_g)
        };
        let (up, down, span) = match (x + h <= hi, x - h >= lo) {
            (true, true) => (at(x + h)?, at(x - h)?, 2.0 * h),
            (true, false) => (at(x + h)?, base.mean_g.clone(), h),
            _ => (base.mean_g.clone(), at(x - h)?, h),
        };
        Ok(up.iter().zip(&down).map(|(a, b)| (a - b) / span).collect())
    }
}
