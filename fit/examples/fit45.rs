//! The default fit of the rigid 45 degree cone's records, printed as fit.json.
//!
//! `cargo run -p gannet-fit --release --example fit45 -- [DIR] [--mat] [--progress]
//! [--bootstrap N] [--vary F=LO..HI]... [--fix F=V]... [--base TOML] [--window FROM..TO]
//! [--no-fit] [--fit-bias] [--out OUT]`
//!
//! DIR holds the authors' `SR45HHH_n.csv` (or, with `--mat`, `SR45HHH.mat`) files; by default
//! `$GANNET_DROPS_DIR`, else `../shared/data/drops` beside the workspace. The experiment is
//! built from the file names (HHH = drop height in cm) over the base `--base` (TOML of the
//! `[base]` table; the rigid 45 degree prototype in water of 997 kg/m3 by default). The
//! summary line and the wall time go to stderr.

use std::path::{Path, PathBuf};
use std::time::Instant;

use gannet_fit::parameters::{FreeParameter, parse_fixed};
use gannet_fit::{Experiment, FitOptions, calibrate_with_progress};

const BASE: &str = "projectile.spring = \"rigid\"\nnose.beta_deg = 45\nwater.rho = 997\n";

/// The command line.
#[derive(Default)]
struct Args {
    dir: Option<PathBuf>,
    mat: bool,
    progress: bool,
    base: Option<String>,
    out: Option<PathBuf>,
    options: FitOptions,
}

fn parse_args() -> Result<Args, Box<dyn std::error::Error>> {
    let mut a = Args::default();
    let mut free: Vec<FreeParameter> = vec![];
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = || it.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--mat" => a.mat = true,
            "--progress" => a.progress = true,
            "--no-fit" => a.options.fit_law = false,
            "--fit-bias" => a.options.fit_bias = true,
            "--bootstrap" => a.options.bootstrap = value()?.parse()?,
            "--vary" => free.push(FreeParameter::parse(&value()?)?),
            "--fix" => a.options.fixed.push(parse_fixed(&value()?)?),
            "--base" => a.base = Some(value()?),
            "--window" => {
                let v = value()?;
                let (lo, hi) = v.split_once("..").ok_or("--window FROM..TO (s)")?;
                a.options.window = Some((lo.parse()?, hi.parse()?));
            }
            "--out" => a.out = Some(value()?.into()),
            _ if !arg.starts_with("--") => a.dir = Some(arg.into()),
            _ => return Err(format!("unknown flag {arg}").into()),
        }
    }
    if !free.is_empty() {
        a.options.free = Some(free);
    }
    Ok(a)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = parse_args()?;
    let dir = args
        .dir
        .clone()
        .or_else(|| std::env::var_os("GANNET_DROPS_DIR").map(PathBuf::from))
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data/drops"));
    let base = args.base.as_deref().unwrap_or(BASE);
    let text = experiment_text(&dir, base, args.mat)?;
    let exp = Experiment::from_toml(&text, &dir.join("fit45.toml"))?;
    let started = Instant::now();
    let verbose = args.progress;
    let fit = calibrate_with_progress(&exp, &args.options, &|p| {
        if verbose {
            eprintln!(
                "evaluation {}: {} runs, RMS {:.5} g",
                p.evaluations, p.runs, p.rms_g
            );
        }
    })?;
    eprintln!(
        "{} trials, {} samples: RMS {:.4} g, {} evaluations ({} runs), {:.3} s wall on {} threads",
        fit.report.trials.len(),
        fit.report.samples,
        fit.report.rms_g,
        fit.report.evaluations,
        fit.report.runs,
        started.elapsed().as_secs_f64(),
        rayon::current_num_threads()
    );
    if let Some(out) = &args.out {
        fit.write(out)?;
    }
    println!("{}", fit.report.to_json());
    Ok(())
}

/// An experiment over every 45 degree record in `dir`.
fn experiment_text(
    dir: &Path,
    base: &str,
    mat: bool,
) -> Result<String, Box<dyn std::error::Error>> {
    let mut text = format!("[base]\n{base}\n[record]\ntime = 0\nforce = 1\nunit = \"g\"\n");
    let mut names: Vec<String> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.starts_with("SR45") && n.ends_with(if mat { ".mat" } else { ".csv" }))
        .collect();
    names.sort();
    for name in names {
        let height: f64 = name[4..7].parse::<f64>()? / 100.0;
        let variables = if mat {
            let bytes = std::fs::read(dir.join(&name))?;
            let file = matfile::MatFile::parse(&bytes[..])?;
            file.arrays()
                .iter()
                .map(|a| Some(a.name().to_string()))
                .collect()
        } else {
            vec![None]
        };
        for v in variables {
            let var = v.map_or(String::new(), |v| format!("variable = {v:?}\n"));
            text += &format!("[[trials]]\nfile = {name:?}\n{var}\"entry.height\" = {height}\n");
        }
    }
    Ok(text)
}
