//! `gannet paper`: the paper's study in one command, written into one folder.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use gannet_core::paper::{self, Claims, Table3Result};
use gannet_core::parameters::{BETA, SPEED};
use gannet_core::presets::{CONE_ANGLES, IMPACT_SPEEDS, Spring};
use gannet_core::scenario::{SPRING_KEY, ScenarioSpec, SweepSpec};

use crate::cli::commands::table;
use crate::figures::{self, style::spring_colour};
use crate::package::{archive, layout::FMI2, library};
use crate::study::energy::energy_traces;
use crate::study::force_time::force_time_cases;
use crate::study::rapier_drop::rapier_drop;
use crate::study::sweep::{self as study, RunResult};

/// `gannet paper`'s flags.
#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Output folder (created; its parent must exist).
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
}

const SPRINGS: [Spring; 3] = [Spring::Rigid, Spring::Firm, Spring::Soft];
/// The cones of the paper's Figs. 7, 9 and 10.
const FIGURE_CONES: [f64; 3] = [45.0, 60.0, 80.0];
/// The cones of the paper's Fig. 8 (energy), the most and the least efficient entries.
const ENERGY_CONES: [f64; 2] = [25.0, 80.0];
/// Fig. 8's impact speed: the paper does not say which; its middle one, the CLI's default. (The
/// energy lost by the 80 deg nose up to S = L_p hardly depends on it: 7.4, 8.3 and 8.9 % rigid
/// at 2.2, 3.1 and 5.4 m/s, 4.0 to 5.5 % sprung.)
const ENERGY_SPEED: f64 = 3.1;
/// Fig. 8's depth range: from the surface until the body is under water (the paper's 0.3 m).
const ENERGY_DEPTH: f64 = 0.3;

/// The paper's study into `a.out`: Table 3, the 90-run study, the figures, the claims, the
/// rapier drop and the FMUs, in that order; the summary on stdout (Table 3 first, as soon as it
/// is computed) and in summary.txt.
pub fn run(a: &PaperArgs) -> Result<()> {
    let out = &a.out;
    crate::output::paths::output_folder("--out", out)?;
    let mut summary = String::new();
    let t0 = std::time::Instant::now();
    let rows = table3(out)?;
    let text = table::text(&rows);
    summary.push_str(&text);
    crate::out!("{text}");
    let results = study_runs(out, &mut summary)?;
    let mut figures = paper_figures(out, &rows, &results)?;
    claims(out, &mut summary)?;
    let rapier = rapier(out)?;
    let _ = writeln!(
        summary,
        "\nrapier3d drop (60 deg, firm, 3.1 m/s, dt = 1e-5 s): {rapier}"
    );
    figures.push(out.join("rapier_drop.png"));
    fmus(out, &mut summary)?;
    let _ = writeln!(summary, "\nFigures:");
    for f in &figures {
        let _ = writeln!(summary, "  {}", f.display());
    }
    let _ = writeln!(summary, "\nTotal {:.2} s.", t0.elapsed().as_secs_f64());
    write(&out.join("summary.txt"), &summary)?;
    crate::output::stdout::print(&summary[text.len()..])
}

/// Table 3 computed, into table3.txt and table3.json.
fn table3(out: &Path) -> Result<Vec<Table3Result>> {
    let rows = paper::table3()?;
    write(&out.join("table3.txt"), &table::text(&rows))?;
    write(
        &out.join("table3.json"),
        &serde_json::to_string_pretty(&rows)?,
    )?;
    Ok(rows)
}

/// The 90-run study: 10 cones x 3 springs x 3 speeds on the paper's prototypes.
fn study_spec() -> Result<SweepSpec> {
    Ok(SweepSpec {
        engine: None,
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
    })
}

/// The 90-run study run, into study.csv; its line of the summary.
fn study_runs(out: &Path, summary: &mut String) -> Result<Vec<RunResult>> {
    let spec = study_spec()?;
    let ts = std::time::Instant::now();
    let results = study::run_all(spec.expand()?)?;
    let study_time = ts.elapsed().as_secs_f64();
    study::write_csv(&results, &spec.keys(), &out.join("study.csv"))?;
    let _ = writeln!(
        summary,
        "\nStudy: {} runs (10 cones x 3 springs x 3 speeds) in {study_time:.3} s -> study.csv",
        results.len()
    );
    Ok(results)
}

/// Figs. 5, 7, 8, 9 and 10 from Table 3 and the study, then the force-time grids; the files.
fn paper_figures(out: &Path, rows: &[Table3Result], results: &[RunResult]) -> Result<Vec<PathBuf>> {
    let mut written = vec![];
    let f = out.join("fig5_cmax_vs_beta.png");
    figures::table3::fig5(rows, &f)?;
    written.push(f);
    let figure_runs: Vec<&RunResult> = results
        .iter()
        .filter(|r| FIGURE_CONES.contains(&r.metrics.beta_deg))
        .collect();
    let f = out.join("fig7_peaks_vs_omega.png");
    figures::sweep::fig7(&figure_runs, &f)?;
    written.push(f);
    let energy_runs: Vec<&RunResult> = results
        .iter()
        .filter(|r| ENERGY_CONES.contains(&r.metrics.beta_deg) && r.metrics.u0 == ENERGY_SPEED)
        .collect();
    let f = out.join("fig8_energy_vs_depth.png");
    let traces = energy_traces(&energy_runs, ENERGY_DEPTH)?;
    figures::sweep::fig8(&energy_runs, &traces, ENERGY_DEPTH, &f)?;
    written.push(f);
    let f = out.join("fig9_impulse_vs_speed.png");
    figures::sweep::fig9(&figure_runs, &f)?;
    written.push(f);
    let f = out.join("fig10_jerk_vs_speed.png");
    figures::sweep::fig10(&figure_runs, &f)?;
    written.push(f);
    written.extend(force_time(out)?);
    Ok(written)
}

/// The claims of sections 5.3 and 6, into claims.json and the summary.
fn claims(out: &Path, summary: &mut String) -> Result<()> {
    let c = paper::claims()?;
    summary.push_str(&claims_text(&c));
    write(&out.join("claims.json"), &serde_json::to_string_pretty(&c)?)
}

/// The claims' lines of the summary, the paper's values in brackets.
fn claims_text(c: &Claims) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "\nClaims at 5.4 m/s (paper in brackets):");
    let _ = writeln!(
        s,
        "  body jerk, 80 deg rigid -> 45 deg rigid: -{:.1} % (~98 %)",
        100.0 * c.jerk_reduction_45_rigid
    );
    let _ = writeln!(
        s,
        "  body jerk, 80 deg rigid -> soft spring:  -{:.1} % (~99 %)",
        100.0 * c.jerk_reduction_80_soft
    );
    let _ = writeln!(
        s,
        "  body jerk, 80 deg rigid -> firm spring:  -{:.1} % (~97 %)",
        100.0 * c.jerk_reduction_80_firm
    );
    let _ = writeln!(
        s,
        "  body peak force, 80 deg, firm / soft spring: -{:.1} % / -{:.1} % (~90 %)",
        100.0 * c.peak_reduction_80_firm,
        100.0 * c.peak_reduction_80_soft
    );
    let _ = writeln!(
        s,
        "  impulse per unit body mass, sprung vs rigid (45, 60, 80 deg): within {:.2} % (~1.5 %)",
        100.0 * c.impulse_per_mass_max_difference
    );
    s
}

/// One drop in rapier3d with the water-entry hook beside the core's, into rapier_drop.png; its
/// line of the summary.
fn rapier(out: &Path) -> Result<String> {
    let d = rapier_drop()?;
    let firm = spring_colour(Some(&Spring::Firm), &[]);
    let path = out.join("rapier_drop.png");
    figures::drop::rapier_vs_core(&d.core, d.rapier, firm, d.t_star_end, &path)?;
    Ok(d.summary)
}

/// The FMUs (FMI 2.0), for fmpy and other FMI tools, into fmu/; their lines of the summary.
fn fmus(out: &Path, summary: &mut String) -> Result<()> {
    let library = library::default_library()?;
    let fmus = archive::package(
        &out.join("fmu"),
        2,
        &FMI2,
        &archive::host_only(&library),
        false,
    )?;
    let _ = writeln!(
        summary,
        "\nFMUs (FMI 2.0, model exchange and co-simulation):"
    );
    for f in &fmus {
        let _ = writeln!(summary, "  {}", f.display());
    }
    Ok(())
}

/// Write a whole text file, the error naming it.
fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

/// The cones of each force-time grid: the sharp ones and the blunt ones, each grid on one t*
/// range that shows the sprung bodies' first peaks.
const FORCE_TIME: [(&str, [f64; 5], f64); 2] = [
    ("10-40deg", [10.0, 12.0, 25.0, 30.0, 40.0], 3.0),
    ("45-80deg", [45.0, 50.0, 60.0, 70.0, 80.0], 10.0),
];

/// Force against time for rigid, firm and soft at every cone and 2.2, 3.1 and 5.4 m/s (Figs. 4
/// and 6): for each group of cones one grid for the body and one for the nose, a row per cone
/// and a column per speed, every panel on the group's t* range.
fn force_time(out: &Path) -> Result<Vec<PathBuf>> {
    let mut written = vec![];
    for (name, cones, t_end) in FORCE_TIME {
        let cases = force_time_cases(&cones, &IMPACT_SPEEDS, &SPRINGS, t_end)?;
        let fb = out.join(format!("force_time_body_{name}.png"));
        let fnose = out.join(format!("force_time_nose_{name}.png"));
        figures::force_time::force_time_grids(&cases, IMPACT_SPEEDS.len(), t_end, &fb, &fnose)?;
        written.extend([fb, fnose]);
    }
    Ok(written)
}
