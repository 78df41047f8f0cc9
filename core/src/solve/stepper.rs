//! The loop around an embedded one-step method, written once for both integrators
//! ([`super::dormand_prince`] and [`super::rosenbrock`]): the error norm, the step-size control
//! and its rejections, landing on a time limit, the redo of the last step onto an event, the
//! dense output of the last two steps. A method brings its stages, its error estimate, its
//! dense output and its controller's memory ([`Method`]).
//!
//! Written here rather than taken from a crate because the model needs, all at once: stepping
//! one accepted step at a time on a state whose length is chosen at run time (N segments) with no
//! allocation per step; redoing the last step so that it ends exactly on an event (the law has
//! kinks at S = L_p, h and h + h_body, and a smooth method must not step across them); the dense
//! output of the last two steps, to bracket and refine force peaks; and a cloneable state, for
//! the FMU's get/set state. `ode_solvers` has no event location; `differential-equations`
//! and others drive a whole solve through callbacks and own the loop. The method and the
//! step-size controller follow Hairer, Norsett & Wanner, Solving ODEs I, code DOPRI5.

use super::dense::DenseStep;
use super::system::{OdeSystem, Tolerances};
use crate::declare::error::{Error, Result};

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
    pub(super) tol: Tolerances,
    pub(super) t: f64,
    pub(super) y: Vec<f64>,
    /// `f(t, y)` (the explicit method's first stage of the next step, FSAL).
    pub(super) dy: Vec<f64>,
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
    pub(super) stats: Stats,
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
    pub(super) fn scale(&self, a: f64, b: f64) -> f64 {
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
/// written once for both integrators, [`super::dormand_prince::Dopri5`] and [`super::rosenbrock::Rodas4`].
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

/// The shortest step the stepper takes at time `t` (s): a step of this size or less
/// underflows, since `t + h` can no longer be told from `t` to the ~1e-14 the solution is
/// worth (2^-46 ~ 1.4e-14 of t is 64 ulps). Below 1 ms it stays at 1e-17 s.
pub fn underflow_limit(t: f64) -> f64 {
    1e-14 * t.abs().max(1e-3)
}

/// A step redone onto an event restarts at no less than this many times
/// [`underflow_limit`]: a sliver onto a second event just behind the first (the law's two
/// kinks coincide when `L_p = h`, and two located times differ by the dense output's
/// rounding, ~1e-14 s) would otherwise hand its own size on to the next step and underflow.
pub const RESTART_FLOOR: f64 = 1e3;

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

    /// Accept the trial step of size `h`, ending at `t_end` (`t + h` up to rounding): move to
    /// its end and build its dense output. The end is taken as given rather than summed, so
    /// that a step cut to land on a limit lands on it exactly (`t + (limit - t)` can round an
    /// ulp short of `limit`, which left a sliver below [`underflow_limit`] to step).
    fn accept<S: OdeSystem + ?Sized>(&mut self, h: f64, t_end: f64)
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
        st.t = t_end;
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
            let lands = h >= span * (1.0 - 1e-12) || t + 1.01 * h >= t_limit;
            if lands {
                h = span;
            }
            if h <= underflow_limit(t) {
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
                    self.accept(h, if lands { t_limit } else { t + h });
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
        self.accept(h, t_end);
        self.st.has_prev = keep_prev;
        // The solution is not smooth across the event: start again with a cautious step.
        self.st.h = h
            .min(self.st.h)
            .max(1e-3 * h)
            .max(RESTART_FLOOR * underflow_limit(t_end));
        self.method.reset();
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// `y'' = -y` as a first-order system.
    pub(crate) struct Oscillator;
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
}
