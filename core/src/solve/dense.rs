//! The dense output of one accepted step: the solution between its ends, for events and peaks
//! located inside a step.

/// The 4th-order continuous extension of one step, valid on `[t0, t0 + h]`.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct DenseStep {
    pub t0: f64,
    pub h: f64,
    /// `y(t0 + th h) = r1 + th (r2 + (1 - th) (r3 + th (r4 + (1 - th) r5)))`, component-wise,
    /// the five blocks of N one after the other (Hairer's form; a Rosenbrock step's cubic
    /// fits it with `r5 = 0`, [`super::rosenbrock`]).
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
