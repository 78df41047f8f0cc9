//! The examples run as a user runs them, and agree with the CLI.

use std::path::PathBuf;
use std::process::Command;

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
}
