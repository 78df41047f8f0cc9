//! The explicit integrator: Dormand-Prince 5(4) (Hairer, Norsett & Wanner, Solving ODEs I, code
//! DOPRI5) as a [`Method`] of the [`Stepper`], with its coefficients from
//! [`super::tableau::DORMAND_PRINCE_5`].

use super::stepper::{Method, SAFETY, StepState, Stepper, Trial};
use super::system::OdeSystem;
// The coefficients, read from the tableau: `T.a[i][j]` is Hairer's `a_(i+1)(j+1)` (rows and
// columns from 0). The indices are constants, so each entry compiles to the number itself.
use super::tableau::DORMAND_PRINCE_5 as T;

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
        let (y, k1, ynew, dynew) = st.trial();
        // Re-slicing everything to n lets the compiler drop the bounds checks in the loops.
        let (y, k1) = (&y[..n], &k1[..n]);
        let (ynew, dynew) = (&mut ynew[..n], &mut dynew[..n]);
        self.stages(sys, t, h, y, k1);
        self.solution(h, y, k1, ynew);
        sys.rhs(t + h, ynew, dynew);
        let nc = sys.controlled_dim().min(n);
        self.error_estimate(h, k1, dynew, nc);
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
                * (T.d[0] * k1[i]
                    + T.d[2] * k3[i]
                    + T.d[3] * k4[i]
                    + T.d[4] * k5[i]
                    + T.d[5] * k6[i]
                    + T.d[6] * dynew[i]);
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

impl DormandPrince {
    /// Stages 2 to 6 of a step of size `h` from `(t, y)`, where `k1 = f(t, y)`, into `k2`..`k6`.
    #[inline]
    fn stages<S: OdeSystem + ?Sized>(&mut self, sys: &S, t: f64, h: f64, y: &[f64], k1: &[f64]) {
        let n = y.len();
        let DormandPrince {
            k2,
            k3,
            k4,
            k5,
            k6,
            ytmp,
            ..
        } = self;
        let (k2, k3, k4, k5, k6) = (
            &mut k2[..n],
            &mut k3[..n],
            &mut k4[..n],
            &mut k5[..n],
            &mut k6[..n],
        );
        let ytmp = &mut ytmp[..n];
        for i in 0..n {
            ytmp[i] = y[i] + h * T.a[1][0] * k1[i];
        }
        sys.rhs(t + T.c[1] * h, ytmp, k2);
        for i in 0..n {
            ytmp[i] = y[i] + h * (T.a[2][0] * k1[i] + T.a[2][1] * k2[i]);
        }
        sys.rhs(t + T.c[2] * h, ytmp, k3);
        for i in 0..n {
            ytmp[i] = y[i] + h * (T.a[3][0] * k1[i] + T.a[3][1] * k2[i] + T.a[3][2] * k3[i]);
        }
        sys.rhs(t + T.c[3] * h, ytmp, k4);
        for i in 0..n {
            ytmp[i] = y[i]
                + h * (T.a[4][0] * k1[i]
                    + T.a[4][1] * k2[i]
                    + T.a[4][2] * k3[i]
                    + T.a[4][3] * k4[i]);
        }
        sys.rhs(t + T.c[4] * h, ytmp, k5);
        for i in 0..n {
            ytmp[i] = y[i]
                + h * (T.a[5][0] * k1[i]
                    + T.a[5][1] * k2[i]
                    + T.a[5][2] * k3[i]
                    + T.a[5][3] * k4[i]
                    + T.a[5][4] * k5[i]);
        }
        sys.rhs(t + h, ytmp, k6);
    }

    /// The step's 5th-order solution `ynew` from its stages.
    #[inline]
    fn solution(&self, h: f64, y: &[f64], k1: &[f64], ynew: &mut [f64]) {
        let n = y.len();
        let (k3, k4, k5, k6) = (&self.k3[..n], &self.k4[..n], &self.k5[..n], &self.k6[..n]);
        for i in 0..n {
            ynew[i] = y[i]
                + h * (T.a[6][0] * k1[i]
                    + T.a[6][2] * k3[i]
                    + T.a[6][3] * k4[i]
                    + T.a[6][4] * k5[i]
                    + T.a[6][5] * k6[i]);
        }
    }

    /// The error estimate of the step, for its first `nc` components (the controlled ones),
    /// into the stage workspace `ytmp` (free now); `dynew = f(ynew)` is the seventh stage.
    #[inline]
    fn error_estimate(&mut self, h: f64, k1: &[f64], dynew: &[f64], nc: usize) {
        let n = k1.len();
        let (k3, k4, k5, k6) = (&self.k3[..n], &self.k4[..n], &self.k5[..n], &self.k6[..n]);
        let ytmp = &mut self.ytmp[..n];
        for i in 0..nc {
            ytmp[i] = h
                * (T.e[0] * k1[i]
                    + T.e[2] * k3[i]
                    + T.e[3] * k4[i]
                    + T.e[4] * k5[i]
                    + T.e[5] * k6[i]
                    + T.e[6] * dynew[i]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::stepper::tests::{Oscillator, check_truncation, oscillator_to_ten};

    #[test]
    fn harmonic_oscillator_to_tolerance() {
        let (_, end, worst) = oscillator_to_ten::<_, DormandPrince>(&Oscillator, 1e-10, &[0.37]);
        assert!(end < 1e-8, "{end}");
        assert!(worst < 1e-8, "dense output error {worst}");
    }

    /// Step `y'' = -y` from `(1, 0)` (the system `sys`) twice, then redo the last step to end
    /// halfway through it: the stepper ends on that time, on the solution, with the step before

    #[test]
    fn truncation_ends_on_the_requested_time() {
        check_truncation::<_, DormandPrince>(&Oscillator);
    }
}
