//! The variables FMI 3.0 adds beyond a model's own, with value references after the model's
//! variables: the independent variable `time`, then one local variable per event indicator
//! (FMI 3.0 names event indicators by variable). The 3.0 description declares them and the
//! FMI 3.0 getters answer them.

use super::info::ModelInfo;

/// The value reference of the independent variable `time`.
pub fn time_vr(info: &ModelInfo) -> usize {
    info.variables.len()
}

/// The value reference of event indicator `k` (from 0).
pub fn indicator_vr(info: &ModelInfo, k: usize) -> usize {
    info.variables.len() + 1 + k
}

/// What an FMI 3.0 value reference beyond the model's variables stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extra {
    /// The independent variable.
    Time,
    /// Event indicator `k` (from 0).
    Indicator(usize),
}

/// The extra variable behind `vr`, if it is one.
pub fn extra(info: &ModelInfo, vr: usize) -> Option<Extra> {
    let n = info.variables.len();
    if vr == n {
        Some(Extra::Time)
    } else if vr > n && vr <= n + info.event_indicators {
        Some(Extra::Indicator(vr - n - 1))
    } else {
        None
    }
}
