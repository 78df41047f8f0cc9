//! Synthetic recovery: drops simulated with known law parameters, a bias, the records' noise
//! (0.003 g) and a contact offset, sampled at 4032 Hz, are fitted back.

mod common;

use std::path::{Path, PathBuf};

use gannet_core::scenario::ScenarioSpec;
use gannet_fit::model::TrialModel;
use gannet_fit::parameters::{FreeParameter, appendix_a, set_field};
use gannet_fit::{Calibration, Experiment, FitOptions, calibrate};

const BASE: &str = "[base]\nprojectile.spring = \"rigid\"\nnose.beta_deg = 45\nwater.rho = 997\n";
/// The true law: k, L_p/h, tau (the paper's 45 degree values are 0.664, 0.851, 1.40).
const TRUE: [f64; 3] = [0.75, 0.92, 2.2];
const BIAS: f64 = 0.012;
const NOISE: f64 = 0.003;
const RATE: f64 = 4032.0;

/// A small deterministic Gaussian generator (Box-Muller on an LCG).
struct Noise(u64);
impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn gauss(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
    }
}

/// Simulate one trial's record of the scenario `base` (an experiment's `[base]` text) with
/// `fields` at `values`, dropped from `height` with contact at `t0`, and write it as CSV.
fn write_record(
    path: &Path,
    base: &str,
    truth: (&[String], &[f64]),
    height: f64,
    t0: f64,
    noise: &mut Noise,
) {
    let mut table: toml::Table = toml::from_str(base).unwrap();
    let mut table = table.remove("base").unwrap().as_table().unwrap().clone();
    set_field(&mut table, "entry.height", height).unwrap();
    let model = TrialModel {
        table,
        sensor: 0,
        name: "synthetic".into(),
    };
    let scenario = model.scenario(truth.0, truth.1).unwrap();
    let clock: Vec<f64> = (0..=400).map(|k| -0.05 + k as f64 / RATE).collect();
    let ends: Vec<f64> = clock.iter().map(|t| t - t0).collect();
    let f = model.interval_forces(&scenario, &ends).unwrap();
    let mut text = String::from("t_s,axial_g\n");
    for (t, m) in clock.iter().zip(&f.mean_g) {
        text += &format!("{t:.7},{:.6}\n", m + BIAS + NOISE * noise.gauss());
    }
    std::fs::write(path, text).unwrap();
}

/// Six synthetic trials (three heights, two each) of the rigid cone and the true law, and
/// their true contact times.
fn experiment(name: &str) -> (PathBuf, Vec<f64>) {
    let fields: Vec<String> = appendix_a().into_iter().map(|p| p.field).collect();
    experiment_of(name, BASE, (&fields, &TRUE))
}

/// Six synthetic trials of `base` with `truth` (fields and values).
fn experiment_of(name: &str, base: &str, truth: (&[String], &[f64])) -> (PathBuf, Vec<f64>) {
    let dir = common::scratch(name);
    let mut text = format!("{base}[record]\ntime = \"t_s\"\nforce = \"axial_g\"\n");
    let mut noise = Noise(7);
    let mut t0s = vec![];
    for (i, h) in [0.25, 0.25, 0.75, 0.75, 1.5, 1.5].into_iter().enumerate() {
        let t0 = 1e-3 * (0.4 * i as f64 - 0.9);
        let file = format!("drop{i}.csv");
        write_record(&dir.join(&file), base, truth, h, t0, &mut noise);
        text += &format!("[[trials]]\nfile = \"{file}\"\n\"entry.height\" = {h}\n");
        t0s.push(t0);
    }
    let path = dir.join("experiment.toml");
    std::fs::write(&path, text).unwrap();
    (path, t0s)
}

fn check_recovery(fit: &Calibration, t0s: &[f64]) {
    let r = &fit.report;
    assert!(r.converged, "{}", r.termination);
    assert!((r.rms_g - NOISE).abs() < 0.3 * NOISE, "rms {}", r.rms_g);
    for (field, truth) in fit.problem.fields.iter().zip(TRUE) {
        let p = &r.params[field];
        let se = p.stderr.unwrap();
        assert!(
            (p.value - truth).abs() < 3.0 * se,
            "{field}: {} +- {se}, true {truth}",
            p.value
        );
        assert!(se < 0.05 * truth, "{field}: stderr {se}");
    }
    for (t, truth) in r.trials.iter().zip(t0s) {
        let se = t.t0_stderr_s.unwrap();
        assert!(
            (t.t0_s - truth).abs() < 3.0 * se + 1e-6,
            "t0 {} +- {se}, true {truth}",
            t.t0_s
        );
        assert!((t.bias_g - BIAS).abs() < 0.002, "bias {}", t.bias_g);
    }
}

#[test]
fn a_synthetic_drop_set_is_recovered_within_its_errors_from_the_paper_and_the_middle() {
    let (path, t0s) = experiment("recovery");
    let exp = Experiment::from_file(&path).unwrap();
    let fit = calibrate(&exp, &FitOptions::default()).unwrap();
    check_recovery(&fit, &t0s);
    let by_height = fit.report.rms_by_setting("entry.height");
    assert_eq!(by_height.len(), 3);
    assert_eq!(
        by_height.iter().map(|g| g.2).sum::<usize>(),
        fit.report.samples
    );
    assert!(by_height.iter().all(|g| (g.1 - NOISE).abs() < 0.5 * NOISE));
    let trace = fit.trace(4, 300).unwrap();
    assert_eq!(trace.time_s.len(), fit.report.trials[4].samples);
    assert_eq!(trace.fine_model_g.len(), 300);
    for ((m, d), r) in trace
        .model_g
        .iter()
        .zip(&trace.data_g)
        .zip(&trace.residual_g)
    {
        assert!((m - d - r).abs() < 1e-12);
    }
    let peak = trace.fine_model_g.iter().copied().fold(0.0, f64::max);
    // An interval's mean is below the instantaneous peak it straddles, though not far.
    let mean_peak = fit.report.trials[4].peak_model_g;
    assert!(
        mean_peak <= peak && mean_peak > 0.8 * peak,
        "{mean_peak} {peak}"
    );
    let middle: Vec<_> = appendix_a()
        .into_iter()
        .map(|mut p| {
            p.initial = Some(p.middle());
            p
        })
        .collect();
    let options = FitOptions {
        free: Some(middle),
        ..FitOptions::default()
    };
    let from_middle = calibrate(&exp, &options).unwrap();
    check_recovery(&from_middle, &t0s);
    for (a, b) in fit.point.globals.iter().zip(&from_middle.point.globals) {
        assert!((a - b).abs() < 1e-3 * a.abs(), "{a} vs {b}");
    }
}

#[test]
fn the_fragment_is_a_scenario_the_core_reads_with_the_fitted_law() {
    let (path, _) = experiment("fragment");
    let exp = Experiment::from_file(&path).unwrap();
    let fit = calibrate(&exp, &FitOptions::default()).unwrap();
    let out = path.parent().unwrap().join("out");
    fit.write(&out).unwrap();
    let text = std::fs::read_to_string(out.join("fit.toml")).unwrap();
    let mut spec = ScenarioSpec::from_toml(&text).unwrap();
    // The first trial's entry, so that the fragment runs (and packages) as is.
    assert!(
        spec.entry.height == Some(0.25) && spec.entry.speed.is_none(),
        "{text}"
    );
    spec.entry.speed = Some(3.0);
    spec.entry.height = None;
    let s = spec.build().unwrap();
    let f = s.projectile.law().fits();
    let p = &fit.report.params;
    assert_eq!(
        f.added_mass_coefficient,
        p["nose.fit.added_mass_coefficient"].value
    );
    assert_eq!(f.peak_depth_ratio, p["nose.fit.peak_depth_ratio"].value);
    assert_eq!(f.decay, p["nose.fit.decay"].value);
    assert_eq!(
        f.drag_coefficient,
        fit.report.fixed["nose.fit.drag_coefficient"]
    );
    assert_eq!(s.projectile.segments(), 1);
    assert_eq!(s.projectile.law().water().rho, 997.0);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).unwrap()).unwrap();
    for key in ["params", "correlation", "rms_g", "evaluations", "trials"] {
        assert!(json.get(key).is_some(), "fit.json lacks {key}");
    }
    let p = &json["params"]["nose.fit.decay"];
    assert!(p["value"].is_f64() && p["stderr"].is_f64() && p["ci95"][1].is_f64());
    let t = &json["trials"][0];
    for key in [
        "file",
        "variable",
        "rms_g",
        "t0_s",
        "bias_g",
        "peak_data_g",
        "peak_model_g",
    ] {
        assert!(t.get(key).is_some(), "a trial lacks {key}");
    }
    assert_eq!(json["correlation"]["fields"].as_array().unwrap().len(), 3);
}

#[test]
fn no_fit_scores_the_paper_and_a_free_bias_warns() {
    let (path, _) = experiment("nofit");
    let exp = Experiment::from_file(&path).unwrap();
    let options = FitOptions {
        fit_law: false,
        ..FitOptions::default()
    };
    let paper = calibrate(&exp, &options).unwrap();
    assert!(paper.report.params.is_empty() && !paper.report.fitted);
    assert!(paper.report.rms_g > 3.0 * NOISE, "{}", paper.report.rms_g);
    let options = FitOptions {
        fit_bias: true,
        ..FitOptions::default()
    };
    let free = calibrate(&exp, &options).unwrap();
    assert!(
        free.report
            .warnings
            .iter()
            .any(|w| w.contains("bias is fitted"))
    );
    assert!(free.report.trials.iter().all(|t| t.bias_fitted));
    assert!(free.report.rms_g < 1.3 * NOISE);
}

#[test]
fn a_bootstrap_gives_intervals_around_the_fit() {
    let (path, _) = experiment("bootstrap");
    let exp = Experiment::from_file(&path).unwrap();
    let options = FitOptions {
        bootstrap: 40,
        ..FitOptions::default()
    };
    // The progress line moves with every resample refitted, not only during the fit.
    let seen = std::sync::Mutex::new(vec![]);
    let sink = |p: &gannet_fit::solve::Progress| {
        if let Some((k, n)) = p.bootstrap {
            seen.lock().unwrap().push((k, n));
        }
    };
    let fit = gannet_fit::calibrate_with_progress(&exp, &options, &sink).unwrap();
    let mut seen = seen.into_inner().unwrap();
    seen.sort();
    let expected: Vec<(usize, usize)> = (1..=40).map(|k| (k, 40)).collect();
    assert_eq!(seen, expected, "one report per resample, 1 to 40 of 40");
    let b = fit.report.bootstrap.as_ref().unwrap();
    assert_eq!(b.resamples, 40);
    assert!(b.failed <= 8, "{} failed", b.failed);
    for p in fit.report.params.values() {
        let [lo, hi] = p.ci95;
        let (lo, hi) = (lo.unwrap(), hi.unwrap());
        assert!(
            lo <= hi && lo < p.value + 1e-9 && hi > p.value - 1e-9,
            "{lo} {} {hi}",
            p.value
        );
    }
    assert!(fit.report.ci95_method.contains("bootstrap"));
}

#[test]
fn the_spring_of_a_sprung_body_is_recovered_from_its_rear_body() {
    let base = "[base]\nprojectile.spring = \"firm\"\nnose.beta_deg = 45\nwater.rho = 997\n";
    let fields = vec![
        "projectile.spring".to_string(),
        "nose.fit.added_mass_coefficient".into(),
    ];
    let truth = [5000.0, 0.75];
    let (path, _) = experiment_of("sprung", base, (&fields, &truth));
    let exp = Experiment::from_file(&path).unwrap();
    let free = vec![
        FreeParameter::parse("projectile.spring=2000..20000").unwrap(),
        FreeParameter::parse("nose.fit.added_mass_coefficient=0.1..3").unwrap(),
    ];
    let options = FitOptions {
        free: Some(free),
        ..FitOptions::default()
    };
    let fit = calibrate(&exp, &options).unwrap();
    let r = &fit.report;
    assert!(r.converged, "{}", r.termination);
    // The sprung body's default window runs to 40 ms at least.
    assert!(
        r.trials
            .iter()
            .all(|t| t.window_s[1] - t.t0_s >= 0.04 - 1e-12)
    );
    for (field, t) in fields.iter().zip(truth) {
        let p = &r.params[field];
        let se = p.stderr.unwrap();
        assert!(
            (p.value - t).abs() < 3.0 * se,
            "{field}: {} +- {se}, true {t}",
            p.value
        );
    }
    assert!((r.rms_g - NOISE).abs() < 0.3 * NOISE, "rms {}", r.rms_g);
}
