//! Flags that describe one drop, turned into a scenario through the same checks as a file.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use gannet_core::scenario::{Scenario, ScenarioSpec, set_path};

/// The projectile, the entry and the run, from flags and/or a scenario file.
#[derive(Debug, Clone, Args)]
pub struct DropArgs {
    /// Scenario file (TOML); the flags below override its fields.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Cone half-angle beta in degrees, in (0, 90) [default: 60]. Paper prototypes exist for
    /// 10..80 deg; between the paper's angles the cone mass is interpolated.
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub cone: Option<f64>,
    /// rigid, firm (8.16 N/mm), soft (1.74 N/mm) or a stiffness in N/m [default: firm].
    #[arg(long, value_name = "rigid|firm|soft|N/m")]
    pub spring: Option<String>,
    /// Damper between nose and body, N s/m [default: 10, the paper's].
    #[arg(long, value_name = "N s/m", allow_negative_numbers = true)]
    pub damping: Option<f64>,
    /// Impact speed U0, m/s [default: 3.1].
    #[arg(
        long,
        value_name = "m/s",
        conflicts_with = "height",
        allow_negative_numbers = true
    )]
    pub speed: Option<f64>,
    /// Drop height of the nose tip above the water, m (U0 = sqrt(2 g H)).
    #[arg(long, value_name = "m", allow_negative_numbers = true)]
    pub height: Option<f64>,
    /// Simulated time after impact, s [default: 0.1].
    #[arg(long, value_name = "s", allow_negative_numbers = true)]
    pub duration: Option<f64>,
}

/// The scenario used when neither a file nor a flag says otherwise: the paper's 60 deg nose
/// with the firm spring at 3.1 m/s (its Fig. 5).
pub const DEFAULT_SCENARIO: &str =
    "[nose]\nbeta_deg = 60.0\n[projectile]\nspring = \"firm\"\n[entry]\nspeed = 3.1\n";

impl DropArgs {
    /// The scenario as a TOML table: the file (or the default), with the flags applied.
    pub fn table(&self) -> Result<toml::Table> {
        let mut t: toml::Table = match &self.scenario {
            Some(f) => {
                let text = std::fs::read_to_string(f)
                    .with_context(|| format!("reading scenario {}", f.display()))?;
                // Parse through the checked reader first so that its errors name the file.
                ScenarioSpec::from_toml(&text).with_context(|| format!("in {}", f.display()))?;
                toml::from_str(&text)?
            }
            None => toml::from_str(DEFAULT_SCENARIO)?,
        };
        if let Some(c) = self.cone {
            set_path(&mut t, "nose.beta_deg", c.into())?;
        }
        if let Some(s) = &self.spring {
            set_path(&mut t, "projectile.spring", s.clone().into())?;
        }
        if let Some(c) = self.damping {
            set_path(&mut t, "projectile.damping", c.into())?;
        }
        if self.speed.is_some() || self.height.is_some() {
            let mut e = toml::Table::new();
            if let Some(u) = self.speed {
                e.insert("speed".into(), u.into());
            }
            if let Some(h) = self.height {
                e.insert("height".into(), h.into());
            }
            t.insert("entry".into(), e.into());
        }
        if let Some(d) = self.duration {
            set_path(&mut t, "run.duration", d.into())?;
        }
        Ok(t)
    }

    pub fn scenario(&self) -> Result<Scenario> {
        let spec = ScenarioSpec::from_table(self.table()?)?;
        Ok(spec.build()?)
    }
}
