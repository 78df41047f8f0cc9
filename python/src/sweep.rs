//! A sweep's results.csv: the sweep file (or a table), expanded, run and written by the CLI's
//! own code (`gannet sweep`'s spec, the study's runs and its CSV writer).

use std::path::PathBuf;

use anyhow::Result;
use gannet::cli::commands::sweep::{SweepArgs, spec};
use gannet::study::sweep as study;
use gannet_core::scenario::SweepSpec;
use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::error::raise;
use crate::scenario::table;

/// Run the sweep of the file at `path` or of the JSON table `spec_json`; its results.csv.
#[pyfunction]
#[pyo3(signature = (path=None, spec_json=None))]
pub fn sweep<'py>(
    py: Python<'py>,
    path: Option<PathBuf>,
    spec_json: Option<String>,
) -> PyResult<Bound<'py, PyBytes>> {
    let csv = py
        .detach(|| run(path, spec_json.as_deref()))
        .map_err(raise)?;
    Ok(PyBytes::new(py, &csv))
}

/// The sweep's CSV, as `gannet sweep` writes it.
fn run(path: Option<PathBuf>, spec_json: Option<&str>) -> Result<Vec<u8>> {
    let spec = match spec_json {
        Some(text) => SweepSpec::from_toml(&toml::to_string(&table(text)?)?)?,
        None => spec(&file_args(path))?,
    };
    let results = study::run_all(spec.expand()?)?;
    let mut csv = vec![];
    study::write_csv_to(&results, &mut csv, "the sweep's results")?;
    Ok(csv)
}

/// `gannet sweep FILE`'s arguments, without flags.
fn file_args(path: Option<PathBuf>) -> SweepArgs {
    SweepArgs {
        file: path,
        cone: vec![],
        spring: vec![],
        speed: vec![],
        set: vec![],
        out: PathBuf::from("sweep"),
        no_plots: true,
        shard: None,
    }
}
