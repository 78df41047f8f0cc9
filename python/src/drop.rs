//! One drop and the law: `simulate` gives the metrics as `gannet simulate --json` prints them
//! and the time series as `--csv` writes it (through the CLI's own writers), `law` evaluates
//! the force law on arrays of points, its values named as `gannet law --json` names them.

use anyhow::{Result, anyhow};
use gannet::cli::commands::law as law_command;
use gannet::cli::commands::simulate::json;
use gannet::study::series;
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::parameters::{BETA, BODY_LENGTH, DIAMETER};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::error::raise;
use crate::scenario::PyScenario;

/// Run `scenario`'s drop: its metrics as `gannet simulate --json`'s line, and with `series`
/// its time series as `gannet simulate --csv`'s file.
#[pyfunction]
#[pyo3(signature = (scenario, series=true))]
pub fn simulate<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    series: bool,
) -> PyResult<(String, Option<Bound<'py, PyBytes>>)> {
    let (metrics, csv) = py.detach(|| run(scenario, series)).map_err(raise)?;
    Ok((metrics, csv.map(|b| PyBytes::new(py, &b))))
}

/// The drop's metrics line, and its CSV when asked for: the same calls as `gannet simulate`.
fn run(sc: &PyScenario, with_series: bool) -> Result<(String, Option<Vec<u8>>)> {
    let sc = &sc.scenario;
    if !with_series {
        let m = gannet_core::simulate::simulate(&sc.projectile, sc.entry, &sc.run)?;
        return Ok((json(sc, &m)?, None));
    }
    let mut csv = vec![];
    let m = series::write_csv_to(sc, &mut csv, "the time series")?;
    Ok((json(sc, &m)?, Some(csv)))
}

/// The law of the nose (`beta_deg`, `diameter`, `h_body`, the core's defaults when not given)
/// at each pair of `depth` and
/// `velocity` (native-endian f64 bytes of equal length): the names of the values, and the
/// values, one column after the other (as f64 bytes), in the names' order.
#[pyfunction]
#[pyo3(signature = (depth, velocity, beta_deg=None, diameter=None, h_body=None))]
pub fn law<'py>(
    py: Python<'py>,
    depth: &[u8],
    velocity: &[u8],
    beta_deg: Option<f64>,
    diameter: Option<f64>,
    h_body: Option<f64>,
) -> PyResult<(Vec<&'static str>, Bound<'py, PyBytes>)> {
    let (depth, velocity) = (floats(depth), floats(velocity));
    let beta_deg = beta_deg.unwrap_or(BETA.default_value());
    let diameter = diameter.unwrap_or(DIAMETER.default_value());
    let h_body = h_body.unwrap_or(BODY_LENGTH.default_value());
    let columns = py
        .detach(|| evaluate(Nose::new(beta_deg, diameter, h_body), &depth, &velocity))
        .map_err(raise)?;
    let bytes: Vec<u8> = columns.iter().flat_map(|x| x.to_ne_bytes()).collect();
    Ok((law_command::names(), PyBytes::new(py, &bytes)))
}

/// Native-endian f64 values from their bytes.
fn floats(bytes: &[u8]) -> Vec<f64> {
    bytes
        .chunks_exact(8)
        .map(|b| f64::from_ne_bytes(b.try_into().expect("chunks of 8")))
        .collect()
}

/// The law's columns at the points, checked as `gannet law` checks them; an error names the
/// keyword argument (`beta_deg`, `depth`, ...).
fn evaluate(nose: Nose, depth: &[f64], velocity: &[f64]) -> Result<Vec<f64>> {
    if depth.len() != velocity.len() {
        return Err(anyhow!(
            "depth and velocity: {} and {} values (allowed: arrays of one shape)",
            depth.len(),
            velocity.len()
        ));
    }
    let law = WaterEntryLaw::paper(nose, Water::default()).map_err(nose_error)?;
    law_command::check_inputs("depth", depth, "velocity", velocity)?;
    let n = depth.len();
    let mut columns = vec![0.0; law_command::names().len() * n];
    for (i, (&s, &v)) in depth.iter().zip(velocity).enumerate() {
        let values = law_command::point(&law, s, v);
        if !values.iter().all(|x| x.is_finite()) {
            // `gannet law`'s own refusal, naming the output and the point.
            law_command::finite_forces(&law, &[(s, v)])?;
        }
        for (k, x) in values.into_iter().enumerate() {
            columns[k * n + i] = x;
        }
    }
    Ok(columns)
}

/// An error about the nose, starting with the keyword argument of its field (`nose.h_body`
/// gives `h_body: `), as `gannet law`'s starts with the flag.
fn nose_error(e: gannet_core::Error) -> anyhow::Error {
    match &e {
        gannet_core::Error::Invalid(p) => {
            let keyword = p.field.rsplit('.').next().unwrap_or(&p.field);
            anyhow!("{keyword}: {e}")
        }
        _ => e.into(),
    }
}
