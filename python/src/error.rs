//! The one exception of the package: bad input as the CLI's one-line error.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    gannet,
    ScenarioError,
    PyValueError,
    "Bad input to gannet (a scenario, a sweep, law inputs, a fit): one line naming the field, \
     the value and what is allowed, as the gannet CLI prints it."
);

/// `e` as a [`ScenarioError`] whose message is the CLI's one-line error (without `error: `).
pub fn raise(e: anyhow::Error) -> PyErr {
    ScenarioError::new_err(gannet::report::one_line(&format!("{e:#}")))
}
