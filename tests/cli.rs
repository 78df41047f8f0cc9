//! Smoke tests of every `gannet` subcommand, as a user runs them.

mod common;

use std::process::{Command, Output};

use common::{is_png, scratch};

fn gannet(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gannet"))
        .args(args)
        .output()
        .expect("gannet runs")
}

fn ok(args: &[&str]) -> String {
    let o = gannet(args);
    assert!(
        o.status.success(),
        "gannet {args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

fn fails(args: &[&str]) -> String {
    let o = gannet(args);
    assert_eq!(
        o.status.code(),
        Some(2),
        "gannet {args:?} should fail cleanly; stdout {}",
        String::from_utf8_lossy(&o.stdout)
    );
    String::from_utf8(o.stderr).unwrap()
}

#[test]
fn every_subcommand_has_help() {
    for sub in [
        "simulate", "table", "sweep", "paper", "fmu", "law", "optimize", "fit",
    ] {
        let out = ok(&[sub, "--help"]);
        assert!(out.contains("Usage: gannet"), "{sub}: {out}");
    }
    assert!(ok(&["simulate", "--help"]).contains("--cone"));
}

#[test]
fn simulate_json_has_the_paper_keys() {
    let out = ok(&[
        "simulate", "--cone", "80", "--spring", "rigid", "--speed", "2.2", "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    for key in [
        "c_max_body",
        "t_star_max_body",
        "c_max_nose",
        "t_star_max_nose",
        "jerk_body",
        "jerk_nose",
        "jerk_star_body",
        "impulse_body",
        "omega0",
        "c_global_max_body",
    ] {
        assert!(v[key].is_number(), "{key} missing in {out}");
    }
    let c = v["c_max_body"].as_f64().unwrap();
    assert!((c - 14.919).abs() < 0.02 * 14.919, "{c}");
    assert_eq!(v["c_max_nose"], v["c_max_body"], "rigid: nose = body");
    assert_eq!(v["omega0"].as_f64().unwrap(), 0.0);

    let firm = ok(&[
        "simulate", "--cone", "60", "--spring", "firm", "--speed", "3.1", "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(firm.trim()).unwrap();
    let w = (8160.0f64 * (0.5268 + 0.06428) / (0.5268 * 0.06428)).sqrt();
    assert!((v["omega0"].as_f64().unwrap() - w).abs() < 1e-9 * w);
    assert!(v["c_max_nose"].as_f64().unwrap() > v["c_max_body"].as_f64().unwrap());
}

#[test]
fn simulate_writes_csv_and_plot() {
    let d = scratch("simulate");
    let (csv, png) = (d.join("run.csv"), d.join("run.png"));
    let out = ok(&[
        "simulate",
        "--height",
        "0.5",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(out.contains("C_max body"), "{out}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let head = text.lines().next().unwrap();
    for col in [
        "t [s]",
        "x[1] [m]",
        "x[2] [m]",
        "v[2] [m/s]",
        "f[1] [m/s2]",
        "f[2] [m/s2]",
        "L[1] [N]",
        "C_body [1]",
        "C_nose [1]",
        "F_unsteady [N]",
        "F_drag [N]",
        "F_buoyancy [N]",
        "added_mass [kg]",
        "E_kinetic [J]",
        "E_spring [J]",
        "W_drag [J]",
    ] {
        assert!(
            head.split(',').any(|c| c == col),
            "column {col} missing: {head}"
        );
    }
    assert!(
        text.lines().count() > 1000,
        "0.32 s of fall + 0.1 s at 1e-4 s"
    );
    assert!(is_png(&png));
}

#[test]
fn table_json_reproduces_table_3() {
    let v: serde_json::Value = serde_json::from_str(&ok(&["table", "--json"])).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 10);
    for r in rows {
        assert!(r["beta_deg"].is_number() && r["c_max"].is_number() && r["t_star_max"].is_number());
        if r["checked"].as_bool().unwrap() {
            assert!(r["c_max_deviation"].as_f64().unwrap().abs() < 0.02, "{r}");
        }
    }
    assert!(ok(&["table"]).contains("within 2 %"));
}

#[test]
fn sweep_over_flags_and_over_a_file() {
    let d = scratch("sweep");
    let out = ok(&[
        "sweep",
        "--cone",
        "45,80",
        "--spring",
        "rigid,firm",
        "--speed",
        "2.2,5.4",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(out.contains("8 runs"), "{out}");
    let csv = std::fs::read_to_string(d.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 9);
    for f in [
        "fig7_peaks_vs_omega.png",
        "fig10_jerk_vs_speed.png",
        "fig9_impulse_vs_speed.png",
        "fig8_energy_vs_depth.png",
    ] {
        assert!(is_png(&d.join(f)), "{f}");
    }
    let file = d.join("sweep.toml");
    std::fs::write(
        &file,
        "[base]\nnose = { beta_deg = 60 }\nentry = { speed = 3.1 }\n[grid]\n\"nose.h_body\" = [0.1, 0.3]\n[[cases]]\n\"projectile.spring\" = \"soft\"\n",
    )
    .unwrap();
    let out = ok(&[
        "sweep",
        file.to_str().unwrap(),
        "--set",
        "nose.diameter=0.04,0.052",
        "--out",
        d.join("f").to_str().unwrap(),
        "--no-plots",
    ]);
    assert!(out.contains("4 runs"), "{out}");
}

#[test]
fn paper_writes_the_study() {
    let d = scratch("paper");
    ok(&["paper", "--out", d.to_str().unwrap()]);
    for f in [
        "table3.txt",
        "table3.json",
        "study.csv",
        "summary.txt",
        "claims.json",
    ] {
        assert!(d.join(f).exists(), "{f}");
    }
    assert_eq!(
        std::fs::read_to_string(d.join("study.csv"))
            .unwrap()
            .lines()
            .count(),
        91
    );
    for f in [
        "fig5_cmax_vs_beta.png",
        "fig7_peaks_vs_omega.png",
        "fig8_energy_vs_depth.png",
        "fig9_impulse_vs_speed.png",
        "fig10_jerk_vs_speed.png",
        "force_time_body_10-40deg.png",
        "force_time_nose_10-40deg.png",
        "force_time_body_45-80deg.png",
        "force_time_nose_45-80deg.png",
        "rapier_drop.png",
    ] {
        assert!(is_png(&d.join(f)), "{f}");
    }
    // Table 3 says what each row is with the names of the study's CSV: the same peak kind for
    // the same run (rigid, 2.2 m/s), in the text, the JSON and the CSV.
    let rows: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(d.join("table3.json")).unwrap()).unwrap();
    let csv = std::fs::read_to_string(d.join("study.csv")).unwrap();
    let head: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (beta, spring, speed, kind) = (
        col("nose.beta_deg"),
        col("projectile.spring"),
        col("entry.speed"),
        col("peak_kind_body"),
    );
    let text = std::fs::read_to_string(d.join("table3.txt")).unwrap();
    for r in &rows {
        let b = r["beta_deg"].as_f64().unwrap();
        let in_csv = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect::<Vec<_>>())
            .find(|c| {
                c[beta].parse::<f64>().unwrap() == b
                    && c[spring] == "rigid"
                    && c[speed].parse::<f64>().unwrap() == 2.2
            })
            .unwrap();
        let k = r["peak_kind"].as_str().unwrap();
        assert_eq!(k, in_csv[kind], "beta {b}");
        let line = text
            .lines()
            .find(|l| l.split('|').next().unwrap().trim() == b.to_string())
            .unwrap();
        assert!(line.contains(k), "{line}");
        // Every rigid prototype's value sits on the kink at S = L_p.
        assert!((r["depth_over_peak_depth"].as_f64().unwrap() - 1.0).abs() < 1e-6);
        let paper = r["paper_value"].as_str().unwrap();
        assert_eq!(paper, if b <= 30.0 { "transition" } else { "peak" }, "{b}");
        assert!(line.contains(&format!("| {paper:<10} |")), "{line}");
    }
    let kind_of = |b: f64| {
        rows.iter().find(|r| r["beta_deg"] == b).unwrap()["peak_kind"]
            .as_str()
            .unwrap()
            .to_string()
    };
    // Every rigid row is a maximum on the kink (the value falls just past S = L_p), the sharp
    // cones' exceeded later by the entering body's buoyancy.
    for b in [10.0, 25.0, 30.0, 40.0, 80.0] {
        assert_eq!(kind_of(b), "local_maximum", "{b}");
    }
}

#[test]
fn bad_input_is_a_clear_error() {
    let e = fails(&["simulate", "--cone", "95"]);
    assert!(
        e.contains("nose.beta_deg") && e.contains("95") && e.contains("[5, 85]"),
        "{e}"
    );
    let e = fails(&["simulate", "--speed", "-2"]);
    assert!(e.contains("entry.speed") && e.contains("-2"), "{e}");
    let e = fails(&["simulate", "--spring", "bouncy"]);
    assert!(
        e.contains("projectile.spring") && e.contains("bouncy"),
        "{e}"
    );
    let e = fails(&["simulate", "--duration", "0"]);
    assert!(e.contains("run.duration"), "{e}");
    let d = scratch("bad");
    let f = d.join("s.toml");
    std::fs::write(&f, "[nose]\nbeta_deg = 60\nangle = 3\n[entry]\nspeed = 3\n").unwrap();
    let e = fails(&["simulate", "--scenario", f.to_str().unwrap()]);
    assert!(e.contains("angle") && e.contains("s.toml"), "{e}");
    let e = fails(&["sweep", "--cone", "45,100", "--out", d.to_str().unwrap()]);
    assert!(e.contains("nose.beta_deg") && e.contains("100"), "{e}");
    let e = fails(&["simulate", "--scenario", "/nonexistent/x.toml"]);
    assert!(e.contains("/nonexistent/x.toml"), "{e}");
}

#[test]
fn the_text_output_says_what_the_json_says() {
    let out = ok(&["simulate", "--duration", "0.05"]);
    assert!(out.contains("over 0.05 s after impact"), "{out}");
    assert!(
        out.contains("(local_maximum)") && !out.contains("LocalMaximum"),
        "{out}"
    );
    assert!(out.contains("firm spring (8160 N/m)"), "{out}");
    let out = ok(&["simulate", "--spring", "5000"]);
    assert!(out.contains("5000 N/m spring"), "{out}");
    assert!(out.contains("over 0.1 s after impact"), "{out}");
    let d = scratch("text");
    let f = d.join("one.toml");
    std::fs::write(
        &f,
        "[projectile]\nmasses = [0.6]\n[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n",
    )
    .unwrap();
    let out = ok(&["simulate", "--scenario", f.to_str().unwrap()]);
    assert!(out.contains("1 segment (rigid)"), "{out}");
}

#[test]
fn a_closed_pipe_ends_the_command_quietly() {
    use std::process::Stdio;
    let d = scratch("pipe");
    // The reader goes away before the command prints (`gannet paper | head -0`).
    for args in [
        vec!["paper", "--out", d.join("p").to_str().unwrap()],
        vec!["table"],
        vec!["fmu", "--out", d.join("f").to_str().unwrap()],
        // The time series written to the pipe (`gannet simulate --csv /dev/stdout | head -2`).
        vec!["simulate", "--csv", "/dev/stdout"],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_gannet"))
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn a_full_stdout_is_a_write_error_not_a_panic() {
    let d = scratch("full");
    let out = d.join("f");
    ok(&["fmu", "--out", out.to_str().unwrap()]);
    let fmu = out.join("WaterEntryForce.fmu");
    for args in [
        vec!["fmu", "--check", fmu.to_str().unwrap()],
        vec!["table"],
        vec!["law", "--depth", "0.01", "--velocity", "3", "--json"],
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_gannet"))
            .args(&args)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("writing to stdout"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn memory_follows_the_request() {
    let d = scratch("memory");
    let f = d.join("fine.toml");
    std::fs::write(
        &f,
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3.1\n[run]\noutput_interval = 1e-9\n",
    )
    .unwrap();
    let s = f.to_str().unwrap();
    // Without --csv nothing is sampled: the metrics come from the solver (10^8 samples would
    // take minutes and gigabytes).
    let m: serde_json::Value =
        serde_json::from_str(&ok(&["simulate", "--scenario", s, "--json"])).unwrap();
    assert!(m["c_max_body"].is_number());
    // A plot keeps a bounded number of points whatever the interval.
    let png = d.join("fine.png");
    ok(&["simulate", "--scenario", s, "--plot", png.to_str().unwrap()]);
    assert!(is_png(&png));
    // A CSV of 10^8 rows is refused before anything is written, with the way out.
    let csv = d.join("fine.csv");
    let e = fails(&["simulate", "--scenario", s, "--csv", csv.to_str().unwrap()]);
    assert!(
        e.contains("run.output_interval")
            && e.contains("1e-9")
            && e.contains("run.max_samples = 1e7")
            && e.contains("raise run.max_samples"),
        "{e}"
    );
    assert!(!csv.exists());
    // Raising the limit is how to get it: a coarser request that fits streams its rows.
    std::fs::write(
        &f,
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3.1\n[run]\noutput_interval = 1e-6\nmax_samples = 200000\n",
    )
    .unwrap();
    ok(&["simulate", "--scenario", s, "--csv", csv.to_str().unwrap()]);
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap().lines().count(),
        100_002
    );
    // 10^5 segments run (memory and time linear in N: no N x N matrix); more than the declared
    // limit is refused before anything is built.
    let chain = |n: usize| {
        let masses = vec!["0.01"; n].join(", ");
        format!(
            "[projectile]\nmasses = [{masses}]\nstiffness = 1e4\n[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[run]\nduration = 0.01\n"
        )
    };
    std::fs::write(&f, chain(100_000)).unwrap();
    let m: serde_json::Value =
        serde_json::from_str(&ok(&["simulate", "--scenario", s, "--json"])).unwrap();
    assert_eq!(m["segments"], 100_000);
    // Its CSV's rows are wide (six columns a segment): a series of more numbers than
    // run.max_values is refused before anything is written, not let fill the disk.
    std::fs::write(&f, chain(100_000) + "output_interval = 1e-5\n").unwrap();
    let wide = d.join("wide.csv");
    let e = fails(&["simulate", "--scenario", s, "--csv", wide.to_str().unwrap()]);
    assert!(
        e.contains("run.max_values: 3e8")
            && e.contains("samples of 600024 columns")
            && e.contains("raise run.max_values"),
        "{e}"
    );
    assert!(!wide.exists());
    std::fs::write(&f, chain(1_000_001)).unwrap();
    let e = fails(&["simulate", "--scenario", s]);
    assert!(
        e.contains("projectile.segments") && e.contains("1000001") && e.contains("[1, 1e6]"),
        "{e}"
    );
}

/// Bad input of every kind: exit code 2 and one line naming what is wrong, never a panic, an
/// abort or Rust's Debug text.
#[test]
fn bad_inputs_are_one_line_errors() {
    // A file without end is read only to a bound, then refused in one line.
    let e = fails(&["fmu", "--check", "/dev/zero"]);
    assert!(e.contains("/dev/zero: past 256 MiB"), "{e}");
    // So is an FMU whose libraries inflate past it together, each under it (a zip bomb).
    let bomb = scratch("zip-bomb").join("bomb.fmu");
    {
        use std::io::Write;
        let mut z = zip::ZipWriter::new(std::fs::File::create(&bomb).unwrap());
        let deflate = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let zeros = vec![0u8; 100 << 20];
        for k in 0..3 {
            z.start_file(format!("binaries/x86_64-linux/lib{k}.so"), deflate)
                .unwrap();
            z.write_all(&zeros).unwrap();
        }
        z.finish().unwrap();
    }
    let e = fails(&["fmu", "--check", bomb.to_str().unwrap()]);
    assert!(e.contains("lib2.so: past 256 MiB"), "{e}");
    let d = scratch("fuzz");
    let dir = d.to_str().unwrap().to_string();
    let bad_toml = d.join("bad.toml");
    std::fs::write(&bad_toml, "[nose\nbeta_deg = 60\n").unwrap();
    let unknown = d.join("unknown.toml");
    std::fs::write(
        &unknown,
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[run]\nsteps = 3\n",
    )
    .unwrap();
    let base = d.join("base.toml");
    std::fs::write(&base, "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n").unwrap();
    let nofile = d.join("nofile.toml");
    let p = |f: &std::path::Path| f.to_str().unwrap().to_string();
    let case = |a: &[&str], n: &[&str]| -> (Vec<String>, Vec<String>) {
        (
            a.iter().map(|s| s.to_string()).collect(),
            n.iter().map(|s| s.to_string()).collect(),
        )
    };
    let cases = [
        case(
            &["simulate", "--spring", "-100"],
            &["projectile.spring", "-100", "[0, 1e12]"],
        ),
        case(&["simulate", "--spring", ""], &["projectile.spring"]),
        case(&["simulate", "--spring", "bouncy"], &["--spring", "bouncy"]),
        case(
            &["simulate", "--plot", "noext"],
            &["--plot", "noext", ".png"],
        ),
        case(
            &["simulate", "--plot", "/nonexistent/dir/x.png"],
            &["--plot", "/nonexistent/dir/x.png", "does not exist"],
        ),
        case(
            &["simulate", "--csv", "/nonexistent/x.csv"],
            &["--csv", "/nonexistent/x.csv"],
        ),
        case(&["simulate", "--csv", &dir], &["--csv", "folder"]),
        case(
            &["paper", "--out", "/nonexistent/a/b"],
            &["--out", "/nonexistent/a/b"],
        ),
        case(
            &["sweep", "--cone", "45", "--out", "/nonexistent/s"],
            &["--out", "/nonexistent/s"],
        ),
        case(&["simulate", "--cone", "abc"], &["--cone", "abc"]),
        case(&["simulate", "--cone"], &["--cone"]),
        case(
            &["simulate", "--cone", "nan"],
            &["--cone", "nose.beta_deg", "NaN"],
        ),
        case(&["simulate", "--cone", "inf"], &["nose.beta_deg", "inf"]),
        case(
            &["simulate", "--cone", "85"],
            &["nose.beta_deg", "85", "[10, 80]"],
        ),
        case(
            &["simulate", "--speed", "0"],
            &["--speed", "entry.speed", "[0.001, 100]"],
        ),
        case(&["simulate", "--height", "-1"], &["entry.height", "-1"]),
        case(
            &["simulate", "--speed", "1", "--height", "1"],
            &["--speed", "--height"],
        ),
        case(
            &["simulate", "--duration", "-1"],
            &["--duration", "run.duration", "-1"],
        ),
        case(
            &["simulate", "--damping", "-1"],
            &["projectile.damping", "-1"],
        ),
        case(&["simulate", "--bogus"], &["--bogus"]),
        case(&["bogus"], &["bogus"]),
        case(&[], &["subcommand"]),
        case(
            &["simulate", "--scenario", "/nonexistent.toml"],
            &["/nonexistent.toml"],
        ),
        case(&["simulate", "--scenario", &dir], &[&dir]),
        case(
            &["simulate", "--scenario", &p(&bad_toml)],
            &["bad.toml", "line 1"],
        ),
        case(
            &["simulate", "--scenario", &p(&unknown)],
            &["steps", "line 6"],
        ),
        case(
            &["law", "--depth", "0.01", "--velocity", "1e300"],
            &["velocity = 1e300", "not a finite number"],
        ),
        case(
            &["law", "--depth", "nan", "--velocity", "1"],
            &["--depth", "NaN"],
        ),
        case(&["law", "--depth", "0.01"], &["--velocity"]),
        case(
            &["sweep", "--cone", "45,abc", "--out", &dir],
            &["--cone", "abc"],
        ),
        case(
            &["sweep", "--set", "nope", "--out", &dir],
            &["--set", "nope"],
        ),
        case(
            &["sweep", "--set", "nose.colour=1", "--out", &dir],
            &["colour"],
        ),
        case(
            &["sweep", "--speed", "-1", "--out", &dir],
            &["entry.speed", "-1"],
        ),
        case(
            &["fmu", "--segments", "0", "--out", &dir],
            &["segments", "1..="],
        ),
        case(
            &["fmu", "--segments", "10001", "--out", &dir],
            &["segments = 10001", "1..=10000"],
        ),
        case(&["table", "extra"], &["extra"]),
        case(
            &["law", "--cone", "95", "--depth", "0.01", "--velocity", "1"],
            &["--cone", "nose.beta_deg", "95"],
        ),
        case(
            &[
                "law",
                "--diameter",
                "-1",
                "--depth",
                "0.01",
                "--velocity",
                "1",
            ],
            &["--diameter", "nose.diameter", "-1"],
        ),
        case(
            &[
                "optimize",
                "--scenario",
                &p(&base),
                "--vary",
                "projectile.stifness=1..2",
                "--minimize",
                "c_max_body",
                "--out",
                &p(&d.join("opt")),
            ],
            &["--vary", "projectile.stifness", "unknown field `stifness`"],
        ),
        case(
            &["simulate", "--scenario", &p(&nofile)],
            &["--scenario", "nofile.toml", "no such file"],
        ),
        case(
            &["sweep", &p(&nofile), "--out", &dir],
            &["sweep FILE", "nofile.toml", "no such file"],
        ),
    ];
    for (args, needles) in &cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let e = fails(&args);
        let lines: Vec<&str> = e.lines().collect();
        assert_eq!(lines.len(), 1, "{args:?}: {e}");
        assert!(lines[0].starts_with("error: "), "{args:?}: {e}");
        for bad in [
            "panicked", "Some(", "Error(", "Error {", "Os {", "Usage:", "os error",
        ] {
            assert!(!e.contains(bad), "{args:?}: {bad:?} in {e}");
        }
        for n in needles {
            assert!(e.contains(n.as_str()), "{args:?}: {n:?} missing in {e}");
        }
    }
    assert!(
        !std::path::Path::new("/nonexistent").exists(),
        "no folder created"
    );
    assert!(!d.join("opt").exists(), "nothing optimised");
    // A field of --vary is the flag's: not blamed on the scenario file.
    let e = fails(&[
        "optimize",
        "--scenario",
        &p(&base),
        "--vary",
        "projectile.stifness=1..2",
        "--minimize",
        "c_max_body",
    ]);
    assert!(!e.contains("scenario file"), "{e}");
}

#[test]
fn fmu_packages_both_models() {
    let d = scratch("fmu");
    let out = ok(&["fmu", "--out", d.to_str().unwrap(), "--segments", "3"]);
    assert!(out.contains("SegmentedProjectile.fmu"), "{out}");
    for f in ["WaterEntryForce.fmu", "SegmentedProjectile.fmu"] {
        let b = std::fs::read(d.join(f)).unwrap();
        assert!(b.starts_with(b"PK"), "{f} is a zip");
        let text = String::from_utf8_lossy(&b);
        assert!(
            text.contains("modelDescription.xml")
                && text.contains("binaries/linux64/")
                && text.contains("documentation/index.html")
        );
    }
    let e = fails(&["fmu", "--out", d.to_str().unwrap(), "--segments", "0"]);
    assert!(e.contains("segments") && e.contains("1..="), "{e}");
}

/// The entries of an FMU archive: name to contents.
fn fmu_entries(path: &std::path::Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut b = vec![];
            std::io::Read::read_to_end(&mut f, &mut b).unwrap();
            (f.name().to_string(), b)
        })
        .collect()
}

#[test]
fn fmu_packages_a_scenarios_projectile() {
    let d = scratch("fmu-scenario");
    let neck = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/neck.toml");
    for (version, binaries, fmi) in [
        ("2", "binaries/linux64/", "2.0"),
        ("3", "binaries/x86_64-linux/", "3.0"),
    ] {
        let out = d.join(format!("v{version}"));
        let text = ok(&[
            "fmu",
            "--scenario",
            neck,
            "--fmi-version",
            version,
            "--out",
            out.to_str().unwrap(),
        ]);
        // What was written and from what: N, the switches, the default experiment.
        for s in [
            "SegmentedProjectile.fmu",
            "SegmentedProjectile of 5 segment(s) from",
            "use_prototype_masses = false, use_paper_fit = true",
            "stopTime 0.1 s (run.duration), tolerance 1e-7 (run.rtol), stepSize 1e-4 s (run.output_interval)",
        ] {
            assert!(text.contains(s), "{s}: {text}");
        }
        assert!(
            !text.contains("note:"),
            "neck.toml is all in the FMU: {text}"
        );
        // The projectile alone.
        let files: Vec<_> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(files, ["SegmentedProjectile.fmu"]);
        let e = fmu_entries(&out.join("SegmentedProjectile.fmu"));
        let names: Vec<&str> = e.keys().map(String::as_str).collect();
        assert!(names.iter().any(|n| n.starts_with(binaries)), "{names:?}");
        let xml = String::from_utf8(e["modelDescription.xml"].clone()).unwrap();
        assert!(xml.contains(&format!(r#"fmiVersion="{fmi}""#)));
        assert!(xml.contains("-N5-") && xml.contains("start values from the scenario neck.toml"));
        let html = String::from_utf8(e["documentation/index.html"].clone()).unwrap();
        assert!(html.contains("<code>neck.toml</code>: N = 5"), "{html}");
        // The binary recognises the description's GUID with the design shipped beside it.
        let res = out.join("resources");
        std::fs::create_dir_all(&res).unwrap();
        std::fs::write(res.join("design.json"), &e["resources/design.json"]).unwrap();
        let attr = if fmi == "2.0" {
            "guid=\""
        } else {
            "instantiationToken=\""
        };
        let guid = xml.split(attr).nth(1).unwrap().split('"').next().unwrap();
        assert!(
            gannet_fmu::models::from_token(guid, Some(&res)).is_ok(),
            "{guid}"
        );
    }
    // What the FMU does not carry is said.
    let tight = d.join("tight.toml");
    std::fs::write(
        &tight,
        "[nose]\nbeta_deg = 45\n[entry]\nheight = 0.5\n[run]\natol = 1e-9\nsolver = \"explicit\"\n",
    )
    .unwrap();
    let text = ok(&[
        "fmu",
        "--scenario",
        tight.to_str().unwrap(),
        "--out",
        d.join("t").to_str().unwrap(),
    ]);
    for s in [
        "SegmentedProjectile of 1 segment(s)",
        "note: entry.height = 0.5 m is U0 = sqrt(2 g H) = 3.1321 m/s: the FMU starts at impact",
        "note: run.atol = 1e-9 is not in the FMU",
        "note: run.solver = explicit is not in the FMU",
    ] {
        assert!(text.contains(s), "{s}: {text}");
    }
    // Bad scenarios: one line, naming the file or the field.
    let still = d.join("still.toml");
    std::fs::write(
        &still,
        "[nose]\nbeta_deg = 60\n[water]\ng = 0\n[entry]\nheight = 1\n",
    )
    .unwrap();
    let colour = d.join("colour.toml");
    std::fs::write(
        &colour,
        "[nose]\nbeta_deg = 60\ncolour = 1\n[entry]\nspeed = 3\n",
    )
    .unwrap();
    let missing = d.join("missing.toml");
    let out = d.join("bad");
    let out = out.to_str().unwrap();
    for (file, needles) in [
        (
            &missing,
            &["--scenario", "missing.toml", "no such file"][..],
        ),
        (&still, &["still.toml", "entry.height", "water.g = 0"]),
        (&colour, &["colour.toml", "colour"]),
    ] {
        let e = fails(&["fmu", "--scenario", file.to_str().unwrap(), "--out", out]);
        assert_eq!(e.lines().count(), 1, "{e}");
        for n in needles {
            assert!(e.contains(n), "{n}: {e}");
        }
    }
    let e = fails(&["fmu", "--scenario", neck, "--segments", "3", "--out", out]);
    assert!(e.lines().count() == 1 && e.contains("--segments"), "{e}");
    assert!(
        !std::path::Path::new(out).exists(),
        "nothing written for a refused scenario"
    );
}

#[test]
fn law_prints_the_force_law() {
    let v: serde_json::Value = serde_json::from_str(&ok(&[
        "law",
        "--cone",
        "80",
        "--depth=0.003,-0.1",
        "--velocity",
        "5.4",
        "--json",
    ]))
    .unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert!(rows[0]["F_hydro"].as_f64().unwrap() > 100.0);
    assert_eq!(
        rows[1]["F_hydro"].as_f64().unwrap(),
        0.0,
        "no force above the water"
    );
    let e = fails(&["law", "--cone", "95", "--depth", "0.01", "--velocity", "1"]);
    assert!(e.contains("nose.beta_deg") && e.contains("95"), "{e}");
}

#[test]
fn flags_fill_what_a_partial_scenario_leaves_out() {
    let d = scratch("partial");
    let f = d.join("entry_only.toml");
    std::fs::write(&f, "[entry]\nspeed = 2.2\n").unwrap();
    let json = |args: &[&str]| -> serde_json::Value { serde_json::from_str(&ok(args)).unwrap() };
    let m = json(&[
        "simulate",
        "--scenario",
        f.to_str().unwrap(),
        "--cone",
        "45",
        "--json",
    ]);
    assert_eq!(m["beta_deg"], 45.0);
    assert_eq!(m["u0"], 2.2, "the file's entry");
    assert_eq!(m["segments"], 1, "a scenario without a spring is rigid");
    // Table 3's 45 deg row: the same drop as the flags alone give.
    let flags = json(&[
        "simulate", "--cone", "45", "--spring", "rigid", "--speed", "2.2", "--json",
    ]);
    assert_eq!(m["c_max_body"], flags["c_max_body"]);
    // Without the cone, the error names what is missing.
    let e = fails(&["simulate", "--scenario", f.to_str().unwrap()]);
    assert!(e.contains("nose.beta_deg") && e.contains("missing"), "{e}");
    // A flag's entry replaces the file's.
    let m = json(&[
        "simulate",
        "--scenario",
        f.to_str().unwrap(),
        "--cone",
        "45",
        "--height",
        "0.5",
        "--json",
    ]);
    assert!((m["u0"].as_f64().unwrap() - (2.0f64 * 9.81 * 0.5).sqrt()).abs() < 1e-12);
    // Both entries in a file: said in words, not as Rust's Debug.
    std::fs::write(&f, "[entry]\nspeed = 2.2\nheight = 0.5\n").unwrap();
    let e = fails(&[
        "simulate",
        "--scenario",
        f.to_str().unwrap(),
        "--cone",
        "45",
    ]);
    assert!(e.contains("both speed = 2.2 and height = 0.5"), "{e}");
}

/// The optimiser against a brute-force scan of a one-variable design: the 80 deg nose at
/// 5.4 m/s on a spring of 8160 N/m, its damper varied in 0..100 N s/m to minimise the body's
/// largest force (an interior minimum: too little damping rings, too much is rigid).
#[test]
fn optimize_finds_the_scans_minimum() {
    use gannet_core::scenario::ScenarioSpec;
    use gannet_core::simulate::simulate;
    let d = scratch("optimize");
    let base = "[nose]\nbeta_deg = 80\n[entry]\nspeed = 5.4\n[projectile]\nmasses = [0.5268, 0.05998]\nstiffness = 8160\ndamping = 10\n";
    let f = d.join("base.toml");
    std::fs::write(&f, base).unwrap();
    let scan = |c: f64| {
        let s = ScenarioSpec::from_toml(&base.replace("damping = 10", &format!("damping = {c}")))
            .unwrap()
            .build()
            .unwrap();
        simulate(&s.projectile, s.entry, &s.run)
            .unwrap()
            .c_global_max_body
            .unwrap()
    };
    let (c_best, f_best) = (0..=1000)
        .map(|i| 0.1 * i as f64)
        .map(|c| (c, scan(c)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert!(c_best > 5.0 && c_best < 50.0, "interior: {c_best}");
    let out: serde_json::Value = serde_json::from_str(&ok(&[
        "optimize",
        "--scenario",
        f.to_str().unwrap(),
        "--vary",
        "projectile.damping=0..100",
        "--minimize",
        "c_global_max_body",
        "--out",
        d.to_str().unwrap(),
        "--json",
    ]))
    .unwrap();
    let c = out["best"]["projectile.damping"].as_f64().unwrap();
    let obj = out["metrics"]["c_global_max_body"].as_f64().unwrap();
    // The scan's grid is 0.1 N s/m: the optimiser is at least as low, and next to it.
    assert!(obj <= f_best * (1.0 + 1e-9), "{obj} vs scan {f_best}");
    assert!((c - c_best).abs() < 0.2, "{c} vs scan {c_best}");
    assert!(out["evaluations"].as_u64().unwrap() <= 200);
    assert_eq!(out["feasible"], true);
    // The best design is a scenario that simulate accepts, and gives the same number.
    let again: serde_json::Value = serde_json::from_str(&ok(&[
        "simulate",
        "--scenario",
        d.join("best.toml").to_str().unwrap(),
        "--json",
    ]))
    .unwrap();
    assert_eq!(again["c_global_max_body"].as_f64().unwrap(), obj);
    assert!(is_png(&d.join("optimize.png")));
    // A constraint no design meets is reported, not hidden.
    let out: serde_json::Value = serde_json::from_str(&ok(&[
        "optimize",
        "--scenario",
        f.to_str().unwrap(),
        "--vary",
        "projectile.damping=0..100",
        "--minimize",
        "c_global_max_body",
        "--subject-to",
        "c_global_max_body<=0.5",
        "--max-evaluations",
        "30",
        "--out",
        d.to_str().unwrap(),
        "--json",
    ]))
    .unwrap();
    assert_eq!(out["feasible"], false);
    // Bad requests name what is wrong.
    let e = fails(&[
        "optimize",
        "--scenario",
        f.to_str().unwrap(),
        "--vary",
        "projectile.damping=5..1",
        "--minimize",
        "c_max_body",
    ]);
    assert!(e.contains("--vary") && e.contains("LO < HI"), "{e}");
    let e = fails(&[
        "optimize",
        "--scenario",
        f.to_str().unwrap(),
        "--vary",
        "projectile.damping=0..1",
        "--minimize",
        "c_maxx",
    ]);
    assert!(
        e.contains("c_maxx") && e.contains("c_global_max_body"),
        "{e}"
    );
    let e = fails(&[
        "optimize",
        "--scenario",
        f.to_str().unwrap(),
        "--vary",
        "projectile.damping=-5..1",
        "--minimize",
        "c_max_body",
    ]);
    assert!(e.contains("projectile.damping") && e.contains("-5"), "{e}");
}

/// An optimisation over --speeds of a base without [entry] writes a best.toml that simulate
/// runs (at one of the speeds, a comment naming them); without --speeds, the base's missing
/// entry is reported as the scenario file's, not a --vary's.
#[test]
fn optimize_over_speeds_writes_a_runnable_best_toml() {
    let d = scratch("optimize_speeds");
    let base = "[nose]\nbeta_deg = 80\n[projectile]\nmasses = [0.5268, 0.05998]\nstiffness = 8160\ndamping = 10\n";
    let f = d.join("base.toml");
    std::fs::write(&f, base).unwrap();
    let out: serde_json::Value = serde_json::from_str(&ok(&[
        "optimize",
        "--scenario",
        f.to_str().unwrap(),
        "--vary",
        "projectile.damping=0..100",
        "--minimize",
        "c_global_max_body",
        "--speeds",
        "2.2,3.1,5.4",
        "--max-evaluations",
        "20",
        "--out",
        d.to_str().unwrap(),
        "--json",
    ]))
    .unwrap();
    assert_eq!(out["designs"], 20);
    assert_eq!(out["evaluations"], 60);
    let best = d.join("best.toml");
    let text = std::fs::read_to_string(&best).unwrap();
    assert!(
        text.contains("# Optimised over --speeds 2.2, 3.1, 5.4 m/s"),
        "{text}"
    );
    let again: serde_json::Value = serde_json::from_str(&ok(&[
        "simulate",
        "--scenario",
        best.to_str().unwrap(),
        "--json",
    ]))
    .unwrap();
    assert!([2.2, 3.1, 5.4].contains(&again["u0"].as_f64().unwrap()));
    let e = fails(&[
        "optimize",
        "--scenario",
        f.to_str().unwrap(),
        "--vary",
        "projectile.stiffness=100..1000",
        "--minimize",
        "c_global_max_body",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(
        e.contains("base.toml") && e.contains("[entry]") && e.contains("--speeds"),
        "{e}"
    );
    assert!(!e.contains("--vary"), "{e}");
}

/// Issue 18: absurd values are refused before any run by the law's ranges, naming the field
/// and what is allowed; a value that cannot be computed is not available, never inf or NaN;
/// work and file sizes are bounded up front; sweep and neck errors name what the user wrote.
#[test]
fn absurd_values_are_refused_before_any_run() {
    let d = scratch("absurd");
    let f = d.join("s.toml");
    let s = f.to_str().unwrap();
    let out = d.join("sweep");
    let o = out.to_str().unwrap();
    let write = |body: &str| std::fs::write(&f, format!("[nose]\nbeta_deg = 60\n{body}")).unwrap();
    let cases: [(&str, Vec<&str>, Vec<&str>); 12] = [
        (
            "[entry]\nspeed = \"fast\"\n",
            vec!["simulate", "--scenario", s],
            vec!["entry.speed", "fast", "line 4"],
        ),
        (
            "[entry]\nspeed = 3\n",
            vec!["simulate", "--scenario", s, "--speed", "1e300"],
            vec!["entry.speed", "1e300", "[0.001, 100] m/s"],
        ),
        (
            "[entry]\nspeed = 3\n",
            vec!["simulate", "--scenario", s, "--speed", "1e-300"],
            vec!["entry.speed", "1e-300"],
        ),
        (
            "[entry]\nspeed = 3\n",
            vec!["simulate", "--scenario", s, "--height=5e-324"],
            vec!["entry.height", "5e-324", "[1e-6, 500] m"],
        ),
        (
            "[entry]\nspeed = 3\n",
            vec!["simulate", "--scenario", s, "--height", "1.797e308"],
            vec!["entry.height", "1.797e308"],
        ),
        (
            "[water]\ng = 0\n[entry]\nheight = 1\n",
            vec!["simulate", "--scenario", s],
            vec!["entry.height", "g = 0"],
        ),
        (
            "[entry]\nspeed = 3\n",
            vec!["simulate", "--scenario", s, "--duration", "1e300"],
            vec!["run.duration", "1e300", "(0, 1000] s"],
        ),
        (
            "[entry]\nspeed = 3\n[run]\nmax_step = 1e-12\n",
            vec!["simulate", "--scenario", s],
            vec!["run.max_step", "1e-12", "raise run.max_step"],
        ),
        (
            "[entry]\nspeed = 3\n",
            vec!["simulate", "--scenario", s, "--spring", "1e20"],
            vec!["projectile.spring", "1e20", "[0, 1e12]"],
        ),
        (
            "[entry]\nspeed = 3\n",
            vec!["sweep", "--speed", "1e-300,30", "--out", o],
            vec![
                "sweep (its file or --set)",
                "entry.speed=1e-300",
                "[0.001, 100]",
            ],
        ),
        (
            "[entry]\nspeed = 3\n[projectile.neck]\nsegments = 2\nmass = 0.05\nstiffness = 8160\n",
            vec!["simulate", "--scenario", s],
            vec!["projectile.neck.mass", "N = 2"],
        ),
        (
            "[entry]\nspeed = 3\n[projectile.neck]\nsegments = 4\nstiffness = 8160\n",
            vec!["simulate", "--scenario", s],
            vec!["projectile.neck.mass", "neck segments"],
        ),
    ];
    for (body, args, needles) in &cases {
        write(body);
        let e = fails(args);
        assert_eq!(e.lines().count(), 1, "{args:?}: {e}");
        for n in needles {
            assert!(e.contains(n), "{args:?} on {body:?}: {n:?} missing in {e}");
        }
        assert!(
            !e.contains("000000000"),
            "{args:?}: a number written out in full: {e}"
        );
    }
    assert!(!out.exists(), "nothing swept");
    // A --set typo is the sweep's, not a scenario file's.
    write("[entry]\nspeed = 3\n");
    let e = fails(&["sweep", "--set", "projectile.stifness=1", "--out", o]);
    assert!(
        e.contains("--set") && e.contains("stifness") && !e.contains("scenario file"),
        "{e}"
    );
    // No gravity: J* is not available; nothing infinite is printed.
    write("[water]\ng = 0\n[entry]\nspeed = 3\n");
    let m: serde_json::Value =
        serde_json::from_str(&ok(&["simulate", "--scenario", s, "--json"])).unwrap();
    assert!(m["jerk_star_body"].is_null() && m["jerk_body"].as_f64().unwrap().is_finite());
    assert!(!ok(&["simulate", "--scenario", s]).contains("inf"));
    // A file past the reader's cap is refused unread, with the cap.
    let big = format!("[nose]\nbeta_deg = 60\n# {}\n", "x".repeat(9 << 20));
    std::fs::write(&f, big).unwrap();
    let e = fails(&["simulate", "--scenario", s]);
    assert!(
        e.contains("--scenario") && e.contains("at most 8 MiB"),
        "{e}"
    );
}

/// Issue 18's last messages: each names what is wrong and what is allowed.
#[test]
fn the_last_messages_name_what_is_wrong() {
    let d = scratch("messages");
    let f = d.join("s.toml");
    let s = f.to_str().unwrap();
    // The least output interval said is one that is allowed: 1e-8 s over 0.1 s is 10^7 + 1
    // samples, so "more than 1e-8 s".
    std::fs::write(
        &f,
        "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[run]\noutput_interval = 1e-8\n",
    )
    .unwrap();
    let csv = d.join("o.csv");
    let e = fails(&["simulate", "--scenario", s, "--csv", csv.to_str().unwrap()]);
    assert!(e.contains("more than 1e-8 s"), "{e}");
    // An output folder that is a symbolic link loop.
    let (a, b) = (d.join("loop_a"), d.join("loop_b"));
    std::os::unix::fs::symlink(&b, &a).unwrap();
    std::os::unix::fs::symlink(&a, &b).unwrap();
    let e = fails(&["sweep", "--cone", "45", "--out", a.to_str().unwrap()]);
    assert!(
        e.contains("symbolic link") && !e.contains("File exists"),
        "{e}"
    );
    // Model descriptions into a folder that cannot be made: the path is named.
    let under_file = f.join("x");
    let e = fails(&["fmu", "--descriptions", under_file.to_str().unwrap()]);
    assert!(e.contains(under_file.to_str().unwrap()), "{e}");
    // A budget too small for a simplex still evaluates a design.
    let ex = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/optimize_80deg.toml");
    for n in ["1", "2"] {
        let out = d.join(format!("opt{n}"));
        let j: serde_json::Value = serde_json::from_str(&ok(&[
            "optimize",
            "--scenario",
            ex,
            "--vary",
            "projectile.stiffness=2000..30000",
            "--vary",
            "projectile.damping=0..100",
            "--minimize",
            "c_global_max_body",
            "--max-evaluations",
            n,
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]))
        .unwrap();
        assert_eq!(j["designs"], 1, "--max-evaluations {n}");
    }
}

/// The dry check the fuzz harness drives (`gannet::cli::command_line::check`, every refusal
/// before any work, nothing run) refuses what the command refuses, with the very line it
/// prints, and accepts what it would run.
#[test]
fn the_dry_check_refuses_as_the_command_does() {
    let refused: [&[&str]; 8] = [
        &["simulate", "--spring", "-100"],
        &["simulate", "--speed", "1e300"],
        &["simulate", "--plot", "noext"],
        &["sweep", "--set", "nose.nothing=1,2", "--no-plots"],
        &["law", "--cone", "100", "--depth", "0.01", "--velocity", "3"],
        &["simulate", "--no-such-flag"],
        &["bounce"],
        &[],
    ];
    for args in refused {
        let line = gannet::cli::command_line::check(args.iter().map(Into::into))
            .expect_err(&format!("{args:?} is refused"));
        assert_eq!(fails(args), format!("error: {line}\n"), "{args:?}");
    }
    let accepted: [&[&str]; 3] = [
        &["simulate", "--cone", "45"],
        &["law", "--depth", "0.01", "--velocity", "3"],
        &["fit", "--help"],
    ];
    for args in accepted {
        assert_eq!(
            gannet::cli::command_line::check(args.iter().map(Into::into)),
            Ok(()),
            "{args:?}"
        );
    }
}
