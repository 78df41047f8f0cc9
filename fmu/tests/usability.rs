//! What a newcomer meets first: setting the cone gives that cone's prototype, `peak_depth` is a
//! calculated parameter, a result too large for a number is an error, not fmi2OK.

mod common;

use common::{CS, Fmu, ME};
use gannet_core::law::{Water, WaterEntryLaw};
use gannet_core::nose::Nose;
use gannet_core::paper;
use gannet_core::presets::Spring;
use gannet_fmu::exports::*;
use gannet_fmu::fmi2::fmi2Status::{fmi2Error, fmi2OK, fmi2Warning};
use gannet_fmu::models::{Package, packages};

fn projectile(n: usize) -> Package {
    packages(n).unwrap().remove(1)
}

fn force() -> Package {
    packages(2).unwrap().remove(0)
}

/// The first local maximum of C_body in co-simulation, stepping by `h` up to `end`.
fn cs_peak(f: &Fmu, h: f64, end: f64) -> f64 {
    let (mut a, mut b) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    let steps = (end / h).round() as usize;
    for k in 0..steps {
        assert_eq!(fmi2DoStep(f.c, k as f64 * h, h, 0), fmi2OK, "{:?}", f.log());
        let c = f.get("C_body");
        if b > a && b >= c {
            return b;
        }
        (a, b) = (b, c);
    }
    panic!("no peak before {end} s");
}

#[test]
fn setting_the_cone_gives_that_cones_prototype() {
    // The README's call: beta_deg = 80, U0 = 5.4, nothing else (the firm spring by its k).
    let want = paper::run_prototype(80.0, Spring::Firm, 5.4)
        .unwrap()
        .c_max_body
        .unwrap();
    let f = Fmu::new(&projectile(2), CS);
    assert_eq!(f.set("beta_deg", 80.0), fmi2OK);
    assert_eq!(f.set("U0", 5.4), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2OK, "{:?}", f.log());
    let got = cs_peak(&f, 1e-5, 0.02);
    assert!(
        (got - want).abs() < 1e-3 * want,
        "FMU {got} vs CLI {want} ({:+.3} %)",
        100.0 * (got - want) / want
    );
    // The 60 deg prototype's nose mass, which the FMU kept before, peaks 1.3 % lower.
    let f = Fmu::new(&projectile(2), CS);
    assert_eq!(f.set_bool("use_prototype_masses", false), fmi2OK);
    assert_eq!(f.set("beta_deg", 80.0), fmi2OK);
    assert_eq!(f.set("U0", 5.4), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2OK);
    let own = cs_peak(&f, 1e-5, 0.02);
    assert!((own - want).abs() > 5e-3 * want, "{own} vs {want}");

    // The soft spring is found by its stiffness (its 1.5 g on the body), and a rigid
    // projectile of one segment is the rigid prototype (sampled finely: its peak is a kink).
    let soft = paper::run_prototype(80.0, Spring::Soft, 5.4).unwrap();
    let f = Fmu::new(&projectile(2), CS);
    for (name, v) in [("beta_deg", 80.0), ("U0", 5.4), ("k[1]", 1740.0)] {
        assert_eq!(f.set(name, v), fmi2OK);
    }
    assert_eq!(f.init(0.0, None), fmi2OK);
    let got = cs_peak(&f, 1e-5, 0.02);
    let want = soft.c_max_body.unwrap();
    assert!((got - want).abs() < 1e-3 * want, "soft: {got} vs {want}");
    let rigid = paper::run_prototype(80.0, Spring::Rigid, 5.4).unwrap();
    let f = Fmu::new(&projectile(1), CS);
    assert_eq!(f.set("beta_deg", 80.0), fmi2OK);
    assert_eq!(f.set("U0", 5.4), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2OK);
    let got = cs_peak(&f, 1e-7, 2e-3);
    let want = rigid.c_max_body.unwrap();
    assert!((got - want).abs() < 1e-3 * want, "rigid: {got} vs {want}");
}

#[test]
fn masses_set_but_not_used_are_warned_of() {
    let f = Fmu::new(&projectile(2), ME);
    assert_eq!(f.set("beta_deg", 80.0), fmi2OK);
    assert_eq!(f.set("m[1]", 0.6), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2Warning);
    let log = f.last_log();
    assert!(
        log.contains("m[1] = 0.6 is not used")
            && log.contains("80 deg prototype")
            && log.contains("use_prototype_masses = false"),
        "{log}"
    );
    // The prototype's own value is no surprise.
    let f = Fmu::new(&projectile(2), ME);
    assert_eq!(f.set("m[2]", 0.0300 + 0.03428), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2OK, "{:?}", f.log());
    // A cone without a prototype says how to give the masses.
    let f = Fmu::new(&projectile(2), ME);
    assert_eq!(f.set("beta_deg", 85.0), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2Error);
    let log = f.last_log();
    assert!(
        log.contains("beta_deg = 85") && log.contains("use_prototype_masses = false"),
        "{log}"
    );
    // ... and with the switch off, the masses given run that cone.
    let f = Fmu::new(&projectile(2), ME);
    assert_eq!(f.set_bool("use_prototype_masses", false), fmi2OK);
    assert_eq!(f.set("beta_deg", 85.0), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2OK, "{:?}", f.log());
    // The fits of WaterEntryForce likewise.
    let f = Fmu::new(&force(), ME);
    assert_eq!(f.set("C_ds", 0.5), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2Warning);
    assert!(
        f.last_log().contains("C_ds = 0.5 is not used"),
        "{:?}",
        f.log()
    );
}

#[test]
fn the_projectiles_fits_are_the_laws_own_when_the_paper_fit_is_off() {
    use gannet_core::fits::FitOverrides;
    use gannet_core::scenario::ScenarioSpec;
    // Set while use_paper_fit = true, a fit value is not used, and said so.
    let f = Fmu::new(&projectile(2), ME);
    assert_eq!(f.set("tau", 1.5), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2Warning);
    assert!(
        f.last_log().contains("tau = 1.5 is not used"),
        "{:?}",
        f.log()
    );
    // With it off, the projectile peaks as the core's with that decay (the others start as
    // the paper's at the default cone).
    let f = Fmu::new(&projectile(2), CS);
    assert_eq!(f.set_bool("use_paper_fit", false), fmi2OK);
    assert_eq!(f.set("tau", 1.5), fmi2OK);
    assert_eq!(f.init(0.0, None), fmi2OK, "{:?}", f.log());
    let got = cs_peak(&f, 1e-5, 0.02);
    let mut spec = ScenarioSpec::paper_default();
    spec.nose.fit = FitOverrides {
        decay: Some(1.5),
        ..FitOverrides::default()
    };
    let s = spec.build().unwrap();
    let m = gannet_core::simulate::simulate(&s.projectile, s.entry, &s.run).unwrap();
    let (want, paper) = (
        m.c_max_body.unwrap(),
        paper::run_prototype(60.0, Spring::Firm, 3.1)
            .unwrap()
            .c_max_body
            .unwrap(),
    );
    assert!((got - want).abs() < 1e-4 * want, "{got} vs {want}");
    assert!((want - paper).abs() > 1e-3 * paper, "tau moves the peak");
}

#[test]
fn peak_depth_is_a_calculated_parameter() {
    let p = force();
    let xml = p.model_description();
    let line = xml
        .lines()
        .find(|l| l.contains("name=\"peak_depth\""))
        .unwrap();
    assert!(
        line.contains("causality=\"calculatedParameter\"")
            && line.contains("variability=\"fixed\"")
            && line.contains("initial=\"calculated\""),
        "{line}"
    );
    let vr = p.model.info().index("peak_depth").unwrap() + 1;
    let outputs = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
    let initial = &xml[xml.find("<InitialUnknowns>").unwrap()..];
    let unknown = format!("<Unknown index=\"{vr}\"/>");
    assert!(!outputs.contains(&unknown) && initial.contains(&unknown));
    let lp = |beta: f64| {
        WaterEntryLaw::paper(Nose::paper(beta), Water::default())
            .unwrap()
            .peak_depth()
    };
    // Known in initialization mode from the parameters set so far, fixed after it.
    let f = Fmu::new(&p, CS);
    assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    assert_eq!(f.set("beta_deg", 70.0), fmi2OK);
    assert_eq!(f.get("peak_depth"), lp(70.0));
    assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    assert_eq!(f.get("peak_depth"), lp(70.0));
    assert_eq!(f.set("peak_depth", 0.01), fmi2Error);
    assert!(
        f.last_log().contains("calculated by the model"),
        "{}",
        f.last_log()
    );
}

#[test]
fn a_result_too_large_for_a_number_is_an_error_naming_the_input() {
    let f = Fmu::new(&force(), CS);
    assert_eq!(f.init(0.0, None), fmi2OK);
    assert_eq!(f.set("depth", 0.01), fmi2OK);
    assert_eq!(f.set("velocity", 1e300), fmi2OK);
    let mut v = 0.0;
    let vr = f.vr("F_hydro");
    assert_eq!(unsafe { fmi2GetReal(f.c, &vr, 1, &mut v) }, fmi2Error);
    let log = f.last_log();
    assert!(
        log.contains("not finite") && log.contains("velocity = 1e300") && log.contains("F_"),
        "{log}"
    );
    // Saved and restored, the state still has no number to hand out (issue 18: the restore
    // used to forget it, and fmi2GetReal answered NaN or inf with fmi2OK).
    let mut st: gannet_fmu::fmi2::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut st) }, fmi2OK);
    assert_eq!(fmi2SetFMUstate(f.c, st), fmi2OK);
    assert_eq!(unsafe { fmi2GetReal(f.c, &vr, 1, &mut v) }, fmi2Error);
    assert!(f.last_log().contains("not finite"), "{}", f.last_log());
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut st) }, fmi2OK);
    // A sane input again: finite values, fmi2OK.
    assert_eq!(f.set("velocity", 3.0), fmi2OK);
    assert!(f.get("F_hydro").is_finite());

    // Model exchange: a state too large gives the derivatives and the outputs no number.
    let f = Fmu::new(&projectile(2), ME);
    assert_eq!(f.init(0.0, None), fmi2OK);
    assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
    let mut x = [0.0; 8];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), 8) },
        fmi2OK
    );
    x[1] = 0.01;
    x[3] = 1e300;
    assert_eq!(
        unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), 8) },
        fmi2OK
    );
    let mut dx = [0.0; 8];
    assert_eq!(
        unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), 8) },
        fmi2Error
    );
    let log = f.last_log();
    assert!(
        log.contains("not finite") && log.contains("v[2] = 1e300"),
        "{log}"
    );
}

#[test]
fn the_default_experiment_is_what_fmpy_samples() {
    // fmpy's default output: ME every 10^(round(log10(stop)) - 3) s, CS the stepSize doubled
    // until at most 1000 samples. Both are the stepSize here.
    for p in packages(2).unwrap() {
        let e = p.model.info().experiment;
        let me = 10f64.powf((e.stop - e.start).log10().round() - 3.0);
        let mut cs = e.step;
        while (e.stop - e.start) / cs > 1000.0 {
            cs *= 2.0;
        }
        assert!((me - e.step).abs() < 1e-15 && cs == e.step, "{e:?}");
    }
}
