//! The bounded reparametrisation and scaling of the unknowns the optimiser sees.
//!
//! A bounded global `x` in `[lo, hi]` is `x = lo + (hi - lo) (1 + sin(theta)) / 2` (the
//! transformation of MINUIT and lmfit): every `theta` is inside the bounds, the middle of the
//! bounds is `theta = 0`, and the whole interval spans `theta` in `[-pi/2, pi/2]`, so every
//! global is of order one whatever its unit. A contact time is bounded the same way, within
//! [`crate::nuisance::CONTACT_SLACK`] of the one detected on its record's slam; a bias moves in
//! units of [`BIAS_SCALE`].
/// The unit of a bias's internal coordinate (g).
pub const BIAS_SCALE: f64 = 1e-2;

/// One bounded interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounded {
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

impl Bounded {
    /// The value at internal coordinate `theta`.
    pub fn value(&self, theta: f64) -> f64 {
        let x = self.lo + (self.hi - self.lo) * 0.5 * (1.0 + theta.sin());
        x.clamp(self.lo, self.hi)
    }

    /// The internal coordinate of `x` (clamped into the bounds first).
    pub fn theta(&self, x: f64) -> f64 {
        let u = 2.0 * (x.clamp(self.lo, self.hi) - self.lo) / (self.hi - self.lo) - 1.0;
        u.clamp(-1.0, 1.0).asin()
    }

    /// `dx / dtheta` at `theta`.
    pub fn slope(&self, theta: f64) -> f64 {
        (self.hi - self.lo) * 0.5 * theta.cos()
    }

    /// Whether `x` lies on a bound, to within `1e-4` of the interval. Near a bound the map
    /// is flat (`x - hi ~ (theta - pi/2)^2`), so the optimiser stops short of it by up to
    /// `1e-6` of the interval (measured: 7.4e-7 for a coefficient pressed on its bound); a
    /// value that close has its errors cut by the bound all the same.
    pub fn on_bound(&self, x: f64) -> bool {
        let tol = 1e-4 * (self.hi - self.lo);
        x <= self.lo + tol || x >= self.hi - tol
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_round_trips_and_stays_inside() {
        let b = Bounded { lo: 0.1, hi: 3.0 };
        for x in [0.1, 0.5, 1.55, 2.999] {
            assert!((b.value(b.theta(x)) - x).abs() < 1e-12);
        }
        assert_eq!(b.theta(1.55), 0.0);
        for t in [-10.0, 2.0, 7.5] {
            let x = b.value(t);
            assert!((0.1..=3.0).contains(&x));
        }
        let t = 0.3;
        let d = (b.value(t + 1e-6) - b.value(t - 1e-6)) / 2e-6;
        assert!((d - b.slope(t)).abs() < 1e-6);
    }
}
