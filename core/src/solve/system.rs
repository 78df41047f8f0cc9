//! The problem a solver is given: a first-order system `dy/dt = f(t, y)` ([`OdeSystem`]) and
//! the error control it is solved to ([`Tolerances`]). A solver knows a problem only through
//! this trait (and [`super::rosenbrock::StiffSystem`], its Jacobian, for an implicit one).

use crate::declare::parameters::{ATOL, MAX_STEP, RTOL};

/// A first-order system `dy/dt = f(t, y)`.
pub trait OdeSystem {
    /// The length of the state.
    fn dim(&self) -> usize;
    /// `dy = f(t, y)`.
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]);
    /// How many leading components the error control watches; the rest are quadratures
    /// (integrals of the solution) carried along at the same order but not steering the step.
    fn controlled_dim(&self) -> usize {
        self.dim()
    }
}

/// Error control: a step is accepted when the RMS of `err_i / (atol + rtol |y_i|)` is <= 1.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
    /// Largest step (s).
    pub max_step: f64,
}

impl Default for Tolerances {
    /// Tight enough that the slamming peak `C_max` is converged to better than 0.01 %
    /// (`c_max_is_converged_to_a_hundredth_of_a_percent_at_default_tolerances` in
    /// core/tests/paper.rs).
    fn default() -> Self {
        Tolerances {
            rtol: RTOL.default_value(),
            atol: ATOL.default_value(),
            max_step: MAX_STEP.default_value(),
        }
    }
}
