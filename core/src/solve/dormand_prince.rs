//! The explicit integrator: Dormand-Prince 5(4) (Hairer, Norsett & Wanner, Solving ODEs I, code
//! DOPRI5) as a [`Method`] of the [`Stepper`], with its coefficients from
//! [`super::tableau::DORMAND_PRINCE_5`].

use super::stepper::{Method, SAFETY, StepState, Stepper, Trial};
use super::system::OdeSystem;
use super::tableau::DORMAND_PRINCE_5 as T;

// The coefficients the stages below use, read from the tableau at compile time (named as in
// Hairer's DOPRI5, so that the loops read as the book's formulas).
const C2: f64 = T.c[1];
const C3: f64 = T.c[2];
const C4: f64 = T.c[3];
const C5: f64 = T.c[4];
const A21: f64 = T.a[1][0];
const A31: f64 = T.a[2][0];
const A32: f64 = T.a[2][1];
const A41: f64 = T.a[3][0];
const A42: f64 = T.a[3][1];
const A43: f64 = T.a[3][2];
const A51: f64 = T.a[4][0];
const A52: f64 = T.a[4][1];
const A53: f64 = T.a[4][2];
const A54: f64 = T.a[4][3];
const A61: f64 = T.a[5][0];
const A62: f64 = T.a[5][1];
const A63: f64 = T.a[5][2];
const A64: f64 = T.a[5][3];
const A65: f64 = T.a[5][4];
const A71: f64 = T.a[6][0];
const A73: f64 = T.a[6][2];
const A74: f64 = T.a[6][3];
const A75: f64 = T.a[6][4];
const A76: f64 = T.a[6][5];
const E1: f64 = T.e[0];
const E3: f64 = T.e[2];
const E4: f64 = T.e[3];
const E5: f64 = T.e[4];
const E6: f64 = T.e[5];
const E7: f64 = T.e[6];
const D1: f64 = T.d[0];
const D3: f64 = T.d[2];
const D4: f64 = T.d[3];
const D5: f64 = T.d[4];
const D6: f64 = T.d[5];
const D7: f64 = T.d[6];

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
