//! The solvers, apart from the problems they solve: a solver sees a problem only through
//! [`OdeSystem`] (its right-hand side) and, for an implicit one, [`StiffSystem`] (its Jacobian,
//! an operator the problem provides: the chain's is [`crate::model::jacobian`]).
//!
//! - [`stepper`]: the loop around a one-step method, written once ([`Stepper`], [`Method`]);
//! - [`dormand_prince`] and [`rosenbrock`]: the explicit Dormand-Prince 5(4) and the L-stable
//!   RODAS4, each a [`Method`] whose coefficients are data in [`tableau`];
//! - [`dense`]: the dense output of a step; [`system`]: the problem's trait and the tolerances;
//! - [`root`]: Brent's root finder and maximiser (events and peaks inside a step);
//! - [`eigen`]: the eigenvalues and vectors of a symmetric tridiagonal matrix (the chain's modes).
//!
//! A new solver is a file here that implements [`Method`] (its tableau in [`tableau`]); the
//! simulation chooses it by name (`run.solver`, [`crate::simulate::solver`]).

pub mod dense;
pub mod dormand_prince;
pub mod eigen;
pub mod root;
pub mod rosenbrock;
pub mod stepper;
pub mod system;
pub mod tableau;

pub use dense::DenseStep;
pub use dormand_prince::{Dopri5, DormandPrince};
pub use root::{brent_max, brent_root};
pub use rosenbrock::{Rodas4, Rosenbrock, ShiftedSolve, Singular, StiffSystem};
pub use stepper::{MAX_SHRINK, Method, SAFETY, Stats, StepState, Stepper, Trial};
pub use system::{OdeSystem, Tolerances};
