//! The bounded Levenberg-Marquardt solve.
//!
//! The optimiser is the `levenberg-marquardt` crate (0.15): a faithful Rust port of MINPACK's
//! `lmder`, the trust-region Levenberg-Marquardt with column scaling that scipy's
//! `least_squares(method="lm")` and most fitting tools wrap, on nalgebra. It takes the
//! Jacobian from the problem (here [`Problem::jacobian`], which exploits the trials' block
//! structure) and has no bounds of its own; the bounds come from the reparametrisation of
//! [`crate::bounded`]. argmin 0.10 has no least-squares trust region with a user Jacobian
//! (only Gauss-Newton and scalar minimisers), so it was not used.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt, TerminationReason};
use nalgebra::{DMatrix, DVector, Dyn, Owned};

use crate::bounded::{BIAS_SCALE, Bounded};
use crate::error::{FitError, Result};
use crate::model::IntervalForces;
use crate::problem::{Point, Problem};

/// The residual (g) that stands for a sample where the core refused a run: large, so the
/// optimiser rejects the step that led there.
const REFUSED_RESIDUAL: f64 = 1e3;

/// Where every internal coordinate starts from (its `theta` or offset added to it). MINPACK
/// sizes its first trust region by the scaled norm of the start, so a start at 0 (the middle
/// of every bound, no offset yet) would give it none and stop it where it began.
const ORIGIN: f64 = 1.0;

/// A progress report during a solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Residual evaluations so far.
    pub evaluations: usize,
    /// Runs of the core so far (one trial each).
    pub runs: usize,
    /// The RMS residual (g) at the latest point.
    pub rms_g: f64,
    /// During the bootstrap, after the fit: resamples refitted so far and asked for.
    pub bootstrap: Option<(usize, usize)>,
}

/// A progress sink; it may be called from any thread.
pub type ProgressSink<'a> = &'a (dyn Fn(&Progress) + Sync);

/// How a solve ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The point reached.
    pub point: Point,
    /// Residual evaluations (each runs every trial once).
    pub evaluations: usize,
    /// Why the optimiser stopped, in words.
    pub termination: String,
    /// Whether that is a success (converged, or no further improvement possible).
    pub converged: bool,
}

/// Solve `problem` from `start`. Convergence: the relative reduction of the sum of squares
/// below 1e-6, or the scaled step below 1e-5. Finer tolerances buy nothing: the model's
/// differences are accurate to about 1e-5 (see [`crate::problem::DIFFERENCE_STEP`]), the
/// parameters' standard errors are about 1e-2 of their values, and on the 45 degree records
/// the last twenty iterations to 1e-8 moved the RMS residual by 3e-5 of itself.
pub fn solve(problem: &Problem, start: &Point, progress: ProgressSink<'_>) -> Result<Solution> {
    let mut lm = Internal::new(problem, start, progress);
    let x0 = lm.x.clone();
    lm.set_params(&x0);
    if lm.forces.is_none() {
        return Err(FitError::Fit(format!(
            "the model cannot be run at the start: {}",
            lm.refusal.take().unwrap_or_default()
        )));
    }
    let (lm, report) = LevenbergMarquardt::new()
        .with_ftol(1e-5)
        .with_xtol(1e-4)
        .with_gtol(1e-10)
        .with_patience(20)
        .minimize(lm);
    let converged = matches!(
        report.termination,
        TerminationReason::Converged { .. }
            | TerminationReason::Orthogonal
            | TerminationReason::ResidualsZero
            | TerminationReason::NoImprovementPossible(_)
    );
    Ok(Solution {
        point: lm.point,
        evaluations: report.number_of_evaluations,
        termination: in_words(&report.termination),
        converged,
    })
}

/// Why the optimiser stopped, in words (the tolerances are [`solve`]'s).
pub fn in_words(t: &TerminationReason) -> String {
    match t {
        TerminationReason::Converged {
            ftol: true,
            xtol: true,
        } => "the sum of squares and the step both stopped changing (ftol 1e-5, xtol 1e-4)".into(),
        TerminationReason::Converged { ftol: true, .. } => {
            "the sum of squares stopped changing (by less than 1e-5 of itself)".into()
        }
        TerminationReason::Converged { .. } => {
            "the step stopped changing the parameters (by less than 1e-4 of their scale)".into()
        }
        TerminationReason::Orthogonal => {
            "the residuals are orthogonal to every parameter's column (gradient below 1e-10)".into()
        }
        TerminationReason::ResidualsZero => "the residuals are zero".into(),
        TerminationReason::NoImprovementPossible(why) => {
            format!("no further improvement possible ({why})")
        }
        TerminationReason::LostPatience => {
            "the optimiser gave up after its most evaluations, 20 (n + 1) for n unknowns".into()
        }
        TerminationReason::Numerical(why) => format!("a numerical failure ({why})"),
        TerminationReason::User(why) => format!("stopped: {why}"),
        TerminationReason::NoParameters => "nothing to fit".into(),
        TerminationReason::NoResiduals => "no samples to fit".into(),
        TerminationReason::WrongDimensions(why) => format!("a dimension mismatch ({why})"),
    }
}

/// The problem as the optimiser sees it: scaled, bounded coordinates.
struct Internal<'a> {
    problem: &'a Problem,
    start: Point,
    bounds: Vec<Bounded>,
    /// Each trial's contact time, bounded near its detected slam (see
    /// [`crate::problem::PreparedTrial::contact_bounds`]).
    contacts: Vec<Bounded>,
    x: DVector<f64>,
    point: Point,
    forces: Option<Vec<IntervalForces>>,
    residuals: DVector<f64>,
    refusal: Option<String>,
    evaluations: usize,
    progress: ProgressSink<'a>,
}

impl<'a> Internal<'a> {
    fn new(problem: &'a Problem, start: &Point, progress: ProgressSink<'a>) -> Self {
        let bounds: Vec<Bounded> = problem
            .bounds
            .iter()
            .map(|&(lo, hi)| Bounded { lo, hi })
            .collect();
        let contacts: Vec<Bounded> = problem
            .trials
            .iter()
            .map(|t| {
                let (lo, hi) = t.contact_bounds();
                Bounded { lo, hi }
            })
            .collect();
        let mut x = DVector::from_element(problem.unknowns(), ORIGIN);
        for (i, b) in bounds.iter().enumerate() {
            x[i] = ORIGIN + b.theta(start.globals[i]);
        }
        let g = bounds.len();
        for (i, c) in contacts.iter().enumerate() {
            x[g + i] = ORIGIN + c.theta(start.t0[i]);
        }
        Internal {
            problem,
            start: start.clone(),
            bounds,
            contacts,
            x,
            point: start.clone(),
            forces: None,
            residuals: DVector::zeros(0),
            refusal: None,
            evaluations: 0,
            progress,
        }
    }

    /// The physical point of internal coordinates `x`.
    fn point_at(&self, x: &DVector<f64>) -> Point {
        let g = self.bounds.len();
        let n = self.problem.trials.len();
        let mut p = self.start.clone();
        for (i, b) in self.bounds.iter().enumerate() {
            p.globals[i] = b.value(x[i] - ORIGIN);
        }
        for i in 0..n {
            p.t0[i] = self.contacts[i].value(x[g + i] - ORIGIN);
            if self.problem.fit_bias {
                p.bias[i] = self.start.bias[i] + BIAS_SCALE * (x[g + n + i] - ORIGIN);
            }
        }
        p
    }

    /// `d(physical)/d(internal)` of each unknown.
    fn scales(&self) -> Vec<f64> {
        let g = self.bounds.len();
        let n = self.problem.trials.len();
        let mut s: Vec<f64> = (0..g)
            .map(|i| self.bounds[i].slope(self.x[i] - ORIGIN))
            .collect();
        s.extend((0..n).map(|i| self.contacts[i].slope(self.x[g + i] - ORIGIN)));
        if self.problem.fit_bias {
            s.extend(std::iter::repeat_n(BIAS_SCALE, n));
        }
        s
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Internal<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.x = x.clone();
        self.point = self.point_at(x);
        self.evaluations += 1;
        let m = *self.problem.offsets().last().unwrap();
        match self.problem.evaluate(&self.point) {
            Ok(f) => {
                let r = self.problem.residuals(&self.point, &f);
                self.residuals = DVector::from_vec(r);
                self.forces = Some(f);
            }
            Err(e) => {
                self.refusal = Some(e.to_string());
                self.residuals = DVector::from_element(m, REFUSED_RESIDUAL);
                self.forces = None;
            }
        }
        (self.progress)(&Progress {
            evaluations: self.evaluations,
            runs: self.problem.runs(),
            rms_g: (self.residuals.norm_squared() / m.max(1) as f64).sqrt(),
            bootstrap: None,
        });
    }

    fn params(&self) -> DVector<f64> {
        self.x.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        Some(self.residuals.clone())
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let forces = self.forces.as_ref()?;
        let mut j = self.problem.jacobian(&self.point, forces).ok()?;
        for (c, s) in self.scales().into_iter().enumerate() {
            j.column_mut(c).scale_mut(s);
        }
        Some(j)
    }
}
