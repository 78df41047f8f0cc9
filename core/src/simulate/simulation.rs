//! Running a drop: the solver driven across the law's events ([`Simulation`]), and the two
//! ways to run one to its end ([`simulate`], [`simulate_sampled`]). The peaks are followed in
//! [`super::locate`], the paper's quantities read in [`super::report`].

use serde::Serialize;

use crate::declare::error::{Error, Result};
use crate::declare::metrics::Metrics;
use crate::declare::parameters::{DURATION, OUTPUT_INTERVAL};
use crate::declare::quantity::number;
use crate::model::law::EventKind;
use crate::model::projectile::{Energy, Projectile};
use crate::simulate::entry::{Entry, IMPULSE_WINDOW, RunOptions, step_budget};
use crate::simulate::peaks::{PEAK_PROMINENCE, first_peak_floor};
use crate::simulate::solver::{Integrator, RunSpan, SolverChoice};
use crate::simulate::trackers::{Level, Observable, PeakTracker, ShorteningTracker};
use crate::solve::root::brent_root;
use crate::solve::stepper::{Stats, underflow_limit};
use crate::solve::system::{OdeSystem, Tolerances};

/// An event located on the solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct EventRecord {
    pub kind: EventKind,
    /// Time (s, 0 at impact).
    pub t: f64,
    /// Whether the nose was going down through the level.
    pub downward: bool,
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
    pub(super) p: Projectile,
    pub(super) solver: Integrator,
    pub(super) u0: f64,
    pub(super) t_impact: Option<f64>,
    pub(super) v1_impact: f64,
    pub(super) f_impact: [f64; 2],
    pub(super) levels: Vec<Level>,
    pub(super) trackers: [PeakTracker; 3],
    pub(super) events: Vec<EventRecord>,
    pub(super) ledger_max: f64,
    /// The largest shortening so far of any link and of the whole chain (m): [`Shortening::ALL`].
    pub(super) shortening: [ShorteningTracker; 2],
    pub(super) impulse: Option<f64>,
    pub(super) reached_peak_depth: bool,
    pub(super) buf_y: Vec<f64>,
    pub(super) buf_dy: Vec<f64>,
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
        let g = p.law().water().g;
        entry.validate_at(g)?;
        let u0 = entry.impact_speed(g);
        let (t0, y0, t_impact) = start(&p, entry, g)?;
        let levels = levels(&p, t_impact.is_none());
        let run = RunSpan {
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
        self.run_to(t_end, &mut |sim, t_before| {
            if let Some((every, sink)) = output.as_mut() {
                sim.emit(t_before, *every, &mut **sink);
            }
        })
    }

    /// Advance to the last of `times` (s, 0 at impact, sorted, none before [`Self::time`]),
    /// handing `sink` the solution at each of them. The steps are the solver's own, stopped
    /// only on events; the samples come from each step's dense output (the state at a step's
    /// end from the step itself), so a dense grid of times costs no more steps than the run.
    pub fn advance_through(&mut self, times: &[f64], sink: &mut dyn FnMut(&Sample)) -> Result<()> {
        if let Some(t) = times.iter().find(|t| !t.is_finite()) {
            return Err(Error::Solver(format!("cannot sample at t = {t}")));
        }
        if let Some(w) = times.windows(2).find(|w| w[0] > w[1]) {
            return Err(Error::Solver(format!(
                "sample times must increase: {} then {}",
                w[0], w[1]
            )));
        }
        let Some(&last) = times.last() else {
            return Ok(());
        };
        if times[0] < self.time() {
            return Err(Error::Solver(format!(
                "sample time {} s is before the run's time {} s",
                times[0],
                self.time()
            )));
        }
        let mut next = self.emit_through(times, 0, sink);
        self.run_to(last, &mut |sim, _| {
            next = sim.emit_through(times, next, sink)
        })
    }

    /// Hand `sink` the solution at `times[from..]` up to the current time, from the last
    /// step's dense output (at the current time, the step's end itself); the index of the
    /// first time not reached.
    fn emit_through(&mut self, times: &[f64], from: usize, sink: &mut dyn FnMut(&Sample)) -> usize {
        let now = self.solver.t();
        let mut k = from;
        while let Some(&t) = times.get(k).filter(|&&t| t <= now) {
            let (y, dy) = match self.solver.last_step() {
                Some(step) if t < now => {
                    step.eval(t, &mut self.buf_y);
                    self.p.rhs(t, &self.buf_y, &mut self.buf_dy);
                    (&self.buf_y[..], &self.buf_dy[..])
                }
                _ => (self.solver.y(), self.solver.dy()),
            };
            sink(&Sample { t, y, dy });
            k += 1;
        }
        k
    }

    /// Advance to `t_end`, stopping exactly on every event, the end of the impulse window and
    /// `t_end`; `after_step` is called after each step with the step's start time.
    fn run_to(&mut self, t_end: f64, after_step: &mut dyn FnMut(&mut Self, f64)) -> Result<()> {
        if !t_end.is_finite() {
            return Err(Error::Solver(format!("cannot advance to t = {t_end}")));
        }
        let window_end = self.t_impact.map(|t| t + IMPULSE_WINDOW);
        let max_step = self.solver.tolerances().max_step;
        let budget = step_budget(t_end - self.solver.t(), max_step);
        let steps = |s: Stats| (s.accepted + s.rejected) as f64;
        let first = steps(self.solver.stats());
        while self.solver.t() < t_end {
            if steps(self.solver.stats()) - first > budget {
                return Err(Error::Solver(format!(
                    "step budget exceeded: {} steps to t = {} s of {} s (run.max_step = {} s); the motion is stiffer than the solver can follow: set run.solver = \"implicit\", soften projectile.stiffness, or shorten run.duration",
                    number(budget),
                    number(self.solver.t()),
                    number(t_end),
                    number(max_step)
                )));
            }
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
            after_step(self, t_before);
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
        // An event within the underflow limit of the step's end is taken at the end: cut
        // there, the step would leave a sliver to its limit too short to step.
        if te > t0 && t1 - te > underflow_limit(t1) {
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

    pub(super) fn on_impact(&mut self) {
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
            tr.floor = first_peak_floor(obs.value(&self.p, y, dy), scale);
        }
    }

    /// `I = int m_1 f_1 dt = m_1 (g t - (v_1(t) - v_1(0)))` since impact (docs/model.md section 5).
    pub(super) fn impulse_now(&self) -> f64 {
        let n = self.p.segments();
        let g = self.p.law().water().g;
        let t = self.solver.t() - self.t_impact.unwrap_or(0.0);
        self.p.chain().masses[0] * (g * t - (self.solver.y()[n] - self.v1_impact))
    }

    /// The energy terms now.
    pub fn energy(&self) -> Energy {
        self.p.energy(self.solver.y())
    }
}

/// Where a drop starts: the time, the state and, for an entry at a speed, the impact time (0).
/// A drop from a height starts at release, `t = -sqrt(2H/g)`, so that impact is at t = 0.
fn start(p: &Projectile, entry: Entry, g: f64) -> Result<(f64, Vec<f64>, Option<f64>)> {
    Ok(match entry {
        Entry::Speed(u) => (0.0, p.impact_state(u), Some(0.0)),
        Entry::Height(h) => {
            if g <= 0.0 {
                return Err(crate::declare::error::invalid(
                    "water.g",
                    g,
                    "> 0 for a drop from a height (give entry.speed instead)",
                ));
            }
            (-(2.0 * h / g).sqrt(), p.state_at(-h, 0.0), None)
        }
    })
}

/// The levels a drop stops on, all below the nose at the start: the surface (for a drop from a
/// height, `before_impact`) and the depths where the law changes form.
fn levels(p: &Projectile, before_impact: bool) -> Vec<Level> {
    let mut levels = vec![];
    if before_impact {
        levels.push(Level {
            kind: EventKind::Impact,
            depth: 0.0,
            side: -1.0,
        });
    }
    for (kind, depth) in p.law().event_depths() {
        levels.push(Level {
            kind,
            depth,
            side: -1.0,
        });
    }
    levels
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
