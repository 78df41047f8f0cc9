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
