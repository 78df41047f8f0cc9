//! The paper's quantities of a run so far (docs/model.md section 5), read off a [`Simulation`]'s
//! trackers: the first and largest peaks, the jerks, the impulse, the energy and the chain's
//! shortening.

use crate::declare::metrics::{Metrics, PeakKind};
use crate::model::law::WaterEntryLaw;
use crate::simulate::entry::IMPULSE_WINDOW;
use crate::simulate::peaks::Peak;
use crate::simulate::simulation::Simulation;

/// The first peaks of a run, in time since impact: of `C_body`, `C_nose` and the nose's
/// specific force, with how the body's and the nose's were found, and the largest `C_body`.
struct FirstPeaks {
    body: Option<Peak>,
    /// The nose depth at the body's first peak.
    body_depth: Option<f64>,
    nose: Option<Peak>,
    nose_specific: Option<Peak>,
    global: Option<Peak>,
    kind_body: PeakKind,
    kind_nose: PeakKind,
}

impl Simulation {
    /// The paper's quantities for the run so far.
    pub fn metrics(&self) -> Metrics {
        let p = &self.p;
        let law = p.law();
        let n = p.segments();
        let u0 = self.u0;
        let q = p.force_scale(u0);
        let h = law.cone_height();
        let peaks = self.first_peaks();
        let (body, nose, global) = (peaks.body, peaks.nose, peaks.global);
        let m1 = p.chain().masses[0];
        let mn = p.chain().masses[n - 1];
        let tstar = |t: f64| t * u0 / h;
        let (jerk_body, jerk_nose) = self.jerks(&peaks);
        let omega0 = p.omega0();
        let e0 = p.initial_energy(u0);
        let energy = self.energy();
        let (impulse, impulse_window) = self.impulse_and_window();
        Metrics {
            segments: n,
            beta_deg: law.nose().beta_deg,
            u0,
            cone_height: h,
            peak_depth: law.peak_depth(),
            peak_kind_body: peaks.kind_body,
            peak_kind_nose: peaks.kind_nose,
            c_max_body: body.map(|b| b.value / q),
            t_max_body: body.map(|b| b.t),
            t_star_max_body: body.map(|b| tstar(b.t)),
            depth_max_body: body.and(peaks.body_depth),
            c_max_nose: nose.map(|b| b.value / q),
            t_star_max_nose: nose.map(|b| tstar(b.t)),
            c_global_max_body: global.map(|b| b.value / q),
            t_star_global_max_body: global.map(|b| tstar(b.t)),
            jerk_body,
            jerk_nose,
            jerk_star_body: jerk_star(law, u0, m1, jerk_body),
            jerk_star_nose: jerk_star(law, u0, mn, jerk_nose),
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

    /// Each tracker's first peak (its first local maximum, else its value at `S = L_p`) and how
    /// it was found, in time since impact.
    fn first_peaks(&self) -> FirstPeaks {
        let n = self.p.segments();
        let t_imp = self.t_impact.unwrap_or(f64::NAN);
        let rel = |pk: Option<Peak>| {
            pk.map(|p| Peak {
                t: p.t - t_imp,
                value: p.value,
            })
        };
        // For N = 1 only the body is tracked: nose = body.
        let tracker = |k: usize| &self.trackers[if n == 1 { 0 } else { k }];
        let first = |k: usize| {
            let tr = tracker(k);
            rel(tr.first.or(tr.at_peak_depth))
        };
        let kind = |k: usize| match (tracker(k).first, tracker(k).at_peak_depth) {
            (Some(_), _) => PeakKind::LocalMaximum,
            (None, Some(_)) => PeakKind::AtPeakDepth,
            (None, None) => PeakKind::NotReached,
        };
        let body = &self.trackers[0];
        FirstPeaks {
            body: first(0),
            body_depth: body.first_depth.or(body.at_peak_depth_depth),
            nose: first(1),
            nose_specific: first(2),
            global: rel(body.global()),
            kind_body: kind(0),
            kind_nose: kind(1),
        }
    }

    /// The jerks to the first peaks, `J = (f(t_pk) - f(0+)) / t_pk` (m/s^3), of the body's and
    /// the nose's specific forces (the nose's is the body's for a rigid projectile).
    fn jerks(&self, peaks: &FirstPeaks) -> (Option<f64>, Option<f64>) {
        let m1 = self.p.chain().masses[0];
        let jerk_body = peaks
            .body
            .map(|b| jerk(b.value / m1, self.f_impact[0], b.t));
        let jerk_nose = if self.p.segments() == 1 {
            jerk_body
        } else {
            peaks
                .nose_specific
                .map(|b| jerk(b.value, self.f_impact[1], b.t))
        };
        (jerk_body, jerk_nose)
    }

    /// The impulse on the body and the time after impact it was integrated over: read at the
    /// end of the window, or at the end of a shorter run.
    fn impulse_and_window(&self) -> (Option<f64>, Option<f64>) {
        let impulse = self
            .impulse
            .or_else(|| self.t_impact.map(|_| self.impulse_now()));
        let window = match (self.impulse, self.t_impact) {
            (Some(_), _) => Some(IMPULSE_WINDOW),
            (None, Some(t)) => Some(self.solver.t() - t),
            (None, None) => None,
        };
        (impulse, window)
    }
}

/// The jerk to a first peak, `J = (f(t_pk) - f(0+)) / t_pk` (m/s^3), from the specific force
/// at the peak `at_peak`, just after impact `at_impact` and the peak's time since impact `t_pk`
/// (docs/model.md section 5).
pub fn jerk(at_peak: f64, at_impact: f64, t_pk: f64) -> f64 {
    (at_peak - at_impact) / t_pk
}

/// The paper's normalised jerk `J* = J m / (0.5 rho g A U0^2)` of a segment of mass `m` under
/// `law` at impact speed `u0`, as the paper writes it (units s/m, Errata E4); scaled by `g`,
/// it is not available without gravity.
pub fn jerk_star(law: &WaterEntryLaw, u0: f64, m: f64, jerk: Option<f64>) -> Option<f64> {
    let w = law.water();
    let scale = 0.5 * w.rho * w.g * law.nose().base_area() * u0 * u0;
    jerk.filter(|_| w.g > 0.0).map(|j| j * m / scale)
}
