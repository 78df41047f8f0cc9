//! The first-peak rule ([`gannet_core::peaks::PEAK_PROMINENCE`]) on sampled series: the paper's
//! rigid and N = 2 runs, sampled, peak where any first local maximum was before the rule and
//! where the solver's own tracker puts them; a long neck's rear body peaks at its slam.

use gannet_core::metrics::PeakKind;
use gannet_core::paper;
use gannet_core::peaks::{first_local_maximum, first_local_maximum_scaled, is_local_maximum};
use gannet_core::prelude::*;
use gannet_core::presets::{CONE_ANGLES, IMPACT_SPEEDS};
use gannet_core::simulate::simulate_sampled;

/// The rule before the prominence: the first sample above the one before, not below the next.
fn any_first_local_maximum(s: &[(f64, f64)]) -> Option<(f64, f64)> {
    s.windows(3)
        .find(|w| is_local_maximum(w[0].1, w[1].1, w[2].1))
        .map(|w| w[1])
}

/// `C_body` and `C_nose` of a drop, sampled every `every` seconds from impact.
fn sampled(p: &Projectile, u0: f64, opts: &RunOptions, every: f64) -> [Vec<(f64, f64)>; 2] {
    let q = p.force_scale(u0);
    let (mut body, mut nose) = (vec![], vec![]);
    simulate_sampled(p, Entry::Speed(u0), opts, every, &mut |s| {
        body.push((s.t, p.body_force(s.dy) / q));
        nose.push((s.t, p.nose_force(s.y, s.dy) / q));
    })
    .unwrap();
    [body, nose]
}

#[test]
fn the_paper_runs_sampled_peak_where_they_did_before_the_rule() {
    let opts = RunOptions::default();
    let mut checked = 0;
    for beta in CONE_ANGLES {
        for spring in [Spring::Rigid, Spring::Firm, Spring::Soft] {
            let p = paper::prototype(beta, spring).unwrap();
            let h = p.law().cone_height();
            for u0 in IMPACT_SPEEDS {
                // 100 samples over the time the cone takes to go in.
                let every = h / u0 / 100.0;
                let m = simulate(&p, Entry::Speed(u0), &opts).unwrap();
                for (k, s) in sampled(&p, u0, &opts, every).iter().enumerate() {
                    let new = first_local_maximum(s.iter().copied()).map(|p| (p.t, p.value));
                    assert_eq!(
                        new,
                        any_first_local_maximum(s),
                        "{beta} deg {spring:?} {u0} m/s, series {k}"
                    );
                    // In C = F / q the solver's own scale is 1: the same peak.
                    let scaled = first_local_maximum_scaled(s.iter().copied(), 1.0);
                    assert_eq!(scaled.map(|p| (p.t, p.value)), new);
                    // Where the solver finds a local maximum, the samples find it too, within
                    // a sample of it: a little lower, as most of these peaks are the cusp of the
                    // added mass's slope at S = L_p. At 10 and 12 deg the value dips past the
                    // cusp and recovers within less than a sample (the solver's tracker looks
                    // just past the kink, docs/model.md section 8), and the samples see no
                    // maximum there.
                    let (kind, c, t_star) = if k == 0 {
                        (m.peak_kind_body, m.c_max_body, m.t_star_max_body)
                    } else {
                        (m.peak_kind_nose, m.c_max_nose, m.t_star_max_nose)
                    };
                    if kind != PeakKind::LocalMaximum {
                        continue;
                    }
                    let (c, t_star) = (c.unwrap(), t_star.unwrap());
                    let what = format!("{beta} deg {spring:?} {u0} m/s, series {k}");
                    let Some((t, v)) = new else {
                        assert!(beta <= 12.0, "{what}: no sampled peak, the solver's {c}");
                        continue;
                    };
                    assert!(
                        (t * u0 / h - t_star).abs() <= 0.011
                            && v <= c * (1.0 + 1e-9)
                            && v > 0.97 * c,
                        "{what}: sampled {v} at t* {}, solver {c} at {t_star}",
                        t * u0 / h
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 100, "{checked} peaks compared with the solver's");
}

#[test]
fn a_long_necks_sampled_body_peak_is_the_slam() {
    // The neck of core/tests/stiff.rs at N = 200: C_body ripples at ~1e-14 before the
    // compression wave arrives; the slam's peak is C ~ 1.78 at t* ~ 1.85.
    let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
    let p = Projectile::new(
        presets::neck(60.0, Spring::Firm, 10.0, 200, 0.040).unwrap(),
        law,
    )
    .unwrap();
    let opts = RunOptions {
        duration: 0.02,
        ..Default::default()
    };
    let (u0, h) = (3.1, p.law().cone_height());
    let [body, _] = sampled(&p, u0, &opts, h / u0 / 200.0);
    let (t, _) = any_first_local_maximum(&body).unwrap();
    assert!(
        t * u0 / h < 1.0,
        "the old rule stopped on a ripple at t* {}",
        t * u0 / h
    );
    let peak = first_local_maximum(body.iter().copied()).unwrap();
    let m = simulate(&p, Entry::Speed(u0), &opts).unwrap();
    assert!(
        (peak.t * u0 / h - m.t_star_max_body.unwrap()).abs() < 0.01,
        "{peak:?}"
    );
    assert!(
        (peak.value - m.c_max_body.unwrap()).abs() < 1e-3,
        "{peak:?}"
    );
}
