//! The extension module `gannet._gannet` of the Python package `gannet` (python/gannet/):
//! scenarios, drops, the law, sweeps and fits, each through the same code as the `gannet` CLI
//! (its scenario flags, its JSON and CSV writers), so that the package's results equal the
//! CLI's to the last digit. Every call computes with the GIL released.
//!
//! - [`error`]: [`error::ScenarioError`], the one exception, with the CLI's one-line message;
//! - [`scenario`]: a checked scenario from a file, a table or the CLI's drop flags;
//! - [`mod@drop`]: one drop's metrics (as `gannet simulate --json`) and time series (as `--csv`),
//!   and the law on arrays (as `gannet law --json`);
//! - [`sweep`]: a sweep's results.csv;
//! - [`fit`]: the fit report of `gannet fit --json`.

use pyo3::prelude::*;

pub mod drop;
pub mod error;
pub mod fit;
pub mod scenario;
pub mod sweep;

/// The module `gannet._gannet`.
#[pymodule]
fn _gannet(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ScenarioError", m.py().get_type::<error::ScenarioError>())?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_function(wrap_pyfunction!(scenario::scenario, m)?)?;
    m.add_function(wrap_pyfunction!(drop::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(drop::law, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_check, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_read, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::output_folder, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    Ok(())
}
