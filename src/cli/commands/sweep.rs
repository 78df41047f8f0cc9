//! `gannet sweep`: a design sweep run in parallel, one CSV row per run, and the paper's figures.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use gannet_core::scenario::{Engine, ScenarioSpec, SweepRun, SweepSpec};

use crate::cli::flags::{self, field_of};
use crate::figures;
use crate::study::energy::energy_traces;
use crate::study::shard::Shard;
use crate::study::sweep::{self as study, RunResult};

#[derive(Debug, Args)]
pub struct SweepArgs {
    #[arg(
        value_name = "FILE",
        help = "Sweep file (TOML: [base] scenario, [grid] of dotted keys to lists, [[cases]])"
    )]
    pub file: Option<PathBuf>,
    /// Cone half-angles to sweep, degrees, comma-separated (sets nose.beta_deg).
    #[arg(
        long,
        value_name = "DEG,..",
        value_delimiter = ',',
        allow_negative_numbers = true,
        value_parser = flags::number
    )]
    pub cone: Vec<f64>,
    /// Springs to sweep: rigid, firm, soft or N/m, comma-separated (sets projectile.spring).
    #[arg(
        long,
        value_name = "S,..",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub spring: Vec<String>,
    /// Impact speeds to sweep, m/s, comma-separated (sets entry.speed).
    #[arg(
        long,
        value_name = "m/s,..",
        value_delimiter = ',',
        allow_negative_numbers = true,
        value_parser = flags::number
    )]
    pub speed: Vec<f64>,
    /// Any scenario field: --set nose.h_body=0.1,0.25 (repeatable).
    #[arg(long, value_name = "KEY=V,..")]
    pub set: Vec<String>,
    /// Output folder for results.csv and the figures (created; its parent must exist).
    #[arg(long, value_name = "DIR", default_value = "sweep")]
    pub out: PathBuf,
    /// Skip the figures.
    #[arg(long)]
    pub no_plots: bool,
    /// Run only the K-th of N contiguous slices of the runs (for a job array): the shards'
    /// results.csv rows, from 1/N to N/N, are the unsharded rows, each run once.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// Where each case is dropped: 1d (the 1-D model) or rapier (the rapier3d scene, which
    /// takes oblique entries and bending necks); overrides the sweep file's `engine`.
    #[arg(long, value_name = "1d|rapier")]
    pub engine: Option<String>,
}

fn value(s: &str) -> toml::Value {
    let s = s.trim();
    match s.parse::<f64>() {
        Ok(v) => v.into(),
        Err(_) => s.to_string().into(),
    }
}

pub fn spec(a: &SweepArgs) -> Result<SweepSpec> {
    let mut spec = match &a.file {
        Some(f) => {
            let text = crate::output::paths::read_input("sweep FILE", f)?;
            SweepSpec::from_toml_in(&text, f.parent())
                .with_context(|| format!("in {}", f.display()))?
        }
        None => SweepSpec {
            base: toml::Table::try_from(ScenarioSpec::paper_default())?,
            ..Default::default()
        },
    };
    if !a.cone.is_empty() {
        spec.grid.insert(
            field_of("--cone").into(),
            a.cone.iter().map(|&c| c.into()).collect(),
        );
    }
    if !a.spring.is_empty() {
        spec.grid.insert(
            field_of("--spring").into(),
            a.spring.iter().map(|s| s.clone().into()).collect(),
        );
    }
    if !a.speed.is_empty() {
        spec.grid.insert(
            field_of("--speed").into(),
            a.speed.iter().map(|&u| u.into()).collect(),
        );
        if let Some(e) = spec.base.get_mut("entry").and_then(|e| e.as_table_mut()) {
            e.remove("height");
        }
    }
    if let Some(e) = &a.engine {
        // Checked here, so that a bad word is blamed on the flag.
        Engine::parse(e).map_err(|err| anyhow::anyhow!("--engine: {err}"))?;
        spec.engine = Some(e.clone());
    }
    for s in &a.set {
        let Some((k, vs)) = s.split_once('=') else {
            bail!("--set {s:?}: expected KEY=V1,V2,.. such as nose.h_body=0.1,0.25");
        };
        spec.grid
            .insert(k.trim().to_string(), vs.split(',').map(value).collect());
    }
    Ok(spec)
}

/// The sweep and the runs it makes (of its shard), each checked, before any is run or anything
/// written.
pub fn runs(a: &SweepArgs) -> Result<(SweepSpec, Vec<SweepRun>)> {
    let spec = spec(a)?;
    let mut runs = spec.expand()?;
    if let Some(shard) = a.shard {
        runs = shard.take(runs)?;
    }
    Ok((spec, runs))
}

pub fn run(a: &SweepArgs) -> Result<()> {
    let (spec, runs) = runs(a)?;
    crate::output::paths::output_folder("--out", &a.out)?;
    let n = runs.len();
    let t = std::time::Instant::now();
    let results = study::run_all(runs)?;
    let csv = a.out.join("results.csv");
    study::write_csv(&results, &spec.keys(), &csv)?;
    crate::out!(
        "{n} runs in {:.2} s -> {}",
        t.elapsed().as_secs_f64(),
        csv.display()
    );
    if !a.no_plots {
        for f in figures(&results, &a.out)? {
            crate::out!("figure {}", f.display());
        }
    }
    Ok(())
}

/// The sweep's figures into `dir`: Figs. 7 (a-d), 9 and 10 (a, b) over every run, the peaks
/// against each 3-D field the sweep varies, and Fig. 8 over the runs at the highest impact
/// speed, down to the deepest body end.
fn figures(results: &[RunResult], dir: &Path) -> Result<Vec<PathBuf>> {
    let all: Vec<&RunResult> = results.iter().collect();
    let mut written = vec![];
    let f = dir.join("fig7_peaks_vs_omega.png");
    figures::sweep::fig7(&all, &f)?;
    written.push(f);
    let f = dir.join("fig9_impulse_vs_speed.png");
    figures::sweep::fig9(&all, &f)?;
    written.push(f);
    let f = dir.join("fig10_jerk_vs_speed.png");
    figures::sweep::fig10(&all, &f)?;
    written.push(f);
    for q in figures::sweep::varied_three_d(&all) {
        let f = dir.join(format!("peaks_vs_{}.png", q.name));
        figures::sweep::peaks_vs(&all, q, &f)?;
        written.push(f);
    }
    if results.iter().any(|r| r.engine != Engine::OneD) {
        // Fig. 8 reruns each design in the 1-D model for its energy: not the scene's drop.
        crate::out!(
            "no fig8_energy_vs_depth.png: its energy ledger is the 1-D model's, not the rapier scene's"
        );
        return Ok(written);
    }
    let top = results.iter().map(|r| r.metrics.u0).fold(0.0, f64::max);
    let fast: Vec<&RunResult> = results.iter().filter(|r| r.metrics.u0 == top).collect();
    let depth = fast
        .iter()
        .map(|r| {
            let n = r.scenario.projectile.law().nose();
            r.metrics.cone_height + n.body_length
        })
        .fold(0.0, f64::max);
    let f = dir.join("fig8_energy_vs_depth.png");
    let traces = energy_traces(&fast, depth)?;
    figures::sweep::fig8(&fast, &traces, depth, &f)?;
    written.push(f);
    Ok(written)
}
