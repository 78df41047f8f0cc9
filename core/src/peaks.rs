//! Peaks of a sampled series: the paper's first peak read from samples (a rapier drop, a
//! recorded time series) rather than from the solver's dense solution.

use crate::simulate::Peak;

/// Whether the middle of three consecutive samples is a local maximum: above the one before,
/// not below the one after (a plateau peaks at its first sample).
#[inline]
pub fn is_local_maximum(before: f64, at: f64, after: f64) -> bool {
    at > before && at >= after
}

/// The first local maximum of `(t, value)` samples in time order: the first sample above the
/// one before it and not below the one after it (the solver's peak tracker brackets a peak the
/// same way before refining it on the dense solution). `None` when the samples never rise then
/// fall, or hold fewer than three points.
pub fn first_local_maximum(samples: impl IntoIterator<Item = (f64, f64)>) -> Option<Peak> {
    let mut it = samples.into_iter();
    let (mut a, mut b) = (it.next()?, it.next()?);
    for c in it {
        if is_local_maximum(a.1, b.1, c.1) {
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
    }
}
