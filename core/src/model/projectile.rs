//! The segmented projectile: the chain of docs/model.md section 4 with the law acting on its nose.

use crate::declare::error::Result;
use crate::model::chain::Chain;
use crate::model::law::{HydroForces, WaterEntryLaw};
use crate::solve::system::OdeSystem;

/// Number of work integrals carried in the state after positions and velocities.
pub const QUADRATURES: usize = 4;

/// Indices of the work integrals, counted from `2 N` in the state vector.
pub mod work {
    /// `int F_d v_N dt`, the work against steady drag (J).
    pub const DRAG: usize = 0;
    /// `int F_b v_N dt`, the work against buoyancy (J).
    pub const BUOYANCY: usize = 1;
    /// `int sum c_j (de_j/dt)^2 dt`, dissipated in the dampers (J).
    pub const DAMPERS: usize = 2;
    /// `int 0.5 dm/dS v^2 |v| dt`, dissipated by the unsteady term (J) (docs/model.md section 5).
    pub const UNSTEADY: usize = 3;
}

/// A projectile: its chain and the law on its nose (the last segment).
///
/// The state is `[x_1..x_N, v_1..v_N, W_drag, W_buoyancy, W_dampers, D_unsteady]`, downward
/// positive, `x_i` the displacement since impact (so `S = x_N`).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Projectile {
    chain: Chain,
    law: WaterEntryLaw,
    /// The chain's lowest natural frequencies (up to [`crate::model::chain::REPORTED_MODES`]),
    /// computed once by bisection on its tridiagonal form, O(N).
    eigenfrequencies: Vec<f64>,
}

/// The energy terms (docs/model.md section 5) at one instant (J).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct Energy {
    /// `sum 0.5 m_i v_i^2`.
    pub kinetic: f64,
    /// `kinetic` by part: the rear body's `0.5 m_1 v_1^2`, the neck segments' (2 to N - 1) and
    /// the head's (the nose, N; 0 for a rigid projectile, whose one segment is its body). The
    /// three sum to `kinetic`.
    pub kinetic_body: f64,
    pub kinetic_neck: f64,
    pub kinetic_head: f64,
    /// `sum 0.5 k_j e_j^2`.
    pub spring: f64,
    /// `0.5 m_a v_N^2`, carried by the water.
    pub water: f64,
    pub work_drag: f64,
    pub work_buoyancy: f64,
    pub dissipated_dampers: f64,
    pub dissipated_unsteady: f64,
    /// `sum m_i g x_i`.
    pub work_gravity: f64,
}

impl Energy {
    /// The sprung energy `E_kinetic + E_spring` (paper eq. 5.2).
    pub fn mechanical(&self) -> f64 {
        self.kinetic + self.spring
    }

    /// Ledger residual: everything held or spent, minus what came in (`E0 + W_g`). Zero for an
    /// exact solution.
    pub fn ledger_residual(&self, e0: f64) -> f64 {
        self.kinetic
            + self.spring
            + self.water
            + self.work_drag
            + self.work_buoyancy
            + self.dissipated_dampers
            + self.dissipated_unsteady
            - e0
            - self.work_gravity
    }
}

impl Projectile {
    /// Validates the chain (`projectile.*` fields) and joins it to the law.
    pub fn new(chain: Chain, law: WaterEntryLaw) -> Result<Self> {
        chain.validate()?;
        let eigenfrequencies = chain.lowest_eigenfrequencies(crate::model::chain::REPORTED_MODES);
        Ok(Projectile {
            chain,
            law,
            eigenfrequencies,
        })
    }

    pub fn chain(&self) -> &Chain {
        &self.chain
    }
    pub fn law(&self) -> &WaterEntryLaw {
        &self.law
    }
    /// The lowest non-zero natural frequencies of the chain (rad/s), ascending, up to
    /// [`crate::model::chain::REPORTED_MODES`] of them; [`Chain::eigenfrequencies`] gives them all.
    pub fn eigenfrequencies(&self) -> &[f64] {
        &self.eigenfrequencies
    }
    /// The fundamental `omega0` (rad/s), 0 for a rigid projectile.
    pub fn omega0(&self) -> f64 {
        self.eigenfrequencies.first().copied().unwrap_or(0.0)
    }
    /// Number of segments N.
    pub fn segments(&self) -> usize {
        self.chain.len()
    }
    /// Length of the state vector.
    pub fn state_len(&self) -> usize {
        2 * self.segments() + QUADRATURES
    }

    /// The state at impact: every segment at 0 moving down at `u0`, springs unloaded.
    pub fn impact_state(&self, u0: f64) -> Vec<f64> {
        self.state_at(0.0, u0)
    }

    /// Every segment at position `x` with velocity `v`, springs unloaded, no work done yet.
    pub fn state_at(&self, x: f64, v: f64) -> Vec<f64> {
        let n = self.segments();
        let mut y = vec![0.0; self.state_len()];
        y[..n].fill(x);
        y[n..2 * n].fill(v);
        y
    }

    /// Nose depth `S` from the state.
    #[inline]
    pub fn depth(&self, y: &[f64]) -> f64 {
        y[self.segments() - 1]
    }

    /// Nose velocity `dS/dt` from the state.
    #[inline]
    pub fn nose_velocity(&self, y: &[f64]) -> f64 {
        y[2 * self.segments() - 1]
    }

    /// Velocity `v_i = dx_i/dt` of segment `i` (m/s, down positive; 0 = rear body, N - 1 =
    /// nose) from the state.
    #[inline]
    pub fn segment_velocity(&self, y: &[f64], i: usize) -> f64 {
        y[self.segments() + i]
    }

    /// Compression `-e_j = x_j - x_{j+1}` of link `j` (m), the shortening of its spring:
    /// positive when shortened (the sign of `max_compression`).
    #[inline]
    pub fn compression(&self, y: &[f64], j: usize) -> f64 {
        y[j] - y[j + 1]
    }

    /// Kinetic energy `0.5 m_i v_i^2` of segment `i` (J).
    #[inline]
    pub fn segment_kinetic_energy(&self, y: &[f64], i: usize) -> f64 {
        let v = self.segment_velocity(y, i);
        0.5 * self.chain.masses[i] * v * v
    }

    /// Force `L_j = k_j e_j + c_j de_j/dt` of link `j` (N), tension positive.
    #[inline]
    pub fn link_force(&self, y: &[f64], j: usize) -> f64 {
        let n = self.segments();
        let e = y[j + 1] - y[j];
        let ed = y[n + j + 1] - y[n + j];
        self.chain.stiffness[j] * e + self.chain.damping[j] * ed
    }

    /// Hydrodynamic forces on the nose for this state.
    #[inline]
    pub fn hydro(&self, y: &[f64]) -> HydroForces {
        self.law.evaluate(self.depth(y), self.nose_velocity(y))
    }

    /// Specific force `f_i = g - a_i` of segment `i` (m/s^2), what an accelerometer reads;
    /// `dy` is the state derivative.
    #[inline]
    pub fn specific_force(&self, dy: &[f64], i: usize) -> f64 {
        self.law.water().g - dy[self.segments() + i]
    }

    /// Dynamic pressure scale times area, `q = 0.5 rho A U0^2` (N).
    pub fn force_scale(&self, u0: f64) -> f64 {
        self.law.nose().force_scale(self.law.water().rho, u0)
    }

    /// Body force `m_1 f_1` (N): `C_body = m_1 f_1 / q`.
    #[inline]
    pub fn body_force(&self, dy: &[f64]) -> f64 {
        self.chain.masses[0] * self.specific_force(dy, 0)
    }

    /// Nose force `m_N f_N - L_{N-1}` (N): `C_nose` times `q` (paper eq. 4.5). For N = 1 it is the body force.
    #[inline]
    pub fn nose_force(&self, y: &[f64], dy: &[f64]) -> f64 {
        let n = self.segments();
        let mf = self.chain.masses[n - 1] * self.specific_force(dy, n - 1);
        if n == 1 {
            mf
        } else {
            mf - self.link_force(y, n - 2)
        }
    }

    /// The energy terms at this state (docs/model.md section 5).
    pub fn energy(&self, y: &[f64]) -> Energy {
        let n = self.segments();
        let g = self.law.water().g;
        let m = &self.chain.masses;
        let ke = |i: usize| self.segment_kinetic_energy(y, i);
        let kinetic = (0..n).map(ke).sum();
        let kinetic_head = if n > 1 { ke(n - 1) } else { 0.0 };
        let kinetic_neck = (1..n.saturating_sub(1)).map(ke).sum();
        let spring = (0..n - 1)
            .map(|j| {
                let e = y[j + 1] - y[j];
                0.5 * self.chain.stiffness[j] * e * e
            })
            .sum();
        let v = self.nose_velocity(y);
        let q = &y[2 * n..];
        Energy {
            kinetic,
            kinetic_body: ke(0),
            kinetic_neck,
            kinetic_head,
            spring,
            water: 0.5 * self.law.added_mass(self.depth(y)).0 * v * v,
            work_drag: q[work::DRAG],
            work_buoyancy: q[work::BUOYANCY],
            dissipated_dampers: q[work::DAMPERS],
            dissipated_unsteady: q[work::UNSTEADY],
            work_gravity: (0..n).map(|i| m[i] * g * y[i]).sum(),
        }
    }

    /// Initial energy `E0 = 0.5 (sum m_i) U0^2` (paper eq. 5.1).
    pub fn initial_energy(&self, u0: f64) -> f64 {
        0.5 * self.chain.total_mass() * u0 * u0
    }
}

impl OdeSystem for Projectile {
    fn dim(&self) -> usize {
        self.state_len()
    }

    /// Positions and velocities steer the step; the work integrals follow.
    fn controlled_dim(&self) -> usize {
        2 * self.segments()
    }

    #[inline]
    fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
        self.derivatives(y, dy);
    }
}

impl Projectile {
    /// The state derivative (docs/model.md section 4: `m_i a_i = m_i g + L_i - L_{i-1}`; nose
    /// `(m_N + m_a) a_N = m_N g - F_h - L_{N-1}`), returning the law's forces it used so that a
    /// caller needing both evaluates the law once. Linear in N, no allocation.
    #[inline]
    pub fn derivatives(&self, y: &[f64], dy: &mut [f64]) -> HydroForces {
        let n = self.segments();
        let g = self.law.water().g;
        let m = &self.chain.masses;
        let (k, c) = (&self.chain.stiffness, &self.chain.damping);
        let mut below = 0.0; // L_{i-1}, the link above segment i pulls it up when stretched
        let mut damper_power = 0.0;
        for i in 0..n - 1 {
            let e = y[i + 1] - y[i];
            let ed = y[n + i + 1] - y[n + i];
            let l = k[i] * e + c[i] * ed;
            damper_power += c[i] * ed * ed;
            dy[i] = y[n + i];
            dy[n + i] = g + (l - below) / m[i];
            below = l;
        }
        let s = y[n - 1];
        let v = y[2 * n - 1];
        let f = self.law.evaluate(s, v);
        dy[n - 1] = v;
        dy[2 * n - 1] = (m[n - 1] * g - f.hydro - below) / (m[n - 1] + f.added_mass);
        let q = &mut dy[2 * n..];
        q[work::DRAG] = f.drag * v;
        q[work::BUOYANCY] = f.buoyancy * v;
        q[work::DAMPERS] = damper_power;
        q[work::UNSTEADY] = 0.5 * f.dm_ds * v * v * v.abs();
        f
    }
}
