//! The equations of `WaterEntryForce`: the core's law, evaluated at the inputs.

use std::sync::Arc;

use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;

use super::variables::{self, Vars};
use crate::model::{Model, ModelInfo};

#[derive(Clone)]
pub struct WaterEntryForce {
    info: Arc<ModelInfo>,
    vars: Arc<Vars>,
    law: Option<WaterEntryLaw>,
}

impl Default for WaterEntryForce {
    fn default() -> Self {
        Self::new()
    }
}

impl WaterEntryForce {
    pub fn new() -> Self {
        let (mut info, vars) = variables::declare();
        super::derivatives::declare_dependencies(&mut info, &vars);
        WaterEntryForce {
            info: Arc::new(info),
            vars: Arc::new(vars),
            law: None,
        }
    }

    /// The law for the current parameters (the paper's fits or the user's).
    fn law(&self, values: &[f64]) -> Result<WaterEntryLaw, String> {
        let x = &*self.vars;
        let nose = Nose::new(values[x.beta], values[x.diameter], values[x.body_length]);
        let water = Water {
            rho: values[x.density],
            g: values[x.gravity],
        };
        x.fit.law(&self.info, values, nose, water)
    }
}

impl Model for WaterEntryForce {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn initialize(
        &mut self,
        values: &mut [f64],
        _t0: f64,
        _tolerance: Option<f64>,
    ) -> Result<Vec<String>, String> {
        let law = self.law(values)?;
        self.law = Some(law);
        let x = &*self.vars;
        Ok(x.fit
            .ignored(&self.info, values, values[x.beta], law.fits()))
    }

    fn evaluate(&mut self, values: &mut [f64], _t: f64) {
        // In initialization mode the law follows the parameters set so far.
        let law = match &self.law {
            Some(l) => *l,
            None => match self.law(values) {
                Ok(l) => l,
                Err(_) => return,
            },
        };
        let law = &law;
        let x = &*self.vars;
        let f = law.evaluate(values[x.depth], values[x.velocity]);
        for &(vr, out) in &x.law {
            values[vr] = (out.value)(&f);
        }
        let inertia = f.added_inertia(values[x.acceleration]);
        values[x.added_inertia] = inertia;
        values[x.total] = f.hydro + inertia;
        values[x.peak_depth] = law.peak_depth();
    }

    fn event_indicators(&mut self, _values: &[f64], _out: &mut [f64]) {}

    fn do_step(&mut self, _values: &mut [f64], _t: f64, _h: f64) -> Result<(), String> {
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

    fn tangent(
        &mut self,
        values: &[f64],
        _t: f64,
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let law = self.law.as_ref().ok_or("the model is not initialized")?;
        super::derivatives::tangent(law, &self.vars, values, seed, out);
        Ok(())
    }
}
