//! The equations of `SegmentedProjectile`: the core's projectile, its right-hand side for model
//! exchange and its simulation for co-simulation.

use std::sync::Arc;

use gannet_core::chain::Chain;
use gannet_core::law::Water;
use gannet_core::nose::Nose;
use gannet_core::observe::Instant;
use gannet_core::parameters::SPEED;
use gannet_core::projectile::Projectile;
use gannet_core::simulate::{Entry, Simulation};

use super::design::{Design, co_simulation_tolerances};
use super::variables::{self, Vars};
use crate::model::{Model, ModelInfo, core_error, ignored};

#[derive(Clone)]
pub struct SegmentedProjectile {
    info: Arc<ModelInfo>,
    vars: Arc<Vars>,
    run: Run,
}

/// What changes during a run (and goes into an FMU state).
#[derive(Clone, Default, serde::Serialize, serde::Deserialize)]
struct Run {
    projectile: Option<Projectile>,
    /// Co-simulation only: the run, in its own time (0 at the start time).
    simulation: Option<Simulation>,
    start_time: f64,
    tolerance: Option<f64>,
}

impl SegmentedProjectile {
    /// The default FMU of `n` segments ([`Design::prototype`]).
    pub fn new(n: usize) -> Self {
        Self::with_design(&Design::prototype(n))
    }

    /// The FMU whose parameters start as `design`.
    pub fn with_design(design: &Design) -> Self {
        let (mut info, vars) = variables::declare(design);
        super::derivatives::declare_dependencies(&mut info, &vars);
        SegmentedProjectile {
            info: Arc::new(info),
            vars: Arc::new(vars),
            run: Run::default(),
        }
    }

    /// The masses the model uses: the prototype's for the cone and the springs, or the given.
    fn masses(&self, values: &[f64]) -> Result<Vec<f64>, String> {
        let x = &*self.vars;
        if values[x.use_prototype_masses] == 0.0 {
            return Ok(values[x.masses.clone()].to_vec());
        }
        gannet_core::presets::prototype_masses(values[x.beta], &values[x.stiffness.clone()])
            .map_err(|e| {
                format!(
                    "{}; or set use_prototype_masses = false and give the masses m[i]",
                    core_error(&self.info, &e)
                )
            })
    }

    fn build(&self, values: &[f64]) -> Result<Projectile, String> {
        let x = &*self.vars;
        let error = |e: gannet_core::Error| core_error(&self.info, &e);
        let nose = Nose::new(values[x.beta], values[x.diameter], values[x.body_length]);
        let water = Water {
            rho: values[x.density],
            g: values[x.gravity],
        };
        let law = x.fit.law(&self.info, values, nose, water)?;
        let chain = Chain {
            masses: self.masses(values)?,
            stiffness: values[x.stiffness.clone()].to_vec(),
            damping: values[x.damping.clone()].to_vec(),
        };
        Projectile::new(chain, law).map_err(error)
    }
}

impl Model for SegmentedProjectile {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn initialize(
        &mut self,
        values: &mut [f64],
        t0: f64,
        tolerance: Option<f64>,
    ) -> Result<Vec<String>, String> {
        let x = &*self.vars;
        let u0 = SPEED
            .check(values[x.speed])
            .map_err(|e| core_error(&self.info, &e))?;
        let p = self.build(values)?;
        values[x.states.clone()].copy_from_slice(&p.impact_state(u0));
        let mut warnings = vec![];
        if values[x.use_prototype_masses] != 0.0 {
            let used = p.chain().masses.clone();
            let why = format!(
                "use_prototype_masses = true takes the {} deg prototype's masses ({}); set use_prototype_masses = false to use m[i]",
                values[x.beta],
                used.iter()
                    .enumerate()
                    .map(|(i, m)| format!("m[{}] = {}", i + 1, gannet_core::quantity::number(*m)))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            let start = x.masses.start;
            warnings = ignored(
                &self.info,
                values,
                x.masses.clone(),
                |vr| used.get(vr - start).copied(),
                &why,
            );
        }
        warnings.extend(
            x.fit
                .ignored(&self.info, values, values[x.beta], p.law().fits()),
        );
        self.run = Run {
            projectile: Some(p),
            simulation: None,
            start_time: t0,
            tolerance,
        };
        Ok(warnings)
    }

    fn evaluate(&mut self, values: &mut [f64], t: f64) {
        let Some(p) = &self.run.projectile else {
            return;
        };
        let x = &*self.vars;
        // Parameters and states, then derivatives, then outputs: the declaration's order.
        let (head, tail) = values.split_at_mut(x.derivatives.start);
        let (dy, outputs) = tail.split_at_mut(x.derivatives.len());
        let y = &head[x.states.clone()];
        p.derivatives(y, dy);
        let at = Instant::new(p, head[x.speed], t - self.run.start_time, y, dy);
        for (vr, c) in &x.outputs {
            outputs[vr - x.derivatives.end] = c.value(&at);
        }
    }

    fn evaluate_derivatives(&mut self, values: &mut [f64], _t: f64) {
        let Some(p) = &self.run.projectile else {
            return;
        };
        let x = &*self.vars;
        let (head, tail) = values.split_at_mut(x.derivatives.start);
        p.derivatives(&head[x.states.clone()], &mut tail[..x.derivatives.len()]);
    }

    fn event_indicators(&mut self, values: &[f64], out: &mut [f64]) {
        let Some(p) = &self.run.projectile else {
            out.fill(1.0);
            return;
        };
        let depth = p.depth(&values[self.vars.states.clone()]);
        for (o, (_, level)) in out.iter_mut().zip(p.law().event_depths()) {
            *o = depth - level;
        }
    }

    fn do_step(&mut self, values: &mut [f64], t: f64, h: f64) -> Result<(), String> {
        let x = &*self.vars;
        let run = &mut self.run;
        let Some(p) = &run.projectile else {
            return Err("the model is not initialized".into());
        };
        if run.simulation.is_none() {
            let tol = co_simulation_tolerances(run.tolerance);
            let sim = Simulation::new(p.clone(), Entry::Speed(values[x.speed]), tol)
                .map_err(|e| core_error(&self.info, &e))?;
            run.simulation = Some(sim);
        }
        let sim = run.simulation.as_mut().expect("just set");
        sim.advance_to(t + h - run.start_time, None)
            .map_err(|e| e.to_string())?;
        values[x.states.clone()].copy_from_slice(sim.state());
        Ok(())
    }

    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }

    fn save(&self) -> serde_json::Value {
        serde_json::to_value(&self.run).unwrap_or_default()
    }

    fn restore(&mut self, s: &serde_json::Value) -> Result<(), String> {
        self.run = serde_json::from_value(s.clone()).map_err(|e| e.to_string())?;
        Ok(())
    }

    fn tangent(
        &mut self,
        values: &[f64],
        _t: f64,
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let p = self
            .run
            .projectile
            .as_ref()
            .ok_or("the model is not initialized")?;
        super::derivatives::tangent(p, &self.vars, values, seed, out)
    }
}
