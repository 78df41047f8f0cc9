//! The experiment file: parsed with the core's scenario rules, every error naming the file and
//! the field.

mod common;

use gannet_fit::Experiment;
use gannet_fit::record::{Column, ForceUnit};

const GOOD: &str = "[base]\nprojectile.spring = \"rigid\"\nnose.beta_deg = 45\nwater.rho = 997\n\
[record]\ntime = \"t_s\"\nforce = 1\nunit = \"m/s2\"\nsensor = 1\n\
[[trials]]\nfile = \"a.csv\"\n\"entry.height\" = 1.0\n\
[[trials]]\nfile = \"b.mat\"\nvariable = \"B2\"\nentry.height = 0.5\n";

fn error(text: &str) -> String {
    let e = Experiment::from_toml(text, "dir/exp.toml".as_ref())
        .unwrap_err()
        .to_string();
    assert!(!e.contains('\n'), "{e}");
    assert!(e.contains("dir/exp.toml"), "{e}");
    e
}

#[test]
fn a_good_experiment_is_read() {
    let e = Experiment::from_toml(GOOD, "dir/exp.toml".as_ref()).unwrap();
    assert_eq!(e.record.time, Column::Header("t_s".into()));
    assert_eq!(e.record.force, Column::Index(1));
    assert_eq!(e.record.unit, ForceUnit::MetersPerSecond2);
    assert_eq!(e.trials.len(), 2);
    assert_eq!(e.trials[1].path, std::path::Path::new("dir/b.mat"));
    assert_eq!(e.trials[1].variable.as_deref(), Some("B2"));
    // Dotted keys, quoted or not, are the same setting.
    assert_eq!(e.trials[0].settings[0].0, "entry.height");
    assert_eq!(e.trials[1].settings[0].0, "entry.height");
}

#[test]
fn every_bad_field_is_named() {
    let cases: Vec<(String, Vec<&str>)> = vec![
        (
            GOOD.replace("\"entry.height\" = 1.0", "\"entry.heigth\" = 1.0"),
            vec!["trials[0]", "a.csv", "heigth"],
        ),
        (
            GOOD.replace("nose.beta_deg = 45", "nose.beta_deg = 95"),
            vec!["nose.beta_deg", "95"],
        ),
        (
            GOOD.replace("water.rho = 997", "water.density = 997"),
            vec!["[base]", "density"],
        ),
        (
            GOOD.replace("sensor = 1", "sensor = 0"),
            vec!["record.sensor"],
        ),
        (
            GOOD.replace("unit = \"m/s2\"", "unit = \"furlong\""),
            vec!["record.unit", "m/s2"],
        ),
        (
            GOOD.replace("force = 1", "force = 1\ncolour = 2"),
            vec!["record.colour"],
        ),
        (
            GOOD.replace("variable = \"B2\"\n", ""),
            vec!["trials[1].variable", "b.mat"],
        ),
        (
            GOOD.replace("file = \"a.csv\"\n", ""),
            vec!["trials[0].file"],
        ),
        (format!("{GOOD}[extra]\nx = 1\n"), vec!["\"extra\""]),
        (GOOD.replace("[[trials]]", "[[trials]"), vec!["line"]),
        ("[base]\nnose.beta_deg = 45\n".into(), vec!["no [[trials]]"]),
    ];
    for (text, needles) in cases {
        let e = error(&text);
        for n in needles {
            assert!(e.contains(n), "{n:?} not in {e}");
        }
    }
}

#[test]
fn a_missing_record_is_named_when_read() {
    let d = common::scratch("missing");
    let p = d.join("exp.toml");
    std::fs::write(&p, GOOD).unwrap();
    let e = Experiment::from_file(&p).unwrap();
    let err = e.read_record(0).unwrap_err().to_string();
    assert!(
        err.contains("a.csv") && err.contains("cannot read"),
        "{err}"
    );
    let err = Experiment::from_file(&d.join("none.toml"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("none.toml"), "{err}");
}

/// A base that names a fit table reads it relative to the experiment file, so that every trial
/// is built with the table's law; a missing table is named.
#[test]
fn a_base_reads_its_fit_table_relative_to_the_experiment() {
    let dir = std::env::temp_dir().join(format!("gannet-fit-table-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("tables")).unwrap();
    let decay = [3.67e-4, -5.19e-3, 1.2];
    std::fs::write(
        dir.join("tables/fits.toml"),
        format!(
            "[nose.fit_polynomials]\npeak_depth_ratio = [7.80e-5, -3.77e-3, 8.63e-1]\n\
             added_mass_coefficient = [8.17e-5, 8.38e-3, 1.21e-1]\ndecay = {decay:?}\n"
        ),
    )
    .unwrap();
    let text = GOOD.replace(
        "nose.beta_deg = 45\n",
        "nose.beta_deg = 45\nnose.fit_table = \"tables/fits.toml\"\n",
    );
    let e = Experiment::from_toml(&text, &dir.join("exp.toml")).unwrap();
    let spec = gannet_core::scenario::ScenarioSpec::from_table(e.trial_table(0).unwrap()).unwrap();
    let law = *spec.build().unwrap().projectile.law().fits();
    assert_eq!(law.decay, gannet_core::fits::polynomial(&decay, 45.0));
    let missing = text.replace("tables/fits.toml", "tables/none.toml");
    let err = Experiment::from_toml(&missing, &dir.join("exp.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("nose.fit_table") && err.contains("none.toml"),
        "{err}"
    );
}

/// An experiment file that never ends (`/dev/zero`) is read only to the limit of a TOML file
/// and refused in one line.
#[test]
fn an_experiment_file_without_end_is_refused_at_the_limit() {
    let e = gannet_fit::Experiment::from_file(std::path::Path::new("/dev/zero"))
        .unwrap_err()
        .to_string();
    assert!(!e.contains('\n'), "{e}");
    assert!(e.contains("/dev/zero: more than 8 MiB"), "{e}");
}
