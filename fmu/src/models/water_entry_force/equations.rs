//! The equations of `WaterEntryForce`: the core's law, evaluated at the inputs.

use gannet_core::fits::Fits;
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;

use super::variables::{self, vr};
use crate::model::{Model, ModelInfo};
use crate::models::fmu_error;

#[derive(Clone)]
pub struct WaterEntryForce {
    info: std::sync::Arc<ModelInfo>,
    law: Option<WaterEntryLaw>,
}

impl Default for WaterEntryForce {
    fn default() -> Self {
        Self::new()
    }
}

impl WaterEntryForce {
    pub fn new() -> Self {
        WaterEntryForce {
            info: std::sync::Arc::new(variables::info()),
            law: None,
        }
    }

    /// The law for the current parameters (the paper's fits or the user's).
    pub fn law(v: &[f64]) -> Result<WaterEntryLaw, String> {
        let nose = Nose::new(v[vr::BETA], v[vr::D], v[vr::H_BODY]);
        nose.validate("nose").map_err(|e| fmu_error(&e))?;
        let fits = if v[vr::USE_PAPER_FIT] != 0.0 {
            Fits::paper(v[vr::BETA])
        } else {
            Fits {
                drag_coefficient: v[vr::C_DS],
                peak_depth_ratio: v[vr::LP_OVER_H],
                added_mass_coefficient: v[vr::K],
                decay: v[vr::TAU],
            }
        };
        WaterEntryLaw::new(nose, fits, Water { rho: v[vr::RHO], g: v[vr::G] }).map_err(|e| {
            let msg = fmu_error(&e);
            if v[vr::USE_PAPER_FIT] != 0.0 && msg.contains("C_ds") {
                format!("{msg}: the paper's fit at beta_deg = {} gives it; set use_paper_fit = false and your own values", v[vr::BETA])
            } else {
                msg
            }
        })
    }
}

impl Model for WaterEntryForce {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn initialize(
        &mut self,
        v: &mut [f64],
        _t0: f64,
        _tolerance: Option<f64>,
    ) -> Result<(), String> {
        self.law = Some(Self::law(v)?);
        Ok(())
    }

    fn evaluate(&mut self, v: &mut [f64], _t: f64) {
        let Some(law) = &self.law else { return };
        let f = law.evaluate(v[vr::DEPTH], v[vr::VELOCITY]);
        let inertia = f.added_mass * v[vr::ACCELERATION];
        v[vr::ADDED_MASS] = f.added_mass;
        v[vr::DM_DS] = f.dm_ds;
        v[vr::F_UNSTEADY] = f.unsteady;
        v[vr::F_DRAG] = f.drag;
        v[vr::F_BUOYANCY] = f.buoyancy;
        v[vr::F_HYDRO] = f.hydro;
        v[vr::F_ADDED_INERTIA] = inertia;
        v[vr::F_TOTAL] = f.hydro + inertia;
        v[vr::WETTED_AREA] = f.wetted_area;
        v[vr::SUBMERGED_VOLUME] = f.submerged_volume;
        v[vr::CD] = f.drag_coefficient;
        v[vr::PEAK_DEPTH] = law.peak_depth();
    }

    fn event_indicators(&mut self, _v: &[f64], _out: &mut [f64]) {}

    fn do_step(&mut self, _v: &mut [f64], _t: f64, _h: f64) -> Result<(), String> {
        // No states: the outputs follow the inputs, evaluated after the step.
        Ok(())
    }

    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }

    fn save(&self) -> serde_json::Value {
        serde_json::to_value(self.law).unwrap_or_default()
    }

    fn restore(&mut self, s: &serde_json::Value) -> Result<(), String> {
        self.law = serde_json::from_value(s.clone()).map_err(|e| e.to_string())?;
        Ok(())
    }
}
