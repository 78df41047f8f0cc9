//! What a calibration fits and how: the options of `gannet fit`.

use crate::nuisance::FREE_FALL;
use crate::parameters::{FreeParameter, appendix_a};

/// What to fit and how.
#[derive(Debug, Clone, PartialEq)]
pub struct FitOptions {
    /// The free parameters; `None`: the paper's appendix A set ([`appendix_a`]).
    pub free: Option<Vec<FreeParameter>>,
    /// Fields held at given values (`--fix`).
    pub fixed: Vec<(String, f64)>,
    /// The fit window relative to contact (s, `--window`); `None`: the default per trial.
    pub window: Option<(f64, f64)>,
    /// Free the bias of each trial (`--fit-bias`), instead of measuring it on the free fall.
    pub fit_bias: bool,
    /// Fit the free parameters; `false` (`--no-fit`) scores the scenario as it is, with only
    /// the nuisances fitted.
    pub fit_law: bool,
    /// Bootstrap resamples of the trials (`--bootstrap N`), 0 for none.
    pub bootstrap: usize,
    /// The bootstrap's seed.
    pub seed: u64,
    /// Where the bias is measured, relative to contact (s).
    pub free_fall: (f64, f64),
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            free: None,
            fixed: vec![],
            window: None,
            fit_bias: false,
            fit_law: true,
            bootstrap: 0,
            seed: 16,
            free_fall: FREE_FALL,
        }
    }
}

impl FitOptions {
    /// The free parameters this fit varies (none for `--no-fit`).
    pub fn free_parameters(&self) -> Vec<FreeParameter> {
        match (self.fit_law, &self.free) {
            (false, _) => vec![],
            (true, Some(f)) => f.clone(),
            (true, None) => appendix_a(),
        }
    }
}
