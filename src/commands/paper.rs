//! `gannet paper`: the paper's study in one command, written into one folder.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use gannet_core::paper;
use gannet_core::parameters::{BETA, SPEED};
use gannet_core::presets::{CONE_ANGLES, IMPACT_SPEEDS, Spring};
use gannet_core::scenario::{SPRING_KEY, ScenarioSpec, SweepSpec};
use rayon::prelude::*;

use crate::commands::table;
use crate::series;
use crate::study::{self, RunResult};
use gannet::plot::{self, Mark, Panel, Series};

#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Output folder.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
}

const SPRINGS: [Spring; 3] = [Spring::Rigid, Spring::Firm, Spring::Soft];
const FIGURE_CONES: [f64; 3] = [45.0, 60.0, 80.0];

pub fn run(a: &PaperArgs) -> Result<()> {
    let out = &a.out;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut summary = String::new();
    let t0 = std::time::Instant::now();

    // Table 3.
    let rows = paper::table3()?;
    let text = table::text(&rows);
    std::fs::write(out.join("table3.txt"), &text)?;
    std::fs::write(
        out.join("table3.json"),
        serde_json::to_string_pretty(&rows)?,
    )?;
    summary.push_str(&text);
    println!("{text}");

    // The 90-run study: 10 cones x 3 springs x 3 speeds.
    let study_spec = SweepSpec {
        base: toml::Table::try_from(ScenarioSpec::paper_default())?,
        grid: [
            (
                BETA.key.to_string(),
                CONE_ANGLES.iter().map(|&c| c.into()).collect(),
            ),
            (
                SPRING_KEY.to_string(),
                SPRINGS.iter().map(|s| s.label().into()).collect(),
            ),
            (
                SPEED.key.to_string(),
                IMPACT_SPEEDS.iter().map(|&u| u.into()).collect(),
            ),
        ]
        .into_iter()
        .collect(),
        cases: vec![],
    };
    let ts = std::time::Instant::now();
    let results = study::run_all(study_spec.expand()?)?;
    let study_time = ts.elapsed().as_secs_f64();
    study::write_csv(&results, &out.join("study.csv"))?;
    let _ = writeln!(
        summary,
        "\nStudy: {} runs (10 cones x 3 springs x 3 speeds) in {study_time:.3} s -> study.csv",
        results.len()
    );

    let figure_runs: Vec<RunResult> = results
        .iter()
        .filter(|r| FIGURE_CONES.contains(&r.metrics.beta_deg))
        .cloned()
        .collect();
    let mut figures = study::figures(&figure_runs, out)?;
    figures.extend(force_time(out)?);

    // The claims of sections 5.3 and 6.
    let c = paper::claims()?;
    let _ = writeln!(summary, "\nClaims at 5.4 m/s (paper in brackets):");
    let _ = writeln!(
        summary,
        "  body jerk, 80 deg rigid -> 45 deg rigid: -{:.1} % (~98 %)",
        100.0 * c.jerk_reduction_45_rigid
    );
    let _ = writeln!(
        summary,
        "  body jerk, 80 deg rigid -> soft spring:  -{:.1} % (~99 %)",
        100.0 * c.jerk_reduction_80_soft
    );
    let _ = writeln!(
        summary,
        "  body jerk, 80 deg rigid -> firm spring:  -{:.1} % (~97 %)",
        100.0 * c.jerk_reduction_80_firm
    );
    let _ = writeln!(
        summary,
        "  body peak force, 80 deg, firm / soft spring: -{:.1} % / -{:.1} % (~90 %)",
        100.0 * c.peak_reduction_80_firm,
        100.0 * c.peak_reduction_80_soft
    );
    let _ = writeln!(
        summary,
        "  impulse per unit body mass, sprung vs rigid (45, 60, 80 deg): within {:.2} % (~1.5 %)",
        100.0 * c.impulse_per_mass_max_difference
    );
    std::fs::write(out.join("claims.json"), serde_json::to_string_pretty(&c)?)?;

    // One drop in rapier3d with the water-entry hook, beside the core's.
    let rapier = rapier_drop(out)?;
    let _ = writeln!(
        summary,
        "\nrapier3d drop (60 deg, firm, 3.1 m/s, dt = 1e-5 s): {rapier}"
    );
    figures.push(out.join("rapier_drop.png"));

    // The FMUs, for fmpy and other FMI tools.
    let fmus =
        crate::fmu_package::package(&out.join("fmu"), 2, &crate::fmu_package::default_library()?)?;
    let _ = writeln!(
        summary,
        "\nFMUs (FMI 2.0, model exchange and co-simulation):"
    );
    for f in &fmus {
        let _ = writeln!(summary, "  {}", f.display());
    }
    let _ = writeln!(summary, "\nFigures:");
    for f in &figures {
        let _ = writeln!(summary, "  {}", f.display());
    }
    let _ = writeln!(summary, "\nTotal {:.2} s.", t0.elapsed().as_secs_f64());
    std::fs::write(out.join("summary.txt"), &summary)?;
    print!("{}", &summary[text.len()..]);
    Ok(())
}

/// The paper's 60 deg firm prototype at 3.1 m/s in rapier, its C_body against the core's.
fn rapier_drop(out: &Path) -> Result<String> {
    let (beta, u0) = (60.0, 3.1);
    let chain =
        gannet_core::presets::prototype(beta, Spring::Firm, gannet_core::presets::PAPER_DAMPING)?;
    let builder = gannet_rapier::prelude::SegmentedProjectileBuilder::paper(beta, Spring::Firm)?;
    let r = gannet_rapier::drop::vertical_drop(builder, beta, &chain.masses, u0, 1e-5, 0.05)?;
    let h = gannet_core::nose::Nose::paper(beta).cone_height();
    let mut spec = ScenarioSpec::prototype(beta, Spring::Firm, u0);
    spec.run.duration = 0.05;
    spec.run.output_interval = 1e-5;
    let sc = spec.build()?;
    let ts = series::record(&sc, sc.output_interval)?;
    let panel = Panel {
        title: "rapier3d + hook vs core: 60 deg, firm, 3.1 m/s".into(),
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "C_body (-)".into(),
        series: vec![
            Series {
                label: "core (Dormand-Prince, events)".into(),
                points: ts.xy("t_star", "C_body"),
                mark: Mark::Line,
                colour: 0,
            },
            Series {
                label: "rapier3d-f64, dt = 1e-5 s".into(),
                points: r.samples.iter().map(|s| (s.t * u0 / h, s.c_body)).collect(),
                mark: Mark::Line,
                colour: 1,
            },
        ],
        ..Default::default()
    };
    plot::draw(&out.join("rapier_drop.png"), &[panel], 1, 1)?;
    let m = &ts.metrics;
    let dev = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) => format!("{:+.2} %", 100.0 * (a - b) / b),
        _ => "-".into(),
    };
    Ok(format!(
        "C_max body {:.4} ({} from the core), t*_max {:.4} ({})",
        r.c_max_body.unwrap_or(f64::NAN),
        dev(r.c_max_body, m.c_max_body),
        r.t_star_max_body.unwrap_or(f64::NAN),
        dev(r.t_star_max_body, m.t_star_max_body)
    ))
}

/// Force against time for rigid/firm/soft at 45/60/80 deg and 2.2/3.1/5.4 m/s (Figs. 4 and 6):
/// one 3 x 3 grid for the body, one for the nose.
fn force_time(out: &Path) -> Result<Vec<PathBuf>> {
    let cases: Vec<(f64, f64)> = FIGURE_CONES
        .iter()
        .flat_map(|&b| IMPACT_SPEEDS.iter().map(move |&u| (b, u)))
        .collect();
    let panels: Result<Vec<(Panel, Panel)>> = cases
        .par_iter()
        .map(|&(beta, u)| {
            let mut body = Panel {
                title: format!("body, beta = {beta} deg, U0 = {u} m/s"),
                x_label: "t* = t U0 / h (-)".into(),
                y_label: "C_body (-)".into(),
                ..Default::default()
            };
            let mut nose = Panel {
                title: format!("nose, beta = {beta} deg, U0 = {u} m/s"),
                y_label: "C_nose (-)".into(),
                ..body.clone()
            };
            for (ci, spring) in SPRINGS.iter().enumerate() {
                let h = gannet_core::nose::Nose::paper(beta).cone_height();
                let duration = (12.0 * h / u).min(0.1);
                let mut spec = ScenarioSpec::prototype(beta, *spring, u);
                spec.run.duration = duration;
                spec.run.output_interval = h / u / 100.0;
                let sc = spec.build()?;
                let ts = series::record(&sc, sc.output_interval)?;
                let label = spring.label();
                body.series.push(Series {
                    label: label.clone(),
                    points: ts.xy("t_star", "C_body"),
                    mark: Mark::Line,
                    colour: ci,
                });
                nose.series.push(Series {
                    label,
                    points: ts.xy("t_star", "C_nose"),
                    mark: Mark::Line,
                    colour: ci,
                });
            }
            Ok((body, nose))
        })
        .collect();
    let (body, nose): (Vec<Panel>, Vec<Panel>) = panels?.into_iter().unzip();
    let fb = out.join("force_time_body.png");
    let fnose = out.join("force_time_nose.png");
    plot::draw(&fb, &body, 3, 3)?;
    plot::draw(&fnose, &nose, 3, 3)?;
    Ok(vec![fb, fnose])
}
