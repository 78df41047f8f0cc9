//! The examples run as a user runs them, and agree with the CLI.

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::{is_png, scratch};

fn example(name: &str) -> PathBuf {
    // cargo test builds the examples beside the binaries: target/<profile>/examples/<name>.
    PathBuf::from(env!("CARGO_BIN_EXE_gannet"))
        .parent()
        .unwrap()
        .join("examples")
        .join(name)
}

fn json(cmd: &mut Command) -> serde_json::Value {
    let o = cmd.output().expect("runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn rapier_drop_agrees_with_gannet_simulate() {
    for (cone, spring) in [("80", "rigid"), ("60", "firm")] {
        let r = json(Command::new(example("rapier_drop")).args([
            "--cone",
            cone,
            "--spring",
            spring,
            "--speed",
            "3.1",
            "--duration",
            "0.03",
            "--json",
        ]));
        let n = json(Command::new(env!("CARGO_BIN_EXE_gannet")).args([
            "simulate", "--cone", cone, "--spring", spring, "--speed", "3.1", "--json",
        ]));
        for key in ["c_max_body", "t_star_max_body"] {
            let (a, b) = (r[key].as_f64().unwrap(), n[key].as_f64().unwrap());
            assert!(
                (a - b).abs() < 0.03 * b,
                "{cone} {spring} {key}: rapier {a} vs core {b}"
            );
        }
    }
    let o = Command::new(example("rapier_drop"))
        .args(["--spring", "bouncy"])
        .output()
        .unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--spring"));
    // A bad cone, speed, step or duration, or a misspelt flag: one line naming it, exit code 2,
    // nothing run.
    for (args, field) in [
        (&["--speed=-1"][..], "--speed: invalid entry.speed"),
        (&["--speed", "-1"], "--speed: invalid entry.speed"),
        (&["--dt=0"], "--dt: invalid run.rapier_dt"),
        (&["--duration=-1"], "--duration: invalid run.duration"),
        (&["--cone", "95"], "--cone: invalid nose.beta_deg: 95"),
        (&["--spedd", "3"], "--spedd"),
        (&["--cone", "abc"], "--cone"),
    ] {
        let o = Command::new(example("rapier_drop"))
            .args(args)
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(o.stdout.is_empty(), "{args:?}");
        assert!(
            e.lines().count() == 1 && e.starts_with("error: ") && e.contains(field),
            "{args:?}: {e}"
        );
        assert!(!e.contains("Usage:"), "{args:?}: {e}");
    }
}

#[test]
fn oblique_and_neck_examples_write_their_csv_and_plot() {
    for (name, csv) in [
        ("rapier_oblique", "rapier_oblique.csv"),
        ("rapier_neck", "rapier_neck.csv"),
    ] {
        let d = scratch(name);
        let o = Command::new(example(name))
            .args(["--out", d.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let text = std::fs::read_to_string(d.join(csv)).unwrap();
        let rows: Vec<&str> = text.lines().collect();
        assert!(rows.len() > 1000, "{name}: {} rows", rows.len());
        assert!(
            !text.contains("NaN") && !text.contains("inf"),
            "{name}: non-finite values"
        );
        assert!(is_png(&d.join(csv.replace(".csv", ".png"))), "{name}: plot");
        // The nose went under water and met the water's forces.
        let head: Vec<&str> = rows[0].split(',').collect();
        let col = head.iter().position(|c| *c == "added_mass").unwrap();
        let max_ma = rows[1..]
            .iter()
            .map(|r| r.split(',').nth(col).unwrap().parse::<f64>().unwrap())
            .fold(0.0, f64::max);
        assert!(max_ma > 1e-3, "{name}: added mass {max_ma}");
        // Bad input: one line naming the flag, exit code 2, and no folder made for it.
        let nodir = d.join("nodir");
        let out = nodir.join("x");
        for args in [
            vec!["--out", out.to_str().unwrap()],
            vec!["--bogus"],
            vec!["--out"],
        ] {
            let o = Command::new(example(name)).args(&args).output().unwrap();
            let e = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{name} {args:?}: {e}");
            assert!(
                e.lines().count() == 1 && e.starts_with("error: ") && e.contains(args[0]),
                "{name} {args:?}: {e}"
            );
            assert!(!e.contains("Usage:"), "{name} {args:?}: {e}");
        }
        assert!(
            !nodir.exists(),
            "{name}: no folder made for a missing parent"
        );
        let e = Command::new(example(name))
            .args(["--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&e.stderr);
        assert!(e.contains(out.to_str().unwrap()), "{name}: {e}");
    }
}

/// rapier_fmu loads the FMU through the `fmi` crate: built only with the feature `fmi-import`.
#[cfg(feature = "fmi-import")]
#[test]
fn rapier_fmu_agrees_with_the_native_hook() {
    let d = scratch("fmu");
    let ok = Command::new(env!("CARGO_BIN_EXE_gannet"))
        .args(["fmu", "--out", d.to_str().unwrap()])
        .status()
        .unwrap();
    assert!(ok.success());
    let v = json(Command::new(example("rapier_fmu")).args([
        "--fmu",
        d.join("WaterEntryForce.fmu").to_str().unwrap(),
        "--json",
    ]));
    let diff = v["relative_difference"].as_f64().unwrap();
    assert!(diff.abs() < 1e-12, "FMU vs native hook: {diff}");
    assert!(
        v["c_max_body"].as_f64().unwrap() > 10.0,
        "80 deg rigid slams: {v}"
    );
    // The hint names the project's folder, never one made from the path given (here the root).
    for path in ["/nonexistent/WaterEntryForce.fmu", "/WaterEntryForce.fmu"] {
        let o = Command::new(example("rapier_fmu"))
            .args(["--fmu", path])
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && e.contains("not found"), "{e}");
        assert!(
            e.contains("fmu --out out/fmu") && !e.contains("--out /"),
            "{e}"
        );
    }
}
