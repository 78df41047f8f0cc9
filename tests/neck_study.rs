//! examples/neck_study.rs (docs/neck-study.md) with a reduced budget (`--quick`): its optimised
//! neck keeps within the stroke limit at every speed and carries less than the uniform neck it
//! started from, the scenario file it writes loads back through `gannet simulate --scenario` with
//! the same metrics, and rapier agrees with the 1-D model on the drops that have an exact 1-D
//! counterpart.
//!
//! The example's source is compiled into this test (not its binary run), so that
//! `cargo test --test neck_study`, which does not build the examples, tests the current code.

mod common;

use std::process::Command;

use clap::Parser;
use common::{is_png, scratch};
use serde_json::Value;

#[allow(dead_code)]
#[path = "../examples/neck_study.rs"]
mod study;

/// The example with these arguments, as its `main` runs it.
fn run_study(args: &[&str]) -> anyhow::Result<()> {
    study::run(study::Args::parse_from(
        std::iter::once("neck_study").chain(args.iter().copied()),
    ))
}

fn simulate(args: &[&str]) -> Value {
    let o = Command::new(env!("CARGO_BIN_EXE_gannet"))
        .arg("simulate")
        .args(args)
        .arg("--json")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn f(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

fn design<'a>(summary: &'a Value, label: &str) -> &'a Value {
    summary["designs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["label"] == label)
        .unwrap_or_else(|| panic!("no design {label}"))
}

#[test]
fn the_quick_study_finds_a_feasible_neck_softer_than_the_uniform_one() {
    let d = scratch("neck-study");
    let out = d.join("study");
    run_study(&["--quick", "--out", out.to_str().unwrap()]).unwrap();
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(is_png(&out.join("neck_study.png")));

    // The limit is the firm N = 2 spring's stroke at the fastest speed, as gannet simulate says.
    let limit = f(&s, "limit");
    let firm = simulate(&["--cone", "60", "--spring", "firm", "--speed", "5.4"]);
    assert_eq!(limit, f(&firm, "max_neck_compression"));

    // Every search's best design holds the limit; the profiled one carries less than the uniform
    // neck and no more than the uniform one with its damping free (it contains it).
    let searches = s["searches"].as_array().unwrap();
    assert_eq!(searches.len(), 4);
    for x in searches {
        assert_eq!(x["feasible"], true, "{}", x["label"]);
        assert!(x["constrained"][0].as_f64().unwrap() <= limit, "{x}");
    }
    let uniform = f(design(&s, "uniform N=8"), "worst_objective");
    let damped = f(&searches[1], "objective");
    let profiled = f(&searches[2], "objective");
    assert!(
        profiled < 0.9 * uniform,
        "profiled {profiled} vs uniform {uniform}"
    );
    assert!(profiled <= damped, "profiled {profiled} vs damped {damped}");
    // Issue 18: a search whose space holds the uniform design ends no worse than it.
    assert!(damped <= uniform, "damped {damped} vs uniform {uniform}");

    // optimised8.toml loads back through the CLI and gives the metrics the study reported, at
    // every speed; the stroke holds at each.
    let file = out.join("optimised8.toml");
    let file = file.to_str().unwrap();
    let reported = design(&s, "optimised N=8")["metrics"].as_array().unwrap();
    for (speed, m) in ["2.2", "3.1", "5.4"].iter().zip(reported) {
        let cli = simulate(&["--scenario", file, "--speed", speed]);
        for key in [
            "c_global_max_body",
            "c_max_body",
            "t_star_max_body",
            "max_neck_compression",
        ] {
            assert_eq!(f(&cli, key), f(m, key), "{speed} m/s {key}");
        }
        assert!(f(&cli, "max_neck_compression") <= limit, "{speed} m/s");
        assert_eq!(f(&cli, "segments"), 8.0);
    }

    // rapier: the vertical drop and the oblique one moving along its axis against the 1-D
    // model at the same speed; the neck bends, a little.
    let r = &s["rapier"];
    let vertical = &r["vertical"];
    let (a, b) = (
        f(vertical, "c_global_max_body"),
        f(vertical, "core_c_global_max_body"),
    );
    assert!(
        (a / b - 1.0).abs() < 0.03,
        "vertical rapier {a} vs core {b}"
    );
    let axial = &r["oblique"][0];
    assert_eq!(f(axial, "sideways"), 0.0);
    let (a, b) = (
        f(axial, "c_global_max_body_axial"),
        f(axial, "core_c_global_max_body"),
    );
    assert!((a / b - 1.0).abs() < 0.03, "oblique rapier {a} vs core {b}");
    let bend = f(&r["oblique"][1], "bend_rear_to_nose_deg");
    assert!(bend > 0.01 && bend < 10.0, "bend {bend} deg");
    for csv in ["rapier_axial.csv", "rapier_sideways.csv"] {
        let text = std::fs::read_to_string(out.join(csv)).unwrap();
        assert!(
            text.lines().count() > 1000 && !text.contains("NaN"),
            "{csv}"
        );
    }
}

#[test]
fn the_study_creates_its_folder_but_never_its_parent() {
    let d = scratch("neck-study-parent");
    let out = d.join("missing").join("study");
    // main prints the error as one line: "error: {e:#}".
    let err = format!(
        "{:#}",
        run_study(&["--quick", "--out", out.to_str().unwrap()]).unwrap_err()
    );
    assert!(
        err.contains("does not exist") && err.contains("missing") && err.lines().count() == 1,
        "{err}"
    );
    assert!(!d.join("missing").exists());
}
