//! Flags that describe one drop, turned into a scenario through the same checks as a file; an
//! error about a field a flag set names the flag ([`super::flags`]).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use gannet_core::scenario::{PerLink, Scenario, ScenarioSpec};

use super::flags::{self, name_the_flag};

/// The projectile, the entry and the run, from flags and/or a scenario file.
#[derive(Debug, Clone, Args)]
pub struct DropArgs {
    /// Scenario file (TOML); the flags below override its fields.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Cone half-angle beta in degrees, in [5, 85] [default: 60]. Paper prototypes exist for
    /// 10..80 deg; between the paper's angles the cone mass is interpolated.
    #[arg(long, value_name = "DEG", allow_negative_numbers = true, value_parser = flags::number)]
    pub cone: Option<f64>,
    /// rigid, firm (8.16 N/mm), soft (1.74 N/mm) or a stiffness in N/m [default: firm].
    #[arg(
        long,
        value_name = "rigid|firm|soft|N/m",
        allow_negative_numbers = true
    )]
    pub spring: Option<String>,
    /// Damper between nose and body, N s/m [default: 10, the paper's].
    #[arg(long, value_name = "N s/m", allow_negative_numbers = true, value_parser = flags::number)]
    pub damping: Option<f64>,
    /// Impact speed U0, m/s [default: 3.1].
    #[arg(
        long,
        value_name = "m/s",
        conflicts_with = "height",
        allow_negative_numbers = true,
        value_parser = flags::number
    )]
    pub speed: Option<f64>,
    /// Drop height of the nose tip above the water, m (U0 = sqrt(2 g H)).
    #[arg(long, value_name = "m", allow_negative_numbers = true, value_parser = flags::number)]
    pub height: Option<f64>,
    /// Simulated time after impact, s [default: 0.1].
    #[arg(long, value_name = "s", allow_negative_numbers = true, value_parser = flags::number)]
    pub duration: Option<f64>,
}

/// The scenario file `f`, parsed (not yet checked: [`ScenarioSpec::build`] does that); an error
/// names the file.
pub fn read_scenario(f: &Path) -> Result<ScenarioSpec> {
    let text = crate::output::paths::read_input("--scenario", f)?;
    // A fit table the file names (`nose.fit_table`) is read relative to the file.
    let spec = ScenarioSpec::from_toml_in(&text, f.parent())
        .with_context(|| format!("in {}", f.display()))?;
    for w in spec.warnings() {
        eprintln!("warning: {}: {w}", f.display());
    }
    Ok(spec)
}

impl DropArgs {
    /// Whether the flag (of [`flags::SCENARIO_FLAGS`]) was given.
    fn given(&self, flag: &str) -> bool {
        match flag {
            "--cone" => self.cone.is_some(),
            "--spring" => self.spring.is_some(),
            "--damping" => self.damping.is_some(),
            "--speed" => self.speed.is_some(),
            "--height" => self.height.is_some(),
            "--duration" => self.duration.is_some(),
            _ => false,
        }
    }

    /// The scenario: the file (or the paper's 60 deg firm prototype at 3.1 m/s), with the flags
    /// set on its fields; a flag fills a field the file leaves out.
    pub fn spec(&self) -> Result<ScenarioSpec> {
        let spec = match &self.scenario {
            Some(f) => read_scenario(f)?,
            None => ScenarioSpec::paper_default(),
        };
        Ok(self.apply(spec))
    }

    /// `spec` with the flags set on its fields (a flag fills a field `spec` leaves out).
    pub fn apply(&self, mut spec: ScenarioSpec) -> ScenarioSpec {
        if let Some(c) = self.cone {
            spec.nose.beta_deg = Some(c);
        }
        if let Some(s) = &self.spring {
            spec.projectile.spring = Some(s.clone());
        }
        if let Some(c) = self.damping {
            spec.projectile.damping = Some(PerLink::All(c));
        }
        if self.speed.is_some() || self.height.is_some() {
            // Only the speed or height: the entry's other fields (a tilt) stay.
            spec.entry.speed = self.speed;
            spec.entry.height = self.height;
        }
        if let Some(d) = self.duration {
            spec.run.duration = d;
        }
        spec
    }

    /// The checked scenario; an error about a field a flag set starts with the flag.
    pub fn scenario(&self) -> Result<Scenario> {
        self.build(&self.spec()?)
    }

    /// `spec` checked and built (with the flags already set on it: [`Self::apply`]); an error
    /// about a field a flag set starts with the flag.
    pub fn build(&self, spec: &ScenarioSpec) -> Result<Scenario> {
        spec.build()
            .map_err(|e| name_the_flag(e, |flag| self.given(flag)))
    }
}
