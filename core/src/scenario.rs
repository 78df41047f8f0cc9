//! Scenario and sweep files (TOML): what to drop, into what, how, and for how long.
//!
//! Every field is checked; an error names the field, the value and the allowed range. A sweep
//! varies any field by its dotted path (`nose.beta_deg`, `projectile.spring`, `entry.speed`).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::chain::Chain;
use crate::error::{Error, Result, invalid};
use crate::fits::{FitOverrides, Fits};
use crate::law::{Water, WaterEntryLaw};
use crate::neck::NeckSpec;
use crate::nose::Nose;
use crate::ode::Tolerances;
use crate::parameters::{
    ATOL, BETA, BODY_LENGTH, DENSITY, DIAMETER, DURATION, GRAVITY, MAX_SAMPLES, MAX_STEP,
    OUTPUT_INTERVAL, RTOL,
};
use crate::presets::{self, PAPER_DAMPING, Spring};
use crate::projectile::Projectile;
use crate::quantity::number;
use crate::simulate::{Entry, RunOptions};

/// One number for every link, or one per link.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PerLink {
    All(f64),
    Each(Vec<f64>),
}

impl PerLink {
    fn expand(&self, links: usize) -> Vec<f64> {
        match self {
            PerLink::All(v) => vec![*v; links],
            PerLink::Each(v) => v.clone(),
        }
    }
}

/// `[projectile]`: a paper prototype (`spring`) or a custom chain (`masses`, rear first).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProjectileSpec {
    /// `rigid`, `firm`, `soft` or a stiffness in N/m: the paper's prototype for `nose.beta_deg`.
    pub spring: Option<String>,
    /// Segment masses (kg), rear body first, nose last: a custom projectile.
    pub masses: Option<Vec<f64>>,
    /// Link stiffness (N/m), one value or one per link (custom projectiles).
    pub stiffness: Option<PerLink>,
    /// Link damping (N s/m), one value or one per link; the paper's 10 N s/m for a prototype,
    /// 0 for a custom projectile.
    pub damping: Option<PerLink>,
    /// A neck described as a design (segments, masses, stiffness and damping profiles).
    pub neck: Option<NeckSpec>,
}

/// `[nose]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoseSpec {
    /// Cone half-angle (degrees), in (0, 90): required.
    pub beta_deg: Option<f64>,
    /// Base diameter (m); the paper's 0.052 by default.
    #[serde(default = "default_diameter")]
    pub diameter: f64,
    /// Cylindrical body length behind the cone (m); 0.25 by default.
    #[serde(default = "default_body_length")]
    pub h_body: f64,
    /// Your own fit values, replacing the paper's polynomials.
    #[serde(default)]
    pub fit: FitOverrides,
}

impl Default for NoseSpec {
    fn default() -> Self {
        NoseSpec {
            beta_deg: None,
            diameter: default_diameter(),
            h_body: default_body_length(),
            fit: FitOverrides::default(),
        }
    }
}

fn default_diameter() -> f64 {
    DIAMETER.default_value()
}
fn default_body_length() -> f64 {
    BODY_LENGTH.default_value()
}

/// `[water]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaterSpec {
    #[serde(default = "default_rho")]
    pub rho: f64,
    #[serde(default = "default_g")]
    pub g: f64,
}

impl Default for WaterSpec {
    fn default() -> Self {
        WaterSpec {
            rho: default_rho(),
            g: default_g(),
        }
    }
}
fn default_rho() -> f64 {
    DENSITY.default_value()
}
fn default_g() -> f64 {
    GRAVITY.default_value()
}

/// `[entry]`: exactly one of `speed` (m/s) and `height` (m).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EntrySpec {
    pub speed: Option<f64>,
    pub height: Option<f64>,
}

/// `[run]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSpec {
    /// Time simulated after impact (s); 0.1 by default.
    #[serde(default = "default_duration")]
    pub duration: f64,
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    #[serde(default = "default_atol")]
    pub atol: f64,
    #[serde(default = "default_max_step")]
    pub max_step: f64,
    /// Interval of the CSV time series (s).
    #[serde(default = "default_output_interval")]
    pub output_interval: f64,
    /// The integrator: `auto`, `explicit` or `implicit` (`run.solver`).
    #[serde(default = "default_solver")]
    pub solver: String,
    /// Most samples a time series may hold ([`MAX_SAMPLES`]).
    #[serde(default = "default_max_samples")]
    pub max_samples: f64,
}

impl Default for RunSpec {
    fn default() -> Self {
        RunSpec {
            duration: default_duration(),
            rtol: default_rtol(),
            atol: default_atol(),
            max_step: default_max_step(),
            output_interval: default_output_interval(),
            solver: default_solver(),
            max_samples: default_max_samples(),
        }
    }
}
fn default_duration() -> f64 {
    DURATION.default_value()
}
fn default_rtol() -> f64 {
    RTOL.default_value()
}
fn default_atol() -> f64 {
    ATOL.default_value()
}
fn default_max_step() -> f64 {
    MAX_STEP.default_value()
}
fn default_solver() -> String {
    crate::parameters::SOLVER.default.to_string()
}
fn default_output_interval() -> f64 {
    OUTPUT_INTERVAL.default_value()
}
fn default_max_samples() -> f64 {
    MAX_SAMPLES.default_value()
}

/// A whole scenario file. Every section may be left out and filled in later (by the CLI's
/// flags, say); [`ScenarioSpec::build`] asks for `nose.beta_deg` and the entry.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    #[serde(default)]
    pub projectile: ProjectileSpec,
    #[serde(default)]
    pub nose: NoseSpec,
    #[serde(default)]
    pub water: WaterSpec,
    #[serde(default)]
    pub entry: EntrySpec,
    #[serde(default)]
    pub run: RunSpec,
}

/// Where a scenario names the paper's spring (`rigid`, `firm`, `soft` or N/m).
pub const SPRING_KEY: &str = "projectile.spring";

/// A checked scenario, ready to run.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub projectile: Projectile,
    pub entry: Entry,
    pub run: RunOptions,
    pub output_interval: f64,
    /// Most samples a time series may hold ([`MAX_SAMPLES`]).
    pub max_samples: f64,
    /// The spring preset, when the projectile is a paper prototype.
    pub spring: Option<Spring>,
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
                    "at least {} s here: {} s of run / {} s is {} samples, above {} = {}; \
                     raise {} in the scenario's [run], or the interval, or shorten {}",
                    number(round3(span / (self.max_samples - 1.0).max(1.0))),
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
}

/// A TOML error in one line: where it is in `text` and what is wrong.
fn toml_error(text: &str, e: toml::de::Error) -> Error {
    let message = e.message().trim().replace('\n', "; ");
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            Error::Parse(format!("line {line}, column {column}: {message}"))
        }
        None => Error::Parse(message),
    }
}

impl ScenarioSpec {
    /// Parse TOML text.
    pub fn from_toml(text: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| toml_error(text, e))
    }

    /// Parse a TOML table (after a sweep set some of its fields).
    pub fn from_table(t: toml::Table) -> Result<Self> {
        // The error's text names the field (`in projectile.neck...`): kept, on one line.
        Self::deserialize(toml::Value::Table(t)).map_err(|e| {
            let lines: Vec<String> = e
                .to_string()
                .lines()
                .map(|l| l.trim().to_string())
                .collect();
            Error::Parse(
                lines
                    .into_iter()
                    .filter(|l| !l.is_empty())
                    .collect::<Vec<_>>()
                    .join("; "),
            )
        })
    }

    /// The paper's prototype of cone `beta_deg` with `spring`, hitting the water at `speed`.
    pub fn prototype(beta_deg: f64, spring: Spring, speed: f64) -> Self {
        let mut s = Self::default();
        s.nose.beta_deg = Some(beta_deg);
        s.projectile.spring = Some(spring.label());
        s.entry.speed = Some(speed);
        s
    }

    /// The paper's 60 deg nose with the firm spring at 3.1 m/s (its Fig. 5): what the CLI
    /// runs when neither a file nor a flag says otherwise.
    pub fn paper_default() -> Self {
        Self::prototype(
            BETA.default_value(),
            Spring::Firm,
            crate::parameters::SPEED.default_value(),
        )
    }

    /// The cone half-angle, which every scenario must give.
    pub fn beta_deg(&self) -> Result<f64> {
        self.nose.beta_deg.ok_or_else(|| {
            BETA.invalid(
                None,
                "missing",
                format!("{} (give it in [nose])", BETA.allowed()),
            )
        })
    }

    /// Check every field and build the projectile.
    pub fn build(&self) -> Result<Scenario> {
        let n = &self.nose;
        let beta = self.beta_deg()?;
        let nose = Nose::new(beta, n.diameter, n.h_body);
        nose.validate()?;
        let water = Water {
            rho: self.water.rho,
            g: self.water.g,
        };
        let law = WaterEntryLaw::new(nose, Fits::paper_with(beta, &n.fit), water)?;
        let (chain, spring) = self.chain(beta)?;
        let projectile = Projectile::new(chain, law)?;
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
            solver: crate::solver::SolverChoice::parse(&r.solver)?,
        };
        run.validate()?;
        OUTPUT_INTERVAL.check(r.output_interval)?;
        MAX_SAMPLES.check(r.max_samples)?;
        Ok(Scenario {
            projectile,
            entry,
            run,
            output_interval: r.output_interval,
            max_samples: r.max_samples,
            spring,
        })
    }

    fn chain(&self, beta_deg: f64) -> Result<(Chain, Option<Spring>)> {
        let p = &self.projectile;
        if let Some(neck) = &p.neck {
            let others = [
                ("projectile.spring", p.spring.is_some()),
                ("projectile.masses", p.masses.is_some()),
                ("projectile.stiffness", p.stiffness.is_some()),
                ("projectile.damping", p.damping.is_some()),
            ];
            if let Some((field, _)) = others.iter().find(|(_, given)| *given) {
                return Err(invalid(
                    *field,
                    "given with [projectile.neck]",
                    "absent: a neck design gives its own masses, stiffness and damping",
                ));
            }
            return Ok((neck.chain(beta_deg)?, None));
        }
        match (&p.masses, &p.spring) {
            (Some(_), Some(s)) => Err(invalid(
                "projectile.spring",
                format!("{s:?}"),
                "absent when projectile.masses is given (a custom projectile takes stiffness and damping)",
            )),
            (Some(masses), None) => {
                let links = masses.len().saturating_sub(1);
                let stiffness = match (&p.stiffness, links) {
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
                let damping = p
                    .damping
                    .as_ref()
                    .map_or(vec![0.0; links], |c| c.expand(links));
                let chain = Chain {
                    masses: masses.clone(),
                    stiffness,
                    damping,
                };
                chain.validate()?;
                Ok((chain, None))
            }
            (None, s) => {
                if p.stiffness.is_some() {
                    return Err(invalid(
                        "projectile.stiffness",
                        "given without projectile.masses",
                        "use projectile.spring = <N/m> for a prototype, or give masses",
                    ));
                }
                let spring = Spring::parse("projectile.spring", s.as_deref().unwrap_or("rigid"))?;
                let damping = match &p.damping {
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
                let chain = presets::prototype(beta_deg, spring, damping)?;
                Ok((chain, Some(spring)))
            }
        }
    }
}

/// `v` to three significant digits, for a message.
fn round3(v: f64) -> f64 {
    format!("{v:.2e}").parse().unwrap_or(v)
}

/// Set `path` (dotted, e.g. `nose.beta_deg`) in a TOML table, creating the tables on the way.
///
/// A number in the path indexes a list the table already holds (from 0): with
/// `stiffness_profile = [1, 1, 1]` in `[projectile.neck]`, `projectile.neck.stiffness_profile.2`
/// is its last weight.
pub fn set_path(table: &mut toml::Table, path: &str, value: toml::Value) -> Result<()> {
    let parts: Vec<&str> = path.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(invalid(
            "sweep key",
            format!("{path:?}"),
            "a dotted path such as nose.beta_deg",
        ));
    }
    let (last, parents) = parts.split_last().expect("split gives one part at least");
    // `at` is where the walk is, `done` the parts of the path it has walked.
    let mut at = table;
    for (i, p) in parents.iter().enumerate() {
        let done = parts[..=i].join(".");
        if parts[i + 1].parse::<usize>().is_ok() && !at.contains_key(*p) {
            return Err(invalid(
                "sweep key",
                format!("{path:?}"),
                format!("an index into a list the base gives: {done} = [..] in the base"),
            ));
        }
        let entry = at
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        if let toml::Value::Array(list) = entry {
            // The next part indexes the list; it must be the last.
            let rest = &parts[i + 1..];
            let len = list.len();
            let slot = rest[0]
                .parse::<usize>()
                .ok()
                .filter(|_| rest.len() == 1)
                .and_then(|j| list.get_mut(j))
                .ok_or_else(|| {
                    let allowed = match len {
                        0 => format!("{done} is an empty list: give its elements in the base"),
                        _ => format!("{done} is a list of {len}: {done}.0 .. {done}.{}", len - 1),
                    };
                    invalid("sweep key", format!("{path:?}"), allowed)
                })?;
            *slot = value;
            return Ok(());
        }
        at = match entry {
            toml::Value::Table(t) => t,
            other => {
                return Err(invalid(
                    "sweep key",
                    format!("{path:?}"),
                    format!(
                        "a path through tables or lists, but {done} is {other}: leave it out of the base or give it as a table"
                    ),
                ));
            }
        };
    }
    at.insert(last.to_string(), value);
    Ok(())
}

/// A sweep file: a base scenario and the fields to vary.
///
/// ```toml
/// [base]                      # a scenario, as in a scenario file
/// nose = { beta_deg = 60 }
/// entry = { speed = 3.1 }
///
/// [grid]                      # every combination
/// "nose.beta_deg" = [45, 60, 80]
/// "projectile.spring" = ["rigid", "firm", "soft"]
///
/// [[cases]]                   # and/or a list of single runs, each over the grid's base
/// "entry.speed" = 5.4
/// ```
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    #[serde(default)]
    pub base: toml::Table,
    #[serde(default)]
    pub grid: BTreeMap<String, Vec<toml::Value>>,
    #[serde(default)]
    pub cases: Vec<BTreeMap<String, toml::Value>>,
}

/// One run of a sweep: the values it set, and its scenario.
#[derive(Debug, Clone)]
pub struct SweepRun {
    pub settings: Vec<(String, toml::Value)>,
    pub scenario: Scenario,
}

/// The most runs a sweep may expand to: every run holds its scenario and metrics (a few kB)
/// until the sweep's CSV is written.
pub const MAX_SWEEP_RUNS: usize = 100_000;

impl SweepSpec {
    pub fn from_toml(text: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| toml_error(text, e))
    }

    /// How many runs [`Self::expand`] makes: the product of the grid's lengths, times the cases.
    pub fn run_count(&self) -> f64 {
        let grid: f64 = self.grid.values().map(|v| v.len() as f64).product();
        grid * self.cases.len().max(1) as f64
    }

    /// Every run: the grid's combinations (the base alone if there is no grid) followed by
    /// each case applied over them. Fails on the first invalid run, naming it.
    pub fn expand(&self) -> Result<Vec<SweepRun>> {
        let n = self.run_count();
        if n > MAX_SWEEP_RUNS as f64 {
            return Err(invalid(
                "sweep",
                format!("{n} runs"),
                format!("at most {MAX_SWEEP_RUNS} runs; split the grid into several sweeps"),
            ));
        }
        let mut combos: Vec<Vec<(String, toml::Value)>> = vec![vec![]];
        for (key, values) in &self.grid {
            if values.is_empty() {
                return Err(invalid(format!("grid.{key}"), "[]", "at least one value"));
            }
            combos = combos
                .into_iter()
                .flat_map(|c| {
                    values.iter().map(move |v| {
                        let mut c = c.clone();
                        c.push((key.clone(), v.clone()));
                        c
                    })
                })
                .collect();
        }
        if !self.cases.is_empty() {
            combos = combos
                .into_iter()
                .flat_map(|c| {
                    self.cases.iter().map(move |case| {
                        let mut c = c.clone();
                        c.extend(case.iter().map(|(k, v)| (k.clone(), v.clone())));
                        c
                    })
                })
                .collect();
        }
        combos
            .into_iter()
            .map(|settings| {
                let mut t = self.base.clone();
                for (k, v) in &settings {
                    set_path(&mut t, k, v.clone())?;
                }
                let label = settings
                    .iter()
                    .map(|(k, v)| format!("{k}={v}"))
                    .collect::<Vec<_>>()
                    .join(", ");
                let scenario = ScenarioSpec::from_table(t)
                    .and_then(|s| s.build())
                    .map_err(|e| {
                        let why = match e {
                            Error::Parse(m) => m,
                            other => other.to_string(),
                        };
                        Error::Parse(format!("run [{label}]: {why}"))
                    })?;
                Ok(SweepRun { settings, scenario })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3.1\n";

    fn err(text: &str) -> String {
        match ScenarioSpec::from_toml(text).and_then(|s| s.build()) {
            Ok(_) => panic!("accepted:\n{text}"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn a_minimal_scenario_is_the_rigid_prototype() {
        let s = ScenarioSpec::from_toml(BASE).unwrap().build().unwrap();
        assert_eq!(s.projectile.segments(), 1);
        assert_eq!(s.entry, Entry::Speed(3.1));
        assert_eq!(s.run.duration, 0.1);
    }

    #[test]
    fn a_custom_chain_broadcasts_its_links() {
        let s = ScenarioSpec::from_toml(&format!(
            "{BASE}[projectile]\nmasses = [0.5, 0.1, 0.1, 0.05]\nstiffness = 5000\ndamping = [1, 2, 3]\n"
        ))
        .unwrap()
        .build()
        .unwrap();
        let c = s.projectile.chain();
        assert_eq!(c.stiffness, vec![5000.0; 3]);
        assert_eq!(c.damping, vec![1.0, 2.0, 3.0]);
    }

    #[test]
    fn a_neck_design_builds_its_chain() {
        let s = ScenarioSpec::from_toml(&format!(
            "{BASE}[projectile.neck]\nsegments = 6\nmass = 0.04\nstiffness = 8160\ndamping = 10\n"
        ))
        .unwrap()
        .build()
        .unwrap();
        let want = presets::neck(60.0, Spring::Firm, 10.0, 6, 0.04).unwrap();
        assert_eq!(s.projectile.chain(), &want);
        let e = ScenarioSpec::from_toml(&format!(
            "{BASE}[projectile]\nspring = \"firm\"\n[projectile.neck]\nsegments = 3\nstiffness = 1\n"
        ))
        .unwrap()
        .build()
        .unwrap_err()
        .to_string();
        assert!(e.contains("projectile.spring") && e.contains("neck"), "{e}");
    }

    #[test]
    fn every_bad_field_is_named() {
        let cases = [
            (
                "[nose]\nbeta_deg = 95\n[entry]\nspeed = 3\n",
                &["nose.beta_deg", "95", "(0, 90)"][..],
            ),
            (
                "[nose]\nbeta_deg = 0\n[entry]\nspeed = 3\n",
                &["nose.beta_deg", "(0, 90)"],
            ),
            (
                "[nose]\nbeta_deg = 60\ndiameter = -0.05\n[entry]\nspeed = 3\n",
                &["nose.diameter", "-0.05", "> 0"],
            ),
            (
                "[nose]\nbeta_deg = nan\n[entry]\nspeed = 3\n",
                &["nose.beta_deg", "NaN"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = inf\n",
                &["entry.speed", "inf"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\nheight = 1\n",
                &["entry", "exactly one"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\n",
                &["entry", "exactly one"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[run]\nduration = 0\n",
                &["run.duration", "0", "> 0"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[run]\nduration = -1\n",
                &["run.duration", "-1"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nmasses = []\n",
                &["N >= 1"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nmasses = [1, -2]\nstiffness = 1\n",
                &["projectile.masses[1]", "-2", "> 0"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nmasses = [1, 2]\nstiffness = -1\n",
                &["projectile.stiffness[0]", "-1", ">= 0"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nmasses = [1, 2]\nstiffness = 1\ndamping = -3\n",
                &["projectile.damping[0]", "-3"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nspring = \"squishy\"\n",
                &["projectile.spring", "squishy"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nspring = \"firm\"\ndamping = -1\n",
                &["projectile.damping", "-1"],
            ),
            (
                "[nose]\nbeta_deg = 60\ncolour = 1\n[entry]\nspeed = 3\n",
                &["unknown field", "colour"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[nose.fit]\ndecay = -1\n",
                &["nose.fit.decay", "-1"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[water]\nrho = 0\n[entry]\nspeed = 3\n",
                &["water.rho", "0"],
            ),
            (
                "[nose]\nbeta_deg = 60\n[entry]\nheight = -1\n",
                &["entry.height", "-1"],
            ),
        ];
        for (text, needles) in cases {
            let e = err(text);
            for n in needles {
                assert!(
                    e.contains(n),
                    "error for\n{text}\nshould contain {n:?}: {e}"
                );
            }
        }
    }

    #[test]
    fn a_toml_error_is_one_line_with_its_place() {
        let e = err("[nose]\nbeta_deg = 60\nangle = 3\n[entry]\nspeed = 3\n");
        assert!(!e.contains('\n'), "{e}");
        assert!(e.contains("line 3, column 1") && e.contains("angle"), "{e}");
        let e = err("[nose\n");
        assert!(!e.contains('\n') && e.contains("line 1"), "{e}");
    }

    #[test]
    fn a_time_series_beyond_the_sample_limit_is_refused_with_the_way_out() {
        let s = ScenarioSpec::from_toml(&format!("{BASE}[run]\noutput_interval = 1e-9\n"))
            .unwrap()
            .build()
            .expect("the interval alone is fine: nothing is sampled until asked");
        let e = s.sample_count(s.output_interval).unwrap_err().to_string();
        for needle in [
            "run.output_interval",
            "1e-9",
            "run.max_samples = 1e7",
            "raise run.max_samples",
            "100000001 samples",
        ] {
            assert!(e.contains(needle), "{needle}: {e}");
        }
        assert_eq!(s.sample_count(1e-4).unwrap(), 1001);
        // From a height, the fall is sampled too.
        let s = ScenarioSpec::from_toml(
            "[nose]\nbeta_deg = 60\n[entry]\nheight = 0.5\n[run]\nmax_samples = 2000\n",
        )
        .unwrap()
        .build()
        .unwrap();
        let fall = (2.0 * 0.5 / 9.81f64).sqrt();
        assert!((s.span() - (fall + 0.1)).abs() < 1e-15);
        assert!(
            s.sample_count(1e-4)
                .unwrap_err()
                .to_string()
                .contains("= 2000")
        );
        assert!(err(&format!("{BASE}[run]\nmax_samples = 0\n")).contains("run.max_samples"));
    }

    #[test]
    fn set_path_reaches_the_neck_profiles_and_names_a_wrong_field() {
        let base = format!(
            "{BASE}[projectile.neck]\nsegments = 4\nmass = 0.03\nstiffness = 3000\ndamping = 10\ndamping_profile = [1, 1, 1]\n"
        );
        let set = |path: &str, v: f64| -> Result<Scenario> {
            let mut t: toml::Table = toml::from_str(&base).unwrap();
            set_path(&mut t, path, v.into())?;
            ScenarioSpec::from_table(t)?.build()
        };
        // A profile's ratio: the table is created.
        let s = set("projectile.neck.stiffness_profile.geometric", 2.0).unwrap();
        let k = &s.projectile.chain().stiffness;
        assert!((k[1] / k[0] - 2.0).abs() < 1e-12 && (k[2] / k[1] - 2.0).abs() < 1e-12);
        // One weight of a listed profile.
        let s = set("projectile.neck.damping_profile.2", 3.0).unwrap();
        let c = &s.projectile.chain().damping;
        assert!((c[2] / c[0] - 3.0).abs() < 1e-12 && c[0] == c[1], "{c:?}");
        // Wrong fields are named, with what is allowed.
        for (path, needles) in [
            (
                "projectile.neck.stiffness_profile.geometrc",
                &[
                    "geometrc",
                    "projectile.neck.stiffness_profile",
                    "{ geometric = r }",
                ][..],
            ),
            (
                "projectile.neck.damping_profile.3",
                &[
                    "projectile.neck.damping_profile is a list of 3",
                    "damping_profile.2",
                ],
            ),
            (
                "projectile.neck.damping_profile.first",
                &["projectile.neck.damping_profile.0"],
            ),
            (
                "projectile.neck.stiffness.ratio",
                &["projectile.neck.stiffness is 3000", "table"],
            ),
            (
                "projectile.neck.stifness",
                &["stifness", "stiffness_profile"],
            ),
            (
                "projectile.neck.stiffness_profile.1",
                &["projectile.neck.stiffness_profile = [..] in the base"],
            ),
        ] {
            let e = set(path, 1.5).unwrap_err().to_string();
            for n in needles {
                assert!(e.contains(n), "{path}: {e} should contain {n:?}");
            }
        }
        let mut t: toml::Table = toml::from_str("[projectile.neck]\nmass_profile = []\n").unwrap();
        let e = set_path(&mut t, "projectile.neck.mass_profile.0", 1.0.into())
            .unwrap_err()
            .to_string();
        assert!(e.contains("mass_profile is an empty list"), "{e}");
    }

    #[test]
    fn a_sweep_expands_its_grid_and_cases() {
        let s = SweepSpec::from_toml(
            "[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n\"nose.beta_deg\" = [45, 80]\n\"projectile.spring\" = [\"rigid\", \"firm\", \"soft\"]\n[[cases]]\n\"entry.speed\" = 2.2\n[[cases]]\n\"entry.speed\" = 5.4\n",
        )
        .unwrap();
        let runs = s.expand().unwrap();
        assert_eq!(runs.len(), 2 * 3 * 2);
        assert!(runs.iter().any(
            |r| r.scenario.entry == Entry::Speed(5.4) && r.scenario.projectile.segments() == 2
        ));
        let bad = SweepSpec::from_toml("[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n\"nose.beta_deg\" = [45, 120]\n").unwrap();
        let e = bad.expand().unwrap_err().to_string();
        assert!(
            e.contains("nose.beta_deg=120") && e.contains("(0, 90)"),
            "{e}"
        );
        let mut huge = SweepSpec::default();
        for k in ["nose.beta_deg", "entry.speed", "nose.h_body"] {
            huge.grid
                .insert(k.into(), vec![toml::Value::from(1.0); 100]);
        }
        let e = huge.expand().unwrap_err().to_string();
        assert!(
            e.contains("1000000 runs") && e.contains("at most 100000"),
            "{e}"
        );
    }
}
