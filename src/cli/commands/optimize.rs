//! `gannet optimize`: minimise a metric of a drop over scenario fields within bounds.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use anyhow::{Context, Result, bail};
use clap::Args;
use gannet_core::observe::projectile::{C_BODY, T_STAR};
use gannet_core::presets::Spring;
use gannet_core::scenario::ScenarioSpec;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::figures::{
    self,
    plot::{Colour, Dash, Look},
    search::{Curve, Search, SearchHistory},
};
use crate::study::optimizer::{
    Aggregate, Constraint, Evaluation, Problem, Variable, metric, minimise,
};
use crate::study::series;

/// `gannet optimize`'s flags.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// The base design (a scenario file); the varied fields are set on it.
    #[arg(long, value_name = "FILE")]
    pub scenario: PathBuf,
    /// A field and its bounds, FIELD=LO..HI (repeatable): projectile.stiffness=2000..30000.
    #[arg(long, value_name = "FIELD=LO..HI", required = true)]
    pub vary: Vec<String>,
    /// The metric to minimise (a name of `simulate --json`, e.g. c_global_max_body).
    #[arg(long, value_name = "METRIC")]
    pub minimize: String,
    /// A bound on another metric, "METRIC<=VALUE" or "METRIC>=VALUE" (repeatable).
    #[arg(long = "subject-to", value_name = "METRIC<=VALUE")]
    pub subject_to: Vec<String>,
    /// Impact speeds (m/s) the design must do well at, comma-separated [default: the scenario's].
    #[arg(long, value_name = "m/s,..", value_delimiter = ',')]
    pub speeds: Vec<f64>,
    /// How the speeds combine in the objective (constraints hold at every speed).
    #[arg(long, value_enum, default_value_t = Aggregate::Worst)]
    pub aggregate: Aggregate,
    /// Designs to try at most: this counts designs, not drops. Each design is one drop per speed
    /// of --speeds, so the drops run (the JSON's `evaluations`) are up to DESIGNS times the number of
    /// speeds; the JSON's `designs` counts the designs tried.
    #[arg(long, value_name = "DESIGNS", default_value_t = 200)]
    pub max_evaluations: usize,
    /// Folder for best.toml, history.csv and the plots.
    #[arg(long, value_name = "DIR", default_value = "optimize")]
    pub out: PathBuf,
    /// Print one JSON object instead of text: best, objective, metrics, evaluations (the drops
    /// run), designs (the designs tried), feasible and scenario.
    #[arg(long)]
    pub json: bool,
}

fn problem(a: &OptimizeArgs, bar: ProgressBar) -> Result<Problem> {
    let text = crate::output::paths::read_input("--scenario", &a.scenario)?;
    // Parsed once through the checked reader, so that its errors name the file.
    let dir = a.scenario.parent();
    ScenarioSpec::from_toml_in(&text, dir)
        .with_context(|| format!("in {}", a.scenario.display()))?;
    let mut base: toml::Table = toml::from_str(&text)?;
    // The designs are built from the table without its file: a fit table it names, inline.
    gannet_core::scenario::fit_table::inline_fit_table(&mut base, dir)
        .with_context(|| format!("in {}", a.scenario.display()))?;
    for &u in &a.speeds {
        gannet_core::parameters::SPEED
            .check(u)
            .context("--speeds")?;
    }
    if !(1..=100_000).contains(&a.max_evaluations) {
        bail!(
            "--max-evaluations {}: allowed 1..=100000",
            a.max_evaluations
        );
    }
    let p = Problem {
        base,
        variables: a
            .vary
            .iter()
            .map(|s| Variable::parse(s))
            .collect::<Result<_>>()?,
        objective: metric(&a.minimize).context("--minimize")?,
        constraints: a
            .subject_to
            .iter()
            .map(|s| Constraint::parse(s))
            .collect::<Result<_>>()?,
        speeds: a.speeds.clone(),
        aggregate: a.aggregate,
        history: Mutex::new(vec![]),
        max_evaluations: a.max_evaluations,
        on_evaluation: Box::new(move || bar.inc(1)),
    };
    check_base(&p, &a.scenario)?;
    p.check()?;
    Ok(p)
}

/// The base design, its varied fields at their midpoints, must have an entry (or `--speeds`
/// give one) before any bound is tried: reported as the scenario file's, not a `--vary`'s.
fn check_base(p: &Problem, file: &Path) -> Result<()> {
    let mid: Vec<f64> = p.variables.iter().map(|v| 0.5 * (v.lo + v.hi)).collect();
    // A field that cannot be set is the --vary's, which p.check reports.
    let Ok(spec) = p.scenario(&mid, p.speeds.first().copied()) else {
        return Ok(());
    };
    if spec.entry.speed.is_none() && spec.entry.height.is_none() {
        bail!(
            "{}: the base design has no impact speed: give one in the file (`[entry]` with \
             `speed = 5.4`, m/s, or `height = ...`, m) or the speeds to optimise over \
             (`--speeds 2.2,3.1,5.4`)",
            file.display()
        );
    }
    // Its other problems are a varied field's (p.check names the --vary) or the file's, which
    // the checked reader has already reported.
    Ok(())
}

/// best.toml's text: the best design, with an entry that runs. When the base has none, the
/// speed of `--speeds` where the objective is worst; a comment names the speeds optimised over.
fn best_toml(p: &Problem, best: &Evaluation, spec: &mut ScenarioSpec) -> Result<String> {
    if p.speeds.is_empty() {
        return Ok(toml::to_string(spec)?);
    }
    let list = p
        .speeds
        .iter()
        .map(|u| gannet_core::quantity::number(*u))
        .collect::<Vec<_>>()
        .join(", ");
    let how = match p.aggregate {
        Aggregate::Worst => "its worst case",
        Aggregate::Mean => "their mean",
    };
    let mut comment = format!("# Optimised over --speeds {list} m/s ({how}).\n");
    if spec.entry.speed.is_none() && spec.entry.height.is_none() {
        let f =
            |m: &gannet_core::metrics::Metrics| (p.objective.value)(m).unwrap_or(f64::NEG_INFINITY);
        let worst = (0..best.metrics.len().min(p.speeds.len()))
            .max_by(|&i, &j| f(&best.metrics[i]).total_cmp(&f(&best.metrics[j])))
            .unwrap_or(0);
        let u = p.speeds[worst];
        // Only the speed or height: the entry's other fields (a tilt) stay.
        spec.entry.speed = Some(u);
        spec.entry.height = None;
        comment.push_str(&format!(
            "# The entry is the speed where the objective is worst, {} m/s; give another to run\n\
             # the design at it.\n",
            gannet_core::quantity::number(u)
        ));
    } else {
        comment.push_str("# The entry is the base scenario's.\n");
    }
    let text = toml::to_string(spec)?;
    Ok(match text.find("[entry]") {
        Some(i) if i == 0 || text[..i].ends_with('\n') => {
            format!("{}{comment}{}", &text[..i], &text[i..])
        }
        _ => format!("{comment}{text}"),
    })
}

/// Search the designs; write best.toml, history.csv and the plots; print the best design (text
/// or JSON).
pub fn run(a: &OptimizeArgs) -> Result<()> {
    let bar = progress_bar(a.max_evaluations);
    let p = problem(a, bar.clone())?;
    // The output folder is checked (and made) before the search, not after it.
    crate::output::paths::output_folder("--out", &a.out)?;
    let restarts = minimise(&p)?;
    bar.finish_and_clear();
    let best = p.best().context("no design could be evaluated")?;
    let best_file = a.out.join("best.toml");
    let mut best_spec = p.scenario(&best.values, None)?;
    std::fs::write(&best_file, best_toml(&p, &best, &mut best_spec)?)
        .with_context(|| format!("writing {}", best_file.display()))?;
    write_history(&p, &a.out.join("history.csv"))?;
    draw(&p, &best_spec, &a.out)?;
    let neck = neck_plots(&p, &best_spec, &a.out)?;
    if a.json {
        return print_json(&p, &best, &best_file, restarts);
    }
    print_text(&p, &best, &a.out, &neck, restarts)
}

/// A bar of the designs tried, drawn on stderr when it is a terminal.
fn progress_bar(designs: usize) -> ProgressBar {
    let bar = ProgressBar::new(designs as u64);
    if std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} designs, {elapsed} elapsed")
                .expect("a valid template"),
        );
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar
}

/// `--json`: the best design, its objective, the metrics where it is worst, the drops and the
/// designs counted, whether it is feasible, and its file.
fn print_json(p: &Problem, best: &Evaluation, best_file: &Path, restarts: usize) -> Result<()> {
    let worst = worst_metrics(p, best);
    let mut bestv = serde_json::Map::new();
    for (v, x) in p.variables.iter().zip(&best.values) {
        bestv.insert(v.field.clone(), (*x).into());
    }
    let out = serde_json::json!({
        "best": bestv,
        "objective": best.objective,
        "metrics": serde_json::to_value(worst)?,
        "evaluations": p.evaluations() * p.speeds.len().max(1),
        "designs": p.evaluations(),
        "restarts": restarts,
        "feasible": best.feasible,
        "scenario": best_file,
    });
    crate::out!("{}", serde_json::to_string(&out)?);
    Ok(())
}

/// The best design as text: the objective and the counts, each varied field, each constrained
/// metric against its bound, and the files written into `out`.
fn print_text(
    p: &Problem,
    best: &Evaluation,
    out: &Path,
    neck: &[PathBuf],
    restarts: usize,
) -> Result<()> {
    crate::out!(
        "{} = {} ({} designs, {} drops, {restarts} restarts){}",
        p.objective.quantity.name,
        best.objective.map_or("-".into(), |v| format!("{v:.6}")),
        p.evaluations(),
        p.evaluations() * p.speeds.len().max(1),
        if best.feasible {
            ""
        } else {
            ": NO design met the constraints; the least violating is shown"
        }
    );
    for (v, x) in p.variables.iter().zip(&best.values) {
        crate::out!("  {} = {x:.6}", v.field);
    }
    for (c, v) in p.constraints.iter().zip(&best.constrained) {
        crate::out!(
            "  {} = {} ({} {})",
            c.metric.quantity.name,
            v.map_or("-".into(), |v| format!("{v:.6}")),
            if c.at_most { "<=" } else { ">=" },
            c.bound
        );
    }
    crate::out!(
        "wrote {}, {}, {}",
        out.join("best.toml").display(),
        out.join("history.csv").display(),
        out.join("optimize.png").display()
    );
    for f in neck {
        crate::out!("wrote {}", f.display());
    }
    Ok(())
}

/// The metrics of the speed where the objective is worst.
fn worst_metrics<'a>(
    p: &Problem,
    best: &'a Evaluation,
) -> Option<&'a gannet_core::metrics::Metrics> {
    best.metrics.iter().max_by(|a, b| {
        let f = |m| (p.objective.value)(m).unwrap_or(f64::NEG_INFINITY);
        f(a).total_cmp(&f(b))
    })
}

fn write_history(p: &Problem, path: &Path) -> Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
    let mut head = vec!["evaluation".to_string()];
    head.extend(p.variables.iter().map(|v| v.field.clone()));
    let q = &p.objective.quantity;
    head.push(format!("{} [{}]", q.name, q.unit));
    head.extend(
        p.constraints
            .iter()
            .map(|c| format!("{} [{}]", c.metric.quantity.name, c.metric.quantity.unit)),
    );
    head.push("feasible".into());
    w.write_record(&head)?;
    let h = p.history.lock().unwrap_or_else(|e| e.into_inner());
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.9e}"));
    for (i, e) in h.iter().enumerate() {
        let mut row = vec![(i + 1).to_string()];
        row.extend(e.values.iter().map(|x| format!("{x:.9e}")));
        row.push(opt(e.objective));
        row.extend(e.constrained.iter().map(|v| opt(*v)));
        row.push(e.feasible.to_string());
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}

/// The objective against the evaluations, and the best design's C_body(t*) against the rigid
/// projectile and the paper's firm spring on the same nose, into optimize.png.
fn draw(p: &Problem, best: &ScenarioSpec, out: &Path) -> Result<()> {
    let history = search_history(p);
    let speed = p.speeds.first().copied();
    let beta = best.beta_deg()?;
    let curves = comparison_curves(best, speed)?;
    let search = Search {
        objective: &p.objective.quantity,
        history,
        beta,
        speed,
        curves,
    };
    figures::search::draw(&search, &out.join("optimize.png"))
}

/// Every design tried, `(evaluation, objective)`: the feasible ones, the others, and the best
/// feasible objective so far.
fn search_history(p: &Problem) -> SearchHistory {
    let h = p.history.lock().unwrap_or_else(|e| e.into_inner());
    let mut so_far = f64::INFINITY;
    let mut history = SearchHistory::default();
    for (i, e) in h.iter().enumerate() {
        let x = (i + 1) as f64;
        if let Some(f) = e.objective {
            if e.feasible {
                history.feasible.push((x, f));
                so_far = so_far.min(f);
            } else {
                history.infeasible.push((x, f));
            }
        }
        if so_far.is_finite() {
            history.running.push((x, so_far));
        }
    }
    history
}

/// C_body(t*) of the best design, and of the paper's rigid projectile and firm spring on the
/// same nose, each at `speed` (else its own entry), sampled a hundredth of h/U0 apart over 4 to
/// 12 h/U0; a design that does not build is left out.
fn comparison_curves(best: &ScenarioSpec, speed: Option<f64>) -> Result<Vec<Curve>> {
    // The paper's colours for its springs (rigid blue, firm orange); the best design in black.
    let mut designs = vec![(
        "best design".to_string(),
        best.clone(),
        Look::line(Colour::Black),
    )];
    for (spring, look) in [
        (
            Spring::Rigid,
            Look::dashed(Colour::Palette(0), Dash::Dashed),
        ),
        (Spring::Firm, Look::dashed(Colour::Palette(1), Dash::Dashed)),
    ] {
        let mut s = best.clone();
        s.projectile = Default::default();
        s.projectile.spring = Some(spring.label());
        designs.push((format!("paper, {}", spring.label()), s, look));
    }
    let mut curves = vec![];
    for (label, mut s, look) in designs {
        if let Some(u) = speed {
            // Only the speed or height: the entry's other fields (a tilt) stay.
            s.entry.speed = Some(u);
            s.entry.height = None;
        }
        let Ok(mut sc) = s.build() else { continue };
        let h = sc.projectile.law().cone_height();
        let u0 = sc.entry.impact_speed(sc.projectile.law().water().g);
        sc.run.duration = sc.run.duration.min(12.0 * h / u0).max(4.0 * h / u0);
        let (x, y) = (T_STAR.quantity.name, C_BODY.quantity.name);
        let ts = series::record(&sc, h / u0 / 100.0, &[x, y])?;
        curves.push(Curve {
            label,
            points: ts.xy(x, y),
            look,
        });
    }
    Ok(curves)
}

/// The best design's neck study (N > 2), at the first speed like its C_body curve: the link
/// forces, the chain's energy and its modes beside optimize.png.
fn neck_plots(p: &Problem, best: &ScenarioSpec, out: &Path) -> Result<Vec<PathBuf>> {
    let mut spec = best.clone();
    if let Some(&u) = p.speeds.first() {
        // Only the speed or height: the entry's other fields (a tilt) stay.
        spec.entry.speed = Some(u);
        spec.entry.height = None;
    }
    let sc = spec.build()?;
    let title = format!("best design, {}", super::simulate::title(&sc));
    crate::cli::neck_study::for_scenario(&sc, &out.join("optimize.png"), &title)
}
