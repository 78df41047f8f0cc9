//! Which integrator runs a drop: the explicit Dormand-Prince ([`crate::solve::dormand_prince`]) or the L-stable
//! Rosenbrock ([`crate::solve::rosenbrock`]), chosen by the scenario's `run.solver` or, by default, by the
//! cost each is expected to have over the run ([`estimate_cost`]): the explicit's steps are
//! bounded by the chain's stiffest mode over the whole run, the implicit's by the accuracy the
//! slam and the chain's ringing need, at a higher cost per step.

use serde::{Deserialize, Serialize};

use crate::declare::error::Result;
use crate::declare::parameters::SOLVER;
use crate::model::jacobian::ChainJacobian;
use crate::model::projectile::Projectile;
use crate::solve::dense::DenseStep;
use crate::solve::dormand_prince::Dopri5;
use crate::solve::rosenbrock::Rodas4;
use crate::solve::stepper::Stats;
use crate::solve::system::Tolerances;

/// `run.solver`: the integrator of a drop.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverChoice {
    /// The solver [`estimate_cost`] expects to be the cheaper for the run.
    #[default]
    Auto,
    /// Dormand-Prince 5(4): the paper's figures were computed with it.
    Explicit,
    /// RODAS4, L-stable: its step does not shrink with the chain's stiffest mode.
    Implicit,
}

impl SolverChoice {
    /// The names of `run.solver`, in [`SOLVER`]'s order.
    pub fn name(self) -> &'static str {
        match self {
            SolverChoice::Auto => "auto",
            SolverChoice::Explicit => "explicit",
            SolverChoice::Implicit => "implicit",
        }
    }

    /// Parse `auto`, `explicit` or `implicit`; the error names `run.solver`.
    pub fn parse(s: &str) -> Result<Self> {
        let all = [
            SolverChoice::Auto,
            SolverChoice::Explicit,
            SolverChoice::Implicit,
        ];
        let i = SOLVER.parse(s)?;
        Ok(all[i])
    }

    /// Whether this choice runs `p` over `run` with the implicit solver: `auto` takes the one
    /// [`estimate_cost`] finds cheaper.
    pub fn implicit_for(self, p: &Projectile, run: &RunSpan) -> bool {
        match self {
            SolverChoice::Auto => estimate_cost(p, run).prefers_implicit(),
            SolverChoice::Explicit => false,
            SolverChoice::Implicit => true,
        }
    }
}

/// Gershgorin's bound on the spectral radius of the chain's part of the Jacobian (1/s): a mode
/// `lambda` of `lambda^2 M + lambda C + K = 0` has `|lambda| <= omega_max + gamma_max`, with
/// `omega_max^2 <= max_i 2 (k_(i-1) + k_i) / m_i` and `gamma_max <= max_i 2 (c_(i-1) + c_i) / m_i`
/// (row sums of `M^-1 K` and `M^-1 C`: the diagonal `(k_(i-1) + k_i) / m_i` and as much again
/// off it; a uniform chain's highest mode reaches `4 k / m`, so the factor 2 is needed).
pub fn stiffness_bound(p: &Projectile) -> f64 {
    let rows = rows(p);
    let w2 = rows.iter().map(|r| r.w2).fold(0.0, f64::max);
    let g = rows.iter().map(|r| r.g).fold(0.0, f64::max);
    w2.sqrt() + g
}

/// Segment `i`'s Gershgorin row sums: `w2 = 2 (k_(i-1) + k_i) / m_i` (stiffness),
/// `g = 2 (c_(i-1) + c_i) / m_i` (damping), links 0 and N absent.
struct Row {
    w2: f64,
    g: f64,
}

fn rows(p: &Projectile) -> Vec<Row> {
    let c = p.chain();
    let n = c.len();
    (0..n)
        .map(|i| {
            let (kb, cb) = if i > 0 {
                (c.stiffness[i - 1], c.damping[i - 1])
            } else {
                (0.0, 0.0)
            };
            let (ka, ca) = if i + 1 < n {
                (c.stiffness[i], c.damping[i])
            } else {
                (0.0, 0.0)
            };
            Row {
                w2: 2.0 * (kb + ka) / c.masses[i],
                g: 2.0 * (cb + ca) / c.masses[i],
            }
        })
        .collect()
}

/// The chain's fastest mode, as the explicit solver's stability sees it: its rate `|lambda|`
/// (1/s) and its damping ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastestMode {
    pub rate: f64,
    pub damping_ratio: f64,
}

/// An estimate of the chain's fastest mode, segment by segment: the larger root of
/// `lambda^2 + g lambda + w^2 = 0` with each segment's row sums ([`stiffness_bound`]), `w` if
/// it is underdamped (`g < 2 w`), `g / 2 + sqrt(g^2 / 4 - w^2)` if not. It is at most the
/// bound, and much nearer the true mode where the damping is comparable to the stiffness (the
/// bound adds the two: 3 times the rate of a critically damped top mode). With the stable
/// reach of [`estimate_cost`], it gives the explicit solver's step count on 87 stiff runs to
/// 6 % (RMS).
pub fn fastest_mode(p: &Projectile) -> FastestMode {
    let mut top = FastestMode {
        rate: 0.0,
        damping_ratio: 1.0,
    };
    for Row { w2, g } in rows(p) {
        let w = w2.sqrt();
        let rate = if g > 2.0 * w {
            0.5 * g + (0.25 * g * g - w2).sqrt()
        } else {
            w
        };
        if rate > top.rate {
            let damping_ratio = if w > 0.0 { g / (2.0 * w) } else { 1.0 };
            top = FastestMode {
                rate,
                damping_ratio,
            };
        }
    }
    top
}

/// What `auto` weighs besides the projectile: the run's length and its tolerances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSpan {
    /// The impact speed `U0` (m/s).
    pub u0: f64,
    /// Simulated time after impact (s).
    pub after_impact: f64,
    /// Simulated time before it (s): the free fall of a drop from a height, 0 for an entry at
    /// a speed.
    pub before_impact: f64,
    pub tolerances: Tolerances,
}

/// The work `auto` expects of each solver on a run ([`estimate_cost`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CostEstimate {
    /// Accepted steps.
    pub explicit_steps: f64,
    pub implicit_steps: f64,
    /// Time (us on the machine the constants were measured on; only their ratio matters).
    pub explicit_cost: f64,
    pub implicit_cost: f64,
}

impl CostEstimate {
    /// Whether the implicit solver is expected to be the cheaper.
    pub fn prefers_implicit(&self) -> bool {
        self.implicit_cost < self.explicit_cost
    }
}

// How the constants below were measured: the drops listed in `estimate_cost`'s doc, each run
// with both solvers at the default tolerances (release build, on 2 cores shared with other
// builds, so times are minima over repeats), counting accepted steps.

/// Dormand-Prince's stable `|h lambda|` on the negative real axis: an overdamped top mode (the
/// shared necks, N = 50 to 1000) costs `3.31` to `3.37` steps per unit of `rate * t`.
const EXPLICIT_REAL_REACH: f64 = 3.3;
/// Nearer the imaginary axis the stable `|h lambda|` is shorter: `3.3 (zeta / 0.4)^0.15` for a
/// top mode of damping ratio `zeta < 0.4` (necks damped at 1 to 50 % of a segment's critical
/// damping: 2.1 at `zeta` = 0.02, 2.7 at 0.1, 3.0 at 0.2), with `zeta` taken as at least 0.005
/// (an undamped neck, whose ringing the explicit must also follow, measured 1.1 to 1.3).
const EXPLICIT_REACH_ZETA: f64 = 0.4;
const EXPLICIT_REACH_EXPONENT: f64 = 0.15;
const EXPLICIT_REACH_MIN_ZETA: f64 = 0.005;
/// The implicit's steps through the slam: `4 + 90 (1 - exp(-(t* / 2)^1.5))`, `t* = t U0 / h`
/// (most of them around the peak, `t*` 0.5 to 3; 5 to 7 steps before `t*` = 0.2).
const SLAM_FIRST: f64 = 4.0;
const SLAM_STEPS: f64 = 90.0;
const SLAM_TSTAR: f64 = 2.0;
const SLAM_SHAPE: f64 = 1.5;
/// After `t* = 0.5`, the chain's ringing: `omega0 (4.5 x^(1/4) - 4)` steps per second, where
/// `x` is `max_j 2 k_j / c_j` over `omega0` (at least 1, at most 100 times the top frequency's
/// ratio): `2 k / c` is where a link's damping, proportional to its stiffness, makes a mode
/// critically damped, so `x` says how many of the chain's modes ring. 2.6 omega0 for the shared
/// necks (`x` = 4.7, their upper modes overdamped), 27 to 52 omega0 for necks damped at 5 % of
/// a segment's critical damping, N = 100 to 1000, all of whose modes ring.
const RING_START: f64 = 0.5;
const RING_SCALE: f64 = 4.5;
const RING_OFFSET: f64 = 4.0;
const RING_CAP: f64 = 100.0;
/// The explicit's own accuracy needs about half the implicit's steps (order 5 against 4:
/// 0.35 to 0.6 on the paper's prototypes). It never decides the choice (the explicit step is
/// the cheaper), only the estimate.
const EXPLICIT_ACCURACY_SHARE: f64 = 0.5;
/// Cost of one step, `a + b N` us: explicit `0.35 + 0.03 N`, implicit `0.4 + 0.1 N` (a Jacobian,
/// a factorization and six tridiagonal solves besides the six right-hand sides). Measured per
/// step: 0.45 / 0.56 us at N = 1, 0.47 / 1.39 at N = 10, 2.6 / 11 at N = 100, 60 / 205 at N =
/// 1000 (where the explicit suffers from the cache more than the line says): the implicit step
/// costs 1.2 to 4.3 times the explicit one, the lines' ratio tends to 3.3.
const EXPLICIT_STEP_COST: (f64, f64) = (0.35, 0.03);
/// The tolerances the accuracy steps were measured at: `rtol` from 1e-9 to 1e-5 (the
/// implicit's steps went as `rtol^-0.23`, the explicit's accuracy steps as `rtol^-0.18`).
const RTOL_MEASURED: (f64, f64) = (1e-9, 1e-5);
const IMPLICIT_STEP_COST: (f64, f64) = (0.4, 0.1);

/// The steps and time each solver is expected to take over `run`.
///
/// - **Explicit**: stability-limited, `rate t / reach` over the time `t` after impact, with the
///   [`fastest_mode`] and Dormand-Prince's stable reach at its damping ratio
///   (`EXPLICIT_REAL_REACH`, 3.3 on the real axis, less towards the imaginary one); or
///   accuracy-limited, about half the implicit's accuracy steps, whichever is more.
/// - **Implicit**: accuracy-limited (L-stable, so not by the stiff modes): the slam's steps, a
///   function of `t* = t U0 / h`, and from `t*` = 0.5 on the steps that follow the chain's
///   ringing, `omega0` and the links' damping (`RING_*`), times `(rtol / 1e-7)^(-1/4)` (the
///   order-3 error estimate; `^(-1/5)` for the explicit's accuracy steps; `rtol` within the
///   measured 1e-9 to 1e-5). Both are at least `t / max_step`, and a free fall before
///   impact adds `t_fall / max_step` to both (a chain falling freely is unstrained: neither
///   solver's step is limited by it).
/// - **Time**: steps times a cost per step linear in N (`*_STEP_COST`).
///
/// Fitted on 454 runs of both solvers: the paper's 30 prototypes at 3 speeds and 3 durations
/// (1 ms to 0.1 s), necks of N = 3 to 1000 with the paper's damper shared (0.5 ms to 0.1 s),
/// and necks of N = 10 to 1000 damped at 0 to 50 % of a segment's critical damping. The
/// estimated implicit steps are within 22 % (RMS) of the measured ones, the explicit's stiff
/// ones within 6 %; on those runs, the solver the estimate prefers was never more than 4 %
/// slower than the other at the measured step counts (by wall time, on a loaded machine:
/// within 20 % in 450 of the 454 runs, 1.5 times at worst). A rule on stiffness alone (the
/// implicit above a stiffness ratio of 200, whatever the run's length) took the implicit in
/// 19 of them where the explicit was 1.2 to 3 times cheaper at the step counts (4.7 times by
/// wall time): necks of N = 30 and 100 damped at 0 to 50 % of a segment's critical damping,
/// whose ringing sets the implicit's steps too (the benchmark's 5 %-damped neck of N = 100
/// over 10 ms: 1.9 times by wall time).
pub fn estimate_cost(p: &Projectile, run: &RunSpan) -> CostEstimate {
    let tol = run.tolerances;
    let t = run.after_impact.max(0.0);
    let tau = if run.u0 > 0.0 {
        p.law().cone_height() / run.u0
    } else {
        f64::INFINITY
    };
    let tstar = if tau.is_finite() { t / tau } else { 0.0 };
    let slam = SLAM_FIRST + SLAM_STEPS * (1.0 - (-(tstar / SLAM_TSTAR).powf(SLAM_SHAPE)).exp());
    let omega0 = p.omega0();
    let rows = rows(p);
    let ringing = if omega0 > 0.0 && tau.is_finite() {
        let c = p.chain();
        let critical = c
            .stiffness
            .iter()
            .zip(&c.damping)
            .map(|(&k, &d)| if d > 0.0 { 2.0 * k / d } else { f64::INFINITY })
            .fold(0.0, f64::max);
        let top = rows.iter().map(|r| r.w2).fold(0.0, f64::max).sqrt();
        let x = (critical.min(RING_CAP * top) / omega0).max(1.0);
        let rate = omega0 * (RING_SCALE * x.powf(0.25) - RING_OFFSET).max(0.0);
        rate * (t - RING_START * tau).max(0.0)
    } else {
        0.0
    };
    // Measured from rtol 1e-9 to 1e-5: not extrapolated beyond.
    let rtol = tol.rtol.clamp(RTOL_MEASURED.0, RTOL_MEASURED.1)
        / crate::declare::parameters::RTOL.default_value();
    let accuracy = slam + ringing;
    let floor = t / tol.max_step;
    let fall = run.before_impact.max(0.0) / tol.max_step;
    let implicit_steps = (accuracy * rtol.powf(-0.25)).max(floor) + fall;
    let mode = fastest_mode(p);
    let reach = EXPLICIT_REAL_REACH
        * (mode.damping_ratio.max(EXPLICIT_REACH_MIN_ZETA) / EXPLICIT_REACH_ZETA)
            .powf(EXPLICIT_REACH_EXPONENT)
            .min(1.0);
    let explicit_steps = (EXPLICIT_ACCURACY_SHARE * accuracy * rtol.powf(-0.2))
        .max(mode.rate * t / reach)
        .max(floor)
        + fall;
    let n = p.segments() as f64;
    let cost = |(a, b): (f64, f64), steps: f64| (a + b * n) * steps;
    CostEstimate {
        explicit_steps,
        implicit_steps,
        explicit_cost: cost(EXPLICIT_STEP_COST, explicit_steps),
        implicit_cost: cost(IMPLICIT_STEP_COST, implicit_steps),
    }
}

/// The stiffness ratio above which an earlier `auto` took the implicit solver, whatever the
/// run's length.
#[deprecated(note = "`auto` weighs the solvers' costs over the run: see `estimate_cost`")]
pub const STIFFNESS_RATIO_THRESHOLD: f64 = 200.0;

/// `stiffness_bound * min(1 / omega0, h / U0)`: how many times faster the chain's stiffest mode
/// is than what the solution must follow (0 for a rigid projectile).
pub fn stiffness_ratio(p: &Projectile, u0: f64) -> f64 {
    let h = p.law().cone_height();
    let mut tau = if u0 > 0.0 { h / u0 } else { f64::INFINITY };
    if p.omega0() > 0.0 {
        tau = tau.min(1.0 / p.omega0());
    }
    if tau.is_finite() {
        stiffness_bound(p) * tau
    } else {
        0.0
    }
}

/// Whether the stiffness ratio exceeds the earlier threshold.
#[deprecated(note = "`auto` weighs the solvers' costs over the run: see `estimate_cost`")]
#[allow(deprecated)]
pub fn is_stiff(p: &Projectile, u0: f64) -> bool {
    stiffness_ratio(p, u0) > STIFFNESS_RATIO_THRESHOLD
}

/// The integrator of a drop, either kind, with one interface.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum Integrator {
    /// Both boxed: the states are a few hundred bytes of vector headers, and unlike in size.
    Explicit(Box<Dopri5>),
    Implicit(Box<Rodas4<ChainJacobian>>),
}

macro_rules! both {
    ($self:expr, $s:ident => $e:expr) => {
        match $self {
            Integrator::Explicit($s) => $e,
            Integrator::Implicit($s) => $e,
        }
    };
}

impl Integrator {
    /// Start `p` at `(t0, y0)` with the explicit or the implicit solver.
    pub fn new(
        p: &Projectile,
        implicit: bool,
        tol: Tolerances,
        t0: f64,
        y0: &[f64],
    ) -> Result<Self> {
        Ok(if implicit {
            Integrator::Implicit(Box::new(Rodas4::new(p, tol, t0, y0)?))
        } else {
            Integrator::Explicit(Box::new(Dopri5::new(p, tol, t0, y0)?))
        })
    }

    pub fn is_implicit(&self) -> bool {
        matches!(self, Integrator::Implicit(_))
    }
    pub fn t(&self) -> f64 {
        both!(self, s => s.t())
    }
    pub fn y(&self) -> &[f64] {
        both!(self, s => s.y())
    }
    pub fn dy(&self) -> &[f64] {
        both!(self, s => s.dy())
    }
    pub fn stats(&self) -> Stats {
        both!(self, s => s.stats())
    }
    pub fn tolerances(&self) -> Tolerances {
        both!(self, s => s.tolerances())
    }
    pub fn last_step(&self) -> Option<&DenseStep> {
        both!(self, s => s.last_step())
    }
    pub fn previous_step(&self) -> Option<&DenseStep> {
        both!(self, s => s.previous_step())
    }
    /// Interpolate over the last two steps; `false` outside them.
    pub fn dense(&self, t: f64, out: &mut [f64]) -> bool {
        both!(self, s => s.dense(t, out))
    }
    /// One accepted step ending at or before `t_limit`.
    pub fn step(&mut self, p: &Projectile, t_limit: f64) -> Result<()> {
        both!(self, s => s.step(p, t_limit))
    }
    /// Redo the last step to end at `t_end`.
    pub fn truncate_last_step(&mut self, p: &Projectile, t_end: f64) {
        both!(self, s => s.truncate_last_step(p, t_end))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{law, nose::Nose};
    use crate::paper::presets::{self, Spring};

    fn projectile(chain: crate::model::chain::Chain) -> Projectile {
        let l = law::WaterEntryLaw::paper(Nose::paper(60.0), law::Water::default()).unwrap();
        Projectile::new(chain, l).unwrap()
    }

    fn run(u0: f64, after_impact: f64) -> RunSpan {
        RunSpan {
            u0,
            after_impact,
            before_impact: 0.0,
            tolerances: Tolerances::default(),
        }
    }

    /// The neck of the targets in docs/benchmarks.md ("Long necks"): the firm spring and the
    /// paper's damper shared over the N - 1 links, 40 g of neck.
    fn shared_neck(n: usize) -> Projectile {
        projectile(presets::neck(60.0, Spring::Firm, 10.0, n, 0.040).unwrap())
    }

    /// The benchmark's other neck: each link damped at 5 % of a neck segment's critical
    /// damping, so that all its modes ring.
    fn ringing_neck(n: usize) -> Projectile {
        let mut chain = presets::neck(60.0, Spring::Firm, 0.0, n, 0.05).unwrap();
        let c = 0.1 * (chain.stiffness[0] * chain.masses[1]).sqrt();
        chain.damping.fill(c);
        projectile(chain)
    }

    #[test]
    fn the_paper_prototypes_stay_explicit_however_long_the_run() {
        for beta in presets::CONE_ANGLES {
            for spring in [Spring::Rigid, Spring::Firm, Spring::Soft] {
                let l =
                    law::WaterEntryLaw::paper(Nose::paper(beta), law::Water::default()).unwrap();
                let p =
                    Projectile::new(presets::prototype(beta, spring, 10.0).unwrap(), l).unwrap();
                for u in presets::IMPACT_SPEEDS {
                    assert!(stiffness_ratio(&p, u) < 20.0, "{beta} {spring:?} {u}");
                    for t in [1e-4, 1e-3, 0.1, 1.0] {
                        for before_impact in [0.0, (2.0 * 1.5 / 9.81_f64).sqrt()] {
                            let r = RunSpan {
                                before_impact,
                                ..run(u, t)
                            };
                            let e = estimate_cost(&p, &r);
                            // Not a close call: the explicit is at least 1.3 times cheaper.
                            assert!(
                                e.implicit_cost > 1.3 * e.explicit_cost,
                                "{beta} {spring:?} {u} m/s, {t} s: {e:?}"
                            );
                            assert!(!SolverChoice::Auto.implicit_for(&p, &r));
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_long_stiff_neck_over_the_whole_run_is_implicit() {
        for n in [100, 1000] {
            let p = shared_neck(n);
            let e = estimate_cost(&p, &run(3.1, 0.1));
            // Measured: N = 1000, 170 implicit steps, the explicit ~3e7.
            assert!(e.implicit_cost < 0.01 * e.explicit_cost, "N {n}: {e:?}");
            assert!(SolverChoice::Auto.implicit_for(&p, &run(3.1, 0.1)));
            assert!(!SolverChoice::Explicit.implicit_for(&p, &run(3.1, 0.1)));
        }
        // A 5 %-damped neck is implicit from N ~ 300 over 10 ms (measured: 3.8 times faster at
        // N = 1000).
        let e = estimate_cost(&ringing_neck(1000), &run(3.1, 0.01));
        assert!(e.prefers_implicit(), "{e:?}");
    }

    #[test]
    fn a_short_run_of_a_moderately_stiff_chain_is_explicit() {
        // Ten segments of the shared neck: a stiffness ratio of 230, which alone took the
        // implicit solver. Over 0.1 s the implicit is 4 times faster (176 steps against 2094);
        // over 0.2 ms the explicit's ~4 steps cost less than the implicit's.
        let p = shared_neck(10);
        assert!(stiffness_ratio(&p, 3.1) > 200.0);
        assert!(SolverChoice::Auto.implicit_for(&p, &run(3.1, 0.1)));
        let e = estimate_cost(&p, &run(3.1, 2e-4));
        assert!(e.explicit_cost < 0.7 * e.implicit_cost, "{e:?}");
        assert!(!SolverChoice::Auto.implicit_for(&p, &run(3.1, 2e-4)));
        // The 5 %-damped neck of N = 100 (ratio 270): explicit at every length measured, 0.5 ms
        // to 0.1 s (1.9 times faster over 10 ms).
        let p = ringing_neck(100);
        assert!(stiffness_ratio(&p, 3.1) > 200.0);
        for t in [5e-3, 0.01, 0.1] {
            assert!(!SolverChoice::Auto.implicit_for(&p, &run(3.1, t)), "{t} s");
        }
    }

    #[test]
    fn a_looser_tolerance_favours_the_implicit() {
        let p = shared_neck(10);
        let mut r = run(3.1, 5e-3);
        let tight = estimate_cost(&p, &r);
        r.tolerances.rtol = 1e-5;
        let loose = estimate_cost(&p, &r);
        // Stability-limited explicit steps do not move; the implicit's fall as rtol^(-1/4).
        assert_eq!(loose.explicit_steps, tight.explicit_steps);
        let ratio = tight.implicit_steps / loose.implicit_steps;
        assert!((ratio - 100f64.powf(0.25)).abs() < 1e-9, "{ratio}");
        // Not extrapolated beyond what was measured: the paper's prototypes stay explicit at
        // any tolerance.
        let p = projectile(presets::prototype(60.0, Spring::Firm, 10.0).unwrap());
        for rtol in [1e-12, 1e-3, 0.5] {
            r.tolerances.rtol = rtol;
            r.after_impact = 0.1;
            assert!(!SolverChoice::Auto.implicit_for(&p, &r), "rtol {rtol}");
        }
    }

    /// Every `|lambda|` of `lambda^2 M + lambda C + K = 0` for the chain of `p`, through the
    /// first-order companion matrix.
    fn modes(p: &Projectile) -> Vec<f64> {
        let c = p.chain();
        let n = c.len();
        let mut a = nalgebra::DMatrix::<f64>::zeros(2 * n, 2 * n);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
        }
        for j in 0..n - 1 {
            let (k, d) = (c.stiffness[j], c.damping[j]);
            for (r, s) in [(j, j), (j + 1, j + 1)] {
                a[(n + r, s)] -= k / c.masses[r];
                a[(n + r, n + s)] -= d / c.masses[r];
            }
            for (r, s) in [(j, j + 1), (j + 1, j)] {
                a[(n + r, s)] += k / c.masses[r];
                a[(n + r, n + s)] += d / c.masses[r];
            }
        }
        a.complex_eigenvalues().iter().map(|z| z.norm()).collect()
    }

    #[test]
    fn the_fastest_mode_estimate_is_near_the_true_one_and_under_the_bound() {
        let uniform = |m: f64, k: f64, c: f64, n: usize| {
            projectile(crate::model::chain::Chain {
                masses: vec![m; n],
                stiffness: vec![k; n - 1],
                damping: vec![c; n - 1],
            })
        };
        let (m, k): (f64, f64) = (0.01, 1000.0);
        let crit = 2.0 * (k * m).sqrt();
        let cases = [
            shared_neck(5),
            shared_neck(20),
            ringing_neck(10),
            ringing_neck(40),
            projectile(presets::prototype(60.0, Spring::Firm, 10.0).unwrap()),
            uniform(m, k, 0.0, 30),
            uniform(m, k, 0.02 * crit, 30),
            uniform(m, k, 0.5 * crit, 30),
            uniform(m, k, 5.0 * crit, 30),
        ];
        for (i, p) in cases.iter().enumerate() {
            let top = modes(p).into_iter().fold(0.0, f64::max);
            let est = fastest_mode(p).rate;
            let bound = stiffness_bound(p);
            assert!(
                bound >= top * (1.0 - 1e-9),
                "case {i}: bound {bound} < {top}"
            );
            assert!(est <= bound, "case {i}");
            // The estimate is not a bound, but near the mode: within 45 % (the bound is up to
            // 3 times off where damping and stiffness are alike).
            assert!(
                (est / top - 1.0).abs() < 0.45,
                "case {i}: estimate {est}, mode {top}, bound {bound}"
            );
        }
    }

    #[test]
    fn the_bound_holds_the_highest_mode() {
        // Uniform free-free chain: omega_max = 2 sqrt(k / m) sin((N - 1) pi / (2 N)) < 2 sqrt(k/m).
        let (n, m, k) = (50usize, 0.01, 1000.0);
        let p = projectile(crate::model::chain::Chain {
            masses: vec![m; n],
            stiffness: vec![k; n - 1],
            damping: vec![0.0; n - 1],
        });
        let top =
            2.0 * (k / m).sqrt() * ((n - 1) as f64 * std::f64::consts::PI / (2.0 * n as f64)).sin();
        let b = stiffness_bound(&p);
        assert!(b >= top && b < 1.01 * 2.0 * (k / m).sqrt(), "{b} vs {top}");
    }

    #[test]
    fn a_bad_solver_names_the_field() {
        assert_eq!(
            SolverChoice::parse("Implicit").unwrap(),
            SolverChoice::Implicit
        );
        let e = SolverChoice::parse("rk45").unwrap_err().to_string();
        assert!(
            e.contains("run.solver") && e.contains("rk45") && e.contains("explicit"),
            "{e}"
        );
    }
}
