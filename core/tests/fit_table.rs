//! Fit tables: the paper's polynomials given as a table, inline or in a file a scenario
//! names, checked with errors that name the field.

use std::path::PathBuf;

use gannet_core::fits::{FitPolynomials, Fits};
use gannet_core::paper::prototypes::CONE_ANGLES;
use gannet_core::scenario::ScenarioSpec;

/// The paper's (A 1)-(A 4) as a user types them from its Table 4.
const PAPER_TABLE: &str = "[nose.fit_polynomials]\n\
    peak_depth_ratio = [7.80e-5, -3.77e-3, 8.63e-1]\n\
    added_mass_coefficient = [8.17e-5, 8.38e-3, 1.21e-1]\n\
    decay = [3.67e-4, -5.19e-3, 8.92e-1]\n\
    drag_coefficient = [3.4e-2, -2.7e-1, 8.5e-1, -3.8e-2]\n";

/// A fresh folder for this test's files.
fn folder(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gannet-fit-table-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn scenario(beta: f64, extra: &str) -> String {
    format!("[nose]\nbeta_deg = {beta}\n{extra}\n[entry]\nspeed = 3.1\n")
}

#[test]
fn the_papers_table_gives_the_papers_fits_bit_for_bit() {
    let spec = ScenarioSpec::from_toml(&format!("{}{PAPER_TABLE}", scenario(45.0, ""))).unwrap();
    let table = spec.nose.fit_polynomials.clone().unwrap();
    assert_eq!(table, FitPolynomials::paper());
    for beta in CONE_ANGLES {
        let f = Fits::from_polynomials(beta, &table);
        let p = Fits::paper(beta);
        let bits = |f: Fits| {
            [
                f.drag_coefficient,
                f.peak_depth_ratio,
                f.added_mass_coefficient,
                f.decay,
            ]
            .map(f64::to_bits)
        };
        assert_eq!(bits(f), bits(p), "beta {beta}");
    }
    // Without drag_coefficient, C_ds is the paper's.
    let no_drag = PAPER_TABLE
        .lines()
        .filter(|l| !l.starts_with("drag"))
        .collect::<Vec<_>>();
    let spec = ScenarioSpec::from_toml(&format!("{}{}", scenario(60.0, ""), no_drag.join("\n")));
    let law = spec
        .unwrap()
        .build()
        .unwrap()
        .projectile
        .law()
        .fits()
        .to_owned();
    assert_eq!(law, Fits::paper(60.0));
}

#[test]
fn a_scenario_names_a_table_file_relative_to_itself_and_its_own_values_win() {
    let d = folder("relative");
    let table = "[nose.fit_polynomials]\npeak_depth_ratio = [0.9]\n\
                 added_mass_coefficient = [1e-3, 0.6]\ndecay = [2.5]\nbeta_range_deg = [40, 60]\n";
    std::fs::create_dir_all(d.join("tables")).unwrap();
    std::fs::write(d.join("tables/fits.toml"), table).unwrap();
    let text = scenario(
        45.0,
        "fit_table = \"tables/fits.toml\"\n[nose.fit]\ndecay = 1.7",
    );
    std::fs::write(d.join("drop.toml"), &text).unwrap();
    let spec = ScenarioSpec::from_file(&d.join("drop.toml")).unwrap();
    assert_eq!(spec.nose.fit_table, None, "read into the scenario");
    let f = *spec.build().unwrap().projectile.law().fits();
    assert_eq!(f.peak_depth_ratio, 0.9);
    assert_eq!(f.added_mass_coefficient, 1e-3 * 45.0 + 0.6);
    assert_eq!(f.decay, 1.7, "[nose.fit] wins over the table");
    assert_eq!(f.drag_coefficient, Fits::paper(45.0).drag_coefficient);
    assert!(spec.warnings().is_empty());
    // Outside the angles it was fitted on, a warning.
    let mut outside = spec.clone();
    outside.nose.beta_deg = Some(70.0);
    let w = outside.warnings();
    assert!(
        w.len() == 1 && w[0].contains("beta_range_deg = [40, 60]"),
        "{w:?}"
    );
    // The same text read without a file: a relative path means nothing, and says so.
    let e = ScenarioSpec::from_toml(&text).unwrap_err().to_string();
    assert!(
        e.contains("nose.fit_table") && e.contains("absolute"),
        "{e}"
    );
    // An absolute path is read from anywhere.
    let abs = d.join("tables/fits.toml");
    let text = scenario(45.0, &format!("fit_table = {:?}", abs.to_str().unwrap()));
    assert!(
        ScenarioSpec::from_toml(&text)
            .unwrap()
            .nose
            .fit_polynomials
            .is_some()
    );
    std::fs::remove_dir_all(d).unwrap();
}

/// The error of `scenario` with `extra` in `[nose]` at `beta`, read from a file in its own
/// folder beside `files` (name, content).
fn error(beta: f64, extra: &str, files: &[(&str, &str)]) -> String {
    let d = folder(&format!("bad-{}", extra.len() + files.len() * 1000));
    for (name, content) in files {
        std::fs::write(d.join(name), content).unwrap();
    }
    std::fs::write(d.join("drop.toml"), scenario(beta, extra)).unwrap();
    let e = ScenarioSpec::from_file(&d.join("drop.toml")).and_then(|s| s.build().map(|_| ()));
    std::fs::remove_dir_all(d).unwrap();
    let e = e.unwrap_err().to_string();
    assert!(!e.contains('\n'), "one line: {e}");
    e
}

#[test]
fn bad_tables_are_refused_naming_the_field() {
    let good = "peak_depth_ratio = [0.9]\nadded_mass_coefficient = [0.6]\ndecay = [2.5]";
    let e = error(45.0, "fit_table = \"missing.toml\"", &[]);
    assert!(
        e.contains("nose.fit_table") && e.contains("missing.toml"),
        "{e}"
    );
    // k = 0.6 - 0.02 B is negative at 45 degrees: the polynomial and the angle are named.
    let neg = "[nose.fit_polynomials]\npeak_depth_ratio = [0.9]\nadded_mass_coefficient = [-0.02, 0.6]\ndecay = [2.5]";
    let e = error(45.0, "fit_table = \"neg.toml\"", &[("neg.toml", neg)]);
    assert!(
        e.contains("nose.fit_polynomials.added_mass_coefficient"),
        "{e}"
    );
    assert!(e.contains("at nose.beta_deg = 45"), "{e}");
    let empty = good.replace("decay = [2.5]", "decay = []");
    let e = error(45.0, &format!("[nose.fit_polynomials]\n{empty}"), &[]);
    assert!(
        e.contains("nose.fit_polynomials.decay") && e.contains("one coefficient"),
        "{e}"
    );
    let nan = good.replace("decay = [2.5]", "decay = [nan, 2.5]");
    let e = error(45.0, &format!("[nose.fit_polynomials]\n{nan}"), &[]);
    assert!(e.contains("nose.fit_polynomials.decay[0]"), "{e}");
    let e = error(
        45.0,
        &format!("[nose.fit_polynomials]\n{good}\nkappa = [1]"),
        &[],
    );
    assert!(e.contains("kappa"), "{e}");
    let both = format!("fit_table = \"t.toml\"\n[nose.fit_polynomials]\n{good}");
    let t = format!("[nose.fit_polynomials]\n{good}");
    let e = error(45.0, &both, &[("t.toml", &t)]);
    assert!(
        e.contains("nose.fit_table") && e.contains("one fit table"),
        "{e}"
    );
    let range = format!("[nose.fit_polynomials]\n{good}\nbeta_range_deg = [60, 40]");
    let e = error(45.0, &range, &[]);
    assert!(e.contains("nose.fit_polynomials.beta_range_deg"), "{e}");
    // A table file holds the table and nothing else.
    let extra = format!("[nose.fit_polynomials]\n{good}\n[water]\nrho = 1000");
    let e = error(45.0, "fit_table = \"x.toml\"", &[("x.toml", &extra)]);
    assert!(e.contains("x.toml") && e.contains("water"), "{e}");
}

#[test]
fn a_sweep_reads_its_bases_table_once_relative_to_its_file() {
    use gannet_core::scenario::SweepSpec;
    let d = folder("sweep");
    let table = "[nose.fit_polynomials]\npeak_depth_ratio = [0.9]\n\
                 added_mass_coefficient = [0.7]\ndecay = [2.5]\n";
    std::fs::write(d.join("fits.toml"), table).unwrap();
    let text = "[base]\nnose = { beta_deg = 45, fit_table = \"fits.toml\" }\n\
                entry = { speed = 3.1 }\n[grid]\n\"nose.beta_deg\" = [45, 60]\n";
    let sweep = SweepSpec::from_toml_in(text, Some(&d)).unwrap();
    // The file is gone before the runs are made: they do not read it again.
    std::fs::remove_dir_all(&d).unwrap();
    let runs = sweep.expand().unwrap();
    for r in &runs {
        assert_eq!(
            r.scenario.projectile.law().fits().added_mass_coefficient,
            0.7
        );
    }
    let e = SweepSpec::from_toml(text).unwrap_err().to_string();
    assert!(
        e.contains("nose.fit_table") && e.contains("absolute"),
        "{e}"
    );
}
