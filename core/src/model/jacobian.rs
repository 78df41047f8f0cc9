//! The Jacobian of a projectile's right-hand side (the equations of motion of docs/model.md
//! section 4, (4.1) and (B 1)), exactly: the chain's springs and dampers make it tridiagonal,
//! the law adds its terms on the nose's row, and the work integrals (which nothing depends on)
//! add rows of their own. Stored in O(N), with what its users need: the product `J d` (an
//! FMU's directional derivatives) and the solve of `(I - a J) z = r` in O(N) (the stage
//! equations of an implicit solver).
//!
//! Written here rather than with a sparse-matrix crate: the structure is fixed and known, and the
//! shifted system reduces to one tridiagonal solve in the velocities (below), which no general
//! sparse solver would find by itself.

use crate::model::law::HydroForces;
use crate::model::projectile::{Projectile, QUADRATURES, work};
pub use crate::solve::rosenbrock::Singular;
use crate::solve::rosenbrock::{ShiftedSolve, StiffSystem};

/// A tridiagonal matrix: row `i` holds `lower[i]` (column `i - 1`), `diag[i]`, `upper[i]`
/// (column `i + 1`); `lower[0]` and `upper[n - 1]` are zero.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tridiagonal {
    pub lower: Vec<f64>,
    pub diag: Vec<f64>,
    pub upper: Vec<f64>,
}

impl Tridiagonal {
    fn zeros(n: usize) -> Self {
        Tridiagonal {
            lower: vec![0.0; n],
            diag: vec![0.0; n],
            upper: vec![0.0; n],
        }
    }

    /// `(T d)_i`.
    #[inline]
    fn row_times(&self, i: usize, d: &[f64]) -> f64 {
        let n = self.diag.len();
        let mut s = self.diag[i] * d[i];
        if i > 0 {
            s += self.lower[i] * d[i - 1];
        }
        if i + 1 < n {
            s += self.upper[i] * d[i + 1];
        }
        s
    }
}

/// `J = d(dy/dt)/dy` of a projectile of N segments, state `[x (N), v (N), work (4)]`.
///
/// The positions' rows are `dx/dt = v` (the identity on the velocities); the velocities' rows
/// are `da/dx` and `da/dv`, tridiagonal; the work integrals' rows depend on the nose's depth and
/// velocity and, for the dampers, on every velocity. No row depends on the work integrals.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ChainJacobian {
    /// `d a_i / d x_j`.
    pub da_dx: Tridiagonal,
    /// `d a_i / d v_j`.
    pub da_dv: Tridiagonal,
    /// `d W_k' / d S` of each work integral's rate (only the nose's depth enters).
    pub dwork_ddepth: [f64; QUADRATURES],
    /// `d W_k' / d v_N` of each work integral's rate but the dampers'.
    pub dwork_dnose_velocity: [f64; QUADRATURES],
    /// `d W_dampers' / d v_i`, for every segment.
    pub ddampers_dv: Vec<f64>,
    /// The factorization of the last [`Self::factor`]: the shift, the forward-eliminated
    /// super-diagonal and the pivots of `I - a da_dv - a^2 da_dx`.
    shift: f64,
    upper_factored: Vec<f64>,
    /// The shifted matrix's sub-diagonal, kept for the solves.
    lower_shifted: Vec<f64>,
    pivots: Vec<f64>,
}

impl ChainJacobian {
    /// A Jacobian of `segments` segments, all zero.
    pub fn new(segments: usize) -> Self {
        ChainJacobian {
            da_dx: Tridiagonal::zeros(segments),
            da_dv: Tridiagonal::zeros(segments),
            dwork_ddepth: [0.0; QUADRATURES],
            dwork_dnose_velocity: [0.0; QUADRATURES],
            ddampers_dv: vec![0.0; segments],
            shift: f64::NAN,
            upper_factored: vec![0.0; segments],
            lower_shifted: vec![0.0; segments],
            pivots: vec![0.0; segments],
        }
    }

    pub fn segments(&self) -> usize {
        self.da_dx.diag.len()
    }

    /// `out = J d` (both of the state's length).
    pub fn mul(&self, d: &[f64], out: &mut [f64]) {
        let n = self.segments();
        let (dx, rest) = d.split_at(n);
        let dv = &rest[..n];
        out[..n].copy_from_slice(dv);
        for i in 0..n {
            out[n + i] = self.da_dx.row_times(i, dx) + self.da_dv.row_times(i, dv);
        }
        let (ds, dvn) = (dx[n - 1], dv[n - 1]);
        for k in 0..QUADRATURES {
            out[2 * n + k] = self.dwork_ddepth[k] * ds + self.dwork_dnose_velocity[k] * dvn;
        }
        out[2 * n + work::DAMPERS] += self
            .ddampers_dv
            .iter()
            .zip(dv)
            .map(|(a, b)| a * b)
            .sum::<f64>();
    }

    /// Factor `I - a J` for [`Self::solve`]. With `z_x = r_x + a z_v` the positions drop out and
    /// the velocities solve `(I - a da_dv - a^2 da_dx) z_v = r_v + a da_dx r_x`, tridiagonal:
    /// forward elimination without pivoting (the chain's rows are diagonally dominant; only the
    /// nose's row, through the law's terms, can lose it, and then a vanishing pivot says so).
    pub fn factor(&mut self, a: f64) -> Result<(), Singular> {
        let ChainJacobian {
            da_dx: x,
            da_dv: v,
            upper_factored,
            lower_shifted,
            pivots,
            ..
        } = self;
        let a2 = a * a;
        let mut prev_upper = 0.0;
        for i in 0..x.diag.len() {
            let lower = -a * v.lower[i] - a2 * x.lower[i];
            let diag = 1.0 - a * v.diag[i] - a2 * x.diag[i];
            let upper = -a * v.upper[i] - a2 * x.upper[i];
            let pivot = diag - lower * prev_upper;
            if !(pivot.is_finite() && pivot.abs() > 1e-14 * diag.abs().max(1.0)) {
                self.shift = f64::NAN;
                return Err(Singular);
            }
            pivots[i] = 1.0 / pivot;
            lower_shifted[i] = lower;
            prev_upper = upper / pivot;
            upper_factored[i] = prev_upper;
        }
        self.shift = a;
        Ok(())
    }

    /// Solve `(I - a J) z = r` with the `a` of the last [`Self::factor`]; `z` and `r` have the
    /// state's length and may not alias.
    pub fn solve(&self, r: &[f64], z: &mut [f64]) {
        let n = self.segments();
        let a = self.shift;
        let (rx, rest) = r.split_at(n);
        let rv = &rest[..n];
        // Right-hand side of the velocities' system, forward-eliminated into z_v (pivots are
        // stored inverted; the ends of the tridiagonal product are taken apart so that the
        // inner loop has no branch).
        let x = &self.da_dx;
        let (lower, inv_pivot) = (&self.lower_shifted[..n], &self.pivots[..n]);
        let zv = &mut z[n..2 * n];
        let mut prev = 0.0;
        for i in 0..n {
            let xr = if i == 0 || i + 1 == n {
                x.row_times(i, rx)
            } else {
                x.lower[i] * rx[i - 1] + x.diag[i] * rx[i] + x.upper[i] * rx[i + 1]
            };
            prev = (rv[i] + a * xr - lower[i] * prev) * inv_pivot[i];
            zv[i] = prev;
        }
        for i in (0..n.saturating_sub(1)).rev() {
            z[n + i] -= self.upper_factored[i] * z[n + i + 1];
        }
        for i in 0..n {
            z[i] = rx[i] + a * z[n + i];
        }
        let (ds, dvn) = (z[n - 1], z[2 * n - 1]);
        let dampers: f64 = self
            .ddampers_dv
            .iter()
            .zip(&z[n..2 * n])
            .map(|(c, v)| c * v)
            .sum();
        for k in 0..QUADRATURES {
            let mut jz = self.dwork_ddepth[k] * ds + self.dwork_dnose_velocity[k] * dvn;
            if k == work::DAMPERS {
                jz += dampers;
            }
            z[2 * n + k] = r[2 * n + k] + a * jz;
        }
    }
}

/// The law at the nose's depth and velocity: its forces `f` and their partials by depth `ds`
/// and by velocity `dv` ([`crate::model::law::WaterEntryLaw::partials`]).
struct LawAt {
    f: HydroForces,
    ds: HydroForces,
    dv: HydroForces,
}

impl Projectile {
    /// The exact Jacobian of [`Projectile::derivatives`] at state `y`, into `j` (made by
    /// [`ChainJacobian::new`] for this projectile's segment count). Linear in N, no allocation.
    pub fn jacobian(&self, y: &[f64], j: &mut ChainJacobian) {
        self.chain_jacobian(j);
        let (s, v) = (self.depth(y), self.nose_velocity(y));
        let (by_depth, by_velocity) = self.law().partials(s, v);
        let law = LawAt {
            f: self.law().evaluate(s, v),
            ds: by_depth,
            dv: by_velocity,
        };
        self.nose_jacobian(y, &law, j);
        self.work_jacobian(y, &law, j);
    }

    /// The springs' and dampers' rows: segment i, `m_i a_i = m_i g + L_i - L_(i-1)`,
    /// `L_j = k_j e_j + c_j de_j/dt` ((4.1), (B 1)).
    fn chain_jacobian(&self, j: &mut ChainJacobian) {
        let n = self.segments();
        let c = self.chain();
        let (m, k, damping) = (&c.masses, &c.stiffness, &c.damping);
        for i in 0..n {
            let (k_below, c_below) = if i > 0 {
                (k[i - 1], damping[i - 1])
            } else {
                (0.0, 0.0)
            };
            let (k_above, c_above) = if i + 1 < n {
                (k[i], damping[i])
            } else {
                (0.0, 0.0)
            };
            let inv_m = 1.0 / m[i];
            j.da_dx.lower[i] = k_below * inv_m;
            j.da_dx.diag[i] = -(k_below + k_above) * inv_m;
            j.da_dx.upper[i] = k_above * inv_m;
            j.da_dv.lower[i] = c_below * inv_m;
            j.da_dv.diag[i] = -(c_below + c_above) * inv_m;
            j.da_dv.upper[i] = c_above * inv_m;
        }
    }

    /// The nose's row at state `y`: `(m_N + m_a) a_N = m_N g - F_h(S, v_N) - L_(N-1)`, so besides its
    /// link's terms (now over `m_N + m_a`) `d a_N/dS = -(dF_h/dS + a_N dm_a/dS) / (m_N + m_a)`
    /// and `d a_N/dv_N = -dF_h/dv / (m_N + m_a)`.
    fn nose_jacobian(&self, y: &[f64], law: &LawAt, j: &mut ChainJacobian) {
        let LawAt { f, ds, dv } = law;
        let n = self.segments();
        let m = &self.chain().masses;
        let nose = n - 1;
        let total = m[nose] + f.added_mass;
        let scale = m[nose] / total;
        // L_(N-1), the nose's link: k (x_N - x_(N-1)) + c (v_N - v_(N-1)).
        let link = if n > 1 {
            self.link_force(y, n - 2)
        } else {
            0.0
        };
        let a_nose = (m[nose] * self.law().water().g - f.hydro - link) / total;
        for t in [&mut j.da_dx, &mut j.da_dv] {
            t.lower[nose] *= scale;
            t.diag[nose] *= scale;
        }
        j.da_dx.diag[nose] -= (ds.hydro + a_nose * ds.added_mass) / total;
        j.da_dv.diag[nose] -= dv.hydro / total;
    }

    /// The work integrals' rates (the energy ledger, docs/model.md section 5): `F_d v_N`,
    /// `F_b v_N`, `sum c_j (de_j/dt)^2` and `0.5 dm/dS v_N^2 |v_N|`.
    fn work_jacobian(&self, y: &[f64], law: &LawAt, j: &mut ChainJacobian) {
        let LawAt { f, ds, dv } = law;
        let n = self.segments();
        let v = self.nose_velocity(y);
        let damping = &self.chain().damping;
        j.dwork_ddepth = [0.0; QUADRATURES];
        j.dwork_dnose_velocity = [0.0; QUADRATURES];
        j.dwork_ddepth[work::DRAG] = ds.drag * v;
        j.dwork_dnose_velocity[work::DRAG] = dv.drag * v + f.drag;
        j.dwork_ddepth[work::BUOYANCY] = ds.buoyancy * v;
        j.dwork_dnose_velocity[work::BUOYANCY] = f.buoyancy;
        j.dwork_ddepth[work::UNSTEADY] = 0.5 * ds.dm_ds * v * v * v.abs();
        j.dwork_dnose_velocity[work::UNSTEADY] = 1.5 * f.dm_ds * v * v.abs();
        j.ddampers_dv.fill(0.0);
        for l in 0..n - 1 {
            let rate = 2.0 * damping[l] * (y[n + l + 1] - y[n + l]);
            j.ddampers_dv[l + 1] += rate;
            j.ddampers_dv[l] -= rate;
        }
    }
}

impl ShiftedSolve for ChainJacobian {
    fn factor(&mut self, a: f64) -> std::result::Result<(), Singular> {
        ChainJacobian::factor(self, a)
    }
    fn solve(&self, r: &[f64], z: &mut [f64]) {
        ChainJacobian::solve(self, r, z)
    }
}

/// The projectile is a stiff system with the exact Jacobian [`Projectile::jacobian`]: what the
/// implicit solver needs of it.
impl StiffSystem for Projectile {
    type Jacobian = ChainJacobian;
    fn new_jacobian(&self) -> ChainJacobian {
        ChainJacobian::new(self.segments())
    }
    fn jacobian(&self, y: &[f64], j: &mut ChainJacobian) {
        Projectile::jacobian(self, y, j)
    }
    fn fits(&self, j: &ChainJacobian) -> bool {
        j.segments() == self.segments()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{law, nose::Nose};
    use crate::paper::presets::{self, Spring};
    use crate::solve::system::OdeSystem;

    fn neck(n: usize) -> Projectile {
        let l = law::WaterEntryLaw::paper(Nose::paper(60.0), law::Water::default()).unwrap();
        let chain = if n == 1 {
            presets::prototype(60.0, Spring::Rigid, 10.0).unwrap()
        } else {
            presets::neck(60.0, Spring::Firm, 10.0, n, 0.01 * (n - 2) as f64).unwrap()
        };
        Projectile::new(chain, l).unwrap()
    }

    /// A state with the nose at `depth`, every segment moving and every link strained.
    fn state(p: &Projectile, depth: f64) -> Vec<f64> {
        let n = p.segments();
        let mut y = p.impact_state(3.1);
        for i in 0..n {
            y[i] = depth - 1e-4 * (n - 1 - i) as f64 * (1.0 + 0.3 * (i % 3) as f64);
            y[n + i] = 3.1 - 0.05 * i as f64;
        }
        y
    }

    #[test]
    fn the_jacobian_is_the_right_hand_sides_derivative() {
        for n in [1, 2, 5] {
            let p = neck(n);
            let lp = p.law().peak_depth();
            for depth in [0.5 * lp, 1.5 * lp, 1.5 * p.law().cone_height()] {
                let y = state(&p, depth);
                let mut j = ChainJacobian::new(n);
                p.jacobian(&y, &mut j);
                let dim = p.state_len();
                for col in 0..dim {
                    let mut e = vec![0.0; dim];
                    e[col] = 1.0;
                    let mut jcol = vec![0.0; dim];
                    j.mul(&e, &mut jcol);
                    // Central difference of the right-hand side along the column.
                    let h = 1e-7 * (1.0 + y[col].abs()) * if col < n { 1e-2 } else { 1.0 };
                    let (mut yp, mut ym) = (y.clone(), y.clone());
                    yp[col] += h;
                    ym[col] -= h;
                    let (mut fp, mut fm) = (vec![0.0; dim], vec![0.0; dim]);
                    p.rhs(0.0, &yp, &mut fp);
                    p.rhs(0.0, &ym, &mut fm);
                    for row in 0..dim {
                        let fd = (fp[row] - fm[row]) / (2.0 * h);
                        let tol = 1e-5 * (1.0 + fd.abs().max(jcol[row].abs()));
                        assert!(
                            (jcol[row] - fd).abs() <= tol,
                            "N {n} S {depth}: J[{row}][{col}] = {} vs {fd}",
                            jcol[row]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn the_shifted_solve_inverts_i_minus_a_j() {
        for n in [1, 2, 7, 200] {
            let p = neck(n);
            let y = state(&p, 0.8 * p.law().peak_depth());
            let mut j = ChainJacobian::new(n);
            p.jacobian(&y, &mut j);
            let dim = p.state_len();
            for a in [1e-6, 1e-4, 1e-2] {
                j.factor(a).unwrap();
                let r: Vec<f64> = (0..dim).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
                let mut z = vec![0.0; dim];
                j.solve(&r, &mut z);
                let mut jz = vec![0.0; dim];
                j.mul(&z, &mut jz);
                for i in 0..dim {
                    let back = z[i] - a * jz[i];
                    assert!(
                        (back - r[i]).abs() <= 1e-9 * (1.0 + r[i].abs() + (a * jz[i]).abs()),
                        "N {n} a {a}: row {i}: {back} vs {}",
                        r[i]
                    );
                }
            }
        }
    }
}
