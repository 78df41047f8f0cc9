//! A scenario's drop in the rapier scene (a sweep's `engine = "rapier"`): the scenario's
//! projectile ([`SegmentedProjectileBuilder::from_scenario`]) with its 3-D fields (the axis
//! tilted from vertical, a sideways speed, bending links, cross-flow drag, rapier's step), in
//! the scenario's water, measured into the core's [`Metrics`] as the 1-D run reports them.
//!
//! What an accelerometer measures in the scene: each body's specific force along its own axis,
//! `f = (g - a) . e` (`e` the unit axis, into the water; for a vertical axis the 1-D model's
//! `g - a`), `a` the mean acceleration over a step, `(v(t) - v(t - dt)) / dt`. The
//! coefficients are the core's: `C_body = m_1 f_1 / q` with `q` =
//! [`Projectile::force_scale`], `C_nose q` the water's axial force on the nose with its added
//! mass' inertia, `F_u + F_d + F_b cos(tilt) + m_a a_N . e_N` (as [`crate::drop`] reads it).
//!
//! Peaks on rapier's solution: rapier evaluates each force once a step and holds it over the
//! step, so its solution between two steps is that step's constant mean acceleration, and a
//! peak between steps is not resolved by it: the peak is the step whose mean is the first
//! local maximum (by the core's rule, [`first_local_maximum_scaled`] with the core's scales),
//! valued at that mean and timed at the middle of its step, where a mean over the step is
//! second-order accurate. Nothing is interpolated: the time is within `dt / 2` of the peak of
//! the scene's own solution, and its value within what the step resolves (the rigid peaks
//! converge to 0.1-0.4 % of the 1-D model's at `dt = 1e-5` s, docs/rapier.md). Where there is
//! no such maximum, the value at the first step whose middle reaches `S = L_p`, as the core
//! does.

use rapier3d_f64::math::Vector;
use rapier3d_f64::pipeline::PhysicsWorld;

use crate::drop::check_steps;
use crate::error::Result;
use crate::hook::WaterEntryHook;
use crate::projectile::{SegmentedProjectile, SegmentedProjectileBuilder};
use crate::water::Water;
use gannet_core::metrics::{self, Metric, Metrics, PeakKind};
use gannet_core::peaks::first_local_maximum_scaled;
use gannet_core::projectile::Projectile;
use gannet_core::scenario::Scenario;
use gannet_core::simulate::IMPULSE_WINDOW;
use gannet_core::simulate::report::{jerk, jerk_star};

/// The metrics a drop in the scene cannot give: the energy at the end and its ledger (the
/// scene's joints hold their springs' energy inside rapier's multibody solver) and the 1-D
/// solver's right-hand-side evaluations. [`scenario_drop`] sets them to `NaN`; a results.csv
/// writes them empty.
pub static NOT_AVAILABLE: [&Metric; 3] = [
    &metrics::ENERGY_END,
    &metrics::LEDGER_MAX,
    &metrics::RHS_EVALS,
];

/// One step's measurements, from the impact on.
#[derive(Debug, Clone, Copy)]
struct Sample {
    /// The middle of the step, since impact (s).
    t: f64,
    /// The nose depth there (m), the mean of the step's ends.
    depth: f64,
    c_body: f64,
    c_nose: f64,
    /// The nose's specific force along its axis (m/s^2).
    f_nose: f64,
}

/// What a drop recorded.
struct Record {
    samples: Vec<Sample>,
    /// The largest shortening of any link, and of the whole chain (m).
    shortening: [f64; 2],
    depth_end: f64,
    steps: usize,
}

/// Drop `sc` in the rapier scene and report the core's metrics (those of [`NOT_AVAILABLE`]
/// `NaN`). The scene's step is `run.rapier_dt`; it runs `run.duration` after impact.
pub fn scenario_drop(sc: &Scenario) -> Result<Metrics> {
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    check_steps(u0, sc.three_d.dt, sc.run.duration, sc.max_samples)?;
    let mut scene = Scene::new(sc, u0)?;
    let record = scene.run(p, u0, sc.three_d.dt, sc.run.duration)?;
    Ok(metrics_of(p, u0, sc.run.duration, sc.three_d.dt, &record))
}

/// The world, the hook and the projectile of one drop.
struct Scene {
    world: PhysicsWorld,
    hook: WaterEntryHook,
    p: SegmentedProjectile,
}

impl Scene {
    /// `sc`'s projectile with its tip one step above the surface, its axis `tilt_deg` from
    /// vertical in the x-y plane, moving so that it arrives at `u0` along the axis plus the
    /// sideways speed along x.
    fn new(sc: &Scenario, u0: f64) -> Result<Self> {
        let (w, d3) = (sc.projectile.law().water(), &sc.three_d);
        let mut world = PhysicsWorld::default();
        world.integration_parameters.dt = d3.dt;
        world.gravity = Vector::new(0.0, -w.g, 0.0);
        let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y).density(w.rho));
        // The added mass rapier holds follows the law every step: a tolerance lets it lag and
        // catch up every few steps, a sawtooth on the nose's specific force whose every tooth
        // would pass the first-peak rule (4 to 9 % in a neck's nose jerk at 1e-3).
        hook.set_added_mass_tolerance(0.0)?;
        let tilt = d3.tilt_deg.to_radians();
        let axis = Vector::new(tilt.sin(), -tilt.cos(), 0.0);
        let at_impact = axis * u0 + Vector::new(d3.sideways_speed, 0.0, 0.0);
        // One step above the surface, falling so as to arrive at the impact's vertical speed.
        let down = -at_impact.y;
        let gap = down * d3.dt;
        let down_start = (down * down - 2.0 * w.g * gap).max(0.0).sqrt();
        let mut b = SegmentedProjectileBuilder::from_scenario(sc)?
            .cross_flow_drag(d3.cross_flow_drag)
            .tip_at(Vector::new(0.0, gap, 0.0))
            .direction(axis)
            .velocity(Vector::new(at_impact.x, -down_start, at_impact.z));
        if let Some((k, c)) = d3.bending {
            b = b.bending(k, c);
        }
        let p = b.build(&mut world, &mut hook)?;
        Ok(Scene { world, hook, p })
    }

    /// Each body's centre, velocity and axis (world), rear first.
    fn bodies(&self) -> Vec<(Vector, Vector, Vector)> {
        self.p
            .segments
            .iter()
            .map(|&h| {
                let b = &self.world.bodies[h];
                let axis = b.position().transform_vector(Vector::Y);
                (b.translation(), b.linvel(), axis)
            })
            .collect()
    }

    /// Step from before the impact to `duration` after it, a sample a step from the impact on.
    fn run(&mut self, p: &Projectile, u0: f64, dt: f64, duration: f64) -> Result<Record> {
        let (n, q, m1) = (p.segments(), p.force_scale(u0), p.chain().masses[0]);
        let g = self.world.gravity;
        let start = self.bodies();
        let rest = lengths(&start);
        let mut prev = start;
        let mut rec = Record {
            samples: vec![],
            shortening: [0.0; 2],
            depth_end: 0.0,
            steps: 0,
        };
        let (mut t, mut t_impact, mut depth_prev) = (0.0, None, 0.0_f64);
        let steps = ((duration + 2.0 * dt) / dt).ceil() as usize + 2;
        for _ in 0..steps {
            self.hook.apply(&mut self.world)?;
            self.world.step();
            (t, rec.steps) = (t + dt, rec.steps + 1);
            let now = self.bodies();
            let d = self.hook.diagnostics(self.p.nose).unwrap_or_default();
            let specific = |i: usize| {
                let a = (now[i].1 - prev[i].1) / dt;
                ((g - a).dot(now[i].2), a.dot(now[i].2))
            };
            let ((f1, _), (f_nose, a_nose)) = (specific(0), specific(n - 1));
            for (max, now_len, rest_len) in shortenings(&now, &rest) {
                rec.shortening[max] = rec.shortening[max].max(rest_len - now_len);
            }
            prev = now;
            if t_impact.is_none() && d.depth > 0.0 {
                t_impact = Some(t - d.depth / d.axial_velocity.max(1e-9));
            }
            let depth = std::mem::replace(&mut depth_prev, d.depth.max(0.0));
            let Some(t0) = t_impact else { continue };
            let cos_tilt = prev[n - 1].2.dot(-Vector::Y);
            let c_body = m1 * f1 / q;
            let wet = d.unsteady + d.drag + d.buoyancy * cos_tilt + d.added_mass * a_nose;
            rec.samples.push(Sample {
                t: (t - 0.5 * dt - t0).max(0.0),
                depth: 0.5 * (depth + depth_prev),
                c_body,
                c_nose: if n == 1 { c_body } else { wet / q },
                f_nose,
            });
            rec.depth_end = d.depth;
            if t - t0 > duration {
                break;
            }
        }
        Ok(rec)
    }
}

/// The distances between consecutive bodies' centres, then between the rear body's and the
/// nose's.
fn lengths(bodies: &[(Vector, Vector, Vector)]) -> Vec<f64> {
    let mut l: Vec<f64> = bodies
        .windows(2)
        .map(|w| (w[1].0 - w[0].0).length())
        .collect();
    l.push((bodies[bodies.len() - 1].0 - bodies[0].0).length());
    l
}

/// Each link's `(0, length now, length at rest)`, then the whole chain's with index 1: what
/// [`Record::shortening`] keeps the largest of (a rigid projectile has no links: none).
fn shortenings(now: &[(Vector, Vector, Vector)], rest: &[f64]) -> Vec<(usize, f64, f64)> {
    if now.len() < 2 {
        return vec![];
    }
    let l = lengths(now);
    let links = l.len() - 1;
    (0..l.len())
        .map(|j| (usize::from(j == links), l[j], rest[j]))
        .collect()
}

/// The first peak of `value` over the samples, by the core's rule at `scale`, else the value
/// at the first sample at `S >= L_p`: the sample and how it was found.
fn first_peak(
    samples: &[Sample],
    value: impl Fn(&Sample) -> f64,
    scale: f64,
    peak_depth: f64,
) -> (Option<Sample>, PeakKind) {
    // Indexed by sample, so that the peak's depth and other values come with it.
    let indexed = samples
        .iter()
        .enumerate()
        .map(|(i, s)| (i as f64, value(s)));
    if let Some(pk) = first_local_maximum_scaled(indexed, scale) {
        return (Some(samples[pk.t as usize]), PeakKind::LocalMaximum);
    }
    match samples.iter().find(|s| s.depth >= peak_depth) {
        Some(s) => (Some(*s), PeakKind::AtPeakDepth),
        None => (None, PeakKind::NotReached),
    }
}

/// The first peaks of a drop, how the body's and the nose's were found, the largest `C_body`
/// and the jerks to the first peaks (m/s^3).
struct Peaks {
    body: (Option<Sample>, PeakKind),
    nose: (Option<Sample>, PeakKind),
    global: Option<Sample>,
    jerk_body: Option<f64>,
    jerk_nose: Option<f64>,
}

/// The peaks of `rec`, a drop of `p` at `u0`: of `C` by the core's rule at its scale 1 (`C` is
/// a force over `q`), of the nose's specific force at `q / m_N`, as the core's trackers.
fn peaks(p: &Projectile, u0: f64, rec: &Record) -> Peaks {
    let (n, q, lp) = (p.segments(), p.force_scale(u0), p.law().peak_depth());
    let (m1, mn) = (p.chain().masses[0], p.chain().masses[n - 1]);
    let s = &rec.samples;
    let body = first_peak(s, |s| s.c_body, 1.0, lp);
    let (nose_f, _) = first_peak(s, |s| s.f_nose, q / mn, lp);
    let first = s.first().copied();
    let finite = |x: f64| Some(x).filter(|x| x.is_finite());
    let jerk_body = body
        .0
        .zip(first)
        .and_then(|(b, f)| finite(jerk(b.c_body * q / m1, f.c_body * q / m1, b.t)));
    let jerk_nose = match n {
        1 => jerk_body,
        _ => nose_f
            .zip(first)
            .and_then(|(b, f)| finite(jerk(b.f_nose, f.f_nose, b.t))),
    };
    Peaks {
        body,
        nose: first_peak(s, |s| s.c_nose, 1.0, lp),
        global: s
            .iter()
            .copied()
            .reduce(|a, b| if b.c_body > a.c_body { b } else { a }),
        jerk_body,
        jerk_nose,
    }
}

/// The core's metrics of a drop of `p` at `u0` from its record.
fn metrics_of(p: &Projectile, u0: f64, duration: f64, dt: f64, rec: &Record) -> Metrics {
    let law = p.law();
    let (n, q, h) = (p.segments(), p.force_scale(u0), law.cone_height());
    let (m1, mn) = (p.chain().masses[0], p.chain().masses[n - 1]);
    let pk = peaks(p, u0, rec);
    let ((body, kind_body), (nose, kind_nose)) = (pk.body, pk.nose);
    let window = duration.min(IMPULSE_WINDOW);
    let wet = !rec.samples.is_empty();
    // The step means times the step: rapier's own integral of m_1 f_1.
    let impulse = wet.then(|| {
        rec.samples
            .iter()
            .filter(|x| x.t <= window)
            .map(|x| x.c_body * q * dt)
            .sum::<f64>()
    });
    let tstar = |t: f64| t * u0 / h;
    let omega0 = p.omega0();
    Metrics {
        segments: n,
        beta_deg: law.nose().beta_deg,
        u0,
        cone_height: h,
        peak_depth: law.peak_depth(),
        peak_kind_body: kind_body,
        peak_kind_nose: kind_nose,
        c_max_body: body.map(|b| b.c_body),
        t_max_body: body.map(|b| b.t),
        t_star_max_body: body.map(|b| tstar(b.t)),
        depth_max_body: body.map(|b| b.depth),
        c_max_nose: nose.map(|b| b.c_nose),
        t_star_max_nose: nose.map(|b| tstar(b.t)),
        c_global_max_body: pk.global.map(|b| b.c_body),
        t_star_global_max_body: pk.global.map(|b| tstar(b.t)),
        jerk_body: pk.jerk_body,
        jerk_nose: pk.jerk_nose,
        jerk_star_body: jerk_star(law, u0, m1, pk.jerk_body),
        jerk_star_nose: jerk_star(law, u0, mn, pk.jerk_nose),
        impulse_body: impulse,
        impulse_per_mass: impulse.map(|i| i / m1),
        impulse_window: wet.then_some(window),
        omega0,
        omega0_h_over_u0: omega0 * h / u0,
        eigenfrequencies: p.eigenfrequencies().to_vec(),
        depth_end: rec.depth_end,
        energy_end_over_e0: f64::NAN,
        ledger_max_residual: f64::NAN,
        max_compression: rec.shortening[0],
        max_neck_compression: rec.shortening[1],
        steps: rec.steps,
        rhs_evals: 0,
    }
}
