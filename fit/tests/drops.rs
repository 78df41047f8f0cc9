//! The authors' rigid 45 degree records (`<workspace>/../shared/data/drops`, or
//! `$GANNET_DROPS_DIR`): the default fit over all heights and trials. Skipped when the folder is
//! absent, failed when it is absent under `CI=true`.

mod common;

use std::path::Path;

use gannet_fit::{Experiment, FitOptions, calibrate};

/// An experiment over every trial of the authors' MAT-files in `dir`.
fn experiment(dir: &Path) -> Experiment {
    let mut text = String::from(
        "[base]\nprojectile.spring = \"rigid\"\nnose.beta_deg = 45\nwater.rho = 997\n\
         [record]\ntime = 0\nforce = 1\nunit = \"g\"\nsensor = 1\n",
    );
    for cm in ["025", "050", "075", "100", "125", "150"] {
        let name = format!("SR45{cm}.mat");
        let bytes = std::fs::read(dir.join(&name)).unwrap();
        let file = matfile::MatFile::parse(&bytes[..]).unwrap();
        let height = cm.parse::<f64>().unwrap() / 100.0;
        for a in file.arrays() {
            text += &format!(
                "[[trials]]\nfile = \"{name}\"\nvariable = \"{}\"\n\"entry.height\" = {height}\n",
                a.name()
            );
        }
    }
    Experiment::from_toml(&text, &dir.join("drops45.toml")).unwrap()
}

#[test]
fn the_default_fit_of_the_45_degree_records_reaches_their_noise_floor() {
    let Some(dir) = common::drops_dir() else {
        return;
    };
    let exp = experiment(&dir);
    assert_eq!(exp.trials.len(), 35);
    let fit = calibrate(&exp, &FitOptions::default()).unwrap();
    let r = &fit.report;
    eprintln!("{}", r.to_json());
    assert!(r.converged, "{}", r.termination);
    assert!(r.rms_g <= 0.12, "RMS {} g", r.rms_g);
    for (field, p) in &r.params {
        assert!(!p.at_bound, "{field} = {} on a bound", p.value);
        assert!(p.stderr_cluster.unwrap() >= p.stderr.unwrap(), "{field}");
    }
    // k and L_p/h trade off on these data: the report shows it.
    let c = &r.correlation;
    let k = c
        .fields
        .iter()
        .position(|f| f.ends_with("added_mass_coefficient"))
        .unwrap();
    let lp = c
        .fields
        .iter()
        .position(|f| f.ends_with("peak_depth_ratio"))
        .unwrap();
    assert!(c.matrix[k][lp].unwrap() < -0.8, "{:?}", c.matrix);
    for t in &r.trials {
        // The README: contact within about a millisecond of the authors' t = 0, bias
        // 0.010-0.016 g.
        assert!(t.t0_s.abs() < 1.5e-3, "{} t0 {}", t.file, t.t0_s);
        assert!(
            (0.008..0.018).contains(&t.bias_g),
            "{} bias {}",
            t.file,
            t.bias_g
        );
        assert!(t.rms_g < 0.3, "{} rms {}", t.file, t.rms_g);
    }
}
