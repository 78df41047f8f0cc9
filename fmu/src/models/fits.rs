//! The fit switch and the four fit values both models declare (`use_paper_fit`, `C_ds`,
//! `Lp_over_h`, `k_added_mass`, `tau`): their declaration, the fits they give, and the warning
//! for a value set while the switch ignores it.

use gannet_core::fits::Fits;
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::parameters::{
    ADDED_MASS_COEFFICIENT, DECAY, DRAG_COEFFICIENT, PEAK_DEPTH_RATIO, USE_PAPER_FIT,
};

use crate::model::variables::{Declaration, Variable};
use crate::model::{ModelInfo, core_error, ignored};

/// The value references of the switch and the fit values.
#[derive(Debug, Clone)]
pub struct FitVars {
    pub use_paper_fit: usize,
    pub drag_coefficient: usize,
    pub peak_depth_ratio: usize,
    pub added_mass_coefficient: usize,
    pub decay: usize,
}

/// A fit value, used when `use_paper_fit = false`.
fn own_fit(q: &'static gannet_core::quantity::Quantity, start: f64) -> Variable {
    Variable::parameter(q).start(start).describe(format!(
        "{} (used when use_paper_fit = false)",
        q.description
    ))
}

impl FitVars {
    /// Declare the switch, starting at `paper`, and the four values, starting at `start`.
    pub fn declare(d: &mut Declaration, paper: bool, start: &Fits) -> Self {
        FitVars {
            use_paper_fit: d.add(Variable::switch(&USE_PAPER_FIT).start(f64::from(paper))),
            drag_coefficient: d.add(own_fit(&DRAG_COEFFICIENT, start.drag_coefficient)),
            peak_depth_ratio: d.add(own_fit(&PEAK_DEPTH_RATIO, start.peak_depth_ratio)),
            added_mass_coefficient: d.add(own_fit(
                &ADDED_MASS_COEFFICIENT,
                start.added_mass_coefficient,
            )),
            decay: d.add(own_fit(&DECAY, start.decay)),
        }
    }

    pub fn paper(&self, values: &[f64]) -> bool {
        values[self.use_paper_fit] != 0.0
    }

    /// The fits the values give: the paper's at `beta_deg`, or the four values.
    pub fn fits(&self, values: &[f64], beta_deg: f64) -> Fits {
        if self.paper(values) {
            return Fits::paper(beta_deg);
        }
        Fits {
            drag_coefficient: values[self.drag_coefficient],
            peak_depth_ratio: values[self.peak_depth_ratio],
            added_mass_coefficient: values[self.added_mass_coefficient],
            decay: values[self.decay],
        }
    }

    /// The law of `nose` in `water` with these fits; an error in the model's names, saying how
    /// to replace a paper fit out of its range.
    pub fn law(
        &self,
        info: &ModelInfo,
        values: &[f64],
        nose: Nose,
        water: Water,
    ) -> Result<WaterEntryLaw, String> {
        let beta = nose.beta_deg;
        let paper = self.paper(values);
        WaterEntryLaw::new(nose, self.fits(values, beta), water).map_err(|e| {
            let msg = core_error(info, &e);
            if paper && msg.contains("C_ds") {
                format!("{msg}: the paper's fit at beta_deg = {beta} gives it; set use_paper_fit = false and your own values")
            } else {
                msg
            }
        })
    }

    /// The warnings for fit values set while `use_paper_fit = true` takes the paper's `used` at
    /// `beta_deg`.
    pub fn ignored(
        &self,
        info: &ModelInfo,
        values: &[f64],
        beta_deg: f64,
        used: &Fits,
    ) -> Vec<String> {
        if !self.paper(values) {
            return vec![];
        }
        let paper = |vr: usize| {
            Some(match vr {
                v if v == self.drag_coefficient => used.drag_coefficient,
                v if v == self.peak_depth_ratio => used.peak_depth_ratio,
                v if v == self.added_mass_coefficient => used.added_mass_coefficient,
                _ => used.decay,
            })
        };
        let why = format!(
            "use_paper_fit = true takes the paper's fits at beta_deg = {beta_deg}; set use_paper_fit = false to use your own"
        );
        let fit = [
            self.drag_coefficient,
            self.peak_depth_ratio,
            self.added_mass_coefficient,
            self.decay,
        ];
        ignored(info, values, fit, paper, &why)
    }
}
