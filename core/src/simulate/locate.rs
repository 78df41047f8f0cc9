//! The peaks of a run, located on the dense solution: each step end is fed to the trackers
//! ([`super::trackers`]), and where the samples rose then fell the maximum is found between
//! them by Brent's method on the dense output of the last two steps.

use crate::model::law::EventKind;
use crate::simulate::entry::IMPULSE_WINDOW;
use crate::simulate::peaks::Peak;
use crate::simulate::simulation::Simulation;
use crate::simulate::trackers::{Observable, Shortening};
use crate::solve::root::brent_max;
use crate::solve::system::OdeSystem;

impl Simulation {
    /// Feed the current point to the trackers and the ledger check.
    pub(super) fn observe_point(&mut self) {
        let Some(t_imp) = self.t_impact else { return };
        let t = self.solver.t();
        if t < t_imp {
            return;
        }
        let e0 = self.p.initial_energy(self.u0);
        let resid = self.p.energy(self.solver.y()).ledger_residual(e0).abs() / e0;
        self.ledger_max = self.ledger_max.max(resid);
        if self.impulse.is_none() && t >= t_imp + IMPULSE_WINDOW * (1.0 - 1e-12) {
            self.impulse = Some(self.impulse_now());
        }
        let at_lp = !self.reached_peak_depth
            && self
                .events
                .last()
                .is_some_and(|e| e.kind == EventKind::PeakDepth && e.t + t_imp == t);
        self.reached_peak_depth |= at_lp;
        self.observe_compression(t);
        // A rigid projectile's nose is its body: track one quantity, copy it at the end.
        let tracked = if self.p.segments() == 1 {
            1
        } else {
            Observable::ALL.len()
        };
        let at_event = self.events.last().is_some_and(|e| e.t + t_imp == t);
        for (i, obs) in Observable::ALL.iter().enumerate().take(tracked) {
            self.track(i, *obs, t, at_lp, at_event);
        }
    }

    /// Feed observable `obs` (tracker `i`) its value at the step end `t`: a local maximum the
    /// samples bracket is located on the dense output; `at_lp` says the nose just reached
    /// `S = L_p`, `at_event` that the step ended on a level.
    fn track(&mut self, i: usize, obs: Observable, t: f64, at_lp: bool, at_event: bool) {
        let v = obs.value(&self.p, self.solver.y(), self.solver.dy());
        if at_lp {
            self.trackers[i].at_peak_depth = Some(Peak { t, value: v });
            self.trackers[i].at_peak_depth_depth = Some(self.p.depth(self.solver.y()));
        }
        let rising = self.trackers[i].count > 0 && v > self.trackers[i].last[1].1;
        let kink = self.trackers[i].kink.take();
        if let Some((ta, tb, tc, vb)) = self.trackers[i].push(t, v) {
            if self.trackers[i].wants(vb) {
                let (peak, depth) = self.refine(obs, ta, tb, tc, vb);
                self.trackers[i].record(peak, depth);
            }
        } else if let Some(k) = kink {
            // The samples rose into the kink and on past it: the value can fall just past
            // the kink and recover within the step. Take the largest value just past it
            // (the step onto the event can end a sliver before the solution's own kink): a
            // maximum if the value falls after it.
            let w = 1e-3 * (t - k.t);
            let (peak, depth) = self.refine(obs, k.t, k.t, k.t + w, k.value);
            if self.value_at(obs, peak.t + w) < peak.value {
                self.trackers[i].record(peak, depth);
            }
        }
        if at_event && rising {
            self.trackers[i].kink = Some(Peak { t, value: v });
        }
    }

    /// Follow the largest shortening of any link, `max_j (-e_j)`, and of the whole
    /// chain, `x_1 - x_N`: at the step ends, and where one rose then fell, located on the dense
    /// output like a force peak.
    fn observe_compression(&mut self, t: f64) {
        let n = self.p.segments();
        if n < 2 {
            return;
        }
        for (k, kind) in Shortening::ALL.into_iter().enumerate() {
            let v = kind.value(self.solver.y(), n);
            let tr = &mut self.shortening[k];
            tr.max = tr.max.max(v);
            let [a, b] = tr.last;
            if t <= b.0 {
                continue;
            }
            if b.1 > a.1 && b.1 >= v && a.0.is_finite() {
                let (solver, buf) = (&self.solver, &mut self.buf_y);
                let f = |s: f64| {
                    if solver.dense(s, buf) {
                        kind.value(buf, n)
                    } else {
                        f64::NEG_INFINITY
                    }
                };
                let (_, top) = brent_max(f, a.0, t, 1e-9 * (t - a.0));
                if top.is_finite() {
                    tr.max = tr.max.max(top);
                }
            }
            tr.last = [b, (t, v)];
        }
    }

    /// An observable on the dense output of the last two steps.
    fn value_at(&mut self, obs: Observable, t: f64) -> f64 {
        if self.solver.dense(t, &mut self.buf_y) {
            self.p.rhs(t, &self.buf_y, &mut self.buf_dy);
            obs.value(&self.p, &self.buf_y, &self.buf_dy)
        } else {
            f64::NEG_INFINITY
        }
    }

    /// Locate the maximum in `[t_a, t_c]` on the dense output of the last two steps; the peak and
    /// the nose depth there.
    ///
    /// A peak on an event (the kink of `dm/dS` at `S = L_p`) is the sample itself; elsewhere
    /// Brent's method locates it to 1e-9 of the bracket, which puts the value within ~1e-15.
    fn refine(&mut self, obs: Observable, ta: f64, tb: f64, tc: f64, vb: f64) -> (Peak, f64) {
        let peak = self.locate(obs, ta, tb, tc, vb);
        let depth = if self.solver.dense(peak.t, &mut self.buf_y) {
            self.p.depth(&self.buf_y)
        } else {
            f64::NAN
        };
        (peak, depth)
    }

    fn locate(&mut self, obs: Observable, ta: f64, tb: f64, tc: f64, vb: f64) -> Peak {
        let (solver, p) = (&self.solver, &self.p);
        let (by, bdy) = (&mut self.buf_y, &mut self.buf_dy);
        let mut f = |t: f64| {
            if solver.dense(t, by) {
                p.rhs(t, by, bdy);
                obs.value(p, by, bdy)
            } else {
                f64::NEG_INFINITY
            }
        };
        let t_imp = self.t_impact.unwrap_or(0.0);
        let xtol = 1e-9 * (tc - ta);
        let (mut lo, mut hi) = (ta, tc);
        if self.events.iter().any(|e| e.t + t_imp == tb) {
            let (left, right) = (f(tb - xtol), f(tb + xtol));
            if left <= vb && right <= vb {
                return Peak { t: tb, value: vb };
            }
            // The step redone onto the event ends within ~rtol of the level, so the solution's
            // own kink can sit just after it: search that sliver, not the whole bracket.
            let w = 1e-4 * (tc - tb);
            if left <= vb && f(tb + w) < right {
                (lo, hi) = (tb, tb + w);
            }
        }
        let (t, v) = brent_max(f, lo, hi, xtol);
        if v.is_finite() && v > vb {
            Peak { t, value: v }
        } else {
            Peak { t: tb, value: vb }
        }
    }
}
