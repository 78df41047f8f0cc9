//! Running a drop: the solver driven across the law's events, with the paper's peaks located on
//! the dense solution (docs/model.md section 5).

use serde::Serialize;

use crate::error::{Error, Result};
use crate::law::EventKind;
use crate::metrics::{Metrics, PeakKind};
use crate::ode::{OdeSystem, Stats, Tolerances, brent_max, brent_root};
use crate::parameters::{ATOL, DURATION, HEIGHT, MAX_STEP, OUTPUT_INTERVAL, RTOL, SPEED};
use crate::projectile::{Energy, Projectile};
use crate::solver::{Integrator, SolverChoice};

/// How the projectile meets the water.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub enum Entry {
    /// Impact at t = 0 with every segment moving down at this speed (m/s).
    Speed(f64),
    /// Released at rest with the nose this high above the surface (m); impact speed
    /// `sqrt(2 g H)` (air drag neglected, docs/model.md section 1).
    Height(f64),
}

impl Entry {
    pub fn validate(&self) -> Result<()> {
        match *self {
            Entry::Speed(u) => SPEED.check(u).map(|_| ()),
            Entry::Height(h) => HEIGHT.check(h).map(|_| ()),
        }
    }

    /// The impact speed `U0` (m/s).
    pub fn impact_speed(&self, g: f64) -> f64 {
        match *self {
            Entry::Speed(u) => u,
            Entry::Height(h) => (2.0 * g * h).sqrt(),
        }
    }
}

/// What a run computes over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Simulated time after impact (s), > 0.
    pub duration: f64,
    pub tolerances: Tolerances,
    /// The integrator (`run.solver`).
    pub solver: SolverChoice,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            duration: DURATION.default_value(),
            tolerances: Tolerances::default(),
            solver: SolverChoice::Auto,
        }
    }
}

impl RunOptions {
    pub fn validate(&self) -> Result<()> {
        DURATION.check(self.duration)?;
        RTOL.check(self.tolerances.rtol)?;
        ATOL.check(self.tolerances.atol)?;
        MAX_STEP.check(self.tolerances.max_step)?;
        Ok(())
    }
}

/// The impulse window of docs/model.md section 5 (s).
pub const IMPULSE_WINDOW: f64 = 0.1;

/// An event located on the solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct EventRecord {
    pub kind: EventKind,
    /// Time (s, 0 at impact).
    pub t: f64,
    /// Whether the nose was going down through the level.
    pub downward: bool,
}

#[derive(Debug, Clone, Copy, Serialize, serde::Deserialize)]
struct Level {
    kind: EventKind,
    depth: f64,
    /// Sign of `S - depth` on the current side.
    side: f64,
}

/// A local maximum of a quantity: its time (s, 0 at impact) and value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct Peak {
    pub t: f64,
    pub value: f64,
}

/// The quantities whose peaks are tracked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Observable {
    /// `m_1 f_1` (N).
    Body,
    /// `m_N f_N - L_{N-1}` (N).
    Nose,
    /// `f_N` (m/s^2).
    NoseSpecific,
}

impl Observable {
    const ALL: [Observable; 3] = [Observable::Body, Observable::Nose, Observable::NoseSpecific];

    fn value(self, p: &Projectile, y: &[f64], dy: &[f64]) -> f64 {
        match self {
            Observable::Body => p.body_force(dy),
            Observable::Nose => p.nose_force(y, dy),
            Observable::NoseSpecific => p.specific_force(dy, p.segments() - 1),
        }
    }
}

/// A shortening the run follows (m, positive when shorter than at impact).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Shortening {
    /// Of the most shortened link, `max_j (x_j - x_{j+1})`, 0 if none shortens.
    Link,
    /// Of the whole chain, rear body to nose, `x_1 - x_N`, 0 if it is not shorter.
    Chain,
}

impl Shortening {
    const ALL: [Shortening; 2] = [Shortening::Link, Shortening::Chain];

    /// Its value on the state `y` of an `n`-segment chain (positions first).
    fn value(self, y: &[f64], n: usize) -> f64 {
        match self {
            Shortening::Link => (0..n - 1).map(|j| y[j] - y[j + 1]).fold(0.0, f64::max),
            Shortening::Chain => (y[0] - y[n - 1]).max(0.0),
        }
    }
}

/// The largest value of a [`Shortening`] so far, and the last two step ends' `(t, value)`.
#[derive(Debug, Clone, Copy, Serialize, serde::Deserialize)]
struct ShorteningTracker {
    max: f64,
    last: [(f64, f64); 2],
}

impl Default for ShorteningTracker {
    fn default() -> Self {
        ShorteningTracker {
            max: 0.0,
            last: [(f64::NEG_INFINITY, 0.0); 2],
        }
    }
}

/// The first-peak rule, defined once in [`crate::peaks`] for this tracker and sampled series.
pub use crate::peaks::PEAK_PROMINENCE;

/// Follows one observable along the step ends and finds its first peak (see
/// [`PEAK_PROMINENCE`]) and its largest local maximum.
#[derive(Debug, Clone, Copy, Default, Serialize, serde::Deserialize)]
struct PeakTracker {
    /// The last two samples (t, value), oldest first.
    last: [(f64, f64); 2],
    count: usize,
    /// The first local maximum above `floor`.
    first: Option<Peak>,
    /// The value at impact plus the prominence: a first peak is above it.
    floor: f64,
    /// The prominence in this observable's unit.
    drop: f64,
    /// The nose depth `S` (m) at `first`.
    first_depth: Option<f64>,
    largest: Option<Peak>,
    /// The value where the nose first reached `S = L_p`, the paper's fallback for runs without
    /// a local maximum (sharp cones behind a spring).
    at_peak_depth: Option<Peak>,
    /// An event point the samples rose into: a maximum on the law's kink if the value falls
    /// just past it, which the next step's end need not show (the value may fall and recover
    /// within that step).
    kink: Option<Peak>,
    /// The nose depth there (`L_p` to the solver's tolerance).
    at_peak_depth_depth: Option<f64>,
}

impl PeakTracker {
    /// Add a sample; returns the bracket `(t_a, t_b, t_c, v_b)` of a local maximum when the
    /// samples rose then fell.
    fn push(&mut self, t: f64, v: f64) -> Option<(f64, f64, f64, f64)> {
        if self.count > 0 && t <= self.last[1].0 {
            return None; // the same point again (an event restart)
        }
        let out = if self.count >= 2 {
            let (a, b) = (self.last[0], self.last[1]);
            crate::peaks::is_local_maximum(a.1, b.1, v).then_some((a.0, b.0, t, b.1))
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
    fn wants(&self, v: f64) -> bool {
        (self.first.is_none() && v > self.floor) || self.largest.is_some_and(|l| v > 0.99 * l.value)
    }

    fn record(&mut self, p: Peak, depth: f64) {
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
    fn global(&self) -> Option<Peak> {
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

/// An output request: the sampling interval (s) and the sink.
pub type SampleOutput<'a> = (f64, &'a mut dyn FnMut(&Sample));

/// One solution point handed to an output sink.
pub struct Sample<'a> {
    /// Time (s, 0 at impact).
    pub t: f64,
    pub y: &'a [f64],
    pub dy: &'a [f64],
}

/// A drop in progress: the projectile, its solver, the events and the peak trackers.
///
/// Cloning it snapshots the whole run.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct Simulation {
    p: Projectile,
    solver: Integrator,
    u0: f64,
    t_impact: Option<f64>,
    v1_impact: f64,
    f_impact: [f64; 2],
    levels: Vec<Level>,
    trackers: [PeakTracker; 3],
    events: Vec<EventRecord>,
    ledger_max: f64,
    /// The largest shortening so far of any link and of the whole chain (m): [`Shortening::ALL`].
    shortening: [ShorteningTracker; 2],
    impulse: Option<f64>,
    reached_peak_depth: bool,
    buf_y: Vec<f64>,
    buf_dy: Vec<f64>,
}

impl Simulation {
    /// Set up a drop with the solver `auto` picks ([`SolverChoice::Auto`]). With
    /// [`Entry::Height`] the run starts at release, at `t = -sqrt(2H/g)`, so that impact is at
    /// t = 0 as for [`Entry::Speed`].
    pub fn new(p: Projectile, entry: Entry, tol: Tolerances) -> Result<Self> {
        Self::with_solver(p, entry, tol, SolverChoice::Auto)
    }

    /// [`Self::new`] with the integrator `solver`; `auto` weighs the solvers over the default
    /// duration ([`DURATION`]).
    pub fn with_solver(
        p: Projectile,
        entry: Entry,
        tol: Tolerances,
        solver: SolverChoice,
    ) -> Result<Self> {
        Self::with_solver_until(p, entry, tol, solver, DURATION.default_value())
    }

    /// The drop `opts` describes, set up to run for `opts.duration` after impact.
    pub fn for_run(p: &Projectile, entry: Entry, opts: &RunOptions) -> Result<Self> {
        Self::with_solver_until(
            p.clone(),
            entry,
            opts.tolerances,
            opts.solver,
            opts.duration,
        )
    }

    /// [`Self::with_solver`] for a run to `t_end` (s, impact at 0): `auto` weighs the solvers'
    /// costs over that run ([`SolverChoice::implicit_for`]).
    pub fn with_solver_until(
        p: Projectile,
        entry: Entry,
        tol: Tolerances,
        solver: SolverChoice,
        t_end: f64,
    ) -> Result<Self> {
        entry.validate()?;
        let g = p.law().water().g;
        let u0 = entry.impact_speed(g);
        let (t0, y0, t_impact) = match entry {
            Entry::Speed(u) => (0.0, p.impact_state(u), Some(0.0)),
            Entry::Height(h) => {
                if g <= 0.0 {
                    return Err(crate::error::invalid(
                        "water.g",
                        g,
                        "> 0 for a drop from a height (give entry.speed instead)",
                    ));
                }
                (-(2.0 * h / g).sqrt(), p.state_at(-h, 0.0), None)
            }
        };
        let law = p.law();
        let mut levels = vec![];
        if t_impact.is_none() {
            levels.push(Level {
                kind: EventKind::Impact,
                depth: 0.0,
                side: -1.0,
            });
        }
        for (kind, depth) in law.event_depths() {
            levels.push(Level {
                kind,
                depth,
                side: -1.0,
            });
        }
        let run = crate::solver::RunSpan {
            u0,
            after_impact: t_end,
            before_impact: -t0,
            tolerances: tol,
        };
        let implicit = solver.implicit_for(&p, &run);
        let solver = Integrator::new(&p, implicit, tol, t0, &y0)?;
        let n = p.state_len();
        let mut sim = Simulation {
            p,
            solver,
            u0,
            t_impact,
            v1_impact: u0,
            f_impact: [0.0; 2],
            levels,
            trackers: [PeakTracker::default(); 3],
            events: vec![],
            ledger_max: 0.0,
            shortening: [ShorteningTracker::default(); 2],
            impulse: None,
            reached_peak_depth: false,
            buf_y: vec![0.0; n],
            buf_dy: vec![0.0; n],
        };
        if sim.t_impact.is_some() {
            sim.on_impact();
            sim.observe_point();
        }
        Ok(sim)
    }

    pub fn projectile(&self) -> &Projectile {
        &self.p
    }
    pub fn time(&self) -> f64 {
        self.solver.t()
    }
    pub fn state(&self) -> &[f64] {
        self.solver.y()
    }
    pub fn derivative(&self) -> &[f64] {
        self.solver.dy()
    }
    pub fn impact_speed(&self) -> f64 {
        self.u0
    }
    pub fn impact_time(&self) -> Option<f64> {
        self.t_impact
    }
    pub fn events(&self) -> &[EventRecord] {
        &self.events
    }
    pub fn stats(&self) -> Stats {
        self.solver.stats()
    }
    pub fn tolerances(&self) -> Tolerances {
        self.solver.tolerances()
    }
    /// Whether the implicit (RODAS4) solver runs this drop.
    pub fn is_implicit(&self) -> bool {
        self.solver.is_implicit()
    }
    /// Largest ledger residual seen at the step ends, over `E0`.
    pub fn ledger_max_residual(&self) -> f64 {
        self.ledger_max
    }

    /// Advance to `t_end`, stopping exactly on every event; `sink` gets the solution every
    /// `every` seconds on the grid `k * every` (from the start time), interpolated.
    pub fn advance_to(&mut self, t_end: f64, mut output: Option<SampleOutput<'_>>) -> Result<()> {
        if !t_end.is_finite() {
            return Err(Error::Solver(format!("cannot advance to t = {t_end}")));
        }
        let window_end = self.t_impact.map(|t| t + IMPULSE_WINDOW);
        while self.solver.t() < t_end {
            // Stop on the end of the impulse window too, to read the impulse there.
            let mut limit = t_end;
            if let (Some(w), None) = (
                window_end.or(self.t_impact.map(|t| t + IMPULSE_WINDOW)),
                self.impulse,
            ) {
                if w > self.solver.t() && w < limit {
                    limit = w;
                }
            }
            let t_before = self.solver.t();
            self.solver.step(&self.p, limit)?;
            self.locate_events();
            if let Some((every, sink)) = output.as_mut() {
                self.emit(t_before, *every, &mut **sink);
            }
            self.observe_point();
        }
        Ok(())
    }

    fn emit(&mut self, t_before: f64, every: f64, sink: &mut dyn FnMut(&Sample)) {
        let t1 = self.solver.t();
        let k0 = (t_before / every).floor() as i64 + 1;
        let mut k = k0;
        loop {
            let t = k as f64 * every;
            if t > t1 * (1.0 + 1e-14) + 1e-18 {
                break;
            }
            if self.solver.dense(t, &mut self.buf_y) {
                self.p.rhs(t, &self.buf_y, &mut self.buf_dy);
                sink(&Sample {
                    t,
                    y: &self.buf_y,
                    dy: &self.buf_dy,
                });
            }
            k += 1;
        }
    }

    /// After a step: find the earliest level crossed and cut the step there.
    fn locate_events(&mut self) {
        let idx = self.p.segments() - 1;
        let Some(step) = self.solver.last_step() else {
            return;
        };
        let (t0, t1) = (step.t0, step.t1());
        let s1 = self.solver.y()[idx];
        let mut earliest: Option<(f64, usize, f64)> = None;
        for (k, lv) in self.levels.iter_mut().enumerate() {
            let g1 = s1 - lv.depth;
            if g1 == 0.0 || g1.signum() == lv.side {
                continue;
            }
            let g0 = step.eval_component(t0, idx) - lv.depth;
            if g0 == 0.0 || g0.signum() == g1.signum() {
                lv.side = g1.signum(); // it was already on this side at the start of the step
                continue;
            }
            let level = lv.depth;
            let te = brent_root(|t| step.eval_component(t, idx) - level, t0, t1, g0, g1);
            if earliest.is_none_or(|(t, _, _)| te < t) {
                earliest = Some((te, k, g1.signum()));
            }
        }
        let Some((te, k, side)) = earliest else {
            return;
        };
        if te > t0 && te < t1 {
            self.solver.truncate_last_step(&self.p, te);
        }
        self.levels[k].side = side;
        let kind = self.levels[k].kind;
        if kind == EventKind::Impact {
            self.t_impact = Some(self.solver.t());
            self.on_impact();
        }
        let t = self.solver.t() - self.t_impact.unwrap_or(0.0);
        self.events.push(EventRecord {
            kind,
            t,
            downward: side > 0.0,
        });
    }

    fn on_impact(&mut self) {
        let n = self.p.segments();
        let (y, dy) = (self.solver.y(), self.solver.dy());
        self.v1_impact = y[n];
        self.f_impact = [
            self.p.specific_force(dy, 0),
            self.p.specific_force(dy, n - 1),
        ];
        let q = self.p.force_scale(self.u0);
        for (tr, obs) in self.trackers.iter_mut().zip(Observable::ALL) {
            let scale = match obs {
                Observable::NoseSpecific => q / self.p.chain().masses[n - 1],
                Observable::Body | Observable::Nose => q,
            };
            tr.drop = PEAK_PROMINENCE * scale;
            tr.floor = crate::peaks::first_peak_floor(obs.value(&self.p, y, dy), scale);
        }
    }

    /// Feed the current point to the trackers and the ledger check.
    fn observe_point(&mut self) {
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
        // A rigid projectile's nose is its body: track one quantity, copy it at the end.
        self.observe_compression(t);
        let tracked = if self.p.segments() == 1 {
            1
        } else {
            Observable::ALL.len()
        };
        let at_event = self.events.last().is_some_and(|e| e.t + t_imp == t);
        for (i, obs) in Observable::ALL.iter().enumerate().take(tracked) {
            let v = obs.value(&self.p, self.solver.y(), self.solver.dy());
            if at_lp {
                self.trackers[i].at_peak_depth = Some(Peak { t, value: v });
                self.trackers[i].at_peak_depth_depth = Some(self.p.depth(self.solver.y()));
            }
            let rising = self.trackers[i].count > 0 && v > self.trackers[i].last[1].1;
            let kink = self.trackers[i].kink.take();
            if let Some((ta, tb, tc, vb)) = self.trackers[i].push(t, v) {
                if self.trackers[i].wants(vb) {
                    let (peak, depth) = self.refine(*obs, ta, tb, tc, vb);
                    self.trackers[i].record(peak, depth);
                }
            } else if let Some(k) = kink {
                // The samples rose into the kink and on past it: the value can fall just past
                // the kink and recover within the step. Take the largest value just past it
                // (the step onto the event can end a sliver before the solution's own kink): a
                // maximum if the value falls after it.
                let w = 1e-3 * (t - k.t);
                let (peak, depth) = self.refine(*obs, k.t, k.t, k.t + w, k.value);
                if self.value_at(*obs, peak.t + w) < peak.value {
                    self.trackers[i].record(peak, depth);
                }
            }
            if at_event && rising {
                self.trackers[i].kink = Some(Peak { t, value: v });
            }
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

    /// `I = int m_1 f_1 dt = m_1 (g t - (v_1(t) - v_1(0)))` since impact (docs/model.md section 5).
    fn impulse_now(&self) -> f64 {
        let n = self.p.segments();
        let g = self.p.law().water().g;
        let t = self.solver.t() - self.t_impact.unwrap_or(0.0);
        self.p.chain().masses[0] * (g * t - (self.solver.y()[n] - self.v1_impact))
    }

    /// The energy terms now.
    pub fn energy(&self) -> Energy {
        self.p.energy(self.solver.y())
    }

    /// The paper's quantities for the run so far.
    pub fn metrics(&self) -> Metrics {
        let p = &self.p;
        let law = p.law();
        let n = p.segments();
        let u0 = self.u0;
        let q = p.force_scale(u0);
        let h = law.cone_height();
        let t_imp = self.t_impact.unwrap_or(f64::NAN);
        let rel = |pk: Option<Peak>| {
            pk.map(|p| Peak {
                t: p.t - t_imp,
                value: p.value,
            })
        };
        // For N = 1 only the body is tracked: nose = body.
        let k_nose = |k: usize| if n == 1 { 0 } else { k };
        let first = |k: usize| {
            let tr = &self.trackers[k_nose(k)];
            rel(tr.first.or(tr.at_peak_depth))
        };
        let body = first(0);
        let body_depth = {
            let tr = &self.trackers[0];
            tr.first_depth.or(tr.at_peak_depth_depth)
        };
        let nose = first(1);
        let nose_f = first(2);
        let kind = |k: usize| match (
            self.trackers[k_nose(k)].first,
            self.trackers[k_nose(k)].at_peak_depth,
        ) {
            (Some(_), _) => PeakKind::LocalMaximum,
            (None, Some(_)) => PeakKind::AtPeakDepth,
            (None, None) => PeakKind::NotReached,
        };
        let global = rel(self.trackers[0].global());
        let m1 = p.chain().masses[0];
        let mn = p.chain().masses[n - 1];
        let g = law.water().g;
        let area = law.nose().base_area();
        let jerk_scale = 0.5 * law.water().rho * g * area * u0 * u0;
        let tstar = |t: f64| t * u0 / h;
        let jerk_body = body.map(|b| (b.value / m1 - self.f_impact[0]) / b.t);
        let jerk_nose = if n == 1 {
            jerk_body
        } else {
            nose_f.map(|b| (b.value - self.f_impact[1]) / b.t)
        };
        let omega0 = p.omega0();
        let e0 = p.initial_energy(u0);
        let energy = self.energy();
        let impulse = self
            .impulse
            .or_else(|| self.t_impact.map(|_| self.impulse_now()));
        // The impulse is read at the end of the window, or at the end of a shorter run.
        let impulse_window = match (self.impulse, self.t_impact) {
            (Some(_), _) => Some(IMPULSE_WINDOW),
            (None, Some(t)) => Some(self.solver.t() - t),
            (None, None) => None,
        };
        Metrics {
            segments: n,
            beta_deg: law.nose().beta_deg,
            u0,
            cone_height: h,
            peak_depth: law.peak_depth(),
            peak_kind_body: kind(0),
            peak_kind_nose: kind(1),
            c_max_body: body.map(|b| b.value / q),
            t_max_body: body.map(|b| b.t),
            t_star_max_body: body.map(|b| tstar(b.t)),
            depth_max_body: body.and(body_depth),
            c_max_nose: nose.map(|b| b.value / q),
            t_star_max_nose: nose.map(|b| tstar(b.t)),
            c_global_max_body: global.map(|b| b.value / q),
            t_star_global_max_body: global.map(|b| tstar(b.t)),
            jerk_body,
            jerk_nose,
            jerk_star_body: jerk_body.map(|j| j * m1 / jerk_scale),
            jerk_star_nose: jerk_nose.map(|j| j * mn / jerk_scale),
            impulse_body: impulse,
            impulse_per_mass: impulse.map(|i| i / m1),
            impulse_window,
            omega0,
            omega0_h_over_u0: omega0 * h / u0,
            eigenfrequencies: p.eigenfrequencies().to_vec(),
            depth_end: p.depth(self.solver.y()),
            energy_end_over_e0: energy.mechanical() / e0,
            ledger_max_residual: self.ledger_max,
            max_compression: self.shortening[0].max,
            max_neck_compression: self.shortening[1].max,
            steps: self.solver.stats().accepted,
            rhs_evals: self.solver.stats().rhs_evals,
        }
    }
}

/// Run a drop for `opts.duration` after impact and return its metrics.
pub fn simulate(p: &Projectile, entry: Entry, opts: &RunOptions) -> Result<Metrics> {
    opts.validate()?;
    let mut sim = Simulation::for_run(p, entry, opts)?;
    sim.advance_to(opts.duration, None)?;
    Ok(sim.metrics())
}

/// Like [`simulate`], handing `sink` the solution every `every` seconds.
pub fn simulate_sampled(
    p: &Projectile,
    entry: Entry,
    opts: &RunOptions,
    every: f64,
    sink: &mut dyn FnMut(&Sample),
) -> Result<Simulation> {
    opts.validate()?;
    OUTPUT_INTERVAL.check(every)?;
    let mut sim = Simulation::for_run(p, entry, opts)?;
    let t0 = sim.time();
    {
        let y = sim.state().to_vec();
        let dy = sim.derivative().to_vec();
        sink(&Sample {
            t: t0,
            y: &y,
            dy: &dy,
        });
    }
    sim.advance_to(opts.duration, Some((every, sink)))?;
    Ok(sim)
}
