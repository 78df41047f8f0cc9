//! Root finding and maximisation on one variable (Brent's methods): the time of an event inside
//! a step, and of a force peak on the dense output.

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
            let (p, q) = interpolation(a, b, c, fa, fb, fc, m);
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

/// Brent's interpolated step from the best estimate `b` as `p / q` (`p >= 0`): the secant
/// through `a` and `b` where `a = c`, else inverse quadratic interpolation through `a`, `b`,
/// `c`; `m` is half the bracket `(c - b) / 2`.
fn interpolation(a: f64, b: f64, c: f64, fa: f64, fb: f64, fc: f64, m: f64) -> (f64, f64) {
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
    (p, q)
}

/// The golden section's smaller part, `(3 - sqrt 5) / 2`.
const CGOLD: f64 = 0.381_966_011_250_105_1;

/// Brent's method (parabolic steps, golden-section fallback) for the maximum of `f` on `[a, b]`,
/// located to `xtol`: `(t, f(t))`. It converges superlinearly on a smooth peak and still finds a
/// kink, where it falls back to golden sections.
pub fn brent_max(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, xtol: f64) -> (f64, f64) {
    // Minimise -f.
    let mut g = |x: f64| -f(x);
    let (a, b) = (a.min(b), a.max(b));
    let x = a + CGOLD * (b - a);
    let fx = g(x);
    let mut s = Search {
        a,
        b,
        x,
        w: x,
        v: x,
        fx,
        fw: fx,
        fv: fx,
    };
    let (mut d, mut e): (f64, f64) = (0.0, 0.0);
    for _ in 0..200 {
        let xm = 0.5 * (s.a + s.b);
        let tol1 = xtol + 1e-15 * s.x.abs();
        let tol2 = 2.0 * tol1;
        if (s.x - xm).abs() <= tol2 - 0.5 * (s.b - s.a) {
            break;
        }
        let parabolic = if e.abs() > tol1 {
            s.parabolic_step(e, xm, tol1, tol2)
        } else {
            None
        };
        match parabolic {
            Some(step) => {
                e = d;
                d = step;
            }
            None => {
                e = if s.x >= xm { s.a - s.x } else { s.b - s.x };
                d = CGOLD * e;
            }
        }
        let u = if d.abs() >= tol1 {
            s.x + d
        } else {
            s.x + tol1.copysign(d)
        };
        s.update(u, g(u));
    }
    (s.x, -s.fx)
}

/// The state of [`brent_max`]'s search for a minimum of `g = -f`: the bracket `[a, b]`, the best
/// point `x`, the second best `w` and the one before it `v`, with their values.
struct Search {
    a: f64,
    b: f64,
    x: f64,
    w: f64,
    v: f64,
    fx: f64,
    fw: f64,
    fv: f64,
}

impl Search {
    /// The step to the minimum of the parabola through `x`, `w` and `v`, if it lies inside the
    /// bracket and is shorter than half the step before last `e`; kept `tol1` off the bracket's
    /// ends (within `tol2` of them it steps `tol1` towards the middle `xm`).
    fn parabolic_step(&self, e: f64, xm: f64, tol1: f64, tol2: f64) -> Option<f64> {
        let Search {
            a,
            b,
            x,
            w,
            v,
            fx,
            fw,
            fv,
        } = *self;
        let r = (x - w) * (fx - fv);
        let mut q = (x - v) * (fx - fw);
        let mut p = (x - v) * q - (x - w) * r;
        q = 2.0 * (q - r);
        if q > 0.0 {
            p = -p;
        }
        q = q.abs();
        if !(p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x)) {
            return None;
        }
        let d = p / q;
        let u = x + d;
        Some(if u - a < tol2 || b - u < tol2 {
            tol1.copysign(xm - x)
        } else {
            d
        })
    }

    /// Take the new point `u`, where `g(u) = fu`: narrow the bracket and keep the three best
    /// points.
    fn update(&mut self, u: f64, fu: f64) {
        if fu <= self.fx {
            if u >= self.x {
                self.a = self.x;
            } else {
                self.b = self.x;
            }
            (self.v, self.fv) = (self.w, self.fw);
            (self.w, self.fw) = (self.x, self.fx);
            (self.x, self.fx) = (u, fu);
        } else {
            if u < self.x {
                self.a = u;
            } else {
                self.b = u;
            }
            if fu <= self.fw || self.w == self.x {
                (self.v, self.fv) = (self.w, self.fw);
                (self.w, self.fw) = (u, fu);
            } else if fu <= self.fv || self.v == self.x || self.v == self.w {
                (self.v, self.fv) = (u, fu);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
