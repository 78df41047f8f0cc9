//! Record against model for one trial, for plots: what the fit compared, and the model's
//! instantaneous reading on a fine grid.

use serde::Serialize;

use crate::calibrate::Calibration;
use crate::error::Result;

/// One trial's record and model around contact (times relative to the model's contact).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trace {
    /// The trial's file (and matrix).
    pub name: String,
    /// Each compared sample's interval start (s, 0 at contact).
    pub time_s: Vec<f64>,
    /// The reading less its bias (g).
    pub data_g: Vec<f64>,
    /// The model's mean over the sample interval (g).
    pub model_g: Vec<f64>,
    /// `model - data` (g).
    pub residual_g: Vec<f64>,
    /// A fine grid (s, 0 at contact) over the window.
    pub fine_time_s: Vec<f64>,
    /// The model's instantaneous specific force on it (g).
    pub fine_model_g: Vec<f64>,
}

impl Calibration {
    /// Trial `i`'s trace, the fine curve at `fine` points.
    pub fn trace(&self, i: usize, fine: usize) -> Result<Trace> {
        let p = &self.problem;
        let t = &p.trials[i];
        let (t0, bias) = (self.point.t0[i], self.point.bias[i]);
        let scenario = t.model.scenario(&p.fields, &self.point.globals)?;
        let ends = t.interval_ends(t0);
        let forces = t.model.interval_forces(&scenario, &ends)?;
        let data_g: Vec<f64> = t.data().iter().map(|d| d - bias).collect();
        let residual_g = forces
            .mean_g
            .iter()
            .zip(&data_g)
            .map(|(m, d)| m - d)
            .collect();
        let (a, b) = t.window;
        let n = fine.max(2);
        let fine_time_s: Vec<f64> = (0..n)
            .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
            .collect();
        let fine_model_g = t.model.specific_force_g(&scenario, &fine_time_s)?;
        let var = t
            .variable
            .as_ref()
            .map_or(String::new(), |v| format!(":{v}"));
        Ok(Trace {
            name: format!("{}{var}", t.file),
            time_s: ends[..ends.len() - 1].to_vec(),
            data_g,
            model_g: forces.mean_g,
            residual_g,
            fine_time_s,
            fine_model_g,
        })
    }
}
