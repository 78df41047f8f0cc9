//! The report of a fit, serialisable to `fit.json`.
//!
//! Schema: `params` keyed by the dotted scenario field (`value`, `stderr`, `stderr_cluster`,
//! `ci95` as `[low, high]`, ...), `correlation` (`fields`, `matrix`), `rms_g` over all samples
//! of all trials in the fit window, `evaluations`, and `trials` (per trial `file`, `variable`,
//! `rms_g`, `t0_s` the record's time at which the model's contact happens, `bias_g` the
//! record's free-fall reading that is subtracted, `peak_data_g` and `peak_model_g`, the largest
//! bias-free reading and model value in the window).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// One free parameter's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParamReport {
    /// The fitted value.
    pub value: f64,
    /// Classical standard error, `s^2 (J^T J)^-1` (null if undetermined).
    pub stderr: Option<f64>,
    /// Cluster-robust standard error, trials as clusters.
    pub stderr_cluster: Option<f64>,
    /// The 95 % interval `[low, high]`: the bootstrap's percentiles when one ran, else the
    /// value +- 1.96 cluster-robust standard errors (see `ci95_method`).
    pub ci95: [Option<f64>; 2],
    /// Where the fit started.
    pub initial: f64,
    /// The bounds.
    pub lower: f64,
    /// The bounds.
    pub upper: f64,
    /// Whether the value lies on a bound (then its errors mean little).
    pub at_bound: bool,
    /// The paper's polynomial value (appendix A), for the law's four fit fields.
    pub paper: Option<f64>,
}

/// A correlation matrix with the fields of its rows and columns.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Correlation {
    /// The fields, in the matrix's order.
    pub fields: Vec<String>,
    /// `matrix[a][b]`, the correlation of `fields[a]` and `fields[b]` (null if undetermined).
    pub matrix: Vec<Vec<Option<f64>>>,
}

/// One trial's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialReport {
    /// The record's file, as the experiment names it.
    pub file: String,
    /// The MAT-file's matrix, if any.
    pub variable: Option<String>,
    /// The trial's own scenario settings (dotted keys).
    pub settings: BTreeMap<String, serde_json::Value>,
    /// RMS residual (g) over the trial's samples in the window.
    pub rms_g: f64,
    /// The record's time at which the model's contact happens (s).
    pub t0_s: f64,
    /// The contact time detected on the record's slam (s), where the fit started; `t0_s` stays
    /// within 3 ms of it.
    pub t0_detected_s: f64,
    /// Its standard error (s), classical.
    pub t0_stderr_s: Option<f64>,
    /// The record's free-fall reading that is subtracted (g).
    pub bias_g: f64,
    /// Whether the bias was fitted rather than measured.
    pub bias_fitted: bool,
    /// The largest bias-free reading in the window (g).
    pub peak_data_g: f64,
    /// The largest model value in the window (g).
    pub peak_model_g: f64,
    /// Samples compared.
    pub samples: usize,
    /// The fit window on the record's clock (s): `[t0 + from, t0 + to]`.
    pub window_s: [f64; 2],
}

/// The bootstrap's summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BootstrapReport {
    /// Resamples asked for.
    pub resamples: usize,
    /// Resamples whose refit failed (left out of the intervals).
    pub failed: usize,
}

/// The whole report: `fit.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// The experiment file.
    pub experiment: String,
    /// Whether the law's parameters were fitted (false for `--no-fit`: only the nuisances).
    pub fitted: bool,
    /// The free parameters, keyed by the dotted scenario field.
    pub params: BTreeMap<String, ParamReport>,
    /// Fields held fixed, with their values (the law's four fit values among them).
    pub fixed: BTreeMap<String, f64>,
    /// The paper's values (appendix A, at the first trial's cone) of the law's four fit fields,
    /// free or fixed.
    pub paper: BTreeMap<String, f64>,
    /// Correlation of the free parameters, from the classical covariance.
    pub correlation: Correlation,
    /// The same from the cluster-robust covariance.
    pub correlation_cluster: Correlation,
    /// RMS residual (g) over all samples of all trials in the fit window.
    pub rms_g: f64,
    /// Samples compared, all trials.
    pub samples: usize,
    /// Residual evaluations of the whole model (every trial once each), the Jacobians'
    /// difference runs counted as evaluations too (one per global per side).
    pub evaluations: usize,
    /// Runs of the core (one trial each), all included.
    pub runs: usize,
    /// The optimiser's residual evaluations alone (each one run per trial).
    pub residual_evaluations: usize,
    /// Why the optimiser stopped.
    pub termination: String,
    /// Whether it converged.
    pub converged: bool,
    /// `"measured on the free fall"` or `"fitted"`.
    pub bias: String,
    /// How `ci95` was made.
    pub ci95_method: String,
    /// The bootstrap, if one ran.
    pub bootstrap: Option<BootstrapReport>,
    /// What a reader should know (a free bias, a parameter on a bound, no convergence).
    pub warnings: Vec<String>,
    /// Wall time of the whole calibration (s).
    pub wall_time_s: f64,
    /// Per trial.
    pub trials: Vec<TrialReport>,
}

impl FitReport {
    /// The report as pretty JSON (NaN and infinities as null).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a report serialises")
    }

    /// The RMS residual (g) of the trials grouped by their value of setting `key` (say
    /// `entry.height`), with each group's sample count, in order of first appearance; trials
    /// without the setting are grouped under null.
    pub fn rms_by_setting(&self, key: &str) -> Vec<(serde_json::Value, f64, usize)> {
        self.group_by(|t| t.settings.get(key).cloned().unwrap_or_default())
            .into_iter()
            .map(|g| (g.key, g.rms_g, g.samples))
            .collect()
    }

    /// The trials grouped by all their settings at once (the trials of one drop height, when
    /// the height is all that differs), in order of first appearance.
    pub fn settings_groups(&self) -> Vec<TrialGroup<BTreeMap<String, serde_json::Value>>> {
        self.group_by(|t| t.settings.clone())
    }

    /// The trials grouped by `key_of`, each group's RMS pooled over its samples.
    fn group_by<K: PartialEq>(&self, key_of: impl Fn(&TrialReport) -> K) -> Vec<TrialGroup<K>> {
        let mut groups: Vec<TrialGroup<K>> = vec![];
        for (i, t) in self.trials.iter().enumerate() {
            let key = key_of(t);
            let sq = t.rms_g * t.rms_g * t.samples as f64;
            match groups.iter_mut().find(|g| g.key == key) {
                Some(g) => {
                    g.trials.push(i);
                    g.rms_g += sq;
                    g.samples += t.samples;
                }
                None => groups.push(TrialGroup {
                    key,
                    trials: vec![i],
                    rms_g: sq,
                    samples: t.samples,
                }),
            }
        }
        for g in &mut groups {
            g.rms_g = (g.rms_g / g.samples.max(1) as f64).sqrt();
        }
        groups
    }
}

/// Trials that share a key (a setting's value, or all their settings).
#[derive(Debug, Clone, PartialEq)]
pub struct TrialGroup<K> {
    /// What they share.
    pub key: K,
    /// Their indices in [`FitReport::trials`].
    pub trials: Vec<usize>,
    /// Their RMS residual (g), over all their samples.
    pub rms_g: f64,
    /// Their samples.
    pub samples: usize,
}

/// `Some(v)` for a finite `v`.
pub fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}
