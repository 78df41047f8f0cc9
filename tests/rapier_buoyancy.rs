//! `rapier_drop --buoyancy paper|per-segment` as a user runs it: the scene beside the core, the
//! convention named, and a bad value refused in one line (docs/rapier.md). The 90 prototypes
//! under both conventions are rapier_plugin/tests/buoyancy.rs.

use std::path::PathBuf;
use std::process::{Command, Output};

/// `cargo test` builds the examples beside the binaries: target/<profile>/examples/<name>.
fn rapier_drop() -> PathBuf {
    let p = PathBuf::from(env!("CARGO_BIN_EXE_gannet"))
        .parent()
        .unwrap()
        .join("examples")
        .join("rapier_drop");
    assert!(
        p.exists(),
        "{} is not built: `cargo test` builds the examples, `cargo test --test rapier_buoyancy` \
         alone does not (cargo build --release --example rapier_drop)",
        p.display()
    );
    p
}

/// Run the example; errors in the message alone (no backtrace, whatever the caller's
/// environment asks for).
fn run(args: &[&str]) -> Output {
    Command::new(rapier_drop())
        .args(args)
        .env_remove("RUST_BACKTRACE")
        .env_remove("RUST_LIB_BACKTRACE")
        .output()
        .unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn rapier_drop_compares_with_the_core_under_either_buoyancy() {
    // 45 deg, soft, 2.2 m/s: the prototype whose rear body's own buoyancy matters most among
    // the paper's blunt cones.
    let drop = ["--cone", "45", "--spring", "soft", "--speed", "2.2"];
    let args = |extra: &[&'static str]| [&drop[..], extra, &["--duration", "0.03"]].concat();
    let default = json(&args(&["--json"]));
    let per_segment = json(&args(&["--buoyancy", "per-segment", "--json"]));
    let paper = json(&args(&["--buoyancy", "PAPER", "--json"]));
    assert_eq!(default["buoyancy"], "per-segment");
    assert_eq!(default, per_segment, "per-segment is the default");
    assert_eq!(paper["buoyancy"], "paper");
    // The same core beside both, 1.0033 at t* = 1.632.
    assert_eq!(paper["core"], per_segment["core"]);
    let core = paper["core"]["c_max_body"].as_f64().unwrap();
    assert!((core - 1.0033).abs() < 1e-3, "{core}");
    let diff = |v: &serde_json::Value, key: &str| v["relative_difference"][key].as_f64().unwrap();
    for key in ["c_max_body", "t_star_max_body"] {
        assert!(diff(&paper, key).abs() < 0.01, "paper {key}: {paper}");
        let rel = paper[key].as_f64().unwrap() / paper["core"][key].as_f64().unwrap() - 1.0;
        assert!((rel - diff(&paper, key)).abs() < 1e-12, "{paper}");
    }
    let d = diff(&per_segment, "c_max_body");
    assert!(
        (0.03..0.05).contains(&d),
        "per-segment +4.1 %: {per_segment}"
    );

    // The text says which convention the scene used, beside the core and the difference.
    let o = run(&[&drop[..], &["--buoyancy", "paper", "--duration", "0.03"]].concat());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for expected in [
        "buoyancy paper",
        "core",
        "C_max body",
        "rapier (paper buoyancy) - core",
    ] {
        assert!(text.contains(expected), "{expected:?} in:\n{text}");
    }
}

#[test]
fn a_bad_buoyancy_is_refused_in_one_line() {
    let o = run(&["--buoyancy", "geometry"]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{e}");
    assert!(
        o.stdout.is_empty(),
        "nothing runs: {}",
        String::from_utf8_lossy(&o.stdout)
    );
    assert_eq!(e.trim_end().lines().count(), 1, "{e}");
    assert!(
        e.contains(r#"invalid --buoyancy: "geometry" (allowed: paper or per-segment)"#),
        "{e}"
    );
}
