//! A checked scenario, as `gannet simulate` builds it: a scenario file or a table, with the
//! CLI's drop flags (`--cone`, `--spring`, ...) set on it, checked by the core. An error about
//! a field a flag set names the keyword argument (`cone: invalid nose.beta_deg: ...`).

use std::path::PathBuf;

use anyhow::{Result, anyhow, bail};
use gannet::cli::drop_args::DropArgs;
use gannet_core::scenario::{Scenario, ScenarioSpec};
use pyo3::prelude::*;

use crate::error::raise;

/// A scenario checked and built (`gannet._gannet.Scenario`); `gannet.Scenario` wraps it.
#[pyclass(name = "Scenario", module = "gannet._gannet", frozen)]
pub struct PyScenario {
    /// The scenario as written, with the flags set: what its `to_json` gives back.
    pub spec: ScenarioSpec,
    /// The checked scenario.
    pub scenario: Scenario,
}

#[pymethods]
impl PyScenario {
    /// The scenario as written (with the keyword arguments set), as JSON text.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.spec).map_err(|e| raise(e.into()))
    }

    /// `beta = 60 deg, firm spring (8160 N/m), U0 = 3.100 m/s`, as `gannet simulate` titles it.
    fn title(&self) -> String {
        gannet::cli::commands::simulate::title(&self.scenario)
    }

    /// The number of segments, rear body to nose.
    #[getter]
    fn segments(&self) -> usize {
        self.scenario.projectile.segments()
    }
}

/// The scenario of the file at `path` or of the JSON table `table_json` (or the paper's 60 deg
/// firm prototype at 3.1 m/s when neither is given), with the drop flags set.
#[pyfunction]
#[pyo3(signature = (path=None, table_json=None, cone=None, spring=None, damping=None, speed=None, height=None, duration=None))]
#[allow(clippy::too_many_arguments)]
pub fn scenario(
    py: Python<'_>,
    path: Option<PathBuf>,
    table_json: Option<String>,
    cone: Option<f64>,
    spring: Option<String>,
    damping: Option<f64>,
    speed: Option<f64>,
    height: Option<f64>,
    duration: Option<f64>,
) -> PyResult<PyScenario> {
    let flags = DropArgs {
        scenario: path,
        cone,
        spring,
        damping,
        speed,
        height,
        duration,
    };
    py.detach(|| build(&flags, table_json.as_deref()))
        .map_err(raise)
}

/// The scenario of `flags` (over the table `table_json` when given), checked.
fn build(flags: &DropArgs, table_json: Option<&str>) -> Result<PyScenario> {
    if flags.speed.is_some() && flags.height.is_some() {
        bail!(
            "speed and height: give one of them (allowed: an impact speed or a drop height, not both)"
        );
    }
    let spec = match table_json {
        Some(text) => {
            if flags.scenario.is_some() {
                bail!("a scenario from a file or from a dict, not both");
            }
            flags.apply(ScenarioSpec::from_table(table(text)?)?)
        }
        None => flags.spec()?,
    };
    let scenario = flags.build(&spec).map_err(keyword)?;
    Ok(PyScenario { spec, scenario })
}

/// A TOML table from the JSON text of a Python dict (`null` is refused: TOML has none).
pub fn table(text: &str) -> Result<toml::Table> {
    serde_json::from_str(text).map_err(|e| anyhow!("scenario dict: {e}"))
}

/// An error the CLI starts with the flag (`--h-body: ...`) starts with the keyword argument
/// (`h_body: ...`).
pub fn keyword(e: anyhow::Error) -> anyhow::Error {
    let text = format!("{e:#}");
    match text.strip_prefix("--").and_then(|t| t.split_once(": ")) {
        Some((flag, rest)) if !flag.contains(' ') => {
            anyhow!("{}: {rest}", flag.replace('-', "_"))
        }
        _ => e,
    }
}
