//! The fit report of `gannet fit --json`: the experiment read and calibrated by the fit crate,
//! its report serialised by the fit crate's own `to_json`.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use gannet_fit::parameters::{FreeParameter, parse_fixed};
use gannet_fit::{Experiment, FitOptions, calibrate};
use pyo3::prelude::*;

use crate::error::raise;

/// Calibrate the experiment at `path`; the report as fit.json's text. `vary` and `fix` are
/// `FIELD=LO..HI` and `FIELD=VALUE` as `--vary` and `--fix` take them; with `out`, fit.toml and
/// fit.json are written there too.
#[pyfunction]
#[pyo3(signature = (path, vary, fix, window=None, fit_bias=false, no_fit=false, bootstrap=None, seed=None, out=None))]
#[allow(clippy::too_many_arguments)]
pub fn fit(
    py: Python<'_>,
    path: PathBuf,
    vary: Vec<String>,
    fix: Vec<String>,
    window: Option<(f64, f64)>,
    fit_bias: bool,
    no_fit: bool,
    bootstrap: Option<usize>,
    seed: Option<u64>,
    out: Option<PathBuf>,
) -> PyResult<String> {
    let options = options(&vary, &fix, window, fit_bias, no_fit, bootstrap, seed).map_err(raise)?;
    py.detach(|| run(&path, &options, out.as_deref()))
        .map_err(raise)
}

/// The calibration's options, as `gannet fit`'s flags give them.
fn options(
    vary: &[String],
    fix: &[String],
    window: Option<(f64, f64)>,
    fit_bias: bool,
    no_fit: bool,
    bootstrap: Option<usize>,
    seed: Option<u64>,
) -> Result<FitOptions> {
    let free = vary
        .iter()
        .map(|s| FreeParameter::parse(s).map_err(|e| anyhow::anyhow!("vary {s}: {e}")))
        .collect::<Result<Vec<_>>>()?;
    let fixed = fix
        .iter()
        .map(|s| parse_fixed(s).map_err(|e| anyhow::anyhow!("fix {s}: {e}")))
        .collect::<Result<Vec<_>>>()?;
    if no_fit && !free.is_empty() {
        bail!("no_fit scores the scenario as it is: give its values with fix, not vary");
    }
    let defaults = FitOptions::default();
    Ok(FitOptions {
        free: (!free.is_empty()).then_some(free),
        fixed,
        window,
        fit_bias,
        fit_law: !no_fit,
        bootstrap: bootstrap.unwrap_or(defaults.bootstrap),
        seed: seed.unwrap_or(defaults.seed),
        ..defaults
    })
}

/// Read, calibrate, write `out` if asked; fit.json's text.
fn run(path: &Path, options: &FitOptions, out: Option<&Path>) -> Result<String> {
    let exp = Experiment::from_file(path)?;
    let fit = calibrate(&exp, options)?;
    if let Some(dir) = out {
        gannet::output::paths::check_output_folder("out", dir)?;
        fit.write(dir)?;
    }
    Ok(fit.report.to_json())
}
