//! One slice of a sweep's runs, for one job of a job array on a batch cluster: `--shard K/N`
//! runs the K-th of N contiguous slices of the runs, in the sweep's order, so that the shards'
//! rows, concatenated from the first to the N-th, are the unsharded results, each run once.

use std::ops::Range;
use std::str::FromStr;

use anyhow::{Result, bail};

/// The K-th (from 1) of N slices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// K, from 1 to [`Self::count`].
    pub index: usize,
    /// N, at least 1.
    pub count: usize,
}

/// What `--shard` allows, in the words of an error.
const ALLOWED: &str = "K/N with whole numbers 1 <= K <= N, e.g. 3/8 for the third of eight slices";

impl FromStr for Shard {
    type Err = String;

    /// `K/N`.
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("{s:?} (allowed: {ALLOWED})");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl Shard {
    /// The indices of this shard's runs among `runs` runs: the K-th of N slices whose lengths
    /// differ by one at most. Refused when the sweep has fewer runs than slices (a shard would
    /// have none, and an empty results.csv has no columns to join on).
    pub fn range(&self, runs: usize) -> Result<Range<usize>> {
        if self.count > runs {
            bail!(
                "invalid --shard: {}/{} (allowed: at most as many slices as the sweep has runs, {runs})",
                self.index,
                self.count
            );
        }
        let at = |k: usize| k * runs / self.count;
        Ok(at(self.index - 1)..at(self.index))
    }

    /// This shard's elements of `all` (the sweep's runs, in order).
    pub fn take<T>(&self, all: Vec<T>) -> Result<Vec<T>> {
        let range = self.range(all.len())?;
        Ok(all
            .into_iter()
            .enumerate()
            .filter(|(i, _)| range.contains(i))
            .map(|(_, r)| r)
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shards_cover_every_run_once_in_order() {
        for runs in [1, 2, 7, 27, 100] {
            for n in 1..=runs.min(9) {
                let all: Vec<usize> = (1..=n)
                    .flat_map(|k| {
                        Shard { index: k, count: n }
                            .take((0..runs).collect())
                            .unwrap()
                    })
                    .collect();
                assert_eq!(all, (0..runs).collect::<Vec<_>>(), "{runs} runs in {n}");
            }
        }
    }

    #[test]
    fn bad_shards_are_refused() {
        for s in ["0/3", "4/3", "3", "a/3", "1/0", "-1/3", "1/3/4"] {
            assert!(s.parse::<Shard>().is_err(), "{s}");
        }
        assert_eq!("2/3".parse(), Ok(Shard { index: 2, count: 3 }));
        assert!(Shard { index: 1, count: 4 }.range(3).is_err());
    }
}
