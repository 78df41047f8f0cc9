//! `gannet sweep` with its cases dropped in the rapier scene (`engine = "rapier"`,
//! `--engine rapier`): the same columns as a 1-D sweep, a vertical rigid drop agreeing with the
//! 1-D model, oblique and bending drops finite and their own, the 1-D engine refusing a 3-D
//! field in one line, the flag overriding the file, and shards of rapier cases.

mod common;

use std::collections::HashMap;
use std::path::Path;
use std::process::{Command, Output};

use common::scratch;

fn gannet(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gannet"))
        .args(args)
        .output()
        .expect("gannet runs")
}

/// One results.csv: its header and its rows, each a map from column to cell.
struct Results {
    header: Vec<String>,
    rows: Vec<HashMap<String, String>>,
    lines: Vec<String>,
}

impl Results {
    /// The number in `column` of row `i`, `None` if the cell is empty.
    fn number(&self, i: usize, column: &str) -> Option<f64> {
        let cell = &self.rows[i][column];
        (!cell.is_empty()).then(|| cell.parse().unwrap())
    }
}

/// `gannet sweep` of the sweep text `toml` (written into `dir`) with `extra` flags.
fn sweep(dir: &Path, name: &str, toml: &str, extra: &[&str]) -> Results {
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, toml).unwrap();
    sweep_file(&file, &dir.join(name), extra)
}

fn sweep_file(file: &Path, out: &Path, extra: &[&str]) -> Results {
    let mut args = vec![
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-plots",
    ];
    args.extend(extra);
    let o = gannet(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| {
            header
                .iter()
                .cloned()
                .zip(rec.unwrap().iter().map(String::from))
                .collect()
        })
        .collect();
    let lines = text.lines().map(String::from).collect();
    Results {
        header,
        rows,
        lines,
    }
}

/// Vertical drops of the paper's rigid prototypes, 20 ms each.
const VERTICAL: &str = r#"
[base]
nose = { beta_deg = 60 }
entry = { speed = 3.1 }
run = { duration = 0.02 }
[grid]
"nose.beta_deg" = [30, 45, 60, 80]
"entry.speed" = [2.2, 5.4]
"#;

#[test]
fn a_vertical_rigid_drop_in_rapier_agrees_with_the_1d_model() {
    let dir = scratch("sweep_rapier_vertical");
    let one_d = sweep(&dir, "oned", VERTICAL, &[]);
    let rapier = sweep(&dir, "rapier", VERTICAL, &["--engine", "rapier"]);
    // The same columns in the same order.
    assert_eq!(rapier.header, one_d.header);
    assert_eq!(rapier.rows.len(), 8);
    // Tolerances: at rapier's default step of 1e-5 s the rigid peaks are within 0.1 to 0.4 % of
    // the 1-D model's (docs/rapier.md; src/study/rapier_drop.rs's 60 deg drop: +0.02 %), their
    // time within half a step (a peak is timed at the middle of its step) over a peak time of
    // 0.8 ms at the fastest, 0.6 %, plus that; the impulse sums the step means, which rapier
    // integrates exactly, the 1-D model to its rtol (measured: 0.1 % at most).
    let tolerance = [
        ("c_max_body [1]", 5e-3),
        ("c_max_nose [1]", 5e-3),
        ("t_star_max_body [1]", 1e-2),
        ("jerk_body [m/s3]", 1e-2),
        ("impulse_body [N.s]", 2e-3),
        ("depth_end [m]", 2e-3),
    ];
    for i in 0..8 {
        assert_eq!(
            rapier.rows[i]["peak_kind_body"],
            one_d.rows[i]["peak_kind_body"]
        );
        agree(&rapier, &one_d, i, &tolerance);
        // The design's numbers are the core's, to the digit.
        for column in [
            "u0 [m/s]",
            "cone_height [m]",
            "peak_depth [m]",
            "omega0 [rad/s]",
        ] {
            assert_eq!(rapier.rows[i][column], one_d.rows[i][column], "{column}");
        }
        // What the scene cannot give is empty, never NaN.
        for column in [
            "energy_end_over_e0 [1]",
            "ledger_max_residual [1]",
            "rhs_evals [1]",
        ] {
            assert_eq!(rapier.rows[i][column], "", "{column}");
            assert!(!one_d.rows[i][column].is_empty(), "{column}");
        }
    }
    for line in &rapier.lines {
        assert!(
            !line.to_lowercase().contains("nan") && !line.contains("inf"),
            "{line}"
        );
    }
}

/// A 4-segment neck at 3.1 m/s: vertical and straight, then oblique, then bending.
const NECK: &str = r#"
engine = "rapier"
[base]
nose = { beta_deg = 45, cross_flow_drag = 1.0 }
entry = { speed = 3.1 }
projectile = { masses = [0.5268, 0.02, 0.02, 0.06428], stiffness = 24480, damping = 10 }
run = { duration = 0.03 }
[[cases]]
"entry.tilt_deg" = 0
[[cases]]
"entry.tilt_deg" = 20
"entry.sideways_speed" = 1.0
[[cases]]
"entry.tilt_deg" = 20
"entry.sideways_speed" = 1.0
"projectile.bending_stiffness" = 0.2
[[cases]]
"entry.tilt_deg" = 20
"entry.sideways_speed" = 1.0
"projectile.bending_stiffness" = 200
"#;

#[test]
fn oblique_and_bending_drops_are_finite_plausible_and_their_own() {
    let dir = scratch("sweep_rapier_oblique");
    let r = sweep(&dir, "neck", NECK, &[]);
    let c = |i: usize, col: &str| r.number(i, col).unwrap();
    for i in 0..4 {
        for col in [
            "c_max_body [1]",
            "c_max_nose [1]",
            "jerk_body [m/s3]",
            "impulse_body [N.s]",
        ] {
            // Positive and of the slam's order (the paper's first peaks: 0.14 to 15).
            assert!(c(i, col).is_finite() && c(i, col) > 0.0, "{i} {col}");
        }
        assert!((0.1..20.0).contains(&c(i, "c_max_body [1]")), "{i}");
        assert!(
            c(i, "max_compression [m]") > 0.0,
            "{i}: a sprung neck shortens"
        );
    }
    // Oblique with a sideways speed: the nose meets the water faster along its axis, 3.1 +
    // 1.0 sin 20 deg = 3.44 m/s, so its peak over the same q is higher, by about
    // (3.44 / 3.1)^2 = 1.23 at most.
    let ratio = c(1, "c_max_nose [1]") / c(0, "c_max_nose [1]");
    assert!(
        (1.05..1.3).contains(&ratio),
        "oblique / vertical nose peak {ratio}"
    );
    // Bending links change the drop, and a stiffer bend comes nearer the straight neck.
    let end = |i: usize| c(i, "depth_end [m]");
    let (soft, stiff) = ((end(2) - end(1)).abs(), (end(3) - end(1)).abs());
    assert!(soft > 1e-4 * end(1) && stiff < soft, "{soft} {stiff}");
}

#[test]
fn the_1d_engine_refuses_a_3d_field_in_one_line() {
    let dir = scratch("sweep_rapier_refused");
    let example = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/sweep_rapier.toml");
    let vertical = dir.join("vertical.toml");
    std::fs::write(&vertical, VERTICAL).unwrap();
    let vertical = vertical.to_str().unwrap();
    for (file, flags, says) in [
        (
            example,
            &["--engine", "1d"][..],
            "invalid entry.sideways_speed: 0.5",
        ),
        (
            vertical,
            &["--set", "entry.tilt_deg=10"],
            "invalid entry.tilt_deg: 10",
        ),
        (
            vertical,
            &["--set", "projectile.bending_damping=1"],
            "invalid projectile.bending_damping: 1",
        ),
        (
            vertical,
            &["--set", "run.rapier_dt=2e-5"],
            "invalid run.rapier_dt: 2e-5",
        ),
        (
            example,
            &["--engine", "3d"],
            "--engine: invalid engine: \"3d\" (allowed: one of 1d, rapier)",
        ),
    ] {
        let out = dir.join("out");
        let mut args = vec!["sweep", file, "--out", out.to_str().unwrap(), "--no-plots"];
        args.extend(flags);
        let o = gannet(&args);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(2), "{flags:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(says), "{err}");
        if !says.starts_with("--") {
            assert!(err.contains("needs engine = \"rapier\""), "{err}");
        }
    }
}

#[test]
fn the_flag_overrides_the_file_and_shards_cover_the_rapier_cases() {
    let dir = scratch("sweep_rapier_shard");
    let file = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/sweep_rapier.toml"
    ));
    let all = sweep_file(file, &dir.join("all"), &[]);
    assert_eq!(all.rows.len(), 9);
    // The example's file says rapier; --engine rapier is the same sweep.
    let flagged = sweep_file(file, &dir.join("flag"), &["--engine", "rapier"]);
    assert_eq!(flagged.lines, all.lines);
    // A 1-D sweep file run with --engine rapier is dropped in the scene: its steps are rapier's
    // (duration / dt and the step before impact), its energy ledger empty.
    let one_d = sweep(&dir, "vertical", VERTICAL, &[]);
    let scene = sweep(&dir, "vertical_rapier", VERTICAL, &["--engine", "rapier"]);
    assert!(scene.number(0, "steps [1]").unwrap() >= 2000.0);
    assert!(one_d.number(0, "steps [1]").unwrap() < 2000.0);
    assert!(scene.number(0, "ledger_max_residual [1]").is_none());
    // A shard whose cases set fewer fields has the whole sweep's columns, those empty.
    let neck = sweep(&dir, "neck", NECK, &[]);
    let first = sweep(&dir, "neck_first", NECK, &["--shard", "1/4"]);
    assert_eq!(first.lines, neck.lines[..2]);
    assert!(
        neck.lines[0]
            .starts_with("entry.tilt_deg,entry.sideways_speed,projectile.bending_stiffness,")
    );
    for n in [2, 4] {
        let mut joined = vec![];
        for k in 1..=n {
            let shard = format!("{k}/{n}");
            let part = sweep_file(file, &dir.join(format!("s{k}of{n}")), &["--shard", &shard]);
            assert_eq!(part.lines[0], all.lines[0], "{shard}'s header");
            joined.extend(part.lines.into_iter().skip(1));
        }
        assert_eq!(joined, all.lines[1..], "{n} shards");
    }
}

/// A vertical 4-segment neck, 30 and 45 deg cones: the nose's peak in the scene against the 1-D
/// model's.
const VERTICAL_NECK: &str = r#"
[base]
nose = { beta_deg = 45 }
entry = { speed = 3.1 }
projectile = { masses = [0.5268, 0.02, 0.02, 0.06428], stiffness = 24480, damping = 10 }
run = { duration = 0.02 }
[grid]
"nose.beta_deg" = [30, 45]
"#;

#[test]
fn a_vertical_necks_nose_peak_in_rapier_agrees_with_the_1d_model() {
    let dir = scratch("sweep_rapier_vertical_neck");
    let one_d = sweep(&dir, "oned", VERTICAL_NECK, &[]);
    let rapier = sweep(&dir, "rapier", VERTICAL_NECK, &["--engine", "rapier"]);
    // The nose's rise is smooth: its first peak is the 1-D model's, not a ripple on the rise.
    // A ripple (the scene's added mass lagging the law and catching up every few steps) made
    // the first "peak" come 1 ms early and the jerk 4 to 9 % high; the scene's own buoyancy
    // moves a neck's peaks by up to 1.4 % (docs/rapier.md), its half-step timing 0.6 %.
    let tolerance = [
        ("c_max_nose [1]", 1.5e-2),
        ("t_star_max_nose [1]", 1e-2),
        ("jerk_nose [m/s3]", 1e-2),
    ];
    for i in 0..2 {
        agree(&rapier, &one_d, i, &tolerance);
    }
}

/// Row `i`'s `column`s in rapier within their relative tolerance of the 1-D model's.
fn agree(rapier: &Results, one_d: &Results, i: usize, tolerance: &[(&str, f64)]) {
    for &(column, tol) in tolerance {
        let (r, o) = (
            rapier.number(i, column).unwrap(),
            one_d.number(i, column).unwrap(),
        );
        assert!(
            ((r - o) / o).abs() < tol,
            "row {i} {column}: rapier {r}, 1-D {o} ({:+.3} %)",
            100.0 * (r - o) / o
        );
    }
}

#[test]
fn a_sweep_of_3d_cases_draws_its_peaks_against_each_3d_field_it_varies() {
    let dir = scratch("sweep_rapier_figures");
    let example = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/sweep_rapier.toml");
    let out = dir.join("out");
    let o = gannet(&["sweep", example, "--out", out.to_str().unwrap()]);
    let said = String::from_utf8(o.stdout).unwrap();
    assert!(o.status.success(), "{said}");
    // The example varies the tilt and the bending stiffness; its sideways speed is one value.
    for (f, drawn) in [
        ("peaks_vs_tilt_deg.png", true),
        ("peaks_vs_k_bending.png", true),
        ("peaks_vs_v_side.png", false),
    ] {
        let png = std::fs::read(out.join(f)).ok();
        assert_eq!(png.is_some(), drawn, "{f}: {said}");
        if let Some(png) = png {
            assert!(
                png.starts_with(b"\x89PNG\r\n\x1a\n") && png.len() > 10_000,
                "{f}"
            );
            assert!(said.contains(f), "{said}");
        }
    }
}
