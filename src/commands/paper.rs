//! `gannet paper`: the paper's study in one command, written into one folder.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use gannet_core::metrics::PeakKind;
use gannet_core::observe::projectile::{C_BODY, C_NOSE, T_STAR};
use gannet_core::paper::{self, PaperValue, Table3Result};
use gannet_core::parameters::{BETA, SPEED};
use gannet_core::presets::{CONE_ANGLES, IMPACT_SPEEDS, Spring};
use gannet_core::scenario::{SPRING_KEY, ScenarioSpec, SweepSpec};
use rayon::prelude::*;

use crate::commands::table;
use crate::series;
use crate::study::{self, RunResult};
use gannet::plot::{self, Colour, Dash, LegendEntry, Look, Marker, Panel, Series, Shape};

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

pub fn run(a: &PaperArgs) -> Result<()> {
    let out = &a.out;
    gannet::paths::output_folder("--out", out)?;
    let mut summary = String::new();
    let t0 = std::time::Instant::now();

    // Table 3.
    let rows = paper::table3()?;
    let text = table::text(&rows);
    write(&out.join("table3.txt"), &text)?;
    write(
        &out.join("table3.json"),
        &serde_json::to_string_pretty(&rows)?,
    )?;
    summary.push_str(&text);
    crate::out!("{text}");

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

    let mut figures = vec![];
    let f = out.join("fig5_cmax_vs_beta.png");
    fig5(&rows, &f)?;
    figures.push(f);
    let figure_runs: Vec<&RunResult> = results
        .iter()
        .filter(|r| FIGURE_CONES.contains(&r.metrics.beta_deg))
        .collect();
    let f = out.join("fig7_peaks_vs_omega.png");
    study::fig7(&figure_runs, &f)?;
    figures.push(f);
    let energy_runs: Vec<&RunResult> = results
        .iter()
        .filter(|r| ENERGY_CONES.contains(&r.metrics.beta_deg) && r.metrics.u0 == ENERGY_SPEED)
        .collect();
    let f = out.join("fig8_energy_vs_depth.png");
    study::fig8(&energy_runs, ENERGY_DEPTH, &f)?;
    figures.push(f);
    let f = out.join("fig9_impulse_vs_speed.png");
    study::fig9(&figure_runs, &f)?;
    figures.push(f);
    let f = out.join("fig10_jerk_vs_speed.png");
    study::fig10(&figure_runs, &f)?;
    figures.push(f);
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
    write(&out.join("claims.json"), &serde_json::to_string_pretty(&c)?)?;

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
    write(&out.join("summary.txt"), &summary)?;
    crate::stdout::print(&summary[text.len()..])
}

/// Write a whole text file, the error naming it.
fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

/// Fig. 5: C_max (a) and t*_max (b) against the cone angle: this model (rigid, 2.2 m/s, marked
/// by how each value was found), the paper's model column (filled where it is a peak, hollow
/// where it is a transition value) and the experiment with its standard deviation.
fn fig5(rows: &[Table3Result], path: &Path) -> Result<()> {
    let ours = Colour::Palette(0);
    let kind_marker = |k: PeakKind| match k {
        PeakKind::LocalMaximum => Marker {
            shape: Shape::Circle,
            filled: true,
        },
        _ => Marker {
            shape: Shape::Circle,
            filled: false,
        },
    };
    let paper_marker = |v: PaperValue| Marker {
        shape: Shape::Square,
        filled: v == PaperValue::Peak,
    };
    let experiment = Marker {
        shape: Shape::Triangle,
        filled: true,
    };
    let mut legend = vec![LegendEntry::new(
        format!("this model, rigid, {} m/s", paper::TABLE3_SPEED),
        Look::line(ours),
    )];
    // Only the kinds some point is of, in words (the text and JSON keep the code names).
    let in_words = |k: PeakKind| match k {
        PeakKind::LocalMaximum => "first local maximum",
        PeakKind::AtPeakDepth => "value at S = L_p",
        PeakKind::NotReached => "not reached",
    };
    for k in [PeakKind::LocalMaximum, PeakKind::AtPeakDepth] {
        if rows.iter().any(|r| r.peak_kind == k) {
            legend.push(LegendEntry::new(
                format!("  {}", in_words(k)),
                Look::points(ours, kind_marker(k)),
            ));
        }
    }
    for v in [PaperValue::Peak, PaperValue::Transition] {
        legend.push(LegendEntry::new(
            format!("paper's model: {}", v.name()),
            Look::points(Colour::Black, paper_marker(v)),
        ));
    }
    legend.push(LegendEntry::new(
        "experiment (mean, sd)",
        Look::points(Colour::Grey, experiment),
    ));
    type Get = fn(&Table3Result) -> f64;
    type Paper = fn(&paper::Table3Row) -> (f64, Option<(f64, f64)>);
    let panel = |title: &str, y: &str, log: bool, get: Get, from_paper: Paper| {
        let mut series = vec![Series::new(
            "",
            rows.iter().map(|r| (r.beta_deg, get(r))).collect(),
            Look::line(ours),
        )];
        for k in [PeakKind::LocalMaximum, PeakKind::AtPeakDepth] {
            series.push(Series::new(
                "",
                rows.iter()
                    .filter(|r| r.peak_kind == k)
                    .map(|r| (r.beta_deg, get(r)))
                    .collect(),
                Look::points(ours, kind_marker(k)),
            ));
        }
        for v in [PaperValue::Peak, PaperValue::Transition] {
            series.push(Series::new(
                "",
                paper::TABLE3
                    .iter()
                    .filter(|t| paper::paper_value(t.beta_deg) == v)
                    .map(|t| (t.beta_deg, from_paper(t).0))
                    .collect(),
                Look::points(Colour::Black, paper_marker(v)),
            ));
        }
        let measured: Vec<(f64, (f64, f64))> = paper::TABLE3
            .iter()
            .filter_map(|t| Some((t.beta_deg, from_paper(t).1?)))
            .collect();
        series.push(Series {
            label: String::new(),
            points: measured.iter().map(|&(b, (m, _))| (b, m)).collect(),
            look: Look::points(Colour::Grey, experiment),
            y_err: measured.iter().map(|&(_, (_, sd))| sd).collect(),
        });
        Panel {
            title: format!("{title} (Fig. 5, Table 3)"),
            x_label: "cone half-angle beta (deg)".into(),
            y_label: y.into(),
            series,
            x_range: Some((5.0, 85.0)),
            log_y: log,
            legend: legend.clone(),
            ..Default::default()
        }
    };
    let panels = [
        panel(
            "a) peak force coefficient",
            "C_max (-)",
            true,
            |r| r.c_max,
            |t| (t.c_max_model, t.c_max_experiment),
        ),
        panel(
            "b) time of the peak",
            "t*_max (-)",
            false,
            |r| r.t_star_max,
            |t| (t.t_star_model, t.t_star_experiment),
        ),
    ];
    plot::draw(path, &panels, 1, 2)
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
    let sc = spec.build()?;
    let (t_star, c_body) = (T_STAR.quantity.name, C_BODY.quantity.name);
    let ts = series::record(&sc, 1e-5, &[t_star, c_body])?;
    let firm = study::spring_colour(Some(&Spring::Firm), &[]);
    let panel = Panel {
        title: "rapier3d + hook vs core: 60 deg, firm, 3.1 m/s".into(),
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "C_body (-)".into(),
        series: vec![
            Series::new(
                "core (Dormand-Prince, events)",
                ts.xy(t_star, c_body),
                Look::line(firm),
            ),
            Series::new(
                "rapier3d-f64, dt = 1e-5 s",
                r.samples.iter().map(|s| (s.t * u0 / h, s.c_body)).collect(),
                Look::dashed(Colour::Black, Dash::Dashed),
            ),
        ],
        x_range: Some((0.0, 0.05 * u0 / h)),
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
        let cases: Vec<(f64, f64)> = cones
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
                    x_range: Some((0.0, t_end)),
                    ..Default::default()
                };
                let mut nose = Panel {
                    title: format!("nose, beta = {beta} deg, U0 = {u} m/s"),
                    y_label: "C_nose (-)".into(),
                    ..body.clone()
                };
                for spring in SPRINGS {
                    let h = gannet_core::nose::Nose::paper(beta).cone_height();
                    let mut spec = ScenarioSpec::prototype(beta, spring, u);
                    spec.run.duration = t_end * h / u;
                    let sc = spec.build()?;
                    let (t_star, c_body, c_nose) = (
                        T_STAR.quantity.name,
                        C_BODY.quantity.name,
                        C_NOSE.quantity.name,
                    );
                    let ts = series::record(&sc, h / u / 200.0, &[t_star, c_body, c_nose])?;
                    let look = Look::line(study::spring_colour(Some(&spring), &[]));
                    body.series
                        .push(Series::new(spring.label(), ts.xy(t_star, c_body), look));
                    nose.series
                        .push(Series::new(spring.label(), ts.xy(t_star, c_nose), look));
                }
                Ok((body, nose))
            })
            .collect();
        let (body, nose): (Vec<Panel>, Vec<Panel>) = panels?.into_iter().unzip();
        let fb = out.join(format!("force_time_body_{name}.png"));
        let fnose = out.join(format!("force_time_nose_{name}.png"));
        plot::draw(&fb, &body, cones.len(), IMPACT_SPEEDS.len())?;
        plot::draw(&fnose, &nose, cones.len(), IMPACT_SPEEDS.len())?;
        written.extend([fb, fnose]);
    }
    Ok(written)
}
