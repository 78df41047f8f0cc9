//! Peaks of a series, and the rule that makes a local maximum the paper's "first peak"
//! ([`PEAK_PROMINENCE`]). One rule for both places that look for it: the solver's peak tracker,
//! which brackets a peak at its step ends and locates it on the dense solution
//! ([`crate::simulate`]), and [`first_local_maximum`] on sampled series (a rapier drop, a
//! recorded time series).

use serde::Serialize;

/// A local maximum of a quantity: its time (s, 0 at impact) and value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct Peak {
    pub t: f64,
    pub value: f64,
}

/// How far a first peak must stand out, as a fraction of the run's scale: the first peak is the
/// first local maximum that rises above the series' value at the start (impact) by more than
/// `PEAK_PROMINENCE * scale` ([`first_peak_floor`]). The solver's tracker takes for `scale` the
/// force scale `q = 0.5 rho A U0^2` (over a segment's mass for a specific force);
/// [`first_local_maximum`] the series' own excursion.
///
/// Why: before the compression wave crosses a long neck the rear body is in free fall, and its
/// `C_body` is zero up to rounding, so ripples of ~1e-14 are local maxima too (measured at
/// N = 200: the "first peak" was 0.0 at t* = 0.0026, with `jerk_body` 0, the slam's 1.78 coming
/// at t* = 1.85). A slam's peak is of the order of the force scale (the paper's first peaks run
/// from 0.14 to 15 q, docs/model.md section 8), a ripple of the order of rounding or of the
/// solver's tolerance (rtol 1e-7 on the state): 1e-3 lies orders of magnitude from both, so
/// neither the paper's N = 2 peaks (Table 3 and the claims print the same numbers) nor a long
/// neck's slam depend on its exact value. (A further condition, that the value fall back by as
/// much after the peak, was tried and left out: the step ends that see the fall are too coarse
/// to decide it the same way at every tolerance.)
pub const PEAK_PROMINENCE: f64 = 1e-3;

/// The level a first peak must rise above: the value at the start `at_start` plus
/// [`PEAK_PROMINENCE`] of `scale`.
#[inline]
pub fn first_peak_floor(at_start: f64, scale: f64) -> f64 {
    at_start + PEAK_PROMINENCE * scale
}

/// Whether the middle of three consecutive samples is a local maximum: above the one before,
/// not below the one after (a plateau peaks at its first sample).
#[inline]
pub fn is_local_maximum(before: f64, at: f64, after: f64) -> bool {
    at > before && at >= after
}

/// The first peak of `(t, value)` samples in time order: the first local maximum
/// ([`is_local_maximum`]: above the sample before it, not below the one after it) that rises
/// above the first sample by more than [`PEAK_PROMINENCE`] of the series' own excursion,
/// `max_i |value_i - value_0|` ([`first_peak_floor`]).
///
/// The rule is the solver's ([`PEAK_PROMINENCE`]), with the scale taken from the samples
/// because a series does not say what it measures: the excursion is in the series' unit and does
/// not move with an offset (a force with a static load, an accelerometer at rest reading `g`),
/// and it is at least the slam's own rise, so a ripple of rounding before the slam (a long
/// neck's rear body in free fall) is never the first peak, while the slam is (the paper's first
/// peaks are 1 % or more of their run's largest value: 0.14 q against at most ~15 q). A series
/// with no slam in it at all has only its ripples for a scale; where the scale is known, pass it
/// to [`first_local_maximum_scaled`] (for `C = F / q` it is 1, exactly the solver's rule).
///
/// `None` when no local maximum rises that far, or the samples hold fewer than three points.
pub fn first_local_maximum(samples: impl IntoIterator<Item = (f64, f64)>) -> Option<Peak> {
    let samples: Vec<(f64, f64)> = samples.into_iter().collect();
    let v0 = samples.first()?.1;
    let excursion = samples.iter().map(|s| (s.1 - v0).abs()).fold(0.0, f64::max);
    first_local_maximum_scaled(samples, excursion)
}

/// [`first_local_maximum`] with the run's scale given (in the samples' unit): the first local
/// maximum above `first_peak_floor(value_0, scale)`. The samples' own rise and fall brackets a
/// peak the same way as the solver's peak tracker does before refining it on the dense
/// solution.
pub fn first_local_maximum_scaled(
    samples: impl IntoIterator<Item = (f64, f64)>,
    scale: f64,
) -> Option<Peak> {
    let mut it = samples.into_iter();
    let (mut a, mut b) = (it.next()?, it.next()?);
    let floor = first_peak_floor(a.1, scale);
    for c in it {
        if b.1 > floor && is_local_maximum(a.1, b.1, c.1) {
            return Some(Peak { t: b.0, value: b.1 });
        }
        (a, b) = (b, c);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(v: &[f64]) -> Vec<(f64, f64)> {
        v.iter()
            .enumerate()
            .map(|(i, &x)| (0.1 * i as f64, x))
            .collect()
    }

    #[test]
    fn the_first_rise_then_fall_is_the_peak() {
        let p = first_local_maximum(series(&[0.0, 1.0, 3.0, 2.0, 5.0, 1.0])).unwrap();
        assert_eq!((p.t, p.value), (0.2, 3.0));
        // A plateau peaks at its first sample.
        let p = first_local_maximum(series(&[0.0, 2.0, 2.0, 1.0])).unwrap();
        assert_eq!((p.t, p.value), (0.1, 2.0));
    }

    #[test]
    fn no_peak_without_a_rise_and_a_fall() {
        assert_eq!(first_local_maximum(series(&[0.0, 1.0, 2.0, 3.0])), None);
        assert_eq!(first_local_maximum(series(&[3.0, 2.0, 1.0])), None);
        assert_eq!(first_local_maximum(series(&[1.0, 2.0])), None);
        assert_eq!(first_local_maximum(std::iter::empty()), None);
        assert_eq!(first_local_maximum(series(&[1.0, 1.0, 1.0, 1.0])), None);
    }

    /// A long neck's rear body: free fall, rounding ripples, then the slam.
    fn rippled_slam(ripple: f64) -> Vec<(f64, f64)> {
        let mut v = vec![0.0, ripple, 0.0, 0.5 * ripple, -ripple, 0.0];
        v.extend([0.2, 0.9, 1.78, 1.2, 0.4, 0.9, 0.3]);
        series(&v)
    }

    #[test]
    fn a_ripple_below_the_prominence_is_skipped_and_the_slam_found() {
        // 1e-14 (what the solver's rounding leaves) and just under the threshold,
        // 1e-3 of the excursion 1.78.
        for ripple in [1e-14, 0.99 * PEAK_PROMINENCE * 1.78] {
            let p = first_local_maximum(rippled_slam(ripple)).unwrap();
            assert_eq!((p.t, p.value), (0.1 * 8.0, 1.78), "ripple {ripple:e}");
        }
        // A bump above it is a peak: the rule skips ripples, not small peaks.
        let p = first_local_maximum(rippled_slam(1.01 * PEAK_PROMINENCE * 1.78)).unwrap();
        assert_eq!(p.t, 0.1);
        // With the scale given: C = F / q has scale 1, the solver's rule.
        let p = first_local_maximum_scaled(rippled_slam(0.9e-3), 1.0).unwrap();
        assert_eq!(p.value, 1.78);
        let p = first_local_maximum_scaled(rippled_slam(1.1e-3), 1.0).unwrap();
        assert_eq!(p.t, 0.1);
    }

    #[test]
    fn the_rule_does_not_move_with_an_offset_or_a_unit() {
        // An accelerometer at rest reads g: the same series on top of it, in other units.
        let base = rippled_slam(1e-12);
        let shifted: Vec<_> = base.iter().map(|&(t, v)| (t, 9.81 + 250.0 * v)).collect();
        let (a, b) = (
            first_local_maximum(base).unwrap(),
            first_local_maximum(shifted).unwrap(),
        );
        assert_eq!(a.t, b.t);
        assert_eq!(b.value, 9.81 + 250.0 * 1.78);
    }
}
