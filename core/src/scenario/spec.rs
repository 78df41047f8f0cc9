//! Scenario files (TOML): what to drop, into what, how, and for how long, as the file says it
//! ([`ScenarioSpec`] and its sections). Every field is checked when the scenario is built
//! ([`super::build`]); an error names the field, the value and the allowed range.

use serde::{Deserialize, Serialize};

use crate::declare::error::{Error, Result};
use crate::declare::parameters::{
    ATOL, BETA, BODY_LENGTH, DENSITY, DIAMETER, DURATION, GRAVITY, MAX_SAMPLES, MAX_STEP,
    MAX_VALUES, OUTPUT_INTERVAL, RTOL, SOLVER, SPEED,
};
use crate::model::fits::{FitOverrides, FitPolynomials, Fits};
use crate::paper::presets::Spring;
use crate::scenario::neck::NeckSpec;
use crate::scenario::per_link::PerLink;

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
    /// Bending (and torsion) stiffness of every link, N m/rad (rapier engine only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bending_stiffness: Option<f64>,
    /// Bending (and torsion) damping of every link, N m s/rad (rapier engine only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bending_damping: Option<f64>,
}

/// `[nose]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoseSpec {
    /// Cone half-angle (degrees), in [5, 85]: required.
    pub beta_deg: Option<f64>,
    /// Base diameter (m); the paper's 0.052 by default.
    #[serde(default = "default_diameter")]
    pub diameter: f64,
    /// Cylindrical body length behind the cone (m); 0.25 by default.
    #[serde(default = "default_body_length")]
    pub h_body: f64,
    /// Your own fit values, replacing the paper's polynomials (and a fit table's).
    #[serde(default)]
    pub fit: FitOverrides,
    /// A fit table in place of the paper's polynomials (`[nose.fit_polynomials]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_polynomials: Option<FitPolynomials>,
    /// A file holding a fit table (`nose.fit_table`), relative to the scenario file; read
    /// into [`Self::fit_polynomials`] when the scenario is read ([`super::fit_table`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_table: Option<String>,
    /// Cross-flow drag coefficient of the wetted nose (rapier engine only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cross_flow_drag: Option<f64>,
}

impl Default for NoseSpec {
    fn default() -> Self {
        NoseSpec {
            beta_deg: None,
            diameter: default_diameter(),
            h_body: default_body_length(),
            fit: FitOverrides::default(),
            fit_polynomials: None,
            fit_table: None,
            cross_flow_drag: None,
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
    /// Tilt of the axis from vertical (degrees; rapier engine only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tilt_deg: Option<f64>,
    /// Horizontal speed added at impact (m/s; rapier engine only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sideways_speed: Option<f64>,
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
    /// Most numbers a time series may hold, rows times columns ([`MAX_VALUES`]).
    #[serde(default = "default_max_values")]
    pub max_values: f64,
    /// rapier's time step of a drop in the scene (s; rapier engine only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rapier_dt: Option<f64>,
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
            max_values: default_max_values(),
            rapier_dt: None,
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
    SOLVER.default.to_string()
}
fn default_output_interval() -> f64 {
    OUTPUT_INTERVAL.default_value()
}
fn default_max_samples() -> f64 {
    MAX_SAMPLES.default_value()
}
fn default_max_values() -> f64 {
    MAX_VALUES.default_value()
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

/// The largest scenario or sweep file read (bytes). The TOML reader holds the whole document
/// as a tree of some 75 bytes for every byte of a long array (16 MiB of `masses` took 1.2 GB);
/// 8 MiB holds the longest chain ([`crate::parameters::MAX_SEGMENTS`] masses of 6 bytes) and
/// 10^5 sweep cases of a few fields, the most a sweep runs ([`super::sweep::MAX_SWEEP_RUNS`]),
/// and keeps the tree near 600 MB, within the 2 GiB any command may take.
pub const MAX_FILE_BYTES: usize = 8 << 20;

/// `text` (a scenario's, a sweep's) read into `T`: one line that says where the error is, the
/// field (`entry.speed`) and what is wrong. Text past [`MAX_FILE_BYTES`] is refused unread.
pub fn parse_toml<T: serde::de::DeserializeOwned>(text: &str) -> Result<T> {
    if text.len() > MAX_FILE_BYTES {
        return Err(Error::Parse(format!(
            "{} bytes, more than the {} MiB a scenario or sweep file may have (the reader holds the whole file in memory); split it",
            text.len(),
            MAX_FILE_BYTES >> 20
        )));
    }
    let de = toml::Deserializer::parse(text).map_err(|e| toml_error(text, e, None))?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let field = (path != "." && !path.is_empty()).then_some(path);
        toml_error(text, e.into_inner(), field.as_deref())
    })
}

/// The error of a table deserialised (not text parsed), on one line: its text names the field
/// (`in projectile.neck...`), and a table has no line and column to give.
pub(crate) fn table_error(e: toml::de::Error) -> Error {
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
}

/// A TOML error in one line: where it is in `text`, the field it is about, what is wrong.
pub(super) fn toml_error(text: &str, e: toml::de::Error, field: Option<&str>) -> Error {
    let message = e.message().trim().replace('\n', "; ");
    // A quoted key may hold a newline (`"a\nb" = 1`): the field is named escaped, on one line.
    let message = match field {
        Some(f) if !message.contains(f) => format!("{}: {message}", f.escape_debug()),
        _ => message,
    };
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
    /// Parse TOML text that comes from no file: a fit table it names (`nose.fit_table`)
    /// must be an absolute path ([`Self::from_file`] reads one relative to its file).
    pub fn from_toml(text: &str) -> Result<Self> {
        Self::from_toml_in(text, None)
    }

    /// Parse a TOML table (after a sweep set some of its fields).
    pub fn from_table(t: toml::Table) -> Result<Self> {
        // The error's text names the field (`in projectile.neck...`): kept, on one line.
        let mut spec = Self::deserialize(toml::Value::Table(t)).map_err(table_error)?;
        spec.read_fit_table(None)?;
        Ok(spec)
    }

    /// The fits this scenario's nose gets at `beta_deg`: its fit table's (the paper's when it
    /// has none) with its own `[nose.fit]` values in place, checked.
    pub fn fits(&self, beta_deg: f64) -> Result<Fits> {
        let n = &self.nose;
        Fits::from_table_with(beta_deg, n.fit_polynomials.as_ref(), &n.fit)
    }

    /// What the scenario asks that the model can do but a user should know: a fit table used
    /// outside the angles it was fitted on.
    pub fn warnings(&self) -> Vec<String> {
        let table = self.nose.fit_polynomials.as_ref();
        match (table, self.nose.beta_deg) {
            (Some(t), Some(beta)) => t.range_warning(beta).into_iter().collect(),
            _ => vec![],
        }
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
        Self::prototype(BETA.default_value(), Spring::Firm, SPEED.default_value())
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
}
