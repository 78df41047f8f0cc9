//! The default experiment the models declare.

use crate::model::DefaultExperiment;

/// The default experiment of both models: the paper's 0.1 s impulse window at the core's
/// tolerance, output every 100 us. fmpy samples at most 1000 points by default (it doubles a
/// co-simulation's stepSize until they fit, and gives model exchange 10^(round(log10 stop) - 3)
/// s), so 1e-4 s is what both of its interfaces use.
pub const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start: 0.0,
    stop: 0.1,
    tolerance: 1e-7,
    step: 1e-4,
};
