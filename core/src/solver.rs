//! Which integrator runs a drop: the explicit Dormand-Prince ([`crate::ode`]) or the L-stable
//! Rosenbrock ([`crate::stiff`]), chosen by the scenario's `run.solver` or, by default, from
//! how stiff the chain is (SPEC 10).

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::jacobian::ChainJacobian;
use crate::ode::{DenseStep, Dopri5, Stats, Tolerances};
use crate::parameters::SOLVER;
use crate::projectile::Projectile;
use crate::stiff::Rodas4;

/// `run.solver`: the integrator of a drop.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverChoice {
    /// The explicit solver unless the chain is stiff ([`is_stiff`]).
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

    /// Whether this choice runs `p`, hitting the water at `u0`, with the implicit solver.
    pub fn implicit_for(self, p: &Projectile, u0: f64) -> bool {
        match self {
            SolverChoice::Auto => is_stiff(p, u0),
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
    let c = p.chain();
    let n = c.len();
    let (mut w2, mut g) = (0.0_f64, 0.0_f64);
    for i in 0..n {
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
        w2 = w2.max(2.0 * (kb + ka) / c.masses[i]);
        g = g.max(2.0 * (cb + ca) / c.masses[i]);
    }
    w2.sqrt() + g
}

/// The stiffness ratio above which `auto` takes the implicit solver.
///
/// The ratio is `stiffness_bound * tau`, `tau` the shortest time the solution must follow: the
/// fundamental's `1 / omega0` and the slam's `h / U0`. The explicit step is bounded by
/// `~3.3 / stiffness_bound` (Dormand-Prince's stability interval on the real and the imaginary
/// axis) wherever the accuracy would allow more, and a Rosenbrock step costs about twice an
/// explicit one. Measured (README's benchmarks): over the default 0.1 s, the shared neck of
/// N = 10 (ratio ~230) runs 5 times faster implicit (2094 explicit steps against 176); over a
/// 10 ms drop, where the implicit's steps crowd into the slam, a 5 %-damped neck of N = 100
/// (ratio ~270) is still 1.7 times faster explicit. 200 is the crossover for the default
/// duration; the paper's prototypes have ratios of 1 to 5 (tested), far below it.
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

/// Whether `auto` runs `p` with the implicit solver: its stiffness ratio exceeds
/// [`STIFFNESS_RATIO_THRESHOLD`].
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
    use crate::presets::{self, Spring};
    use crate::{law, nose::Nose};

    fn projectile(chain: crate::chain::Chain) -> Projectile {
        let l = law::WaterEntryLaw::paper(Nose::paper(60.0), law::Water::default()).unwrap();
        Projectile::new(chain, l).unwrap()
    }

    #[test]
    fn the_paper_prototypes_are_not_stiff_and_long_necks_are() {
        for beta in presets::CONE_ANGLES {
            for spring in [Spring::Rigid, Spring::Firm, Spring::Soft] {
                let l =
                    law::WaterEntryLaw::paper(Nose::paper(beta), law::Water::default()).unwrap();
                let p =
                    Projectile::new(presets::prototype(beta, spring, 10.0).unwrap(), l).unwrap();
                for u in presets::IMPACT_SPEEDS {
                    assert!(
                        stiffness_ratio(&p, u) < 0.1 * STIFFNESS_RATIO_THRESHOLD,
                        "{beta} {spring:?} {u}: {}",
                        stiffness_ratio(&p, u)
                    );
                    assert!(!SolverChoice::Auto.implicit_for(&p, u));
                }
            }
        }
        let p = projectile(presets::neck(60.0, Spring::Firm, 10.0, 100, 0.04).unwrap());
        assert!(SolverChoice::Auto.implicit_for(&p, 3.1));
        assert!(!SolverChoice::Explicit.implicit_for(&p, 3.1));
    }

    #[test]
    fn the_bound_holds_the_highest_mode() {
        // Uniform free-free chain: omega_max = 2 sqrt(k / m) sin((N - 1) pi / (2 N)) < 2 sqrt(k/m).
        let (n, m, k) = (50usize, 0.01, 1000.0);
        let p = projectile(crate::chain::Chain {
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
