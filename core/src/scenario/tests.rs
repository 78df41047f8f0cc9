//! The scenario wing's tests: files read, checked and built, errors named, sweeps expanded.

use super::*;
use crate::declare::error::Result;
use crate::paper::presets::{self, Spring};
use crate::simulate::entry::Entry;

const BASE: &str = "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3.1\n";

fn err(text: &str) -> String {
    match ScenarioSpec::from_toml(text).and_then(|s| s.build()) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_minimal_scenario_is_the_rigid_prototype() {
    let s = ScenarioSpec::from_toml(BASE).unwrap().build().unwrap();
    assert_eq!(s.projectile.segments(), 1);
    assert_eq!(s.entry, Entry::Speed(3.1));
    assert_eq!(s.run.duration, 0.1);
}

#[test]
fn a_custom_chain_broadcasts_its_links() {
    let s = ScenarioSpec::from_toml(&format!(
        "{BASE}[projectile]\nmasses = [0.5, 0.1, 0.1, 0.05]\nstiffness = 5000\ndamping = [1, 2, 3]\n"
    ))
    .unwrap()
    .build()
    .unwrap();
    let c = s.projectile.chain();
    assert_eq!(c.stiffness, vec![5000.0; 3]);
    assert_eq!(c.damping, vec![1.0, 2.0, 3.0]);
}

#[test]
fn a_neck_design_builds_its_chain() {
    let s = ScenarioSpec::from_toml(&format!(
        "{BASE}[projectile.neck]\nsegments = 6\nmass = 0.04\nstiffness = 8160\ndamping = 10\n"
    ))
    .unwrap()
    .build()
    .unwrap();
    let want = presets::neck(60.0, Spring::Firm, 10.0, 6, 0.04).unwrap();
    assert_eq!(s.projectile.chain(), &want);
    let e = ScenarioSpec::from_toml(&format!(
        "{BASE}[projectile]\nspring = \"firm\"\n[projectile.neck]\nsegments = 3\nstiffness = 1\n"
    ))
    .unwrap()
    .build()
    .unwrap_err()
    .to_string();
    assert!(e.contains("projectile.spring") && e.contains("neck"), "{e}");
}

/// Scenario files with one bad field each, and what the error must name.
const BAD_FIELDS: &[(&str, &[&str])] = &[
    (
        "[nose]\nbeta_deg = 95\n[entry]\nspeed = 3\n",
        &["nose.beta_deg", "95", "[5, 85]"],
    ),
    (
        "[nose]\nbeta_deg = 0\n[entry]\nspeed = 3\n",
        &["nose.beta_deg", "[5, 85]"],
    ),
    (
        "[nose]\nbeta_deg = 60\ndiameter = -0.05\n[entry]\nspeed = 3\n",
        &["nose.diameter", "-0.05", "[0.001, 10]"],
    ),
    (
        "[nose]\nbeta_deg = nan\n[entry]\nspeed = 3\n",
        &["nose.beta_deg", "NaN"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = inf\n",
        &["entry.speed", "inf"],
    ),
    // Absurd values, refused by the law's range before any run (issue 18).
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = \"fast\"\n",
        &["entry.speed", "fast", "line 4"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 1e300\n",
        &["entry.speed", "1e300", "[0.001, 100] m/s"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 1e-300\n",
        &["entry.speed", "1e-300", "[0.001, 100] m/s"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nheight = 5e-324\n",
        &["entry.height", "5e-324", "[1e-6, 500] m"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nheight = 1.797e308\n",
        &["entry.height", "1.797e308", "[1e-6, 500] m"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[water]\ng = 1e300\n[entry]\nspeed = 3\n",
        &["water.g", "1e300", "[0, 1000]"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\nheight = 1\n",
        &["entry", "exactly one"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\n",
        &["entry", "exactly one"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[run]\nduration = 0\n",
        &["run.duration", "0", "(0, 1000]"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[run]\nduration = -1\n",
        &["run.duration", "-1"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nmasses = []\n",
        &["N >= 1"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nmasses = [1, -2]\nstiffness = 1\n",
        &["projectile.masses[1]", "-2", "[1e-6, 1e6]"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nmasses = [1, 2]\nstiffness = -1\n",
        &["projectile.stiffness[0]", "-1", "[0, 1e12]"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nmasses = [1, 2]\nstiffness = 1\ndamping = -3\n",
        &["projectile.damping[0]", "-3"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nspring = \"squishy\"\n",
        &["projectile.spring", "squishy"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[projectile]\nspring = \"firm\"\ndamping = -1\n",
        &["projectile.damping", "-1"],
    ),
    (
        "[nose]\nbeta_deg = 60\ncolour = 1\n[entry]\nspeed = 3\n",
        &["unknown field", "colour"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[nose.fit]\ndecay = -1\n",
        &["nose.fit.decay", "-1"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[water]\nrho = 0\n[entry]\nspeed = 3\n",
        &["water.rho", "0"],
    ),
    (
        "[nose]\nbeta_deg = 60\n[entry]\nheight = -1\n",
        &["entry.height", "-1"],
    ),
];

#[test]
fn every_bad_field_is_named() {
    for &(text, needles) in BAD_FIELDS {
        let e = err(text);
        for n in needles {
            assert!(
                e.contains(n),
                "error for\n{text}\nshould contain {n:?}: {e}"
            );
        }
    }
}

#[test]
fn a_toml_error_is_one_line_with_its_place() {
    let e = err("[nose]\nbeta_deg = 60\nangle = 3\n[entry]\nspeed = 3\n");
    assert!(!e.contains('\n'), "{e}");
    assert!(e.contains("line 3, column 1") && e.contains("angle"), "{e}");
    let e = err("[nose\n");
    assert!(!e.contains('\n') && e.contains("line 1"), "{e}");
}

#[test]
fn a_time_series_beyond_the_sample_limit_is_refused_with_the_way_out() {
    let s = ScenarioSpec::from_toml(&format!("{BASE}[run]\noutput_interval = 1e-9\n"))
        .unwrap()
        .build()
        .expect("the interval alone is fine: nothing is sampled until asked");
    let e = s.sample_count(s.output_interval).unwrap_err().to_string();
    for needle in [
        "run.output_interval",
        "1e-9",
        "run.max_samples = 1e7",
        "raise run.max_samples",
        "100000001 samples",
    ] {
        assert!(e.contains(needle), "{needle}: {e}");
    }
    assert_eq!(s.sample_count(1e-4).unwrap(), 1001);
    // From a height, the fall is sampled too.
    let s = ScenarioSpec::from_toml(
        "[nose]\nbeta_deg = 60\n[entry]\nheight = 0.5\n[run]\nmax_samples = 2000\n",
    )
    .unwrap()
    .build()
    .unwrap();
    let fall = (2.0 * 0.5 / 9.81f64).sqrt();
    assert!((s.span() - (fall + 0.1)).abs() < 1e-15);
    assert!(
        s.sample_count(1e-4)
            .unwrap_err()
            .to_string()
            .contains("= 2000")
    );
    assert!(err(&format!("{BASE}[run]\nmax_samples = 0\n")).contains("run.max_samples"));
}

#[test]
fn a_time_series_beyond_the_value_limit_is_refused_with_the_way_out() {
    // Rows are within run.max_samples, but rows times columns are not within run.max_values.
    let s = ScenarioSpec::from_toml(&format!("{BASE}[run]\nmax_values = 1e4\n"))
        .unwrap()
        .build()
        .unwrap();
    let rows = s.sample_count(1e-4).unwrap();
    assert_eq!(s.table_rows(1e-4, 9).unwrap(), rows, "1001 x 9 numbers fit");
    let e = s.table_rows(1e-4, 10).unwrap_err().to_string();
    for needle in [
        "run.max_values: 10000",
        "at least 10010",
        "1001 samples of 10 columns",
        "raise run.max_values",
        "run.output_interval",
    ] {
        assert!(e.contains(needle), "{needle}: {e}");
    }
    assert!(err(&format!("{BASE}[run]\nmax_values = 0.5\n")).contains("run.max_values"));
}

/// Wrong fields of a neck set by dotted path, and what the error must name.
const WRONG_NECK_PATHS: &[(&str, &[&str])] = &[
    (
        "projectile.neck.stiffness_profile.geometrc",
        &[
            "geometrc",
            "projectile.neck.stiffness_profile",
            "{ geometric = r }",
        ],
    ),
    (
        "projectile.neck.damping_profile.3",
        &[
            "projectile.neck.damping_profile is a list of 3",
            "damping_profile.2",
        ],
    ),
    (
        "projectile.neck.damping_profile.first",
        &["projectile.neck.damping_profile.0"],
    ),
    (
        "projectile.neck.stiffness.ratio",
        &["projectile.neck.stiffness is 3000", "table"],
    ),
    (
        "projectile.neck.stifness",
        &["stifness", "stiffness_profile"],
    ),
    (
        "projectile.neck.stiffness_profile.1",
        &["projectile.neck.stiffness_profile = [..] in the base"],
    ),
];

#[test]
fn set_path_reaches_the_neck_profiles_and_names_a_wrong_field() {
    let base = format!(
        "{BASE}[projectile.neck]\nsegments = 4\nmass = 0.03\nstiffness = 3000\ndamping = 10\ndamping_profile = [1, 1, 1]\n"
    );
    let set = |path: &str, v: f64| -> Result<Scenario> {
        let mut t: toml::Table = toml::from_str(&base).unwrap();
        set_path(&mut t, path, v.into())?;
        ScenarioSpec::from_table(t)?.build()
    };
    // A profile's ratio: the table is created.
    let s = set("projectile.neck.stiffness_profile.geometric", 2.0).unwrap();
    let k = &s.projectile.chain().stiffness;
    assert!((k[1] / k[0] - 2.0).abs() < 1e-12 && (k[2] / k[1] - 2.0).abs() < 1e-12);
    // One weight of a listed profile.
    let s = set("projectile.neck.damping_profile.2", 3.0).unwrap();
    let c = &s.projectile.chain().damping;
    assert!((c[2] / c[0] - 3.0).abs() < 1e-12 && c[0] == c[1], "{c:?}");
    // Wrong fields are named, with what is allowed.
    for &(path, needles) in WRONG_NECK_PATHS {
        let e = set(path, 1.5).unwrap_err().to_string();
        for n in needles {
            assert!(e.contains(n), "{path}: {e} should contain {n:?}");
        }
    }
    let mut t: toml::Table = toml::from_str("[projectile.neck]\nmass_profile = []\n").unwrap();
    let e = set_path(&mut t, "projectile.neck.mass_profile.0", 1.0.into())
        .unwrap_err()
        .to_string();
    assert!(e.contains("mass_profile is an empty list"), "{e}");
}

#[test]
fn a_range_of_a_sweep_is_that_slice_of_its_runs() {
    let s = SweepSpec::from_toml(
        "[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n\"nose.beta_deg\" = [45, 60, 80]\n[[cases]]\n\"entry.speed\" = 2.2\n[[cases]]\n\"entry.speed\" = 5.4\n",
    )
    .unwrap();
    let all = s.expand().unwrap();
    let settings = |runs: &[SweepRun]| runs.iter().map(|r| r.settings.clone()).collect::<Vec<_>>();
    for range in [0..6, 0..2, 2..5, 5..6, 4..9, 6..6] {
        let part = s.expand_range(range.clone()).unwrap();
        let end = range.end.min(all.len());
        let start = range.start.min(end);
        assert_eq!(settings(&part), settings(&all[start..end]), "{range:?}");
    }
    // A range's runs are the whole's, in order, whatever the grid and cases.
    let s = SweepSpec::from_toml("[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n\"nose.beta_deg\" = [45, 60, 80]\n\"projectile.spring\" = [\"rigid\", \"firm\"]\n[[cases]]\n\"entry.speed\" = 2.2\n[[cases]]\n\"entry.speed\" = 5.4\n\"nose.h_body\" = 0.1\n").unwrap();
    let all: Vec<_> = s
        .expand()
        .unwrap()
        .into_iter()
        .map(|r| r.settings)
        .collect();
    assert_eq!(all.len(), 12);
    for (a, b) in [(0, 12), (3, 7), (11, 20)] {
        let part: Vec<_> = s
            .expand_range(a..b)
            .unwrap()
            .into_iter()
            .map(|r| r.settings)
            .collect();
        assert_eq!(part, all[a..b.min(12)], "{a}..{b}");
    }
    // Only the range's runs are built: an invalid run outside it does not stop it.
    let bad = SweepSpec::from_toml("[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n\"nose.beta_deg\" = [45, 120]\n").unwrap();
    assert_eq!(bad.expand_range(0..1).unwrap().len(), 1);
    assert!(bad.expand_range(1..2).is_err());
}

#[test]
fn a_sweep_expands_its_grid_and_cases() {
    let s = SweepSpec::from_toml(
        "[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n\"nose.beta_deg\" = [45, 80]\n\"projectile.spring\" = [\"rigid\", \"firm\", \"soft\"]\n[[cases]]\n\"entry.speed\" = 2.2\n[[cases]]\n\"entry.speed\" = 5.4\n",
    )
    .unwrap();
    let runs = s.expand().unwrap();
    assert_eq!(runs.len(), 2 * 3 * 2);
    assert!(runs.iter().any(
        |r| r.scenario.entry == Entry::Speed(5.4) && r.scenario.projectile.segments() == 2
    ));
    let bad = SweepSpec::from_toml("[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n\"nose.beta_deg\" = [45, 120]\n").unwrap();
    let e = bad.expand().unwrap_err().to_string();
    assert!(
        e.contains("nose.beta_deg=120") && e.contains("[5, 85]"),
        "{e}"
    );
    // A batch's runs, by index in any order; those past the last left out, a range far past
    // them clipped before it is walked (it would take hours otherwise).
    let all = s.expand().unwrap();
    let some = s.expand_at([5, 0, 99, 3]).unwrap();
    let want: Vec<_> = [5, 0, 3].iter().map(|&i| all[i].settings.clone()).collect();
    assert_eq!(
        some.iter().map(|r| r.settings.clone()).collect::<Vec<_>>(),
        want
    );
    assert_eq!(s.expand_range(10..usize::MAX).unwrap().len(), 2);
    assert!(s.expand_range(20..30).unwrap().is_empty());
    // Without grid or cases the one run is the base, and its error says so.
    let base = SweepSpec::from_toml("[base]\nnose = { beta_deg = 95 }\n").unwrap();
    let e = base.expand().unwrap_err().to_string();
    assert!(e.contains("run [base]: invalid nose.beta_deg: 95"), "{e}");
    let mut huge = SweepSpec::default();
    for k in ["nose.beta_deg", "entry.speed", "nose.h_body"] {
        huge.grid
            .insert(k.into(), vec![toml::Value::from(1.0); 100]);
    }
    let e = huge.expand().unwrap_err().to_string();
    assert!(
        e.contains("1000000 runs") && e.contains("at most 100000"),
        "{e}"
    );
}
