//! Runs advanced sample by sample, as a fit reads a record, arrive exactly on every sample
//! time, across the law's events and where two of them coincide.

use gannet_core::model::law::EventKind;
use gannet_core::scenario::{Scenario, ScenarioSpec};
use gannet_core::simulate::{Entry, Simulation};

/// The rigid 45 degree cone dropped from `height` with the fit values `fit` (TOML lines of
/// `[nose.fit]`) and the tolerances `rtol`, `atol`.
fn rigid_45(height: f64, fit: &str, rtol: f64, atol: f64) -> Scenario {
    let text = format!(
        "[projectile]\nspring = \"rigid\"\n[nose]\nbeta_deg = 45\n[nose.fit]\n{fit}\n\
         [water]\nrho = 997\n[entry]\nheight = {height}\n[run]\nrtol = {rtol:e}\natol = {atol:e}\n"
    );
    ScenarioSpec::from_toml(&text).unwrap().build().unwrap()
}

/// Advance `s` from impact through the record-like grid `offset + k dt` (s) to 30 ms, 0.25
/// ms apart as the authors' records are sampled: the number of sample times at which the run
/// failed or did not stop exactly on the sample time.
fn misses(s: &Scenario, offset: f64) -> usize {
    let g = s.projectile.law().water().g;
    let entry = Entry::Speed(s.entry.impact_speed(g));
    let mut sim = Simulation::for_run(&s.projectile, entry, &s.run).unwrap();
    let mut missed = 0;
    for k in 1..120 {
        let t = offset + k as f64 * 2.5e-4;
        match sim.advance_to(t, None) {
            Ok(()) if sim.time() == t => {}
            Ok(()) => missed += 1,
            Err(e) => {
                eprintln!("offset {offset:e}, t = {t:e}: {e}");
                return missed + 1;
            }
        }
    }
    missed
}

/// Offsets of the grid, 0.6 us apart over 240 us: they shift where the steps cut and where the
/// events are located relative to the samples.
fn offsets() -> impl Iterator<Item = f64> {
    (0..400).map(|i| i as f64 * 0.6e-6)
}

#[test]
fn sample_by_sample_lands_on_every_sample() {
    // A step cut to land on the sample time used to end at t + (sample - t), which rounds an
    // ulp either side of the sample: short of it, the next step was below the underflow limit.
    for height in [0.25, 1.0] {
        let s = rigid_45(height, "", 1e-9, 1e-12);
        let missed: usize = offsets().map(|o| misses(&s, o)).sum();
        assert_eq!(missed, 0, "height {height} m");
    }
}

#[test]
fn coinciding_kinks_do_not_underflow() {
    // L_p = h: the peak-depth and cone-submerged levels coincide, and the two located times
    // differ only by the dense output's rounding. A redo onto the second, a sliver after the
    // first, used to hand its own size (< 1e-16 s) to the next step.
    let fit = "added_mass_coefficient = 1.55\ndecay = 3.05\npeak_depth_ratio = 1";
    let s = rigid_45(0.25, fit, 1e-10, 1e-13);
    let missed: usize = offsets().map(|o| misses(&s, o)).sum();
    assert_eq!(missed, 0);
    // Both kinks are still stopped on, at the same time to the solver's precision.
    let g = s.projectile.law().water().g;
    let entry = Entry::Speed(s.entry.impact_speed(g));
    let mut sim = Simulation::for_run(&s.projectile, entry, &s.run).unwrap();
    sim.advance_to(0.03, None).unwrap();
    let at = |kind| sim.events().iter().find(|e| e.kind == kind).unwrap().t;
    let (lp, h) = (at(EventKind::PeakDepth), at(EventKind::ConeSubmerged));
    assert!((lp - h).abs() < 1e-12 * h, "{lp:e} {h:e}");
}

#[test]
fn advance_through_samples_the_dense_output_without_cutting_steps() {
    let s = rigid_45(1.0, "", 1e-9, 1e-12);
    let g = s.projectile.law().water().g;
    let entry = Entry::Speed(s.entry.impact_speed(g));
    let times: Vec<f64> = (0..120).map(|k| 1e-4 + k as f64 * 2.5e-4).collect();
    let mut dense = Simulation::for_run(&s.projectile, entry, &s.run).unwrap();
    let mut got = vec![];
    dense
        .advance_through(&times, &mut |p| got.push((p.t, p.y[1], p.dy[1])))
        .unwrap();
    assert_eq!(dense.time(), *times.last().unwrap());
    let mut cut = Simulation::for_run(&s.projectile, entry, &s.run).unwrap();
    let mut cut_v = vec![];
    let mut worst_a: f64 = 0.0;
    for (&t, &(tg, _, a)) in times.iter().zip(&got) {
        cut.advance_to(t, None).unwrap();
        assert_eq!(tg, t);
        cut_v.push(cut.state()[1]);
        worst_a = worst_a.max((a - cut.derivative()[1]).abs() / g);
    }
    // What a fit reads: the mean specific force over each 0.25 ms interval, from the
    // velocity at its ends. The two runs are the same solution to their tolerances (rtol
    // 1e-9 of ~4.4 m/s) along different steps: their velocities differ by their global
    // errors, which mostly cancel over one interval but change across the law's kink at
    // S = L_p (measured: 8.5e-5 g on the interval holding it, under 1e-5 g elsewhere; the
    // records' noise is ~1e-2 g). The instantaneous reading agrees to 4e-7 g.
    let mean = |v: &[f64], k: usize| (v[k + 1] - v[k]) / (g * 2.5e-4);
    let dense_v: Vec<f64> = got.iter().map(|p| p.1).collect();
    let worst_mean = (0..times.len() - 1)
        .map(|k| (mean(&dense_v, k) - mean(&cut_v, k)).abs())
        .fold(0.0, f64::max);
    assert!(
        worst_mean < 2e-4 && worst_a < 1e-5,
        "{worst_mean:e} {worst_a:e}"
    );
    // The grid cut none of the dense run's steps: it takes fewer than one a sample.
    let (steps_dense, steps_cut) = (dense.stats().accepted, cut.stats().accepted);
    assert!(steps_dense < steps_cut / 2, "{steps_dense} vs {steps_cut}");
    // Times that do not increase, or lie behind the run, are refused.
    assert!(dense.advance_through(&[0.04, 0.039], &mut |_| {}).is_err());
    assert!(dense.advance_through(&[0.01], &mut |_| {}).is_err());
    assert!(dense.advance_through(&[f64::NAN], &mut |_| {}).is_err());
}
