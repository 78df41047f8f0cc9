//! An embedded Dormand-Prince 5(4) integrator with error control, dense output and root location.
//!
//! Written here rather than taken from a crate because the model needs, all at once: stepping
//! one accepted step at a time on a state whose length is chosen at run time (N segments) with no
//! allocation per step; redoing the last step so that it ends exactly on an event (the law has
//! kinks at S = L_p, h and h + h_body, and a smooth method must not step across them); the dense
//! output of the last two steps, to bracket and refine force peaks; and a cloneable state, for
//! the FMU's get/set state. `ode_solvers` has no event location; `differential-equations`
//! and others drive a whole solve through callbacks and own the loop. The method and the
//! step-size controller follow Hairer, Norsett & Wanner, Solving ODEs I, code DOPRI5.
//!
//! The loop around a method is written once, [`Stepper`], and shared with the implicit
//! [`crate::stiff::Rodas4`]: the error norm, the step-size control and its rejections, landing
//! on a time limit, the redo of the last step onto an event, the dense output of the last two
//! steps. A method brings its stages, its error estimate, its dense output and its controller's
//! memory ([`Method`]; here [`DormandPrince`]).

use crate::error::{Error, Result};

/// A first-order system `dy/dt = f(t, y)`.
pub trait OdeSystem {
    fn dim(&self) -> usize;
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
        use crate::parameters::{ATOL, MAX_STEP, RTOL};
        Tolerances {
            rtol: RTOL.default_value(),
            atol: ATOL.default_value(),
            max_step: MAX_STEP.default_value(),
        }
    }
}

// Dormand-Prince 5(4) coefficients.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// The 4th-order continuous extension of one step, valid on `[t0, t0 + h]`.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct DenseStep {
    pub t0: f64,
    pub h: f64,
    /// `y(t0 + th h) = r1 + th (r2 + (1 - th) (r3 + th (r4 + (1 - th) r5)))`, component-wise,
    /// the five blocks of N one after the other (Hairer's form; a Rosenbrock step's cubic
    /// fits it with `r5 = 0`, [`crate::stiff`]).
    pub(crate) r: Vec<f64>,
}

impl DenseStep {
    pub(crate) fn with_dim(n: usize) -> Self {
        DenseStep {
            t0: 0.0,
            h: 0.0,
            r: vec![0.0; 5 * n],
        }
    }

    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// The interpolated state at `t` (within the step; slightly outside it extrapolates).
    pub fn eval(&self, t: f64, out: &mut [f64]) {
        let n = out.len();
        let th = if self.h == 0.0 {
            0.0
        } else {
            (t - self.t0) / self.h
        };
        let th1 = 1.0 - th;
        let (r1, rest) = self.r.split_at(n);
        let (r2, rest) = rest.split_at(n);
        let (r3, rest) = rest.split_at(n);
        let (r4, r5) = rest.split_at(n);
        for i in 0..n {
            out[i] = r1[i] + th * (r2[i] + th1 * (r3[i] + th * (r4[i] + th1 * r5[i])));
        }
    }

    /// Component `i` only.
    pub fn eval_component(&self, t: f64, i: usize) -> f64 {
        let n = self.r.len() / 5;
        let th = if self.h == 0.0 {
            0.0
        } else {
            (t - self.t0) / self.h
        };
        let th1 = 1.0 - th;
        let r = &self.r;
        r[i] + th * (r[n + i] + th1 * (r[2 * n + i] + th * (r[3 * n + i] + th1 * r[4 * n + i])))
    }
}

/// Counters of the work done.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    pub rhs_evals: usize,
    /// Jacobians evaluated (the implicit solver's, one per attempted step; 0 for the explicit).
    #[serde(default)]
    pub jacobians: usize,
}

/// The state both integrators share ([`Stepper`]): the current point, the trial step's end, the
/// start of the last accepted step (to redo it onto an event) and the dense output of the last
/// two steps, the tolerances, the next step size and the counters.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct StepState {
    tol: Tolerances,
    t: f64,
    y: Vec<f64>,
    /// `f(t, y)` (the explicit method's first stage of the next step, FSAL).
    dy: Vec<f64>,
    /// The next step size to try.
    h: f64,
    /// The trial step's end and `f` there, filled by [`Method::attempt`].
    ynew: Vec<f64>,
    dynew: Vec<f64>,
    start_y: Vec<f64>,
    start_dy: Vec<f64>,
    cur: DenseStep,
    prev: DenseStep,
    has_step: bool,
    has_prev: bool,
    stats: Stats,
}

impl StepState {
    /// The current point: time, state and `f(t, y)`.
    pub fn t(&self) -> f64 {
        self.t
    }
    pub fn y(&self) -> &[f64] {
        &self.y
    }
    pub fn dy(&self) -> &[f64] {
        &self.dy
    }
    pub fn tolerances(&self) -> Tolerances {
        self.tol
    }

    /// The trial step's end and `f` there, for [`Method::attempt`] to fill, beside the
    /// current point and `f(t, y)`: `(y, dy, ynew, dynew)`.
    pub fn trial(&mut self) -> (&[f64], &[f64], &mut [f64], &mut [f64]) {
        (&self.y, &self.dy, &mut self.ynew, &mut self.dynew)
    }

    /// Count `rhs` evaluations and `jacobians` of a method's step.
    pub fn count(&mut self, rhs: usize, jacobians: usize) {
        self.stats.rhs_evals += rhs;
        self.stats.jacobians += jacobians;
    }

    /// A component's weight in the error norm, `atol + rtol max(|a|, |b|)`, from its values
    /// `a`, `b` at the two ends of the step.
    #[inline]
    fn scale(&self, a: f64, b: f64) -> f64 {
        self.tol.atol + self.tol.rtol * a.abs().max(b.abs())
    }

    /// The scaled error norm of a trial step, the RMS of `err_i / (atol + rtol max(|y_i|,
    /// |ynew_i|))` over the first `controlled` components (the rest are quadratures,
    /// [`OdeSystem::controlled_dim`]): a step is accepted when it is <= 1.
    pub fn error_norm(&self, err: &[f64], controlled: usize) -> f64 {
        let mut sum = 0.0;
        for ((&e, &y), &ynew) in err.iter().zip(&self.y).zip(&self.ynew).take(controlled) {
            let e = e / self.scale(y, ynew);
            sum += e * e;
        }
        (sum / controlled as f64).sqrt()
    }

    /// Hairer's first guess of a starting step, `0.01 |y| / |f|` in the error norm's weights
    /// (1e-6 s where either vanishes), and `|f|^2` in those weights.
    pub fn first_guess(&self) -> (f64, f64) {
        let (mut dnf, mut dny) = (0.0, 0.0);
        for (&y, &f) in self.y.iter().zip(&self.dy) {
            let sk = self.scale(y, 0.0);
            dnf += (f / sk).powi(2);
            dny += (y / sk).powi(2);
        }
        let h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        (h, dnf)
    }
}

/// A trial step of size `h` from `y` (where `f(y) = dy`) to `ynew` (`f(ynew) = dynew`).
#[derive(Debug, Clone, Copy)]
pub struct Trial<'a> {
    pub y: &'a [f64],
    pub dy: &'a [f64],
    pub ynew: &'a [f64],
    pub dynew: &'a [f64],
    pub h: f64,
}

/// What an embedded method brings to a [`Stepper`]: its trial step with an error estimate, the
/// dense output of an accepted step, its first step and its step-size policy. The rest (the
/// error norm, the loop that takes one accepted step ending at or before a limit, the redo of
/// the last step onto an event, the dense output of the last two steps) is the stepper's,
/// written once for both integrators, [`Dopri5`] and [`crate::stiff::Rodas4`].
pub trait Method<S: OdeSystem + ?Sized>: Sized {
    /// The exponent of the error in the step-size factor, `1 / (q + 1)` for an error estimate
    /// of order `q` (or less, for a PI controller).
    const EXPONENT: f64;
    /// The factor by which a step that could not be taken at all shrinks.
    const FAILED: f64;
    /// The method's workspace for `sys`.
    fn new(sys: &S) -> Self;
    /// The first step from `st`'s current point.
    fn initial_step(&mut self, sys: &S, st: &mut StepState) -> f64;
    /// A trial step of size `h` from `st`'s current point: fills [`StepState::trial`]'s end
    /// (`ynew`, `f(ynew)`) and returns the [`StepState::error_norm`], or `None` if the step
    /// cannot be taken (a singular matrix).
    fn attempt(&mut self, sys: &S, st: &mut StepState, h: f64) -> Option<f64>;
    /// The dense output of the trial step just attempted, as [`DenseStep`]'s five blocks `r`.
    fn dense_output(&self, step: Trial<'_>, r: &mut [f64]);
    /// An accepted step of size `h` and error `err <= 1`: the factor `h / h_next`, clamped.
    fn accepted(&mut self, err: f64, h: f64) -> f64;
    /// Forget the step-size history: after a restart, or a redo onto an event (the solution is
    /// not smooth across it).
    fn reset(&mut self);
}

/// The safety factor of the step-size control: aim at 0.9 of the largest step the error allows.
pub const SAFETY: f64 = 0.9;
/// A rejected step shrinks at most this many times.
pub const MAX_SHRINK: f64 = 5.0;

/// An embedded one-step method `M` with error control, dense output over the last two steps and
/// the redo of the last step onto an event. Cloning (or serializing) it snapshots the solve;
/// the serialized form lists the shared state's fields and the method's side by side.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Stepper<M> {
    #[serde(flatten)]
    st: StepState,
    #[serde(flatten)]
    method: M,
}

impl<M> Stepper<M> {
    /// Start at `(t0, y0)`; `y0.len()` must equal `sys.dim()`.
    pub fn new<S: OdeSystem + ?Sized>(sys: &S, tol: Tolerances, t0: f64, y0: &[f64]) -> Result<Self>
    where
        M: Method<S>,
    {
        let n = sys.dim();
        if y0.len() != n {
            return Err(Error::Solver(format!(
                "state has {} values, the system {n}",
                y0.len()
            )));
        }
        if !(tol.rtol.is_finite() && tol.rtol > 0.0 && tol.atol.is_finite() && tol.atol > 0.0) {
            return Err(Error::Solver(format!(
                "tolerances rtol = {}, atol = {} must be finite and > 0",
                tol.rtol, tol.atol
            )));
        }
        let z = vec![0.0; n];
        let mut s = Stepper {
            st: StepState {
                tol,
                t: t0,
                y: y0.to_vec(),
                dy: z.clone(),
                h: 0.0,
                ynew: z.clone(),
                dynew: z.clone(),
                start_y: z.clone(),
                start_dy: z,
                cur: DenseStep::with_dim(n),
                prev: DenseStep::with_dim(n),
                has_step: false,
                has_prev: false,
                stats: Stats::default(),
            },
            method: M::new(sys),
        };
        s.restart(sys, t0, y0);
        Ok(s)
    }

    /// Continue from a new point (after a state was changed from outside).
    pub fn restart<S: OdeSystem + ?Sized>(&mut self, sys: &S, t: f64, y: &[f64])
    where
        M: Method<S>,
    {
        let st = &mut self.st;
        st.t = t;
        st.y.copy_from_slice(y);
        sys.rhs(t, &st.y, &mut st.dy);
        st.stats.rhs_evals += 1;
        st.h = self.method.initial_step(sys, st);
        self.method.reset();
        st.has_step = false;
        st.has_prev = false;
    }

    pub fn t(&self) -> f64 {
        self.st.t
    }
    pub fn y(&self) -> &[f64] {
        &self.st.y
    }
    /// `f(t, y)` at the current point.
    pub fn dy(&self) -> &[f64] {
        &self.st.dy
    }
    pub fn stats(&self) -> Stats {
        self.st.stats
    }
    pub fn tolerances(&self) -> Tolerances {
        self.st.tol
    }
    /// The dense output of the last accepted step, if any.
    pub fn last_step(&self) -> Option<&DenseStep> {
        self.st.has_step.then_some(&self.st.cur)
    }
    /// The dense output of the step before the last one, if any.
    pub fn previous_step(&self) -> Option<&DenseStep> {
        self.st.has_prev.then_some(&self.st.prev)
    }

    /// Interpolate over the last two steps; `false` outside them.
    pub fn dense(&self, t: f64, out: &mut [f64]) -> bool {
        for st in [self.last_step(), self.previous_step()]
            .into_iter()
            .flatten()
        {
            if t >= st.t0 && t <= st.t1() {
                st.eval(t, out);
                return true;
            }
        }
        false
    }

    /// Accept the trial step of size `h`: move to its end and build its dense output.
    fn accept<S: OdeSystem + ?Sized>(&mut self, h: f64)
    where
        M: Method<S>,
    {
        let st = &mut self.st;
        let n = st.y.len();
        std::mem::swap(&mut st.cur, &mut st.prev);
        st.has_prev = st.has_step;
        st.has_step = true;
        st.start_y.copy_from_slice(&st.y);
        st.start_dy.copy_from_slice(&st.dy);
        let step = Trial {
            y: &st.y[..n],
            dy: &st.dy[..n],
            ynew: &st.ynew[..n],
            dynew: &st.dynew[..n],
            h,
        };
        self.method.dense_output(step, &mut st.cur.r[..5 * n]);
        st.cur.t0 = st.t;
        st.cur.h = h;
        st.t += h;
        std::mem::swap(&mut st.y, &mut st.ynew);
        std::mem::swap(&mut st.dy, &mut st.dynew);
        st.stats.accepted += 1;
    }

    /// Take one accepted step that ends at or before `t_limit` (> t).
    ///
    /// The step tried is the controller's, cut to land on `t_limit` rather than leave a sliver.
    /// An accepted step sets the next one by [`Method::accepted`] (no longer than itself right
    /// after a rejection); a rejected one shrinks by `(err^EXPONENT / SAFETY)`, at most
    /// [`MAX_SHRINK`] times, one that cannot be taken by [`Method::FAILED`].
    pub fn step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_limit: f64) -> Result<()>
    where
        M: Method<S>,
    {
        let span = t_limit - self.st.t;
        if span.is_nan() || span <= 0.0 {
            return Err(Error::Solver(format!(
                "cannot step from t = {} to {t_limit}",
                self.st.t
            )));
        }
        let mut reject = false;
        loop {
            let t = self.st.t;
            let mut h = self.st.h.min(self.st.tol.max_step);
            // Land on t_limit rather than leave a sliver.
            if h >= span * (1.0 - 1e-12) || t + 1.01 * h >= t_limit {
                h = span;
            }
            if h <= 1e-14 * t.abs().max(1e-3) {
                return Err(Error::Solver(format!(
                    "step size {h:e} s underflowed at t = {t} s (the solution is not smooth or not finite there)"
                )));
            }
            match self
                .method
                .attempt(sys, &mut self.st, h)
                .filter(|e| e.is_finite())
            {
                Some(err) if err <= 1.0 => {
                    let mut hnew = h / self.method.accepted(err, h);
                    if reject {
                        hnew = hnew.min(h);
                    }
                    self.accept(h);
                    self.st.h = hnew;
                    return Ok(());
                }
                Some(err) => self.st.h = h / (err.powf(M::EXPONENT) / SAFETY).min(MAX_SHRINK),
                // Singular, or an overflow: much shorter.
                None => self.st.h = M::FAILED * h,
            }
            self.st.stats.rejected += 1;
            reject = true;
        }
    }

    /// Redo the last accepted step so that it ends at `t_end` (inside it): used to stop exactly
    /// on an event. The shortened step is accepted as it is (its error is smaller); one that
    /// cannot be taken (a singular matrix, which a shorter step makes less likely) leaves the
    /// step as it was.
    pub fn truncate_last_step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_end: f64)
    where
        M: Method<S>,
    {
        debug_assert!(self.st.has_step);
        let st = &mut self.st;
        let (t0, t1) = (st.cur.t0, st.t);
        let h = t_end - t0;
        if h <= 0.0 {
            return;
        }
        // Back to the start of the last step, keeping the step before it as `prev` and the
        // step's end in `start_y`, `start_dy` until the redo is accepted.
        let back = |st: &mut StepState| {
            std::mem::swap(&mut st.y, &mut st.start_y);
            std::mem::swap(&mut st.dy, &mut st.start_dy);
            std::mem::swap(&mut st.cur, &mut st.prev);
        };
        back(st);
        st.t = t0;
        let keep_prev = st.has_prev;
        st.has_step = keep_prev;
        st.stats.accepted -= 1;
        if !self
            .method
            .attempt(sys, &mut self.st, h)
            .is_some_and(f64::is_finite)
        {
            let st = &mut self.st;
            back(st);
            st.t = t1;
            (st.has_step, st.has_prev) = (true, keep_prev);
            st.stats.accepted += 1;
            return;
        }
        self.accept(h);
        self.st.has_prev = keep_prev;
        // The solution is not smooth across the event: start again with a cautious step.
        self.st.h = h.min(self.st.h).max(1e-3 * h);
        self.method.reset();
    }
}

/// Dormand-Prince 5(4) (Hairer's DOPRI5) as a [`Method`]: its stages, and the PI step-size
/// controller's memory.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct DormandPrince {
    /// The last accepted step's error (at least 1e-4), for the PI controller.
    facold: f64,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    k5: Vec<f64>,
    k6: Vec<f64>,
    ytmp: Vec<f64>,
}

/// The explicit integrator: Dormand-Prince 5(4) with error control, dense output and root
/// location. Its whole state: cloning it snapshots the solve.
pub type Dopri5 = Stepper<DormandPrince>;

impl<S: OdeSystem + ?Sized> Method<S> for DormandPrince {
    /// Hairer's PI controller: `err^0.17 err_old^-0.04`.
    const EXPONENT: f64 = 0.17;
    const FAILED: f64 = 0.1;

    fn new(sys: &S) -> Self {
        let z = vec![0.0; sys.dim()];
        DormandPrince {
            facold: 1e-4,
            k2: z.clone(),
            k3: z.clone(),
            k4: z.clone(),
            k5: z.clone(),
            k6: z.clone(),
            ytmp: z,
        }
    }

    /// Hairer's starting step (HINIT).
    fn initial_step(&mut self, sys: &S, st: &mut StepState) -> f64 {
        let n = st.y.len();
        let (h, dnf) = st.first_guess();
        let h = h.min(st.tol.max_step);
        for i in 0..n {
            self.ytmp[i] = st.y[i] + h * st.dy[i];
        }
        sys.rhs(st.t + h, &self.ytmp, &mut self.k2);
        st.stats.rhs_evals += 1;
        let mut der2: f64 = 0.0;
        for i in 0..n {
            let sk = st.scale(st.y[i], 0.0);
            der2 += ((self.k2[i] - st.dy[i]) / sk).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 {
            (h * 1e-3).max(1e-6)
        } else {
            (0.01 / der12).powf(0.2)
        };
        (100.0 * h).min(h1).min(st.tol.max_step)
    }

    fn attempt(&mut self, sys: &S, st: &mut StepState, h: f64) -> Option<f64> {
        let n = st.y.len();
        let t = st.t;
        let DormandPrince {
            k2,
            k3,
            k4,
            k5,
            k6,
            ytmp,
            ..
        } = self;
        let (y, k1, ynew, dynew) = st.trial();
        // Re-slicing everything to n lets the compiler drop the bounds checks in the loops.
        let (y, k1) = (&y[..n], &k1[..n]);
        let (k2, k3, k4, k5, k6) = (
            &mut k2[..n],
            &mut k3[..n],
            &mut k4[..n],
            &mut k5[..n],
            &mut k6[..n],
        );
        let (ytmp, ynew, dynew) = (&mut ytmp[..n], &mut ynew[..n], &mut dynew[..n]);
        for i in 0..n {
            ytmp[i] = y[i] + h * A21 * k1[i];
        }
        sys.rhs(t + C2 * h, ytmp, k2);
        for i in 0..n {
            ytmp[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
        }
        sys.rhs(t + C3 * h, ytmp, k3);
        for i in 0..n {
            ytmp[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
        }
        sys.rhs(t + C4 * h, ytmp, k4);
        for i in 0..n {
            ytmp[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
        }
        sys.rhs(t + C5 * h, ytmp, k5);
        for i in 0..n {
            ytmp[i] =
                y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
        }
        sys.rhs(t + h, ytmp, k6);
        for i in 0..n {
            ynew[i] =
                y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
        }
        sys.rhs(t + h, ynew, dynew);
        // The error estimate, into the stage workspace (free now).
        let nc = sys.controlled_dim().min(n);
        for i in 0..nc {
            ytmp[i] = h
                * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * dynew[i]);
        }
        st.stats.rhs_evals += 6;
        Some(st.error_norm(&self.ytmp, nc))
    }

    fn dense_output(&self, step: Trial<'_>, r: &mut [f64]) {
        let Trial {
            y,
            dy: k1,
            ynew,
            dynew,
            h,
        } = step;
        let n = y.len();
        let (k3, k4, k5, k6) = (&self.k3[..n], &self.k4[..n], &self.k5[..n], &self.k6[..n]);
        for i in 0..n {
            let ydiff = ynew[i] - y[i];
            let bspl = h * k1[i] - ydiff;
            r[i] = y[i];
            r[n + i] = ydiff;
            r[2 * n + i] = bspl;
            r[3 * n + i] = ydiff - h * dynew[i] - bspl;
            r[4 * n + i] = h
                * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * dynew[i]);
        }
    }

    fn accepted(&mut self, err: f64, _h: f64) -> f64 {
        // Hairer's PI controller (beta = 0.04).
        let fac11 = err.powf(<Self as Method<S>>::EXPONENT);
        let fac = (fac11 * self.facold.powf(-0.04) / SAFETY).clamp(0.2, 10.0);
        self.facold = err.max(1e-4);
        fac
    }

    fn reset(&mut self) {
        self.facold = 1e-4;
    }
}

/// Brent's method for a root of `f` on `[a, b]` with `f(a)`, `f(b)` of opposite signs.
pub fn brent_root(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, fa: f64, fb: f64) -> f64 {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 1e-18;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = d;
            }
        } else {
            d = m;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
    }
    b
}

/// Brent's method (parabolic steps, golden-section fallback) for the maximum of `f` on `[a, b]`,
/// located to `xtol`: `(t, f(t))`. It converges superlinearly on a smooth peak and still finds a
/// kink, where it falls back to golden sections.
pub fn brent_max(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, xtol: f64) -> (f64, f64) {
    const CGOLD: f64 = 0.381_966_011_250_105_1;
    let mut g = |x: f64| -f(x);
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + CGOLD * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = g(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e): (f64, f64) = (0.0, 0.0);
    for _ in 0..200 {
        let xm = 0.5 * (a + b);
        let tol1 = xtol + 1e-15 * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let etemp = e;
            e = d;
            if p.abs() < (0.5 * q * etemp).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = g(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if fu <= fv || v == x || v == w {
                v = u;
                fv = fu;
            }
        }
    }
    (x, -fx)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    struct Oscillator;
    impl OdeSystem for Oscillator {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = -y[0];
        }
    }

    /// Integrate `y'' = -y` from `(1, 0)` (the system `sys`) to t = 10 at `rtol = atol = tol`,
    /// checking the dense output of every step at the fractions `at` of it: the stepper, the
    /// error at t = 10 and the dense output's worst error. The two integrators' tests both run
    /// it.
    pub(crate) fn oscillator_to_ten<S: OdeSystem + ?Sized, M: Method<S>>(
        sys: &S,
        tol: f64,
        at: &[f64],
    ) -> (Stepper<M>, f64, f64) {
        let tol = Tolerances {
            rtol: tol,
            atol: tol,
            max_step: 1.0,
        };
        let mut s = Stepper::<M>::new(sys, tol, 0.0, &[1.0, 0.0]).unwrap();
        let mut mid = [0.0; 2];
        let mut worst: f64 = 0.0;
        while s.t() < 10.0 {
            s.step(sys, 10.0).unwrap();
            let st = s.last_step().unwrap();
            for th in at {
                let tm = st.t0 + th * st.h;
                st.eval(tm, &mut mid);
                worst = worst.max((mid[0] - tm.cos()).abs());
            }
        }
        assert!((s.t() - 10.0).abs() < 1e-15);
        let end = (s.y()[0] - 10f64.cos()).abs();
        (s, end, worst)
    }

    #[test]
    fn harmonic_oscillator_to_tolerance() {
        let (_, end, worst) = oscillator_to_ten::<_, DormandPrince>(&Oscillator, 1e-10, &[0.37]);
        assert!(end < 1e-8, "{end}");
        assert!(worst < 1e-8, "dense output error {worst}");
    }

    /// Step `y'' = -y` from `(1, 0)` (the system `sys`) twice, then redo the last step to end
    /// halfway through it: the stepper ends on that time, on the solution, with the step before
    /// kept. The two integrators' tests both run it.
    pub(crate) fn check_truncation<S: OdeSystem + ?Sized, M: Method<S>>(sys: &S) -> Stepper<M> {
        let tol = Tolerances {
            rtol: 1e-10,
            atol: 1e-10,
            max_step: 0.5,
        };
        let mut s = Stepper::<M>::new(sys, tol, 0.0, &[1.0, 0.0]).unwrap();
        s.step(sys, 1.0).unwrap();
        s.step(sys, 1.0).unwrap();
        let st = s.last_step().unwrap().clone();
        let te = st.t0 + 0.5 * st.h;
        s.truncate_last_step(sys, te);
        assert_eq!(s.t(), te);
        assert!((s.y()[0] - te.cos()).abs() < 1e-9);
        assert!(s.previous_step().is_some());
        s
    }

    #[test]
    fn truncation_ends_on_the_requested_time() {
        check_truncation::<_, DormandPrince>(&Oscillator);
    }

    #[test]
    fn root_and_maximum() {
        let r = brent_root(|x| x * x - 2.0, 0.0, 2.0, -2.0, 2.0);
        assert!((r - 2f64.sqrt()).abs() < 1e-15);
        let (t, v) = brent_max(|x| -(x - 0.3).powi(2) + 1.0, 0.0, 1.0, 1e-10);
        assert!((t - 0.3).abs() < 1e-6 && (v - 1.0).abs() < 1e-12);
        // A kink is found too.
        let (t, _) = brent_max(|x| 1.0 - (x - 0.7).abs(), 0.0, 1.0, 1e-12);
        assert!((t - 0.7).abs() < 1e-10, "{t}");
    }
}
