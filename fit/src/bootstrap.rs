//! Confidence intervals by resampling trials: each resample draws as many trials as the fit has,
//! with replacement, refits from the best point, and the 2.5 and 97.5 percentiles of the
//! refitted globals bound the 95 % interval. Resamples run in parallel.

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::problem::{Point, Problem};
use crate::solve::solve;

/// The outcome of a bootstrap.
#[derive(Debug, Clone, PartialEq)]
pub struct Bootstrap {
    /// The refitted globals of each resample that converged.
    pub samples: Vec<Vec<f64>>,
    /// Resamples whose refit failed or did not converge.
    pub failed: usize,
    /// Per global, the 95 % percentile interval `[low, high]`.
    pub ci95: Vec<[f64; 2]>,
}

/// `n` resamples of `problem`'s trials, each refitted from `best`; seeded by `seed`.
pub fn bootstrap(problem: &Problem, best: &Point, n: usize, seed: u64) -> Bootstrap {
    bootstrap_with_progress(problem, best, n, seed, &|_| {})
}

/// [`bootstrap`], calling `done(k)` as each resample's refit ends (`k` of `n` ended so far;
/// from any thread).
pub fn bootstrap_with_progress(
    problem: &Problem,
    best: &Point,
    n: usize,
    seed: u64,
    done: &(dyn Fn(usize) + Sync),
) -> Bootstrap {
    let ended = AtomicUsize::new(0);
    let refits: Vec<Option<Vec<f64>>> = resamples(problem.trials.len(), n, seed)
        .into_par_iter()
        .map(|picks| {
            let r = refit(problem, best, &picks);
            done(ended.fetch_add(1, Ordering::Relaxed) + 1);
            r
        })
        .collect();
    let samples: Vec<Vec<f64>> = refits.iter().flatten().cloned().collect();
    let failed = n - samples.len();
    let ci95 = (0..problem.fields.len())
        .map(|c| {
            let mut v: Vec<f64> = samples.iter().map(|s| s[c]).collect();
            v.sort_by(f64::total_cmp);
            [percentile(&v, 0.025), percentile(&v, 0.975)]
        })
        .collect();
    Bootstrap {
        samples,
        failed,
        ci95,
    }
}

/// `n` resamples of `count` trials, drawn with replacement one after the other from one
/// generator seeded by `seed` (so that each resample is independent of the others: streams
/// seeded per resample from nearby seeds would be shifted copies of each other).
fn resamples(count: usize, n: usize, seed: u64) -> Vec<Vec<usize>> {
    let mut rng = SplitMix64(seed);
    (0..n)
        .map(|_| (0..count).map(|_| rng.below(count)).collect())
        .collect()
}

/// The globals refitted on the trials `picks` (with repeats), or `None` if that failed.
fn refit(problem: &Problem, best: &Point, picks: &[usize]) -> Option<Vec<f64>> {
    let trials = picks.iter().map(|&i| problem.trials[i].clone()).collect();
    let sub = Problem::new(
        problem.fields.clone(),
        problem.bounds.clone(),
        trials,
        problem.fit_bias,
    );
    let start = Point {
        globals: best.globals.clone(),
        t0: picks.iter().map(|&i| best.t0[i]).collect(),
        bias: picks.iter().map(|&i| best.bias[i]).collect(),
    };
    let s = solve(&sub, &start, &|_| {}).ok()?;
    s.converged.then_some(s.point.globals)
}

/// The `q` quantile of sorted `v` (linear between order statistics); NaN if empty.
pub fn percentile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let x = q * (v.len() - 1) as f64;
    let (i, f) = (x.floor() as usize, x.fract());
    if i + 1 < v.len() {
        v[i] * (1.0 - f) + v[i + 1] * f
    } else {
        v[i]
    }
}

/// Vigna's SplitMix64: a small, well-mixed generator, enough to draw trials.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform index below `n`.
    fn below(&mut self, n: usize) -> usize {
        ((self.next() >> 11) as f64 / (1u64 << 53) as f64 * n as f64) as usize % n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With the default seed (16: few bits set) and others, no two of 200 resamples of 35 trials
    /// agree in more than 8 of their 35 draws (independent draws agree in 1 on average; the
    /// chance of 9 or more in a pair is below 1e-6).
    #[test]
    fn resamples_are_independent_of_each_other() {
        for seed in [16, 0, 1, 12345] {
            let r = resamples(35, 200, seed);
            for (i, a) in r.iter().enumerate() {
                for b in &r[i + 1..] {
                    let same = a.iter().zip(b).filter(|(x, y)| x == y).count();
                    assert!(same <= 8, "seed {seed}: {same} of 35 draws alike");
                }
            }
        }
    }

    #[test]
    fn percentiles_interpolate() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&v, 0.5), 3.0);
        assert_eq!(percentile(&v, 0.0), 1.0);
        assert!((percentile(&v, 0.975) - 4.9).abs() < 1e-12);
        let mut r = SplitMix64(1);
        assert!((0..1000).all(|_| r.below(7) < 7));
    }
}
