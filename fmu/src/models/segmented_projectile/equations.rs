//! The equations of `SegmentedProjectile`: the core's projectile, its right-hand side for model
//! exchange and its simulation for co-simulation.

use std::sync::Arc;

use gannet_core::chain::Chain;
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::ode::Tolerances;
use gannet_core::projectile::Projectile;
use gannet_core::simulate::{Entry, Simulation};

use super::variables::{self, D, G, H_BODY, Layout, RHO, U0, out};
use crate::model::{Model, ModelInfo};
use crate::models::fmu_error;

#[derive(Clone)]
pub struct SegmentedProjectile {
    info: Arc<ModelInfo>,
    layout: Layout,
    state: Dynamic,
}

/// What changes during a run (and goes into an FMU state).
#[derive(Clone, Default, serde::Serialize, serde::Deserialize)]
struct Dynamic {
    projectile: Option<Projectile>,
    /// Co-simulation only: the run, in its own time (0 at the start time).
    simulation: Option<Simulation>,
    start_time: f64,
    tolerance: Option<f64>,
}

impl SegmentedProjectile {
    pub fn new(n: usize) -> Self {
        SegmentedProjectile {
            info: Arc::new(variables::info(n)),
            layout: Layout::new(n),
            state: Dynamic::default(),
        }
    }

    pub fn layout(&self) -> Layout {
        self.layout
    }

    fn build(&self, v: &[f64]) -> Result<Projectile, String> {
        let l = self.layout;
        let n = l.segments;
        let law = WaterEntryLaw::paper(
            Nose::new(v[variables::BETA], v[D], v[H_BODY]),
            Water {
                rho: v[RHO],
                g: v[G],
            },
        )
        .map_err(|e| fmu_error(&e))?;
        let chain = Chain {
            masses: v[l.masses..l.masses + n].to_vec(),
            stiffness: v[l.stiffness..l.stiffness + n - 1].to_vec(),
            damping: v[l.damping..l.damping + n - 1].to_vec(),
        };
        Projectile::new(chain, law).map_err(|e| fmu_error(&e))
    }
}

impl Model for SegmentedProjectile {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn initialize(&mut self, v: &mut [f64], t0: f64, tolerance: Option<f64>) -> Result<(), String> {
        let u0 = v[U0];
        if !(u0.is_finite() && u0 > 0.0) {
            return Err(format!("U0 = {u0} is out of range: allowed > 0 m/s"));
        }
        let p = self.build(v)?;
        let l = self.layout;
        v[l.states..l.states + l.state_len()].copy_from_slice(&p.impact_state(u0));
        self.state = Dynamic {
            projectile: Some(p),
            simulation: None,
            start_time: t0,
            tolerance,
        };
        Ok(())
    }

    fn evaluate(&mut self, v: &mut [f64], _t: f64) {
        let Some(p) = &self.state.projectile else {
            return;
        };
        let l = self.layout;
        let n = l.segments;
        let len = l.state_len();
        let (head, tail) = v.split_at_mut(l.derivatives);
        let y = &head[l.states..l.states + len];
        let (dy, outs) = tail.split_at_mut(len);
        let f = p.derivatives(y, dy);
        let u0 = head[U0];
        let q = p.force_scale(u0);
        let e = p.energy(y);
        outs[out::S] = p.depth(y);
        outs[out::C_BODY] = p.body_force(dy) / q;
        outs[out::C_NOSE] = p.nose_force(y, dy) / q;
        outs[out::F_HYDRO] = f.hydro;
        outs[out::F_UNSTEADY] = f.unsteady;
        outs[out::F_DRAG] = f.drag;
        outs[out::F_BUOYANCY] = f.buoyancy;
        outs[out::ADDED_MASS] = f.added_mass;
        outs[out::E_KINETIC] = e.kinetic;
        outs[out::E_SPRING] = e.spring;
        outs[out::E_WATER] = e.water;
        outs[out::W_GRAVITY] = e.work_gravity;
        outs[out::LEDGER] = e.ledger_residual(p.initial_energy(u0));
        for i in 0..n {
            outs[out::F + i] = p.specific_force(dy, i);
        }
    }

    fn evaluate_derivatives(&mut self, v: &mut [f64], _t: f64) {
        let Some(p) = &self.state.projectile else {
            return;
        };
        let l = self.layout;
        let len = l.state_len();
        let (head, tail) = v.split_at_mut(l.derivatives);
        p.derivatives(&head[l.states..l.states + len], &mut tail[..len]);
    }

    fn event_indicators(&mut self, v: &[f64], out: &mut [f64]) {
        let Some(p) = &self.state.projectile else {
            out.fill(1.0);
            return;
        };
        let law = p.law();
        let s = v[self.layout.states + self.layout.segments - 1];
        for (o, level) in
            out.iter_mut()
                .zip([law.peak_depth(), law.cone_height(), law.full_depth()])
        {
            *o = s - level;
        }
    }

    fn do_step(&mut self, v: &mut [f64], t: f64, h: f64) -> Result<(), String> {
        let l = self.layout;
        let st = &mut self.state;
        let Some(p) = &st.projectile else {
            return Err("the model is not initialized".into());
        };
        if st.simulation.is_none() {
            let d = Tolerances::default();
            let tol = st.tolerance.map_or(d, |rtol| Tolerances {
                rtol,
                atol: rtol * 1e-3,
                max_step: d.max_step,
            });
            st.simulation = Some(
                Simulation::new(p.clone(), Entry::Speed(v[U0]), tol).map_err(|e| fmu_error(&e))?,
            );
        }
        let sim = st.simulation.as_mut().expect("just set");
        sim.advance_to(t + h - st.start_time, None)
            .map_err(|e| e.to_string())?;
        v[l.states..l.states + l.state_len()].copy_from_slice(sim.state());
        Ok(())
    }

    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }

    fn save(&self) -> serde_json::Value {
        serde_json::to_value(&self.state).unwrap_or_default()
    }

    fn restore(&mut self, s: &serde_json::Value) -> Result<(), String> {
        self.state = serde_json::from_value(s.clone()).map_err(|e| e.to_string())?;
        Ok(())
    }
}
