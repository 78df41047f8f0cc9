//! What a run follows along its step ends: the law's levels it must stop on, and the peaks of
//! the forces and of the chain's shortening, bracketed at the step ends before they are located
//! on the dense solution ([`super::locate`]).

use serde::Serialize;

use crate::model::law::EventKind;
use crate::model::projectile::Projectile;
use crate::simulate::peaks::{Peak, is_local_maximum};

/// A depth the nose crosses, where the law changes form: the run stops on it.
#[derive(Debug, Clone, Copy, Serialize, serde::Deserialize)]
pub(super) struct Level {
    pub(super) kind: EventKind,
    pub(super) depth: f64,
    /// Sign of `S - depth` on the current side.
    pub(super) side: f64,
}

/// The quantities whose peaks are tracked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Observable {
    /// `m_1 f_1` (N).
    Body,
    /// `m_N f_N - L_{N-1}` (N).
    Nose,
    /// `f_N` (m/s^2).
    NoseSpecific,
}

impl Observable {
    pub(super) const ALL: [Observable; 3] =
        [Observable::Body, Observable::Nose, Observable::NoseSpecific];

    pub(super) fn value(self, p: &Projectile, y: &[f64], dy: &[f64]) -> f64 {
        match self {
            Observable::Body => p.body_force(dy),
            Observable::Nose => p.nose_force(y, dy),
            Observable::NoseSpecific => p.specific_force(dy, p.segments() - 1),
        }
    }
}

/// A shortening the run follows (m, positive when shorter than at impact).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Shortening {
    /// Of the most shortened link, `max_j (x_j - x_{j+1})`, 0 if none shortens.
    Link,
    /// Of the whole chain, rear body to nose, `x_1 - x_N`, 0 if it is not shorter.
    Chain,
}

impl Shortening {
    pub(super) const ALL: [Shortening; 2] = [Shortening::Link, Shortening::Chain];

    /// Its value on the state `y` of an `n`-segment chain (positions first).
    pub(super) fn value(self, y: &[f64], n: usize) -> f64 {
        match self {
            Shortening::Link => (0..n - 1).map(|j| y[j] - y[j + 1]).fold(0.0, f64::max),
            Shortening::Chain => (y[0] - y[n - 1]).max(0.0),
        }
    }
}

/// The largest value of a [`Shortening`] so far, and the last two step ends' `(t, value)`.
#[derive(Debug, Clone, Copy, Serialize, serde::Deserialize)]
pub(super) struct ShorteningTracker {
    pub(super) max: f64,
    pub(super) last: [(f64, f64); 2],
}

impl Default for ShorteningTracker {
    fn default() -> Self {
        ShorteningTracker {
            max: 0.0,
            last: [(f64::NEG_INFINITY, 0.0); 2],
        }
    }
}

/// Follows one observable along the step ends and finds its first peak (see
/// [`PEAK_PROMINENCE`]) and its largest local maximum.
#[derive(Debug, Clone, Copy, Default, Serialize, serde::Deserialize)]
pub(super) struct PeakTracker {
    /// The last two samples (t, value), oldest first.
    pub(super) last: [(f64, f64); 2],
    pub(super) count: usize,
    /// The first local maximum above `floor`.
    pub(super) first: Option<Peak>,
    /// The value at impact plus the prominence: a first peak is above it.
    pub(super) floor: f64,
    /// The prominence in this observable's unit.
    pub(super) drop: f64,
    /// The nose depth `S` (m) at `first`.
    pub(super) first_depth: Option<f64>,
    pub(super) largest: Option<Peak>,
    /// The value where the nose first reached `S = L_p`, the paper's fallback for runs without
    /// a local maximum (sharp cones behind a spring).
    pub(super) at_peak_depth: Option<Peak>,
    /// An event point the samples rose into: a maximum on the law's kink if the value falls
    /// just past it, which the next step's end need not show (the value may fall and recover
    /// within that step).
    pub(super) kink: Option<Peak>,
    /// The nose depth there (`L_p` to the solver's tolerance).
    pub(super) at_peak_depth_depth: Option<f64>,
}

impl PeakTracker {
    /// Add a sample; returns the bracket `(t_a, t_b, t_c, v_b)` of a local maximum when the
    /// samples rose then fell.
    pub(super) fn push(&mut self, t: f64, v: f64) -> Option<(f64, f64, f64, f64)> {
        if self.count > 0 && t <= self.last[1].0 {
            return None; // the same point again (an event restart)
        }
        let out = if self.count >= 2 {
            let (a, b) = (self.last[0], self.last[1]);
            is_local_maximum(a.1, b.1, v).then_some((a.0, b.0, t, b.1))
        } else {
            None
        };
        self.last[0] = self.last[1];
        self.last[1] = (t, v);
        self.count += 1;
        out
    }

    /// Whether a local maximum of sampled value `v` is worth locating: it may be the first peak
    /// or rival the largest (refinement moves a sampled maximum by far less than 1 %).
    pub(super) fn wants(&self, v: f64) -> bool {
        (self.first.is_none() && v > self.floor) || self.largest.is_some_and(|l| v > 0.99 * l.value)
    }

    pub(super) fn record(&mut self, p: Peak, depth: f64) {
        if p.value <= self.floor {
            return;
        }
        if self.first.is_none() {
            self.first = Some(p);
            self.first_depth = Some(depth);
        }
        if self.largest.is_none_or(|l| p.value > l.value) {
            self.largest = Some(p);
        }
    }

    /// The largest of the local maxima and the last sample.
    pub(super) fn global(&self) -> Option<Peak> {
        let end = (self.count > 0).then_some(Peak {
            t: self.last[1].0,
            value: self.last[1].1,
        });
        match (self.largest, end) {
            (Some(l), Some(e)) if e.value > l.value => Some(e),
            (Some(l), _) => Some(l),
            (None, e) => e,
        }
    }
}
