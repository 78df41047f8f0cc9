//! The default fit of the rigid 45 degree cone's records, printed as fit.json.
//!
//! `cargo run -p gannet-fit --release --example fit45 -- [DIR] [--mat] [--bootstrap N]`
//!
//! DIR holds the authors' `SR45HHH_n.csv` (or, with `--mat`, `SR45HHH.mat`) files; by default
//! `$GANNET_DROPS_DIR`, else `../shared/data/drops` beside the workspace. The experiment is
//! built from the file names (HHH = drop height in cm); the wall time goes to stderr.

use std::path::{Path, PathBuf};
use std::time::Instant;

use gannet_fit::{Experiment, FitOptions, calibrate_with_progress};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mat = args.iter().any(|a| a == "--mat");
    let bootstrap = args
        .iter()
        .position(|a| a == "--bootstrap")
        .and_then(|i| args.get(i + 1))
        .map_or(Ok(0), |n| n.parse())?;
    let dir = args
        .iter()
        .find(|a| !a.starts_with("--") && a.parse::<usize>().is_err())
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("GANNET_DROPS_DIR").map(PathBuf::from))
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data/drops"));
    let text = experiment_text(&dir, mat)?;
    let exp = Experiment::from_toml(&text, &dir.join("fit45.toml"))?;
    let options = FitOptions {
        bootstrap,
        ..FitOptions::default()
    };
    let started = Instant::now();
    let verbose = args.iter().any(|a| a == "--progress");
    let fit = calibrate_with_progress(&exp, &options, &|p| {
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
    println!("{}", fit.report.to_json());
    Ok(())
}

/// An experiment over every 45 degree record in `dir`.
fn experiment_text(dir: &Path, mat: bool) -> Result<String, Box<dyn std::error::Error>> {
    let mut text = String::from(
        "[base]\nprojectile.spring = \"rigid\"\nnose.beta_deg = 45\nwater.rho = 997\n\
         [record]\ntime = 0\nforce = 1\nunit = \"g\"\n",
    );
    let mut names: Vec<String> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.starts_with("SR45") && n.ends_with(if mat { ".mat" } else { ".csv" }))
        .collect();
    names.sort();
    for name in names {
        let height: f64 = name[4..7].parse::<f64>()? / 100.0;
        if mat {
            let bytes = std::fs::read(dir.join(&name))?;
            let file = matfile::MatFile::parse(&bytes[..])?;
            for a in file.arrays() {
                text += &format!(
                    "[[trials]]\nfile = {name:?}\nvariable = {:?}\n\"entry.height\" = {height}\n",
                    a.name()
                );
            }
        } else {
            text += &format!("[[trials]]\nfile = {name:?}\n\"entry.height\" = {height}\n");
        }
    }
    Ok(text)
}
