//! The start values of a `SegmentedProjectile`, in one place: a [`Design`], from which the
//! declaration (`variables::declare`) takes every parameter's start value and the default
//! experiment.
//!
//! The packaged default is the paper's 60 deg firm prototype at 3.1 m/s ([`Design::prototype`]).
//! `gannet fmu --scenario FILE` packages a scenario's ([`Design::from_scenario`], through the
//! core's own [`ScenarioSpec::build`]) and ships it in the FMU as `resources/design.json`
//! ([`RESOURCE`]): the binary reads it at instantiation and declares the same variables with
//! the same start values, so that it recomputes the GUID of the description it was packaged
//! with (a design that does not give that GUID is refused). The host sets any parameter over
//! its start value, as for any FMU.

use std::path::Path;

use gannet_core::Result;
use gannet_core::chain::Chain;
use gannet_core::error::invalid;
use gannet_core::fits::{FitOverrides, Fits};
use gannet_core::law::Water;
use gannet_core::nose::Nose;
use gannet_core::parameters::{
    ATOL, BETA, BODY_LENGTH, DENSITY, DIAMETER, GRAVITY, MAX_SAMPLES, MAX_STEP, MAX_VALUES, SOLVER,
    SPEED,
};
use gannet_core::presets::{self, NECK_SEGMENT_MASS, PAPER_DAMPING, Spring};
use gannet_core::quantity::number;
use gannet_core::scenario::fit_table::read_capped;
use gannet_core::scenario::spec::MAX_FILE_BYTES;
use gannet_core::scenario::{RunSpec, ScenarioSpec};
use gannet_core::simulate::Entry;
use serde::{Deserialize, Serialize};

use crate::model::DefaultExperiment;
use crate::models::experiment::DEFAULT_EXPERIMENT;

/// The file of the FMU's `resources/` folder that holds a packaged design.
pub const RESOURCE: &str = "design.json";

/// Every start value of a `SegmentedProjectile`, and where they come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// The scenario file it was packaged from (its file name); `None` for the default.
    pub source: Option<String>,
    /// `beta_deg`, `d`, `h_body`.
    pub nose: Nose,
    /// `rho`, `g`.
    pub water: Water,
    /// `U0`.
    pub speed: f64,
    /// `m[i]`, `k[j]`, `c[j]`: the segment count N is its masses'.
    pub chain: Chain,
    pub use_prototype_masses: bool,
    /// `C_ds`, `Lp_over_h`, `k_added_mass`, `tau` with `use_paper_fit = false`; `None`: the
    /// paper's fits (`use_paper_fit = true`, the values starting as the paper's).
    pub fits: Option<Fits>,
    pub experiment: DefaultExperiment,
}

impl Design {
    /// The default: the paper's 60 deg firm prototype at 3.1 m/s for N = 2 (rigid for N = 1).
    /// For N > 2 the rear body and the nose are the prototype's, with N - 2 neck segments of
    /// 10 g between them and the firm spring and damper shared out in series (each link N - 1
    /// times stiffer). The masses are the prototype's (`use_prototype_masses = true`).
    pub fn prototype(n: usize) -> Design {
        let beta = BETA.default_value();
        let chain = if n == 1 {
            presets::prototype(beta, Spring::Rigid, PAPER_DAMPING)
        } else {
            let neck = NECK_SEGMENT_MASS * (n - 2) as f64;
            presets::neck(beta, Spring::Firm, PAPER_DAMPING, n, neck)
        };
        Design {
            source: None,
            nose: Nose::new(beta, DIAMETER.default_value(), BODY_LENGTH.default_value()),
            water: Water {
                rho: DENSITY.default_value(),
                g: GRAVITY.default_value(),
            },
            speed: SPEED.default_value(),
            chain: chain.expect("the default cone has a prototype"),
            use_prototype_masses: true,
            fits: None,
            experiment: DEFAULT_EXPERIMENT,
        }
    }

    /// The segment count N.
    pub fn segments(&self) -> usize {
        self.chain.masses.len()
    }

    /// The fit values' start values: the user's, or the paper's at the cone.
    pub fn fit_values(&self) -> Fits {
        self.fits.unwrap_or_else(|| Fits::paper(self.nose.beta_deg))
    }

    /// The design of a scenario, checked and built by the core ([`ScenarioSpec::build`]), from
    /// the file `source`; with the notes on what the FMU does not carry (solver settings that
    /// are the host's, or its co-simulation's own). Refuses what an FMU starting at impact
    /// cannot represent, naming the field.
    pub fn from_scenario(spec: &ScenarioSpec, source: &str) -> Result<(Design, Vec<String>)> {
        let s = spec.build()?;
        let law = s.projectile.law();
        let water = *law.water();
        let mut notes = vec![];
        let speed = match s.entry {
            Entry::Speed(u) => u,
            Entry::Height(h) => {
                let u = s.entry.impact_speed(water.g);
                if u <= 0.0 {
                    return Err(invalid(
                        "entry.height",
                        format!("{} m", number(h)),
                        format!(
                            "none with water.g = {}, where the nose never falls to the water; give entry.speed",
                            number(water.g)
                        ),
                    ));
                }
                notes.push(format!(
                    "entry.height = {} m is U0 = sqrt(2 g H) = {u:.4} m/s: the FMU starts at impact, not at release {:.4} s before",
                    number(h),
                    (2.0 * h / water.g).sqrt()
                ));
                u
            }
        };
        // Fits other than the paper's (overrides or a fit table) are carried as start values.
        let own_fits =
            spec.nose.fit != FitOverrides::default() || spec.nose.fit_polynomials.is_some();
        let fits = own_fits.then_some(*law.fits());
        let r = &spec.run;
        notes.extend(run_notes(r));
        let design = Design {
            source: Some(source.to_string()),
            nose: *law.nose(),
            water,
            speed,
            chain: s.projectile.chain().clone(),
            use_prototype_masses: false,
            fits,
            experiment: DefaultExperiment {
                start: 0.0,
                stop: r.duration,
                tolerance: r.rtol,
                step: r.output_interval,
            },
        };
        Ok((design, notes))
    }

    /// The design in `resources/` (a folder), if there is one there; an error naming the file if
    /// it cannot be read or is not a design.
    pub fn read(resources: &Path) -> std::result::Result<Option<Design>, String> {
        let path = resources.join(RESOURCE);
        // Read to a bound (the core's for scenario files, far above a design of the most
        // segments an FMU takes): a resource folder the host points at may hold anything.
        let text = match read_capped(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(format!("reading {}: {e}", path.display())),
        };
        if text.len() > MAX_FILE_BYTES {
            return Err(format!(
                "{} is larger than {} MiB, more than any design holds",
                path.display(),
                MAX_FILE_BYTES >> 20
            ));
        }
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| format!("{} is not a gannet design: {e}", path.display()))
    }

    /// As `resources/design.json` holds it.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a design serializes") + "\n"
    }
}

/// What the FMU's co-simulation takes for the tolerances, given the tolerance of
/// `fmi2SetupExperiment` (`None`: the core's defaults): that relative tolerance, an absolute one
/// 1000 times smaller, the core's largest step.
pub fn co_simulation_tolerances(rtol: Option<f64>) -> gannet_core::ode::Tolerances {
    let d = gannet_core::ode::Tolerances::default();
    rtol.map_or(d, |rtol| gannet_core::ode::Tolerances {
        rtol,
        atol: rtol * 1e-3,
        max_step: d.max_step,
    })
}

/// The notes on `[run]`'s settings that the FMU does not carry: an absolute tolerance or a
/// largest step other than its co-simulation's own, a solver other than `auto` (what its
/// co-simulation picks), a sample limit. In model exchange they are all the host's.
fn run_notes(r: &RunSpec) -> Vec<String> {
    let own = co_simulation_tolerances(Some(r.rtol));
    let default = RunSpec::default();
    let host = "in model exchange the host's integrator sets its own";
    let mut notes = vec![];
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    if !same(r.atol, own.atol) {
        notes.push(format!(
            "{} = {} is not in the FMU: its co-simulation takes tolerance / 1000 = {}; {host}",
            ATOL.key,
            number(r.atol),
            number(own.atol)
        ));
    }
    if !same(r.max_step, own.max_step) {
        notes.push(format!(
            "{} = {} s is not in the FMU: its co-simulation steps at most {} s; {host}",
            MAX_STEP.key,
            number(r.max_step),
            number(own.max_step)
        ));
    }
    if r.solver != default.solver {
        notes.push(format!(
            "{} = {} is not in the FMU: its co-simulation picks the solver as {} does; {host}",
            SOLVER.key, r.solver, default.solver
        ));
    }
    if r.max_samples != default.max_samples {
        notes.push(format!(
            "{} = {} is not in the FMU: how many samples to keep is the host's",
            MAX_SAMPLES.key,
            number(r.max_samples)
        ));
    }
    if r.max_values != default.max_values {
        notes.push(format!(
            "{} = {} is not in the FMU: how many samples to keep is the host's",
            MAX_VALUES.key,
            number(r.max_values)
        ));
    }
    notes
}
