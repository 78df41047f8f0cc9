//! A sweep's results.csv: the sweep file (or a table), expanded, run and written by the CLI's
//! own code (`gannet sweep`'s spec, the study's runs and its CSV writer).

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use gannet::cli::commands::sweep::{SweepArgs, spec};
use gannet::study::sweep as study;
use gannet_core::scenario::{Engine, SweepSpec};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::error::raise;
use crate::scenario::table;

/// Run the sweep of the file at `path` or of the JSON table `spec_json` (with `runs`,
/// `(start, end, step)`, only those of its runs, as Python's `range` gives them: a cluster's
/// batch; with `engine`, its cases dropped there, as `--engine`): its results.csv as columns,
/// `(text, names, values)`: the CSV of its text columns (the swept fields and the peak's
/// kind), the metric columns' names, and their values (little-endian f64, one column after
/// another), each the number results.csv's text reads back to. A frame of them is the one
/// `pandas.read_csv(..., low_memory=False)` makes of results.csv, without the 10 digits of
/// every number written and parsed.
#[pyfunction]
#[pyo3(signature = (path=None, spec_json=None, runs=None, engine=None))]
pub fn sweep<'py>(
    py: Python<'py>,
    path: Option<PathBuf>,
    spec_json: Option<String>,
    runs: Option<(usize, usize, usize)>,
    engine: Option<String>,
) -> PyResult<(Bound<'py, PyBytes>, Vec<String>, Bound<'py, PyBytes>)> {
    let columns = py
        .detach(|| run(read(path, spec_json.as_deref(), engine)?, runs))
        .map_err(raise)?;
    let values: Vec<u8> = columns
        .values
        .iter()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    Ok((
        PyBytes::new(py, &columns.text),
        columns.names,
        PyBytes::new(py, &values),
    ))
}

/// Runs `start..end` (clipped to the sweep's) of the sweep `spec_json` (the JSON text of
/// [`sweep_read`]) built and checked, without running them: how many there are, or the error
/// of the first bad one, as `gannet sweep` names it. A cluster's client checks the runs
/// slice by slice while its workers run them.
#[pyfunction]
pub fn sweep_check(py: Python<'_>, spec_json: String, start: usize, end: usize) -> PyResult<usize> {
    py.detach(|| {
        let spec = read(None, Some(&spec_json), None)?;
        study::check_range(&spec, start..end)
    })
    .map_err(raise)
}

/// The folder `path` for a cluster's finished batches (`out=`), made if missing, by the CLI's
/// rule for `--out`: a folder in an existing one, never its parents made; else the CLI's error.
#[pyfunction]
pub fn output_folder(path: PathBuf) -> PyResult<()> {
    gannet::output::paths::output_folder("out", &path).map_err(raise)
}

/// The sweep read, its engine's word and its grid's lists checked, its runs counted but not
/// built: how many runs it has, and the sweep as JSON text (a fit table its base names read
/// in) for [`sweep`] and [`sweep_check`] on any machine. What a cluster's client needs to
/// send out batches at once, [`sweep_check`] checking every run meanwhile.
#[pyfunction]
#[pyo3(signature = (path=None, spec_json=None, engine=None))]
pub fn sweep_read(
    py: Python<'_>,
    path: Option<PathBuf>,
    spec_json: Option<String>,
    engine: Option<String>,
) -> PyResult<(usize, String)> {
    py.detach(|| {
        let spec = read(path, spec_json.as_deref(), engine)?;
        spec.engine()?;
        // The first run built: a sweep whose every run is bad stops here.
        let runs = match spec.run_count() {
            n if n > gannet_core::scenario::MAX_SWEEP_RUNS as f64 => spec.expand()?.len(),
            n => spec.expand_range(0..1).map(|_| n as usize)?,
        };
        Ok((runs, serde_json::to_string(&spec)?))
    })
    .map_err(raise)
}

/// The sweep of the file or of the table, as `gannet sweep` reads it, with its `engine`
/// replaced by the one given (as `--engine` replaces it).
fn read(
    path: Option<PathBuf>,
    spec_json: Option<&str>,
    engine: Option<String>,
) -> Result<SweepSpec> {
    // Named as the Python argument (`engine=`), not the CLI's flag.
    if let Some(e) = &engine {
        Engine::parse(e).map_err(|err| anyhow!("engine: {err}"))?;
    }
    match spec_json {
        Some(text) => {
            let mut spec = SweepSpec::from_table(table(text)?).map_err(|e| match e {
                // Named as what the user gave: a dict, not a file.
                gannet_core::Error::Parse(m) => anyhow!("sweep dict: {m}"),
                other => other.into(),
            })?;
            if engine.is_some() {
                spec.engine = engine;
            }
            Ok(spec)
        }
        None => spec(&SweepArgs {
            engine,
            ..file_args(path)
        }),
    }
}

/// The sweep's results (of its runs `(start..end).step_by(step)` only, if asked) as `gannet
/// sweep` writes them, in columns.
fn run(spec: SweepSpec, runs: Option<(usize, usize, usize)>) -> Result<study::Columns> {
    // A batch builds (and so checks) only its own runs.
    let runs = match runs {
        Some((start, end, step)) if step > 0 => {
            // Clipped to the runs before the walk: an end far past them costs nothing.
            let end = end.min(spec.run_count().min(usize::MAX as f64) as usize);
            spec.expand_at((start..end).step_by(step))?
        }
        Some((start, end, step)) => {
            return Err(anyhow!(
                "runs: ({start}, {end}, {step}): allowed a step of 1 or more"
            ));
        }
        None => spec.expand()?,
    };
    study::columns(&study::run_all(runs)?, &spec.keys())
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
        engine: None,
    }
}
