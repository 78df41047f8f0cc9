//! The test body's mount as a second body: does it explain the dip and ring after the peak?
//!
//! `cargo run -p gannet-fit --release --example mount_study -- [DIR] [--window FROM..TO]
//! [--traces OUT]`
//!
//! Fits the rigid 45 degree cone's records (DIR: the authors' `SR45HHH_n.csv` files; by
//! default `$GANNET_DROPS_DIR`) twice over one common window (default -2 ms to 35 ms after
//! contact, the rigid default's longest, so both fits see the same samples): the one-body law on
//! the rigid prototype, and the same law on a body whose nose (cone, bearing and rigid piece)
//! is held on the rear body by a stiff spring and damper, the rig's own mount, whose stiffness
//! and damping are freed beside the law's three parameters. Prints the RMS per drop height, the
//! parameters with their errors, the mount's frequency and the correlations; `--traces OUT`
//! writes each trial's record against both models as `OUT/{one_body,mount}.csv`.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use gannet_core::paper::presets::cone_mass;
use gannet_core::paper::prototypes::{BEARING_MASS, BODY_MASS, RIGID_PIECE_MASS};
use gannet_fit::parameters::{FreeParameter, appendix_a};
use gannet_fit::{Calibration, Experiment, FitOptions, calibrate};

/// The cone's half-angle (degrees).
const BETA_DEG: f64 = 45.0;
/// The fields of the mount: its spring (N/m) and damper (N s/m), with bounds wide enough that
/// neither binds (a steel-and-aluminium mount rings at a few hundred hertz to a few kilohertz).
const MOUNT: [(&str, f64, f64); 2] = [
    ("projectile.stiffness", 2.0e4, 5.0e6),
    ("projectile.damping", 1.0, 2000.0),
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (dir, window, traces) = parse_args()?;
    let rigid =
        format!("projectile.spring = \"rigid\"\nnose.beta_deg = {BETA_DEG}\nwater.rho = 997\n");
    let (m1, m2) = mount_masses()?;
    let mount = format!(
        "projectile.masses = [{m1}, {m2}]\nprojectile.stiffness = 5.0e5\nprojectile.damping = 100.0\nnose.beta_deg = {BETA_DEG}\nwater.rho = 997\n"
    );
    let options = FitOptions {
        window: Some(window),
        ..FitOptions::default()
    };
    let one_body = calibrate(&experiment(&dir, &rigid)?, &options)?;
    let mut free = appendix_a();
    for (field, lo, hi) in MOUNT {
        free.push(FreeParameter::new(field, lo, hi)?);
    }
    let with_mount = FitOptions {
        free: Some(free),
        ..options
    };
    let mounted = calibrate(&experiment(&dir, &mount)?, &with_mount)?;
    print_heights(&one_body, &mounted);
    for (name, fit) in [("one body", &one_body), ("mount", &mounted)] {
        print_fit(name, fit);
    }
    print_mount(&mounted, m1, m2);
    if let Some(out) = traces {
        std::fs::create_dir_all(&out)?;
        write_traces(&one_body, &out.join("one_body.csv"))?;
        write_traces(&mounted, &out.join("mount.csv"))?;
    }
    Ok(())
}

/// The command line: the drops' folder, the common window (s, relative to contact) and the
/// traces' folder.
type Args = (PathBuf, (f64, f64), Option<PathBuf>);

/// Reads [`Args`].
fn parse_args() -> Result<Args, Box<dyn std::error::Error>> {
    let mut dir = std::env::var_os("GANNET_DROPS_DIR").map(PathBuf::from);
    let (mut window, mut traces) = ((-0.002, 0.035), None);
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--window" => {
                let v = it.next().ok_or("--window FROM..TO (s)")?;
                let (lo, hi) = v.split_once("..").ok_or("--window FROM..TO (s)")?;
                window = (lo.parse()?, hi.parse()?);
            }
            "--traces" => traces = Some(it.next().ok_or("--traces OUT")?.into()),
            _ if !arg.starts_with("--") => dir = Some(arg.into()),
            _ => return Err(format!("unknown flag {arg}").into()),
        }
    }
    let dir = dir.ok_or("give the drops' folder (DIR or $GANNET_DROPS_DIR)")?;
    Ok((dir, window, traces))
}

/// The rear body (the sensor's) and the nose the mount holds: the rigid prototype's masses
/// (docs/model.md section 6) split where the rig's mount is, the rigid piece with the nose.
fn mount_masses() -> Result<(f64, f64), Box<dyn std::error::Error>> {
    let nose = cone_mass(BETA_DEG)? + BEARING_MASS + RIGID_PIECE_MASS;
    Ok((BODY_MASS, nose))
}

/// The experiment over every 45 degree CSV record in `dir` on the scenario `base`.
fn experiment(dir: &Path, base: &str) -> Result<Experiment, Box<dyn std::error::Error>> {
    let mut files: Vec<String> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.starts_with("SR45") && n.ends_with(".csv"))
        .collect();
    files.sort();
    let mut text = format!("[base]\n{base}\n[record]\ntime = 0\nforce = 1\nunit = \"g\"\n");
    for f in &files {
        // SR45HHH_n.csv: HHH is the drop height in cm.
        let cm: f64 = f[4..7].parse()?;
        writeln!(
            text,
            "[[trials]]\nfile = {f:?}\n\"entry.height\" = {}",
            cm / 100.0
        )?;
    }
    Ok(Experiment::from_toml(&text, &dir.join("mount_study.toml"))?)
}

/// The RMS residual of each drop height, both fits side by side.
fn print_heights(one_body: &Calibration, mounted: &Calibration) {
    println!("height_m  samples  rms_one_body_g  rms_mount_g");
    let a = one_body.report.rms_by_setting("entry.height");
    let b = mounted.report.rms_by_setting("entry.height");
    for ((h, ra, n), (_, rb, _)) in a.iter().zip(&b) {
        println!("{h:>8}  {n:>7}  {ra:>14.4}  {rb:>11.4}");
    }
    let (ra, rb) = (one_body.report.rms_g, mounted.report.rms_g);
    println!(
        "     all  {:>7}  {ra:>14.4}  {rb:>11.4}",
        one_body.report.samples
    );
}

/// One fit's parameters with their errors and correlations.
fn print_fit(name: &str, fit: &Calibration) {
    let r = &fit.report;
    println!(
        "\n{name}: RMS {:.4} g over {} samples, {} evaluations, {}",
        r.rms_g, r.samples, r.evaluations, r.termination
    );
    for (field, p) in &r.params {
        println!(
            "  {field:<40} {:>12.5e}  se {:>10.3e}  cluster se {:>10.3e}  at bound {}",
            p.value,
            p.stderr.unwrap_or(f64::NAN),
            p.stderr_cluster.unwrap_or(f64::NAN),
            p.at_bound
        );
    }
    for (label, c) in [
        ("classical", &r.correlation),
        ("cluster", &r.correlation_cluster),
    ] {
        println!("  correlation ({label}):");
        for (field, row) in c.fields.iter().zip(&c.matrix) {
            let cells: Vec<String> = row
                .iter()
                .map(|v| format!("{:>7.3}", v.unwrap_or(f64::NAN)))
                .collect();
            println!("    {field:<40} {}", cells.join(" "));
        }
    }
}

/// The mount's frequency in air, `sqrt(k / mu) / 2 pi` with `mu` the two bodies' reduced
/// mass, and its damping ratio `c / (2 sqrt(k mu))`, with errors from the cluster-robust
/// standard errors (the frequency goes as `sqrt(k)`: half the relative error of `k`).
fn print_mount(fit: &Calibration, m1: f64, m2: f64) {
    let p = &fit.report.params;
    let (k, c) = (&p["projectile.stiffness"], &p["projectile.damping"]);
    let mu = m1 * m2 / (m1 + m2);
    let f = (k.value / mu).sqrt() / (2.0 * PI);
    let se = |q: &gannet_fit::report::ParamReport| q.stderr_cluster.unwrap_or(f64::NAN);
    let zeta = c.value / (2.0 * (k.value * mu).sqrt());
    println!(
        "\nmount: {f:.0} +- {:.0} Hz in air (reduced mass {mu:.5} kg), damping ratio {zeta:.3} +- {:.3}",
        0.5 * f * se(k) / k.value,
        zeta * se(c) / c.value
    );
}

/// Every trial's compared samples: `trial,height_m,t_s,data_g,model_g,residual_g`.
fn write_traces(fit: &Calibration, path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let mut out = String::from("trial,height_m,t_s,data_g,model_g,residual_g\n");
    for (i, trial) in fit.report.trials.iter().enumerate() {
        let tr = fit.trace(i, 2)?;
        let h = &trial.settings["entry.height"];
        for k in 0..tr.time_s.len() {
            let (t, d, m, r) = (tr.time_s[k], tr.data_g[k], tr.model_g[k], tr.residual_g[k]);
            writeln!(out, "{},{h},{t:.7},{d:.6},{m:.6},{r:.6}", tr.name)?;
        }
    }
    std::fs::write(path, out)?;
    Ok(())
}
