//! An L-stable Rosenbrock integrator, RODAS4 (Hairer & Wanner, Solving ODEs II, section IV.7,
//! code RODAS), with error control, dense output and the same step / redo-to-an-event interface
//! as the explicit [`super::dormand_prince::Dopri5`], for chains too stiff for an explicit method.
//!
//! Why a Rosenbrock method: a long neck's links are stiff (a shared spring makes each of the
//! N - 1 links N - 1 times stiffer, docs/model.md section 4) and, with the damper shared too, most of its modes
//! are overdamped with real eigenvalues down to `-max (c_(i-1) + c_i) / m_i ~ -1e9 /s`. An explicit
//! method's stable step falls as 1/N there; an L-stable one damps those modes out at any step,
//! so its step is set by the accuracy the slam needs, independent of N. A Rosenbrock method is
//! linearly implicit: one exact Jacobian (the problem's, [`StiffSystem`]; the chain's is [`crate::model::jacobian`]) and one O(N) factorization of
//! `I - h gamma J` per step, then six linear solves, no Newton iteration (so no convergence
//! test, no iteration count to tune, and a cost per step that is exactly known). An ESDIRK or
//! Radau IIA method would need Newton iterations per stage; Radau IIA also couples its stages
//! into a 3N-wide complex system, which breaks the tridiagonal solve. RODAS4 is order 4 with an
//! embedded order-3 solution (the error estimate), both L-stable and stiffly accurate (the last
//! stage is the solution, so a stiff component is where the equation puts it), and has a
//! cubic dense output of its own (order 3), enough to locate events and peaks on.
//!
//! Why written here: no well-kept Rust crate gives events, dense output, a cloneable and
//! serializable state and a structured (tridiagonal) linear solve together; `ode_solvers` has no
//! implicit method, `differential-equations` and `russell_ode` drive the whole solve through
//! callbacks and factor general dense or sparse matrices. The system here is autonomous
//! (`f` does not depend on t), so the method's `df/dt` terms are left out.
//!
//! The coefficients are those of Hairer's RODAS (method 1, Hairer & Wanner's RODAS4), in the
//! transformed variables `u_i` of the book (IV.7.25): `W = I / (h gamma) - J`,
//! `W u_i = f(y0 + sum_j a_ij u_j) + sum_j (c_ij / h) u_j`, `y1 = y0 + u1 + .. + u6` arranged so
//! that the last two stages add `u5` and `u6`; `u6` is the error estimate.

use serde::{Deserialize, Serialize};

use super::stepper::{MAX_SHRINK, Method, SAFETY, StepState, Stepper, Trial};
use super::system::OdeSystem;
// The coefficients, read from the tableau: `T.a[i][j]` is Hairer's `a_(i+1)(j+1)` (rows and
// columns from 0), `T.h[k]` his `H_(k+2)j`. The indices are constants, so each entry compiles to
// the number itself.
use super::tableau::RODAS4 as T;

/// The shifted matrix `I - a J` is singular (a pivot vanished): the step is too long.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Singular;

/// A Jacobian that can factor and solve its shifted system `(I - a J) z = r`.
pub trait ShiftedSolve: Clone + Default {
    /// Factor `I - a J`.
    fn factor(&mut self, a: f64) -> std::result::Result<(), Singular>;
    /// Solve `(I - a J) z = r` with the last factorization.
    fn solve(&self, r: &[f64], z: &mut [f64]);
}

/// An autonomous system with its exact Jacobian.
pub trait StiffSystem: OdeSystem {
    type Jacobian: ShiftedSolve;
    /// A Jacobian of the system's size.
    fn new_jacobian(&self) -> Self::Jacobian;
    /// `j = df/dy` at `y`.
    fn jacobian(&self, y: &[f64], j: &mut Self::Jacobian);
    /// Whether `j` was made for this system (a deserialized solver comes without one).
    fn fits(&self, j: &Self::Jacobian) -> bool;
}

/// Step-size factors: at most 6 times longer, at least 5 times shorter ([`MAX_SHRINK`]), safety
/// 0.9 ([`SAFETY`]) (RODAS's).
const GROW: f64 = 6.0;
const SHRINK: f64 = 1.0 / MAX_SHRINK;

/// RODAS4 as a [`Method`]: its stages, its Jacobian and the predictive step-size controller's
/// memory. The Jacobian is a workspace, rebuilt at every step, and is not serialized.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Rosenbrock<J: ShiftedSolve> {
    /// The last accepted step and its error, for Gustafsson's predictive controller (0: none).
    h_acc: f64,
    err_acc: f64,
    u: [Vec<f64>; 6],
    ytmp: Vec<f64>,
    rtmp: Vec<f64>,
    #[serde(skip)]
    jac: J,
}

/// The implicit integrator: RODAS4 with error control, dense output and the redo of the last
/// step onto an event. Its whole state: cloning (or serializing) it snapshots the solve.
pub type Rodas4<J> = Stepper<Rosenbrock<J>>;

impl<J: ShiftedSolve, S: StiffSystem<Jacobian = J> + ?Sized> Method<S> for Rosenbrock<J> {
    /// Order 3 error estimate: `h_new = h (0.9 / err)^(1/4)`.
    const EXPONENT: f64 = 0.25;
    /// A singular shifted matrix or an overflow: much shorter.
    const FAILED: f64 = 0.25;

    fn new(sys: &S) -> Self {
        let z = vec![0.0; sys.dim()];
        Rosenbrock {
            h_acc: 0.0,
            err_acc: 0.0,
            u: std::array::from_fn(|_| z.clone()),
            ytmp: z.clone(),
            rtmp: z,
            jac: sys.new_jacobian(),
        }
    }

    /// Hairer's first guess, `0.01 |y| / |f|` in the error norm ([`StepState::first_guess`];
    /// the controller corrects it within a few steps, up to 6x a step). A stiff rate would make
    /// a second-derivative estimate meaningless, so none is made.
    fn initial_step(&mut self, _sys: &S, st: &mut StepState) -> f64 {
        st.first_guess().0.min(st.tolerances().max_step)
    }

    /// Returns `None` if `I - h gamma J` is singular.
    fn attempt(&mut self, sys: &S, st: &mut StepState, h: f64) -> Option<f64> {
        let n = st.y().len();
        let t = st.t();
        if !sys.fits(&self.jac) {
            self.jac = sys.new_jacobian();
        }
        sys.jacobian(st.y(), &mut self.jac);
        st.count(0, 1);
        let hg = h * T.gamma;
        self.jac.factor(hg).ok()?;
        let (y, f0, ynew, dynew) = st.trial();
        let (y, f0) = (&y[..n], &f0[..n]);
        self.first_stages(sys, t, hg, y, f0);
        self.last_stages(sys, t, hg, y);
        let (ytmp, u6) = (&self.ytmp[..n], &self.u[5]);
        for i in 0..n {
            ynew[i] = ytmp[i] + u6[i];
        }
        sys.rhs(t + h, ynew, dynew);
        st.count(6, 0);
        // u6 is the error estimate.
        let nc = sys.controlled_dim().min(n);
        Some(st.error_norm(&self.u[5], nc))
    }

    fn dense_output(&self, step: Trial<'_>, r: &mut [f64]) {
        let Trial { y, ynew, .. } = step;
        let n = y.len();
        let [u1, u2, u3, u4, u5, _] = &self.u;
        // (1 - th) y0 + th (y1 + (1 - th) (d1 + th d2))
        //   = y0 + th ((y1 - y0) + (1 - th) (d1 + th (d2 + (1 - th) 0))).
        for i in 0..n {
            r[i] = y[i];
            r[n + i] = ynew[i] - y[i];
            r[2 * n + i] = T.h[0][0] * u1[i]
                + T.h[0][1] * u2[i]
                + T.h[0][2] * u3[i]
                + T.h[0][3] * u4[i]
                + T.h[0][4] * u5[i];
            r[3 * n + i] = T.h[1][0] * u1[i]
                + T.h[1][1] * u2[i]
                + T.h[1][2] * u3[i]
                + T.h[1][3] * u4[i]
                + T.h[1][4] * u5[i];
            r[4 * n + i] = 0.0;
        }
    }

    fn accepted(&mut self, err: f64, h: f64) -> f64 {
        let mut fac =
            (err.powf(<Self as Method<S>>::EXPONENT) / SAFETY).clamp(1.0 / GROW, 1.0 / SHRINK);
        // Gustafsson's predictive controller (RODAS's default): fewer rejections where the
        // error grows step after step, as it does into the slam.
        if self.h_acc > 0.0 {
            let gus = (self.h_acc / h) * (err * err / self.err_acc).powf(0.25) / SAFETY;
            fac = fac.max(gus.clamp(1.0 / GROW, 1.0 / SHRINK));
        }
        self.h_acc = h;
        self.err_acc = err.max(1e-2);
        fac
    }

    fn reset(&mut self) {
        self.h_acc = 0.0;
        self.err_acc = 0.0;
    }
}

impl<J: ShiftedSolve> Rosenbrock<J> {
    /// Stages 1 to 3 of a trial step from `y` (where `f(y) = f0`) into `u1`..`u3`, with
    /// `hg = h gamma` and `I - hg J` factored.
    #[inline]
    fn first_stages<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        hg: f64,
        y: &[f64],
        f0: &[f64],
    ) {
        let n = y.len();
        let Rosenbrock {
            u, ytmp, rtmp, jac, ..
        } = self;
        let (ytmp, rtmp) = (&mut ytmp[..n], &mut rtmp[..n]);
        let [u1, u2, u3, ..] = u;
        // Stage 1: (I - hg J) u1 = hg f(y0).
        for i in 0..n {
            rtmp[i] = hg * f0[i];
        }
        jac.solve(rtmp, u1);
        // Stage 2.
        for i in 0..n {
            ytmp[i] = y[i] + T.a[1][0] * u1[i];
        }
        sys.rhs(t, ytmp, rtmp);
        for i in 0..n {
            rtmp[i] = hg * rtmp[i] + T.gamma * (T.c[1][0] * u1[i]);
        }
        jac.solve(rtmp, u2);
        // Stage 3.
        for i in 0..n {
            ytmp[i] = y[i] + T.a[2][0] * u1[i] + T.a[2][1] * u2[i];
        }
        sys.rhs(t, ytmp, rtmp);
        for i in 0..n {
            rtmp[i] = hg * rtmp[i] + T.gamma * (T.c[2][0] * u1[i] + T.c[2][1] * u2[i]);
        }
        jac.solve(rtmp, u3);
    }

    /// Stages 4 to 6 of the trial step [`Self::first_stages`] began, into `u4`..`u6`, leaving
    /// the embedded (order 3) solution `y0 + u1 + .. + u5` in `ytmp`.
    #[inline]
    fn last_stages<S: OdeSystem + ?Sized>(&mut self, sys: &S, t: f64, hg: f64, y: &[f64]) {
        let n = y.len();
        let Rosenbrock {
            u, ytmp, rtmp, jac, ..
        } = self;
        let (ytmp, rtmp) = (&mut ytmp[..n], &mut rtmp[..n]);
        let [u1, u2, u3, u4, u5, u6] = u;
        // Stage 4.
        for i in 0..n {
            ytmp[i] = y[i] + T.a[3][0] * u1[i] + T.a[3][1] * u2[i] + T.a[3][2] * u3[i];
        }
        sys.rhs(t, ytmp, rtmp);
        for i in 0..n {
            rtmp[i] = hg * rtmp[i]
                + T.gamma * (T.c[3][0] * u1[i] + T.c[3][1] * u2[i] + T.c[3][2] * u3[i]);
        }
        jac.solve(rtmp, u4);
        // Stage 5.
        for i in 0..n {
            ytmp[i] = y[i]
                + T.a[4][0] * u1[i]
                + T.a[4][1] * u2[i]
                + T.a[4][2] * u3[i]
                + T.a[4][3] * u4[i];
        }
        sys.rhs(t, ytmp, rtmp);
        for i in 0..n {
            rtmp[i] = hg * rtmp[i]
                + T.gamma
                    * (T.c[4][0] * u1[i]
                        + T.c[4][1] * u2[i]
                        + T.c[4][2] * u3[i]
                        + T.c[4][3] * u4[i]);
        }
        jac.solve(rtmp, u5);
        // Stage 6, from the embedded (order 3) solution y0 + ... + u5.
        for i in 0..n {
            ytmp[i] += u5[i];
        }
        sys.rhs(t, ytmp, rtmp);
        for i in 0..n {
            rtmp[i] = hg * rtmp[i]
                + T.gamma
                    * (T.c[5][0] * u1[i]
                        + T.c[5][1] * u2[i]
                        + T.c[5][2] * u3[i]
                        + T.c[5][3] * u4[i]
                        + T.c[5][4] * u5[i]);
        }
        jac.solve(rtmp, u6);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::system::Tolerances;

    /// A 2-by-2 system with its dense Jacobian.
    #[derive(Debug, Clone, Default)]
    struct Dense2 {
        j: [[f64; 2]; 2],
        lu: [[f64; 2]; 2],
    }
    impl ShiftedSolve for Dense2 {
        fn factor(&mut self, a: f64) -> std::result::Result<(), Singular> {
            let j = self.j;
            self.lu = [
                [1.0 - a * j[0][0], -a * j[0][1]],
                [-a * j[1][0], 1.0 - a * j[1][1]],
            ];
            let det = self.lu[0][0] * self.lu[1][1] - self.lu[0][1] * self.lu[1][0];
            if det == 0.0 { Err(Singular) } else { Ok(()) }
        }
        fn solve(&self, r: &[f64], z: &mut [f64]) {
            let m = self.lu;
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            z[0] = (m[1][1] * r[0] - m[0][1] * r[1]) / det;
            z[1] = (m[0][0] * r[1] - m[1][0] * r[0]) / det;
        }
    }

    /// `y'' = -w^2 y - c y'` as a first-order system, linear.
    struct Damped {
        w2: f64,
        c: f64,
    }
    impl OdeSystem for Damped {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = -self.w2 * y[0] - self.c * y[1];
        }
    }
    impl StiffSystem for Damped {
        type Jacobian = Dense2;
        fn new_jacobian(&self) -> Dense2 {
            Dense2::default()
        }
        fn jacobian(&self, _y: &[f64], j: &mut Dense2) {
            j.j = [[0.0, 1.0], [-self.w2, -self.c]];
        }
        fn fits(&self, _j: &Dense2) -> bool {
            true
        }
    }

    #[test]
    fn an_oscillator_to_tolerance_with_its_dense_output() {
        let sys = Damped { w2: 1.0, c: 0.0 };
        let (s, end, worst): (Rodas4<Dense2>, _, _) =
            crate::solve::stepper::tests::oscillator_to_ten(&sys, 1e-9, &[0.2, 0.5, 0.9]);
        // Global error of a 4th-order method at rtol 1e-9 over 1.6 periods: ~1e-8.
        assert!(end < 3e-8, "{end}");
        // The dense output is of order 3: its error is a step's (h ~ 0.05), ~1e-7 at most.
        assert!(worst < 3e-7, "dense output error {worst}");
        // ~400 steps of 0.025 (a 4th-order method at 1e-9): no wasted work.
        assert!(s.stats().accepted < 600, "{:?}", s.stats());
    }

    #[test]
    fn a_very_stiff_mode_costs_no_steps() {
        // Overdamped: eigenvalues ~ -1e-3 and -1e9. An explicit method would need ~1e9 steps
        // per unit time; an L-stable one follows the slow mode.
        let sys = Damped { w2: 1e6, c: 1e9 };
        let tol = Tolerances {
            rtol: 1e-8,
            atol: 1e-12,
            max_step: 10.0,
        };
        let mut s = Rodas4::new(&sys, tol, 0.0, &[1.0, 0.0]).unwrap();
        while s.t() < 100.0 {
            s.step(&sys, 100.0).unwrap();
        }
        // The slow mode: y ~ exp(-w2 / c t) after the fast transient.
        // (the slow root of l^2 + c l + w2 = 0, written without cancellation)
        let lam = -2.0 * sys.w2 / (sys.c + (sys.c * sys.c - 4.0 * sys.w2).sqrt());
        let exact = (lam * 100.0).exp();
        assert!(
            (s.y()[0] - exact).abs() < 1e-7 * exact,
            "{} vs {exact}",
            s.y()[0]
        );
        assert!(s.stats().accepted < 200, "{:?}", s.stats());
    }

    #[test]
    fn truncation_ends_on_the_requested_time_and_the_state_serializes() {
        let sys = Damped { w2: 1.0, c: 0.0 };
        let mut s: Rodas4<Dense2> = crate::solve::stepper::tests::check_truncation(&sys);
        // A snapshot through serde goes on exactly as the original.
        let json = serde_json::to_string(&s).unwrap();
        let mut back: Rodas4<Dense2> = serde_json::from_str(&json).unwrap();
        s.step(&sys, 2.0).unwrap();
        back.step(&sys, 2.0).unwrap();
        assert_eq!(s.t(), back.t());
        assert_eq!(s.y(), back.y());
    }
}
