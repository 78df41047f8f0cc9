//! A scenario checked and built ([`Scenario`]): the projectile, its entry and the run, every
//! field in its declared range.

use crate::declare::error::{Result, invalid};
use crate::declare::parameters::{DURATION, MAX_SAMPLES, MAX_VALUES, OUTPUT_INTERVAL};
use crate::declare::quantity::number;
use crate::model::chain::Chain;
use crate::model::law::{Water, WaterEntryLaw};
use crate::model::nose::Nose;
use crate::model::projectile::Projectile;
use crate::paper::presets::{self, PAPER_DAMPING, Spring};
use crate::scenario::per_link::PerLink;
use crate::scenario::spec::{ProjectileSpec, ScenarioSpec};
use crate::scenario::three_d::{Engine, ThreeD};
use crate::simulate::entry::{Entry, RunOptions};
use crate::simulate::solver::SolverChoice;
use crate::solve::system::Tolerances;

/// A checked scenario, ready to run.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub projectile: Projectile,
    pub entry: Entry,
    pub run: RunOptions,
    pub output_interval: f64,
    /// Most samples a time series may hold ([`MAX_SAMPLES`]).
    pub max_samples: f64,
    /// Most numbers a time series may hold, rows times columns ([`MAX_VALUES`]).
    pub max_values: f64,
    /// The spring preset, when the projectile is a paper prototype.
    pub spring: Option<Spring>,
    /// What only a drop in the rapier scene takes (the defaults for the 1-D engine).
    pub three_d: ThreeD,
}

impl Scenario {
    /// The time a run covers (s): the fall from the release height, if any, and the
    /// `run.duration` after impact.
    pub fn span(&self) -> f64 {
        let g = self.projectile.law().water().g;
        let fall = match self.entry {
            Entry::Speed(_) => 0.0,
            Entry::Height(h) => (2.0 * h / g).sqrt(),
        };
        fall + self.run.duration
    }

    /// The number of samples of a time series every `every` seconds over [`Self::span`], if it
    /// is within `run.max_samples`; else the error that says the limit and how to change it.
    /// Checked before a run, so that nothing is computed or written for a refused request.
    pub fn sample_count(&self, every: f64) -> Result<usize> {
        OUTPUT_INTERVAL.check(every)?;
        let span = self.span();
        if !span.is_finite() {
            // A drop from a height without gravity: the run itself refuses it, naming water.g.
            return Ok(0);
        }
        let n = (span / every).floor() + 1.0;
        if n > self.max_samples {
            return Err(OUTPUT_INTERVAL.invalid(
                None,
                format!("{} s", number(every)),
                format!(
                    "more than {} s here: {} s of run / {} s is {} samples, above {} = {}; \
                     raise {} in the scenario's [run], or the interval, or shorten {}",
                    // n = floor(span / every) + 1 <= max exactly when every > span / max.
                    number(span / self.max_samples),
                    number(span),
                    number(every),
                    n as u64,
                    MAX_SAMPLES.key,
                    number(self.max_samples),
                    MAX_SAMPLES.key,
                    DURATION.key
                ),
            ));
        }
        Ok(n as usize)
    }

    /// The number of rows of a time series of `columns` columns every `every` seconds
    /// ([`Self::sample_count`]), if its rows times columns are within `run.max_values`; else
    /// the error that says the size and how to change it, before any run.
    pub fn table_rows(&self, every: f64, columns: usize) -> Result<usize> {
        let n = self.sample_count(every)?;
        let values = n as f64 * columns as f64;
        if values > self.max_values {
            return Err(MAX_VALUES.invalid(
                None,
                number(self.max_values),
                format!(
                    "at least {}, the numbers of this series ({n} samples of {columns} columns); \
                     raise {} in the scenario's [run], or coarsen {}, or shorten {}",
                    number(values),
                    MAX_VALUES.key,
                    OUTPUT_INTERVAL.key,
                    DURATION.key
                ),
            ));
        }
        Ok(n)
    }
}

impl ScenarioSpec {
    /// Check every field and build the projectile, for the core's 1-D model: a field only a
    /// drop in the rapier scene takes ([`ThreeD`]) must be absent or its default.
    pub fn build(&self) -> Result<Scenario> {
        self.build_for(Engine::OneD)
    }

    /// [`Self::build`] for the `engine` a sweep drops it with: the rapier scene takes the 3-D
    /// fields too.
    pub fn build_for(&self, engine: Engine) -> Result<Scenario> {
        let n = &self.nose;
        let beta = self.beta_deg()?;
        let nose = Nose::new(beta, n.diameter, n.h_body);
        nose.validate()?;
        let three_d = self.three_d(engine, beta)?;
        let water = Water {
            rho: self.water.rho,
            g: self.water.g,
        };
        let law = WaterEntryLaw::new(nose, self.fits(beta)?, water)?;
        let (chain, spring) = self.chain(beta)?;
        let projectile = Projectile::new(chain, law)?;
        three_d.check_links(projectile.segments())?;
        let entry = match (self.entry.speed, self.entry.height) {
            (Some(u), None) => Entry::Speed(u),
            (None, Some(h)) => Entry::Height(h),
            (s, h) => {
                let given = match (s, h) {
                    (Some(s), Some(h)) => format!("both speed = {s} and height = {h}"),
                    _ => "neither speed nor height".to_string(),
                };
                return Err(invalid(
                    "entry",
                    given,
                    "exactly one of entry.speed (m/s) and entry.height (m)",
                ));
            }
        };
        entry.validate()?;
        let r = &self.run;
        let run = RunOptions {
            duration: r.duration,
            tolerances: Tolerances {
                rtol: r.rtol,
                atol: r.atol,
                max_step: r.max_step,
            },
            solver: SolverChoice::parse(&r.solver)?,
        };
        run.validate()?;
        OUTPUT_INTERVAL.check(r.output_interval)?;
        MAX_SAMPLES.check(r.max_samples)?;
        MAX_VALUES.check(r.max_values)?;
        Ok(Scenario {
            projectile,
            entry,
            run,
            output_interval: r.output_interval,
            max_samples: r.max_samples,
            max_values: r.max_values,
            spring,
            three_d,
        })
    }

    /// The chain `[projectile]` describes for a nose of `beta_deg`, and the paper's spring when
    /// it is a prototype.
    fn chain(&self, beta_deg: f64) -> Result<(Chain, Option<Spring>)> {
        let p = &self.projectile;
        if let Some(neck) = &p.neck {
            p.only_the_neck()?;
            return Ok((neck.chain(beta_deg)?, None));
        }
        match (&p.masses, &p.spring) {
            (Some(_), Some(s)) => Err(invalid(
                "projectile.spring",
                format!("{s:?}"),
                "absent when projectile.masses is given (a custom projectile takes stiffness and damping)",
            )),
            (Some(masses), None) => Ok((p.custom_chain(masses)?, None)),
            (None, s) => {
                let (chain, spring) = p.prototype_chain(s.as_deref(), beta_deg)?;
                Ok((chain, Some(spring)))
            }
        }
    }
}

impl ProjectileSpec {
    /// With `[projectile.neck]`, none of the fields a neck design gives itself.
    fn only_the_neck(&self) -> Result<()> {
        let others = [
            ("projectile.spring", self.spring.is_some()),
            ("projectile.masses", self.masses.is_some()),
            ("projectile.stiffness", self.stiffness.is_some()),
            ("projectile.damping", self.damping.is_some()),
        ];
        match others.iter().find(|(_, given)| *given) {
            Some((field, _)) => Err(invalid(
                *field,
                "given with [projectile.neck]",
                "absent: a neck design gives its own masses, stiffness and damping",
            )),
            None => Ok(()),
        }
    }

    /// A custom chain of `masses` (rear first) with the links' stiffness and damping given
    /// (one value for every link, or one per link; no damping by default).
    fn custom_chain(&self, masses: &[f64]) -> Result<Chain> {
        let links = masses.len().saturating_sub(1);
        let stiffness = match (&self.stiffness, links) {
            (_, 0) => vec![],
            (Some(k), _) => k.expand(links),
            (None, _) => {
                return Err(invalid(
                    "projectile.stiffness",
                    "missing",
                    format!("N - 1 = {links} values in N/m (or one for every link)"),
                ));
            }
        };
        let damping = self
            .damping
            .as_ref()
            .map_or(vec![0.0; links], |c| c.expand(links));
        let chain = Chain {
            masses: masses.to_vec(),
            stiffness,
            damping,
        };
        chain.validate()?;
        Ok(chain)
    }

    /// The paper's prototype for `beta_deg` with the spring `spring` names (rigid if none) and
    /// one damper (the paper's by default).
    fn prototype_chain(&self, spring: Option<&str>, beta_deg: f64) -> Result<(Chain, Spring)> {
        if self.stiffness.is_some() {
            return Err(invalid(
                "projectile.stiffness",
                "given without projectile.masses",
                "use projectile.spring = <N/m> for a prototype, or give masses",
            ));
        }
        let spring = Spring::parse("projectile.spring", spring.unwrap_or("rigid"))?;
        let damping = match &self.damping {
            None => PAPER_DAMPING,
            Some(PerLink::All(c)) => *c,
            Some(PerLink::Each(c)) if c.len() == 1 => c[0],
            Some(PerLink::Each(c)) => {
                return Err(invalid(
                    "projectile.damping",
                    format!("{} values", c.len()),
                    "one value (N s/m) for a two-segment prototype",
                ));
            }
        };
        Ok((presets::prototype(beta_deg, spring, damping)?, spring))
    }
}
