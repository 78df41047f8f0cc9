//! `gannet fit` as a user runs it: synthetic drops fitted and recovered, `--no-fit` scoring the
//! paper's polynomials, fit.toml run by `simulate` and packaged by `fmu`, `--family` over three
//! synthetic cones, every bad input refused in one line with nothing written, and the authors'
//! 45 degree records through `examples/fit45.toml`.

mod common;
/// The fit crate's test helpers: its MAT-file writer (compressed elements included).
#[path = "../fit/tests/common/mod.rs"]
mod fit_common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gannet_core::fits::Fits;
use gannet_fit::model::TrialModel;
use gannet_fit::parameters::{added_mass_coefficient, decay, peak_depth_ratio, set_field};
use serde_json::Value;

use common::{is_png, scratch};

/// The records' sample rate (Hz), the authors'.
const RATE: f64 = 4032.0;
/// The accelerometer's bias in free fall (g) and its noise (g, standard deviation): the
/// authors' records read 0.010-0.016 g and about 0.003 g.
const BIAS: f64 = 0.013;
const NOISE: f64 = 0.003;

/// Run `gannet args`.
fn gannet(args: &[&str]) -> Output {
    let bin = env!("CARGO_BIN_EXE_gannet");
    Command::new(bin).args(args).output().expect("gannet runs")
}

/// Run `gannet args`, which must succeed; its stdout.
fn ok(args: &[&str]) -> String {
    let o = gannet(args);
    let why = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "gannet {args:?}: {why}");
    String::from_utf8(o.stdout).unwrap()
}

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&ok(args)).expect("--json prints JSON")
}

/// A deterministic normal variate: xorshift64*, then Box-Muller's sine branch.
struct Gauss(u64);
impl Gauss {
    fn next(&mut self) -> f64 {
        let mut u = [0.0; 2];
        for v in &mut u {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
            *v = (bits as f64 + 0.5) / (1u64 << 53) as f64;
        }
        (-2.0 * u[0].ln()).sqrt() * (std::f64::consts::TAU * u[1]).sin()
    }
}

/// One synthetic cone: the rigid prototype at `beta_deg` with the law's `k`, `L_p/h`, `tau`
/// set to `truth`, dropped from each of `heights` (two trials each, contacts scattered by
/// about a millisecond around the record's zero), sampled at the authors' rate with their bias
/// and noise, written as CSV beside `name.toml`, the experiment file returned.
fn synthetic_cone(
    dir: &Path,
    name: &str,
    beta_deg: f64,
    truth: [f64; 3],
    heights: &[f64],
) -> PathBuf {
    let fields = [added_mass_coefficient(), peak_depth_ratio(), decay()].map(String::from);
    let base =
        format!("projectile.spring = \"rigid\"\nnose.beta_deg = {beta_deg}\nwater.rho = 997\n");
    let mut experiment = format!("[base]\n{base}[record]\ntime = \"t_s\"\nforce = \"axial_g\"\n");
    let mut noise = Gauss(0x9e37_79b9 ^ beta_deg.to_bits());
    for (i, h) in heights.iter().flat_map(|h| [*h, *h]).enumerate() {
        let mut table: toml::Table = toml::from_str(&base).unwrap();
        set_field(&mut table, "entry.height", h).unwrap();
        let model = TrialModel {
            table,
            sensor: 0,
            name: name.into(),
        };
        let scenario = model.scenario(&fields, &truth).unwrap();
        let contact = 0.35e-3 * (i as f64 % 5.0) - 0.7e-3;
        let clock: Vec<f64> = (0..450).map(|k| k as f64 / RATE - 0.05).collect();
        let model_time: Vec<f64> = clock.iter().map(|t| t - contact).collect();
        let mean = model
            .interval_forces(&scenario, &model_time)
            .unwrap()
            .mean_g;
        let rows: String = clock
            .iter()
            .zip(&mean)
            .map(|(t, f)| format!("{t:.7},{:.6}\n", f + BIAS + NOISE * noise.next()))
            .collect();
        let file = format!("{name}_{i}.csv");
        std::fs::write(dir.join(&file), format!("t_s,axial_g\n{rows}")).unwrap();
        experiment += &format!("[[trials]]\nfile = \"{file}\"\n\"entry.height\" = {h}\n");
    }
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, experiment).unwrap();
    path
}

/// The true law of the synthetic 45 degree cone: k, L_p/h, tau (the paper's are 0.664, 0.851,
/// 1.40; these differ so that recovering them is not recovering the start).
const TRUTH_45: [f64; 3] = [0.74, 0.93, 2.3];

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn synthetic_drops_are_recovered_within_their_reported_errors() {
    let d = scratch("fit-recovery");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.25, 0.75, 1.5]);
    let out = d.join("out");
    let r = json(&["fit", path(&exp), "--out", path(&out), "--json"]);
    assert_eq!(r["converged"], true, "{}", r["termination"]);
    // The residual is the records' own noise, once the law is right (within 30 %: 2500
    // samples give the RMS to a few per cent; the sample-interval means cost nothing more).
    let rms = r["rms_g"].as_f64().unwrap();
    assert!((rms - NOISE).abs() < 0.3 * NOISE, "RMS {rms}");
    for (field, truth) in [added_mass_coefficient(), peak_depth_ratio(), decay()]
        .iter()
        .zip(TRUTH_45)
    {
        let p = &r["params"][field];
        let (value, se) = (p["value"].as_f64().unwrap(), p["stderr"].as_f64().unwrap());
        // Three standard errors: a 99.7 % interval under the fit's own error model.
        assert!(
            (value - truth).abs() < 3.0 * se,
            "{field}: {value} +- {se}, true {truth}"
        );
        let ci = [
            p["ci95"][0].as_f64().unwrap(),
            p["ci95"][1].as_f64().unwrap(),
        ];
        assert!(ci[0] < value && value < ci[1], "{field}: ci95 {ci:?}");
    }
    for t in r["trials"].as_array().unwrap() {
        let bias = t["bias_g"].as_f64().unwrap();
        // Measured on ~150 free-fall samples of noise 0.003 g: to a few 1e-4 g.
        assert!((bias - BIAS).abs() < 1e-3, "bias {bias}");
    }
    let m = r["correlation"]["matrix"].as_array().unwrap();
    assert_eq!(m.len(), 3);
    assert_eq!(r["correlation"]["fields"].as_array().unwrap().len(), 3);
    for f in ["fit.toml", "fit.json"] {
        assert!(out.join(f).is_file(), "{f} written");
    }
    for h in ["0.25", "0.75", "1.5"] {
        let png = out.join(format!("fit_entry.height-{h}.png"));
        assert!(is_png(&png), "{} drawn", png.display());
    }
    let written: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).unwrap()).unwrap();
    assert_eq!(written["params"], r["params"], "--json prints fit.json");
}

#[test]
fn the_text_summary_and_the_fragment_in_simulate_and_fmu() {
    let d = scratch("fit-text");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5, 1.25]);
    let out = d.join("out");
    let text = ok(&[
        "fit",
        path(&exp),
        "--out",
        path(&out),
        "--fit-bias",
        "--bootstrap",
        "40",
    ]);
    for s in [
        "nose.fit.added_mass_coefficient",
        "cluster",
        "paper",
        "correlation (classical)",
        "correlation (cluster-robust)",
        "drop height 0.5 m",
        "drop height 1.25 m",
        "converged: ",
        "evaluations",
        "warning: the bias is fitted",
        "bootstrap over trials",
        "wrote ",
    ] {
        assert!(text.contains(s), "{s:?} missing from:\n{text}");
    }
    // The parameter rows in the correlation's order, the fixed C_ds listed and marked, the
    // optimiser's stop in words.
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with("  nose.fit."))
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    let order = [added_mass_coefficient(), peak_depth_ratio(), decay()];
    assert_eq!(rows[..3], order, "parameters in the fit's order:\n{text}");
    let correlated: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("correlation (classical)"))
        .skip(2)
        .take(3)
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    assert_eq!(
        correlated, order,
        "correlation rows in the same order:\n{text}"
    );
    let drag = text
        .lines()
        .find(|l| l.trim_start().starts_with("nose.fit.drag_coefficient"))
        .unwrap_or_else(|| panic!("C_ds missing from:\n{text}"));
    assert!(drag.contains("fixed"), "{drag}");
    assert!(!text.contains("Converged {"), "Debug text:\n{text}");
    // fit.toml runs as is, with a height of one's own, and carries the fitted law.
    let fragment = out.join("fit.toml");
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).unwrap()).unwrap();
    assert_eq!(report["bootstrap"]["resamples"], 40);
    assert_eq!(report["bias"], "fitted");
    let fitted = json(&[
        "simulate",
        "--scenario",
        path(&fragment),
        "--height",
        "1.0",
        "--json",
    ]);
    let mut spec: toml::Table =
        toml::from_str(&std::fs::read_to_string(&fragment).unwrap()).unwrap();
    let paper = Fits::paper(45.0);
    for (field, paper) in [
        (added_mass_coefficient(), paper.added_mass_coefficient),
        (peak_depth_ratio(), paper.peak_depth_ratio),
        (decay(), paper.decay),
    ] {
        let value = report["params"][field]["value"].as_f64().unwrap();
        let given = spec["nose"]["fit"][field.rsplit('.').next().unwrap()]
            .as_float()
            .unwrap();
        assert_eq!(given, value, "{field} in fit.toml");
        set_field(&mut spec, field, paper).unwrap();
    }
    let other = d.join("other.toml");
    std::fs::write(&other, toml::to_string(&spec).unwrap()).unwrap();
    let paper = json(&[
        "simulate",
        "--scenario",
        path(&other),
        "--height",
        "1.0",
        "--json",
    ]);
    assert_ne!(
        fitted["c_max_body"], paper["c_max_body"],
        "the fitted law is the one run"
    );
    let fmu = d.join("fmu");
    ok(&["fmu", "--scenario", path(&fragment), "--out", path(&fmu)]);
    assert!(fmu.join("SegmentedProjectile.fmu").is_file());
}

#[test]
fn no_fit_scores_the_paper_s_polynomials_on_the_same_records() {
    let d = scratch("fit-nofit");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5, 1.25]);
    let scored = json(&[
        "fit",
        path(&exp),
        "--no-fit",
        "--json",
        "--out",
        path(&d.join("a")),
    ]);
    let fitted = json(&["fit", path(&exp), "--json", "--out", path(&d.join("b"))]);
    assert_eq!(scored["fitted"], false);
    assert!(scored["params"].as_object().unwrap().is_empty());
    let paper = Fits::paper(45.0);
    for (field, value) in [
        (added_mass_coefficient(), paper.added_mass_coefficient),
        (peak_depth_ratio(), paper.peak_depth_ratio),
        (decay(), paper.decay),
    ] {
        assert_eq!(scored["fixed"][field].as_f64(), Some(value), "{field}");
    }
    // The records were made with another law: the paper's scores worse, by far more than
    // the noise; each trial's contact time is still fitted.
    let (s, f) = (
        scored["rms_g"].as_f64().unwrap(),
        fitted["rms_g"].as_f64().unwrap(),
    );
    assert!(s > 3.0 * f && f < 2.0 * NOISE, "paper {s} g, fitted {f} g");
    assert!(scored["trials"][0]["t0_s"].as_f64().unwrap().abs() < 2e-3);
    assert!(d.join("a/fit.toml").is_file());
}

/// Coefficients (highest power first) at `beta`.
fn polynomial(c: &[Value], beta: f64) -> f64 {
    c.iter()
        .fold(0.0, |acc, c| acc * beta + c.as_f64().unwrap())
}

#[test]
fn a_family_of_three_cones_gives_a_fit_table_through_their_values() {
    let d = scratch("fit-family");
    // A law that varies with the angle as the paper's does (k grows, tau grows).
    let law = |b: f64| [0.3 + 0.01 * b, 0.95 - 0.001 * b, 0.9 + 0.03 * b];
    let exps: Vec<PathBuf> = [30.0, 45.0, 60.0]
        .iter()
        .map(|&b| synthetic_cone(&d, &format!("cone{b}"), b, law(b), &[0.5, 1.25]))
        .collect();
    let out = d.join("out");
    let mut args = vec!["fit", "--family", "--json", "--out", path(&out)];
    args.extend(exps.iter().map(|p| path(p)));
    let family = json(&args);
    let table: toml::Table =
        toml::from_str(&std::fs::read_to_string(out.join("fit_table.toml")).unwrap()).unwrap();
    let polys = table["nose"]["fit_polynomials"].as_table().unwrap();
    assert!(
        polys.get("drag_coefficient").is_none(),
        "C_ds was held at the paper's"
    );
    let range: Vec<f64> = polys["beta_range_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_float().unwrap())
        .collect();
    assert_eq!(range, [30.0, 60.0]);
    let angles = family["angles"].as_array().unwrap();
    assert_eq!(angles.len(), 3);
    for a in angles {
        let beta = a["beta_deg"].as_f64().unwrap();
        for (field, truth) in [added_mass_coefficient(), peak_depth_ratio(), decay()]
            .iter()
            .zip(law(beta))
        {
            let fitted = a["report"]["params"][field]["value"].as_f64().unwrap();
            let key = field.rsplit('.').next().unwrap();
            let c: Vec<Value> = polys[key]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| Value::from(v.as_float().unwrap()))
                .collect();
            assert_eq!(c.len(), 3, "{key}: a quadratic");
            // A quadratic through three points is exact: to rounding of the solve.
            let at = polynomial(&c, beta);
            assert!(
                (at - fitted).abs() < 1e-9 * fitted.abs(),
                "{key} at {beta}: {at} vs {fitted}"
            );
            // And each cone's own fit recovers its law (to a few per cent, as above).
            assert!(
                (fitted - truth).abs() < 0.05 * truth,
                "{key} at {beta}: {fitted} vs {truth}"
            );
        }
        let stem = format!("cone{beta}");
        assert!(
            out.join(&stem).join("fit.toml").is_file(),
            "{stem}/fit.toml"
        );
    }
    assert!(out.join("family.json").is_file());
    assert_eq!(family["cones_with_warnings"], serde_json::json!([]));
    // k bounded below the 45 and 60 degree cones' own (0.75, 0.9): their fits put it on the
    // bound, each says so under its cone, naming its file, and the family says which.
    let text_out = d.join("bounded");
    let mut args = vec!["fit", "--family", "--out", path(&text_out)];
    args.extend([
        "--vary",
        "nose.fit.added_mass_coefficient=0.1..0.7",
        "--vary",
        "nose.fit.peak_depth_ratio=0.4..1.5",
        "--vary",
        "nose.fit.decay=0.1..6",
    ]);
    args.extend(exps.iter().map(|p| path(p)));
    let text = ok(&args);
    for cone in [&exps[1], &exps[2]] {
        let line = format!(
            "  warning: {}: nose.fit.added_mass_coefficient",
            cone.display()
        );
        assert!(text.contains(&line), "{line:?} missing from:\n{text}");
    }
    let first = format!("warning: {}:", exps[0].display());
    assert!(
        !text.contains(&first),
        "the 30 degree cone is clean:\n{text}"
    );
    assert!(
        text.contains("2 of 3 cones that carried warnings"),
        "the family names them:\n{text}"
    );
    let mut args = vec!["fit", "--family", "--no-fit", "--out", path(&text_out)];
    args.extend(exps.iter().map(|p| path(p)));
    refused(
        &args,
        &["--family", "--no-fit", "allowed"],
        &d.join("never"),
    );
}

/// A run that must fail: exit code 2, one line on stderr starting `error:`, holding every one
/// of `names`, and nothing written at `out`.
fn refused(args: &[&str], names: &[&str], out: &Path) {
    let o = gannet(args);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "gannet {args:?} should fail: {e}");
    assert!(
        e.starts_with("error: ") && e.trim_end().lines().count() == 1,
        "one line: {e}"
    );
    for n in names {
        assert!(e.contains(n), "{n:?} missing from {e}");
    }
    assert!(!out.exists(), "gannet {args:?} wrote {}", out.display());
}

/// The synthetic experiment's text with `edit` applied, written as `name.toml` in `d`.
fn edited(d: &Path, exp: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let p = d.join(format!("{name}.toml"));
    std::fs::write(&p, edit(std::fs::read_to_string(exp).unwrap())).unwrap();
    p
}

#[test]
fn bad_experiments_are_refused_in_one_line_naming_file_place_and_field() {
    let d = scratch("fit-bad-files");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5]);
    let out = d.join("out");
    let o = path(&out);
    let record = std::fs::read_to_string(d.join("cone45_0.csv")).unwrap();
    let mut lines: Vec<String> = record.lines().map(String::from).collect();
    lines[7] = "0.01,abc".into();
    std::fs::write(d.join("text.csv"), lines.join("\n")).unwrap();
    lines[7] = "-0.06,0.0".into();
    std::fs::write(d.join("back.csv"), lines.join("\n")).unwrap();
    let rows = 8;
    let data: Vec<f64> = (0..rows)
        .map(|k| k as f64 * 1e-3)
        .chain((0..rows).map(|_| 0.0))
        .collect();
    std::fs::write(
        d.join("drops.mat"),
        fit_common::mat_file(&[("SR451001", rows, 2, data)], true),
    )
    .unwrap();
    std::fs::write(d.join("junk.mat"), b"not a MAT-file at all").unwrap();
    let swap = |from: &'static str, to: &'static str| move |t: String| t.replacen(from, to, 1);
    let mat = "file = \"drops.mat\"\nvariable = \"SR451009\"\n";
    let cases: Vec<(PathBuf, Vec<&str>)> = vec![
        (
            edited(&d, &exp, "missing", swap("cone45_0.csv", "nowhere.csv")),
            vec!["nowhere.csv"],
        ),
        (
            edited(&d, &exp, "column", swap("axial_g\"", "axial\"")),
            vec!["cone45_", "axial", "record.force"],
        ),
        (
            edited(&d, &exp, "cell", swap("cone45_0.csv", "text.csv")),
            vec!["text.csv", "line 8", "abc"],
        ),
        (
            edited(&d, &exp, "time", swap("cone45_0.csv", "back.csv")),
            vec!["back.csv", "line 8", "record.time"],
        ),
        (
            edited(
                &d,
                &exp,
                "key",
                swap("\"entry.height\"", "\"entry.hieght\""),
            ),
            vec!["trials[0]", "hieght"],
        ),
        (
            edited(&d, &exp, "base", swap("water.rho", "water.rhoo")),
            vec!["[base]", "rhoo"],
        ),
        (
            edited(&d, &exp, "variable", swap("file = \"cone45_0.csv\"\n", mat)),
            vec!["drops.mat", "SR451009", "SR451001"],
        ),
        (
            edited(
                &d,
                &exp,
                "junk",
                swap(
                    "file = \"cone45_0.csv\"\n",
                    "file = \"junk.mat\"\nvariable = \"A\"\n",
                ),
            ),
            vec!["junk.mat"],
        ),
        (
            edited(
                &d,
                &exp,
                "csv-variable",
                swap(
                    "file = \"cone45_0.csv\"\n",
                    "file = \"cone45_0.csv\"\nvariable = \"SR451001\"\n",
                ),
            ),
            vec!["trials[0].variable", "SR451001", "only to MAT-files"],
        ),
        (
            edited(
                &d,
                &exp,
                "sensor",
                swap("[record]\n", "[record]\nsensor = 2\n"),
            ),
            vec!["record.sensor = 2", "1 segment;", "allowed: 1"],
        ),
        (
            edited(
                &d,
                &exp,
                "folder",
                swap("[record]\n", "[record]\nfolder = \"no-such\"\n"),
            ),
            vec!["record.folder", "no-such", "TwoBodyConeImpactData"],
        ),
    ];
    for (file, names) in &cases {
        let shown = file.file_name().unwrap().to_str().unwrap();
        let mut names = names.clone();
        names.push(shown);
        refused(&["fit", path(file), "--out", o], &names, &out);
    }
    refused(
        &["fit", path(&d.join("none.toml")), "--out", o],
        &["none.toml", "no such file"],
        &out,
    );
}

#[test]
fn bad_flags_are_refused_in_one_line_naming_the_flag_and_what_is_allowed() {
    let d = scratch("fit-bad-flags");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5]);
    let out = d.join("out");
    let (e, o) = (path(&exp), path(&out));
    let cases: [(&[&str], &[&str]); 14] = [
        (&["--vary", "nose.fit.decay"], &["--vary", "FIELD=LO..HI"]),
        (&["--vary", "nose.fit.decay=3..1"], &["--vary", "LO < HI"]),
        (
            &["--vary", "nose.fit.dekay=1..3"],
            &["--vary nose.fit.dekay=1..3", "dekay"],
        ),
        (
            &["--vary", "entry.height=0.1..2"],
            &["--vary", "entry.height", "each trial"],
        ),
        (&["--fix", "nose.fit.decay"], &["--fix", "FIELD=VALUE"]),
        (
            &["--fix", "nose.fit.drag_coefficient=-1"],
            &["--fix", "drag_coefficient", ">= 0"],
        ),
        (
            &["--fix", "nose.fit.decay=2"],
            &["nose.fit.decay", "both free"],
        ),
        (&["--window", "0.03..0"], &["--window", "FROM < TO"]),
        (&["--window", "soon"], &["--window", "FROM..TO"]),
        (&["--bootstrap", "-3"], &["--bootstrap", "whole number"]),
        (&["--bootstrap", "1"], &["--bootstrap 1", "40 and more"]),
        (
            &["--bootstrap", "50", "--no-fit"],
            &["--bootstrap 50", "--no-fit", "allowed"],
        ),
        (
            &["--vary", "nose.fit=0..1"],
            &["--vary nose.fit=0..1", "added_mass_coefficient", "decay"],
        ),
        (
            &["--out", "/no/such/folder/out"],
            &["--out", "/no/such/folder", "create it first"],
        ),
    ];
    for (flags, names) in cases {
        let mut args = vec!["fit", e];
        args.extend(flags);
        if !flags.contains(&"--out") {
            args.extend(["--out", o]);
        }
        refused(&args, names, &out);
    }
    refused(&["fit", e, e, "--out", o], &["--family"], &out);
    refused(
        &[
            "fit",
            e,
            "--no-fit",
            "--vary",
            "nose.fit.decay=1..3",
            "--out",
            o,
        ],
        &["--no-fit", "--fix"],
        &out,
    );
}

/// The authors' drops: `$GANNET_DROPS_DIR`, else `<repo>/../shared/data/drops` (where
/// examples/fit45.toml's folder points). `None` when absent, a panic when absent under CI=true.
fn drops_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("GANNET_DROPS_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/drops"));
    if dir.join("SR45100_1.csv").is_file() {
        return Some(dir);
    }
    assert!(
        std::env::var("CI").map_or(true, |v| v != "true"),
        "the measured drops are not at {} (CI=true)",
        dir.display()
    );
    eprintln!(
        "skipped: the measured drops are not at {} (set GANNET_DROPS_DIR)",
        dir.display()
    );
    None
}

#[test]
fn the_authors_45_degree_records_through_the_example() {
    let Some(dir) = drops_dir() else {
        return;
    };
    let d = scratch("fit-drops");
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/fit45.toml");
    let text = std::fs::read_to_string(&example).unwrap();
    // The example's own folder when the drops are where it points; else the same file with
    // the folder that holds them.
    let exp = match std::env::var_os("GANNET_DROPS_DIR") {
        None => example.clone(),
        Some(_) => {
            let folder = format!("folder = {:?}", dir.display().to_string());
            let p = d.join("fit45.toml");
            std::fs::write(
                &p,
                text.replacen("folder = \"../../shared/data/drops\"", &folder, 1),
            )
            .unwrap();
            p
        }
    };
    let out = d.join("out");
    let r = json(&["fit", path(&exp), "--out", path(&out), "--json"]);
    assert_eq!(r["trials"].as_array().unwrap().len(), 35);
    let rms = r["rms_g"].as_f64().unwrap();
    // The bar; the library's own fit of these records reaches 0.0959 g, an
    // independent fit of the same law about 0.10 g.
    assert!(rms <= 0.12, "RMS {rms} g");
    let lib = gannet_fit::calibrate(
        &gannet_fit::Experiment::from_file(&exp).unwrap(),
        &gannet_fit::FitOptions::default(),
    )
    .unwrap();
    assert!(
        (lib.report.rms_g - rms).abs() < 1e-9,
        "the command is the library's fit: {rms} vs {}",
        lib.report.rms_g
    );
    for (field, p) in r["params"].as_object().unwrap() {
        assert_eq!(p["at_bound"], false, "{field} on a bound");
    }
    assert_eq!(
        std::fs::read_dir(&out).unwrap().count(),
        8,
        "fit.toml, fit.json, six heights"
    );
    // A long window (to 150 ms) keeps every contact at its slam, within the authors' own
    // alignment of about a ms (the records' knock 0.19-0.24 s after contact is out of reach);
    // one past the records' end (0.25 s) is refused.
    let long = json(&[
        "fit",
        path(&exp),
        "--window=-0.002..0.15",
        "--json",
        "--out",
        path(&d.join("long")),
    ]);
    for t in long["trials"].as_array().unwrap() {
        let t0 = t["t0_s"].as_f64().unwrap();
        assert!(t0.abs() < 2e-3, "{}: t0 {t0}", t["file"]);
    }
    let past = d.join("past");
    refused(
        &[
            "fit",
            path(&exp),
            "--window=-0.002..0.3",
            "--out",
            path(&past),
        ],
        &["--window -0.002..0.3", "record's end", "allowed"],
        &past,
    );
}

/// Each record of the synthetic experiment `exp` (trials `cone45_0.csv`...) rewritten by
/// `edit(t, reading) -> (t, reading)`.
fn edit_records(d: &Path, trials: usize, edit: impl Fn(f64, f64) -> (f64, f64)) {
    for i in 0..trials {
        let file = d.join(format!("cone45_{i}.csv"));
        let text = std::fs::read_to_string(&file).unwrap();
        let mut out = String::from("t_s,axial_g\n");
        for line in text.lines().skip(1) {
            let (t, f) = line.split_once(',').unwrap();
            let (t, f) = edit(t.parse().unwrap(), f.parse().unwrap());
            out += &format!("{t:.7},{f:.6}\n");
        }
        std::fs::write(&file, out).unwrap();
    }
}

#[test]
fn a_long_window_keeps_each_contact_at_its_slam_and_stays_inside_the_records() {
    let d = scratch("fit-long-window");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5, 1.25]);
    // A knock on the tank 45 ms after the record's zero, 30 g for 2 ms, as the authors'
    // records show one 0.19-0.24 s after contact: larger than the slam.
    edit_records(&d, 4, |t, f| {
        (
            t,
            if (0.045..0.047).contains(&t) {
                f + 30.0
            } else {
                f
            },
        )
    });
    let fit = |window: &str, out: &str| {
        json(&[
            "fit",
            path(&exp),
            window,
            "--json",
            "--out",
            path(&d.join(out)),
        ])
    };
    // A window that ends just before the knock, but reaches it from a contact at the knock.
    let r = fit("--window=-0.002..0.044", "a");
    for (i, t) in r["trials"].as_array().unwrap().iter().enumerate() {
        let truth = 0.35e-3 * (i as f64 % 5.0) - 0.7e-3;
        let (t0, found) = (
            t["t0_s"].as_f64().unwrap(),
            t["t0_detected_s"].as_f64().unwrap(),
        );
        // At the slam, not at the knock 45 ms later: to a few of the fit's 0.1 ms errors (the
        // detection is good to the model's misfit of the rise, a fraction of a ms).
        assert!(
            (t0 - truth).abs() < 3e-4,
            "trial {i}: t0 {t0}, true {truth}"
        );
        assert!((found - truth).abs() < 1e-3, "trial {i}: detected {found}");
    }
    assert!((r["rms_g"].as_f64().unwrap() - NOISE).abs() < 0.3 * NOISE);
    // With the knock inside the window the law cannot follow it; the contacts are held
    // within 3 ms of their slams, and the report says which reached that bound.
    let r = fit("--window=-0.002..0.05", "b");
    for t in r["trials"].as_array().unwrap() {
        let shift = t["t0_s"].as_f64().unwrap() - t["t0_detected_s"].as_f64().unwrap();
        assert!(shift.abs() <= 3e-3 + 1e-12, "moved {shift} s");
    }
    let warned = r["warnings"].as_array().unwrap().iter().any(|w| {
        let w = w.as_str().unwrap();
        w.contains("contact time on its bound") && w.contains("cone45_")
    });
    assert!(warned, "{}", r["warnings"]);
    // The records end 61.4 ms after their zero: a window past that is refused, naming it,
    // the record's end and the window every record holds.
    let out = d.join("refused");
    refused(
        &[
            "fit",
            path(&exp),
            "--window=-0.002..0.08",
            "--out",
            path(&out),
        ],
        &[
            "--window -0.002..0.08",
            "record's end at 0.0611",
            "allowed",
            "cone45_",
        ],
        &out,
    );
    refused(
        &[
            "fit",
            path(&exp),
            "--window=-0.06..0.03",
            "--out",
            path(&out),
        ],
        &[
            "--window -0.06..0.03",
            "record's start at -0.0500",
            "allowed",
        ],
        &out,
    );
    refused(
        &[
            "fit",
            path(&exp),
            "--window=-0.04..-0.01",
            "--out",
            path(&out),
        ],
        &["--window -0.04..-0.01", "ends before contact", "TO > 0"],
        &out,
    );
    // Over the free fall the bias is measured on, the window is warned about.
    let r = json(&[
        "fit",
        path(&exp),
        "--window=-0.02..0.03",
        "--json",
        "--out",
        path(&d.join("c")),
    ]);
    let warned = r["warnings"].as_array().unwrap().iter().any(|w| {
        let w = w.as_str().unwrap();
        w.contains("-0.02 s from contact") && w.contains("-0.04..-0.003")
    });
    assert!(warned, "{}", r["warnings"]);
}

#[test]
fn records_without_a_slam_or_in_milliseconds_are_named() {
    let d = scratch("fit-no-slam");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5]);
    let out = d.join("out");
    let ms = edited(&d, &exp, "ms", |t| t);
    // Times in ms: every interval reads as 0.248 s.
    edit_records(&d, 1, |t, f| (1e3 * t, f));
    refused(
        &["fit", path(&ms), "--out", path(&out)],
        &[
            "cone45_0.csv",
            "record.time",
            "not in seconds",
            "-50.0000 to",
        ],
        &out,
    );
    // Back in seconds, but a free fall all through: no slam, the record's times and the
    // window named.
    edit_records(&d, 1, |t, _| (1e-3 * t, BIAS));
    refused(
        &[
            "fit",
            path(&exp),
            "--window=-0.002..0.03",
            "--out",
            path(&out),
        ],
        &[
            "cone45_0.csv",
            "no slam found",
            "times -0.0500 to 0.0611 s",
            "largest reading is 0.013 g",
            "-0.0020..0.0300",
        ],
        &out,
    );
}

#[test]
fn one_trial_says_its_interval_is_not_given_and_why() {
    let d = scratch("fit-one-trial");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5]);
    let text = std::fs::read_to_string(&exp).unwrap();
    let second = text.rfind("[[trials]]").unwrap();
    let one = d.join("one.toml");
    std::fs::write(&one, &text[..second]).unwrap();
    let out = d.join("out");
    let summary = ok(&["fit", path(&one), "--out", path(&out)]);
    assert!(summary.contains(": 1 trial, "), "{summary}");
    assert!(summary.contains("of 1 trial\n"), "{summary}");
    assert!(summary.contains("ci95: n/a: one trial"), "{summary}");
    let refused_out = d.join("refused");
    refused(
        &[
            "fit",
            path(&one),
            "--bootstrap",
            "40",
            "--out",
            path(&refused_out),
        ],
        &["--bootstrap 40", "one trial", "2 or more trials"],
        &refused_out,
    );
}

#[test]
fn a_spring_freed_on_a_rigid_base_is_said_to_make_a_sprung_body() {
    let d = scratch("fit-rigid-sprung");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5]);
    let note = "projectile.spring is varied on a rigid base";
    let rigid = json(&["fit", path(&exp), "--json", "--out", path(&d.join("rigid"))]);
    let said = |r: &Value| {
        r["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().contains(note))
    };
    assert!(!said(&rigid), "{}", rigid["warnings"]);
    let sprung = json(&[
        "fit",
        path(&exp),
        "--vary",
        "projectile.spring=2000..30000",
        "--json",
        "--out",
        path(&d.join("sprung")),
    ]);
    assert!(said(&sprung), "{}", sprung["warnings"]);
}

#[test]
fn a_record_shorter_than_the_default_window_is_fitted_to_its_end_and_said_so() {
    let d = scratch("fit-short-record");
    let exp = synthetic_cone(&d, "cone45", 45.0, TRUTH_45, &[0.5]);
    // The first record cut at 18 ms, before the default window of a 0.5 m drop ends.
    let file = d.join("cone45_0.csv");
    let text = std::fs::read_to_string(&file).unwrap();
    let (header, rows) = text.split_once('\n').unwrap();
    let kept: Vec<&str> = rows
        .lines()
        .filter(|l| l.split(',').next().unwrap().parse::<f64>().unwrap() <= 0.018)
        .collect();
    std::fs::write(&file, format!("{header}\n{}\n", kept.join("\n"))).unwrap();
    let report = json(&["fit", path(&exp), "--json", "--out", path(&d.join("out"))]);
    let warned = report["warnings"].as_array().unwrap().iter().any(|w| {
        let w = w.as_str().unwrap();
        w.contains("1 of 2 records end before the default fit window") && w.contains("cone45_0.csv")
    });
    assert!(warned, "{}", report["warnings"]);
    // A window the user gives past that end is refused, not shortened.
    let refused_out = d.join("refused");
    refused(
        &[
            "fit",
            path(&exp),
            "--window",
            "-0.002..0.0185",
            "--out",
            path(&refused_out),
        ],
        &["--window -0.002..0.0185", "past the record's end"],
        &refused_out,
    );
}
