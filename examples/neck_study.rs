//! A worked study (docs/neck-study.md): the softest neck of 8 segments that keeps within a
//! stroke limit, from a uniform neck to its optimised profile, beside the paper's N = 2 firm and
//! soft springs, then the optimised design dropped obliquely in rapier with bending joints.
//!
//!     cargo run --release --example neck_study                  # into target/neck_study/
//!     cargo run --release --example neck_study -- --out DIR     # DIR's parent must exist
//!
//! Steps:
//! 1. the paper's rigid, firm and soft N = 2 projectiles and the uniform 8-segment neck
//!    (examples/neck_study/uniform8.toml) at every speed; the stroke limit is the firm spring's
//!    largest shortening at the fastest speed;
//! 2. four searches with `gannet optimize`'s optimiser (`gannet::optimizer`): the worst
//!    `c_global_max_body` over the speeds, subject to `max_neck_compression <= limit` at every
//!    speed, varying (a) the neck's stiffness, (b) its stiffness and damping, (c) those and their
//!    geometric profiles along the neck, (d) the stiffness and damping of two bodies with the
//!    neck's mass on the head, the limit of (c);
//! 3. a table, `summary.json`, the best design as `optimised8.toml` and `neck_study.png`
//!    (C_body against t*, and the neck's shortening against the limit);
//! 4. the optimised design in rapier: dropped vertically, then obliquely with bending joints
//!    (moving along its axis, then with a sideways velocity too), against the 1-D model
//!    (`rapier_axial.csv`, `rapier_sideways.csv`).

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Parser;
use gannet::optimizer::{Aggregate, Constraint, Evaluation, Problem, Variable, metric, minimise};
use gannet::plot::{self, Colour, Dash, LegendEntry, Look, Panel, Rule, Series};
use gannet_core::metrics::Metrics;
use gannet_core::presets::Spring;
use gannet_core::scenario::ScenarioSpec;
use gannet_core::simulate::{Sample, simulate, simulate_sampled};
use gannet_rapier::drop::vertical_drop;
use gannet_rapier::prelude::*;
use rapier3d_f64::prelude::*;
use serde_json::json;

#[derive(Parser)]
#[command(about = "The softest 8-segment neck within a stroke limit (docs/neck-study.md)")]
pub struct Args {
    /// Output folder, created if missing (its parent must exist) [default: neck_study/ in the
    /// cargo target directory this example was built in].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// The uniform neck the study starts from (a scenario file with [projectile.neck]).
    #[arg(long, value_name = "FILE", default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/neck_study/uniform8.toml"))]
    base: PathBuf,
    /// Impact speeds the design must hold at (m/s): the objective is the worst, the stroke limit
    /// holds at each.
    #[arg(long, value_delimiter = ',', default_value = "2.2,3.1,5.4")]
    speeds: Vec<f64>,
    /// The speed of the table's first columns, the C_body plot and the rapier drop (m/s)
    /// [default: the base scenario's].
    #[arg(long)]
    speed: Option<f64>,
    /// The stroke limit on max_neck_compression (m) [default: the paper's firm N = 2 spring's
    /// largest compression at the fastest speed].
    #[arg(long)]
    limit: Option<f64>,
    /// Designs each search may evaluate (each one drop per speed).
    #[arg(long, default_value_t = 600)]
    max_evaluations: usize,
    /// Tilt of the rapier drop from vertical (deg).
    #[arg(long, default_value_t = 20.0)]
    tilt: f64,
    /// Sideways velocity added to the rapier drop (m/s), on top of the speed along the axis.
    #[arg(long, default_value_t = 1.0)]
    sideways: f64,
    /// Bending (and torsion) stiffness of every link in rapier (N m/rad).
    #[arg(long, default_value_t = 5.0)]
    bending: f64,
    /// Bending damping of every link in rapier (N m s/rad).
    #[arg(long, default_value_t = 0.05)]
    bending_damping: f64,
    /// Time simulated in rapier after impact (s), in steps of 1e-5 s.
    #[arg(long, default_value_t = 0.03)]
    rapier_duration: f64,
    /// A reduced run for tests: 60 designs per search, 15 ms in rapier.
    #[arg(long)]
    quick: bool,
}

/// A varied field and its bounds.
type Bounds<'a> = (&'a str, f64, f64);

/// The objective and the constraint's metric.
const OBJECTIVE: &str = "c_global_max_body";
const STROKE: &str = "max_neck_compression";

/// rapier's time step (s).
const RAPIER_DT: f64 = 1e-5;

/// One design of the comparison, at every speed.
struct Design {
    label: &'static str,
    spec: ScenarioSpec,
    /// At each of the study's speeds.
    metrics: Vec<Metrics>,
    colour: Colour,
    /// Drawn in the plot (every design is in the table).
    drawn: bool,
}

/// One search: what it varies, and the best design it found.
struct Search {
    label: &'static str,
    problem: Problem,
    best: Evaluation,
    seconds: f64,
}

/// What the comparison and the summary share: the nose, the speeds and the stroke limit.
struct Study<'a> {
    beta: f64,
    /// The speeds every design is run at (m/s).
    speeds: &'a [f64],
    /// The speed of the table's first columns, the plot and the rapier drop (m/s).
    speed: f64,
    /// The fastest of `speeds`, where the stroke is plotted (m/s).
    fastest: f64,
    /// The stroke limit on max_neck_compression (m).
    limit: f64,
}

fn main() {
    if let Err(e) = run(Args::parse()) {
        eprintln!("error: {e:#}");
        std::process::exit(2);
    }
}

pub fn run(mut a: Args) -> Result<()> {
    let clock = Instant::now();
    if a.quick {
        reduce(&mut a);
    }
    let out = out_dir(a.out.as_deref())?;
    let (base, base_spec) = read_base(&a.base)?;
    let beta = base_spec.beta_deg()?;
    let speed = drop_speed(&a, &base_spec)?;
    let fastest = fastest(&a.speeds)?;
    let progress = |step: &str| println!("[{:5.1} s] {step}", clock.elapsed().as_secs_f64());

    // 1. The paper's N = 2 projectiles and the uniform neck, at every speed.
    progress(&format!(
        "{beta} deg nose, speeds {:?} m/s: the paper's prototypes and the uniform neck",
        a.speeds
    ));
    let mut designs = starting_designs(&base_spec, beta, speed, &a.speeds)?;
    let limit = stroke_limit(a.limit, &designs[1], &a.speeds, fastest)?;

    // 2. The searches.
    let two_body = two_body(&base, &base_spec, beta)?;
    let searches = searches(&a, &base, &two_body, limit, &progress)?;
    designs.extend(searched_designs(&searches, &a.speeds)?);
    let optimised = designs[6].spec.clone();
    let best_file = out.join("optimised8.toml");
    write(&best_file, toml::to_string(&optimised)?)?;

    // 3. The table and the plot.
    progress("the comparison");
    let png = out.join("neck_study.png");
    let study = Study {
        beta,
        speeds: &a.speeds,
        speed,
        fastest,
        limit,
    };
    compare(&study, &designs, &optimised, &png)?;

    // 4. rapier.
    progress(&format!(
        "rapier: the optimised design dropped vertically, then {} deg from vertical with bending joints",
        a.tilt
    ));
    let rapier = rapier_drops(&a, &optimised, speed, &out)?;

    let summary = summary(&study, &designs, &searches, &best_file, rapier);
    let summary_file = out.join("summary.json");
    write(&summary_file, serde_json::to_string_pretty(&summary)?)?;
    progress(&format!(
        "wrote {}, {}, {} and {}",
        best_file.display(),
        png.display(),
        summary_file.display(),
        out.join("rapier_*.csv").display()
    ));
    Ok(())
}

/// `--quick`: 60 designs per search, 15 ms in rapier.
fn reduce(a: &mut Args) {
    a.max_evaluations = a.max_evaluations.min(60);
    a.rapier_duration = a.rapier_duration.min(0.015);
}

/// `contents` into `path`, an error naming the file.
fn write(path: &Path, contents: String) -> Result<()> {
    std::fs::write(path, contents).with_context(|| format!("writing {}", path.display()))
}

/// The uniform neck the study starts from, as a table (for the searches to vary) and as a
/// scenario; an error unless it has a [projectile.neck].
fn read_base(path: &Path) -> Result<(toml::Table, ScenarioSpec)> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let spec = ScenarioSpec::from_toml(&text).with_context(|| format!("in {}", path.display()))?;
    if spec.projectile.neck.is_none() {
        bail!(
            "{}: the study needs a [projectile.neck] design",
            path.display()
        );
    }
    let table: toml::Table = toml::from_str(&text)?;
    Ok((table, spec))
}

/// The speed of the table's first columns, the plot and the rapier drop: `--speed`, else the
/// base scenario's.
fn drop_speed(a: &Args, base_spec: &ScenarioSpec) -> Result<f64> {
    Ok(match (a.speed, base_spec.entry.speed) {
        (Some(u), _) | (None, Some(u)) => u,
        (None, None) => bail!("give --speed or entry.speed in {}", a.base.display()),
    })
}

/// The fastest of the study's speeds, where the stroke limit is taken; an error unless every
/// speed is positive.
fn fastest(speeds: &[f64]) -> Result<f64> {
    if speeds.is_empty() || speeds.iter().any(|u| !(u.is_finite() && *u > 0.0)) {
        bail!("--speeds {:?}: positive speeds in m/s", speeds);
    }
    Ok(speeds.iter().copied().fold(f64::NEG_INFINITY, f64::max))
}

/// The paper's rigid, firm and soft N = 2 projectiles at `speed` and the uniform neck, each run
/// at every speed.
fn starting_designs(
    base_spec: &ScenarioSpec,
    beta: f64,
    speed: f64,
    speeds: &[f64],
) -> Result<Vec<Design>> {
    let mut designs = vec![];
    for (label, spring, colour) in [
        // The project's colours for the paper's springs: rigid blue, firm orange, soft green.
        ("rigid", Spring::Rigid, Colour::Palette(0)),
        ("firm N=2", Spring::Firm, Colour::Palette(1)),
        ("soft N=2", Spring::Soft, Colour::Palette(2)),
    ] {
        let spec = ScenarioSpec::prototype(beta, spring, speed);
        designs.push(Design {
            label,
            metrics: at_speeds(&spec, speeds)?,
            spec,
            colour,
            drawn: true,
        });
    }
    designs.push(Design {
        label: "uniform N=8",
        metrics: at_speeds(base_spec, speeds)?,
        spec: base_spec.clone(),
        colour: Colour::Palette(3),
        drawn: true,
    });
    Ok(designs)
}

/// The stroke limit: `--limit`, else the firm N = 2 spring's largest shortening at the fastest
/// speed; printed with where it came from.
fn stroke_limit(given: Option<f64>, firm: &Design, speeds: &[f64], fastest: f64) -> Result<f64> {
    let firm_stroke = stroke_at(firm, speeds, fastest);
    let limit = given.unwrap_or(firm_stroke);
    if !(limit.is_finite() && limit > 0.0) {
        bail!("--limit {limit}: a stroke in m > 0");
    }
    println!(
        "  stroke limit max_neck_compression <= {:.3} mm ({})",
        limit * 1e3,
        if given.is_some() {
            "--limit".to_string()
        } else {
            format!("the firm N = 2 spring's at {fastest} m/s")
        }
    );
    Ok(limit)
}

/// The limit a profile can reach: the neck's mass on the head, one link at the body.
fn two_body(base: &toml::Table, base_spec: &ScenarioSpec, beta: f64) -> Result<toml::Table> {
    let mut two_body = base.clone();
    let proto = gannet_core::presets::prototype(beta, Spring::Firm, 10.0)?;
    let neck = base_spec.projectile.neck.as_ref().expect("checked above");
    let head = neck.head_mass.unwrap_or(proto.masses[1]) + neck.mass;
    for (field, v) in [
        ("projectile.neck.segments", toml::Value::Integer(2)),
        ("projectile.neck.mass", 0.0.into()),
        ("projectile.neck.head_mass", head.into()),
    ] {
        gannet_core::scenario::set_path(&mut two_body, field, v)?;
    }
    Ok(two_body)
}

/// The four searches, each reported in a line: the uniform neck's stiffness, its stiffness and
/// damping, those and their profiles, then the two-body limit of a profile.
fn searches(
    a: &Args,
    base: &toml::Table,
    two_body: &toml::Table,
    limit: f64,
    progress: &dyn Fn(&str),
) -> Result<Vec<Search>> {
    let k = ("projectile.neck.stiffness", 500.0, 20000.0);
    let c = ("projectile.neck.damping", 0.0, 40.0);
    let rk = ("projectile.neck.stiffness_profile.geometric", 0.1, 10.0);
    let rc = ("projectile.neck.damping_profile.geometric", 0.1, 10.0);
    let plans: [(&'static str, Vec<Bounds>); 3] = [
        ("uniform, stiffness", vec![k]),
        ("uniform, stiffness + damping", vec![k, c]),
        ("profiled (optimised)", vec![k, c, rk, rc]),
    ];
    let mut searches = vec![];
    for (label, vars) in plans {
        progress(&format!(
            "search \"{label}\": {} variables, up to {} designs x {} speeds",
            vars.len(),
            a.max_evaluations,
            a.speeds.len()
        ));
        let s = search(label, base, &vars, limit, &a.speeds, a.max_evaluations)?;
        report(&s);
        searches.push(s);
    }
    progress("search \"two bodies, neck mass on the head\": the limit of a profile");
    let s = search(
        "two bodies, neck mass on the head, stiffness + damping",
        two_body,
        &[k, c],
        limit,
        &a.speeds,
        a.max_evaluations,
    )?;
    report(&s);
    searches.push(s);
    Ok(searches)
}

/// The best design of each search, run at every speed: the optimised one (the third) and the
/// uniform k+c drawn, the other two in the table only.
fn searched_designs(searches: &[Search], speeds: &[f64]) -> Result<Vec<Design>> {
    let mut designs = vec![];
    for (s, label, colour, drawn) in [
        (
            &searches[0],
            "uniform N=8, k only",
            Colour::Palette(8),
            false,
        ),
        (&searches[1], "uniform N=8, k+c", Colour::Palette(4), true),
        (&searches[2], "optimised N=8", Colour::Black, true),
        (
            &searches[3],
            "N=2, heavy head, k+c",
            Colour::Palette(5),
            false,
        ),
    ] {
        let spec = s.problem.scenario(&s.best.values, None)?;
        designs.push(Design {
            label,
            metrics: at_speeds(&spec, speeds)?,
            spec,
            colour,
            drawn,
        });
    }
    Ok(designs)
}

/// The table, the optimised chain's links and the figure at `png`.
fn compare(study: &Study, designs: &[Design], optimised: &ScenarioSpec, png: &Path) -> Result<()> {
    let &Study {
        beta,
        speeds,
        speed,
        fastest,
        limit,
    } = study;
    let i_speed = speeds
        .iter()
        .position(|&u| (u - speed).abs() < 1e-12)
        .context("--speed must be one of --speeds")?;
    print_table(designs, speeds, i_speed, fastest, limit)?;
    let chain = optimised.build()?.projectile.chain().clone();
    println!(
        "  optimised chain: k_j = [{}] N/m, c_j = [{}] N s/m",
        list(&chain.stiffness, 0),
        list(&chain.damping, 2)
    );
    let drawn: Vec<&Design> = designs.iter().filter(|d| d.drawn).collect();
    plot(png, &drawn, beta, speed, fastest, limit)
}

/// `summary.json`: the study's settings, every design at every speed, every search's best design
/// and the rapier drops.
fn summary(
    study: &Study,
    designs: &[Design],
    searches: &[Search],
    best_file: &Path,
    rapier: serde_json::Value,
) -> serde_json::Value {
    let limit = study.limit;
    json!({
        "beta_deg": study.beta,
        "speeds": study.speeds,
        "speed": study.speed,
        "objective": OBJECTIVE,
        "constraint": format!("{STROKE} <= {limit}"),
        "limit": limit,
        "designs": designs.iter().map(|d| json!({
            "label": d.label,
            "metrics": d.metrics,
            "worst_objective": worst(&d.metrics, OBJECTIVE),
            "worst_stroke": worst(&d.metrics, STROKE),
            "scenario": d.spec,
        })).collect::<Vec<_>>(),
        "searches": searches.iter().map(|s| json!({
            "label": s.label,
            "variables": s.problem.variables.iter().zip(&s.best.values).map(|(v, x)| json!({
                "field": v.field, "lo": v.lo, "hi": v.hi, "best": x,
            })).collect::<Vec<_>>(),
            "objective": s.best.objective,
            "constrained": s.best.constrained,
            "feasible": s.best.feasible,
            "designs": s.problem.evaluations(),
            "seconds": s.seconds,
        })).collect::<Vec<_>>(),
        "optimised_scenario": best_file,
        "rapier": rapier,
    })
}

/// The output folder: created if missing, its parent never.
fn out_dir(given: Option<&Path>) -> Result<PathBuf> {
    let dir = match given {
        Some(d) => d.to_path_buf(),
        // target/<profile>/examples/neck_study: neck_study/ beside <profile>.
        None => std::env::current_exe()?
            .ancestors()
            .nth(3)
            .map(|t| t.join("neck_study"))
            .unwrap_or_else(|| PathBuf::from("target/neck_study")),
    };
    if !dir.is_dir() {
        let parent = dir
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        if !parent.is_dir() {
            bail!(
                "--out {}: its parent {} does not exist (create it, or give another --out)",
                dir.display(),
                parent.display()
            );
        }
        std::fs::create_dir(&dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    Ok(dir)
}

fn at_speed(spec: &ScenarioSpec, u: f64) -> ScenarioSpec {
    let mut s = spec.clone();
    s.entry.speed = Some(u);
    s.entry.height = None;
    s
}

fn run_spec(spec: &ScenarioSpec) -> Result<Metrics> {
    let sc = spec.build()?;
    Ok(simulate(&sc.projectile, sc.entry, &sc.run)?)
}

fn at_speeds(spec: &ScenarioSpec, speeds: &[f64]) -> Result<Vec<Metrics>> {
    speeds
        .iter()
        .map(|&u| run_spec(&at_speed(spec, u)))
        .collect()
}

fn value(m: &Metrics, name: &str) -> f64 {
    metric(name)
        .ok()
        .and_then(|q| (q.value)(m))
        .unwrap_or(f64::NAN)
}

fn worst(ms: &[Metrics], name: &str) -> f64 {
    ms.iter()
        .map(|m| value(m, name))
        .fold(f64::NEG_INFINITY, f64::max)
}

fn stroke_at(d: &Design, speeds: &[f64], u: f64) -> f64 {
    speeds
        .iter()
        .position(|&s| s == u)
        .map_or(f64::NAN, |i| d.metrics[i].max_neck_compression)
}

/// One line on a search's best design.
fn report(s: &Search) {
    println!(
        "  worst {OBJECTIVE} = {:.4} ({}), {} designs in {:.1} s; {}",
        s.best.objective.unwrap_or(f64::NAN),
        if s.best.feasible {
            "within the limit"
        } else {
            "NO design met the limit"
        },
        s.problem.evaluations(),
        s.seconds,
        s.problem
            .variables
            .iter()
            .zip(&s.best.values)
            .map(|(v, x)| format!("{} = {x:.4}", short(&v.field)))
            .collect::<Vec<_>>()
            .join(", ")
    );
}

/// `projectile.neck.stiffness_profile.geometric` -> `stiffness_profile.geometric`.
fn short(field: &str) -> &str {
    field.strip_prefix("projectile.neck.").unwrap_or(field)
}

fn list(v: &[f64], digits: usize) -> String {
    v.iter()
        .map(|x| format!("{x:.digits$}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Minimise the worst objective over the speeds, subject to the stroke limit at every speed,
/// with `gannet optimize`'s optimiser.
fn search(
    label: &'static str,
    base: &toml::Table,
    vars: &[Bounds],
    limit: f64,
    speeds: &[f64],
    budget: usize,
) -> Result<Search> {
    let t = Instant::now();
    let problem = Problem {
        base: base.clone(),
        variables: vars
            .iter()
            .map(|&(field, lo, hi)| Variable {
                field: field.to_string(),
                lo,
                hi,
            })
            .collect(),
        objective: metric(OBJECTIVE)?,
        constraints: vec![Constraint::parse(&format!("{STROKE}<={limit}"))?],
        speeds: speeds.to_vec(),
        aggregate: Aggregate::Worst,
        history: Mutex::new(vec![]),
        max_evaluations: budget,
        on_evaluation: Box::new(|| {}),
    };
    problem.check()?;
    minimise(&problem)?;
    let best = problem
        .best()
        .with_context(|| format!("search {label}: no design could be evaluated"))?;
    Ok(Search {
        label,
        problem,
        best,
        seconds: t.elapsed().as_secs_f64(),
    })
}

/// Both tables: every design at `speeds[i]`, then its worst over the speeds against the limit.
fn print_table(
    designs: &[Design],
    speeds: &[f64],
    i: usize,
    fastest: f64,
    limit: f64,
) -> Result<()> {
    print_at_speed(designs, speeds[i], i)?;
    print_over_speeds(designs, speeds, fastest, limit);
    Ok(())
}

/// Each design's links, body peaks and strokes at `u`, the `i`-th of the speeds.
fn print_at_speed(designs: &[Design], u: f64, i: usize) -> Result<()> {
    println!(
        "\n  at {u} m/s          | k_s (N/m) | c_s (N s/m) | zeta | C_max body | t*_max | C_global | F_body (N) | stroke (mm) | worst link (mm)"
    );
    for d in designs {
        let m = &d.metrics[i];
        let p = d.spec.build()?.projectile;
        let (ks, cs, zeta) = series_link(p.chain());
        println!(
            "  {:<20} | {:>9} | {:>11} | {:>4} | {:>10.4} | {:>6.3} | {:>8.4} | {:>10.2} | {:>11.3} | {:>15.3}",
            d.label,
            or_dash(ks, 0),
            or_dash(cs, 2),
            or_dash(zeta, 2),
            m.c_max_body.unwrap_or(f64::NAN),
            m.t_star_max_body.unwrap_or(f64::NAN),
            m.c_global_max_body.unwrap_or(f64::NAN),
            m.c_global_max_body.unwrap_or(f64::NAN) * p.force_scale(u),
            m.max_neck_compression * 1e3,
            m.max_compression * 1e3,
        );
    }
    Ok(())
}

/// `x` with `digits` decimals, `-` where it is not finite (the links of a rigid projectile).
fn or_dash(x: f64, digits: usize) -> String {
    if x.is_finite() {
        format!("{x:.digits$}")
    } else {
        "-".into()
    }
}

/// Each design's worst objective over the speeds against the uniform neck's, and its stroke at
/// `fastest` against the limit.
fn print_over_speeds(designs: &[Design], speeds: &[f64], fastest: f64, limit: f64) {
    println!(
        "\n  over {speeds:?} m/s  | worst C_global (at m/s) | vs uniform N=8 | stroke at {fastest} m/s (mm) | limit {:.3} mm",
        limit * 1e3
    );
    let uniform = worst(&designs[3].metrics, OBJECTIVE);
    for d in designs {
        let (w, at) = worst_at(d);
        let stroke = stroke_at(d, speeds, fastest);
        println!(
            "  {:<20} | {:>14.4} ({:>3}) | {:>+12.1} % | {:>24.3} | {}",
            d.label,
            w,
            at,
            100.0 * (w / uniform - 1.0),
            stroke * 1e3,
            if worst(&d.metrics, STROKE) <= limit * (1.0 + 1e-9) {
                "within"
            } else {
                "beyond"
            }
        );
    }
    println!();
}

/// A design's worst objective over the speeds, and the speed it is at.
fn worst_at(d: &Design) -> (f64, f64) {
    d.metrics.iter().map(|m| (value(m, OBJECTIVE), m.u0)).fold(
        (f64::NEG_INFINITY, f64::NAN),
        |a, b| if b.0 > a.0 { b } else { a },
    )
}

/// The links in series (`k_s`, `c_s`) and the damping ratio of the two-body equivalent (the
/// rear body against the rest on them): `zeta = c_s / (2 sqrt(k_s m_1 m_r / (m_1 + m_r)))`.
fn series_link(c: &gannet_core::chain::Chain) -> (f64, f64, f64) {
    if c.len() < 2 {
        return (f64::NAN, f64::NAN, f64::NAN);
    }
    let ks = 1.0 / c.stiffness.iter().map(|k| 1.0 / k).sum::<f64>();
    let cs = 1.0 / c.damping.iter().map(|k| 1.0 / k).sum::<f64>();
    let (m1, mr) = (c.masses[0], c.total_mass() - c.masses[0]);
    (ks, cs, cs / (2.0 * (ks * m1 * mr / (m1 + mr)).sqrt()))
}

/// C_body(t*) at `speed` and the neck's shortening at `fastest`, with the limit, drawn with
/// `gannet::plot`: one colour per design (the paper's rigid, firm and soft in the palette's first
/// three), one legend beside the panels.
fn plot(
    path: &Path,
    designs: &[&Design],
    beta: f64,
    speed: f64,
    fastest: f64,
    limit: f64,
) -> Result<()> {
    // The load's t* axis; the stroke's is twice as long.
    let t_end = t_star_end(designs, speed);
    let mut load = Panel {
        title: format!("Body load, {beta} deg nose at {speed} m/s"),
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "C_body = m_1 f_1 / (0.5 rho A U0^2) (-)".into(),
        x_range: Some((0.0, t_end)),
        ..Default::default()
    };
    let limit_rule = Rule {
        label: "stroke limit".into(),
        at: limit * 1e3,
        look: Look::dashed(Colour::Black, Dash::Dashed),
    };
    let mut stroke = Panel {
        title: format!("Neck stroke at {fastest} m/s (limit {:.2} mm)", limit * 1e3),
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "shortening x_1 - x_N (mm), < 0: stretched".into(),
        x_range: Some((0.0, 2.0 * t_end)),
        hlines: vec![limit_rule.clone()],
        ..Default::default()
    };
    let mut legend = vec![];
    for d in designs {
        let look = Look::line(d.colour);
        legend.push(LegendEntry::new(d.label, look));
        let c = series(&d.spec, speed, t_end, |p, s, q| p.body_force(s.dy) / q)?;
        load.series.push(Series::new(d.label, c, look));
        let n = d.spec.build()?.projectile.segments();
        if n > 1 {
            let s = series(&d.spec, fastest, 2.0 * t_end, move |_, s, _| {
                s.y[0] - s.y[n - 1]
            })?;
            let s = s.into_iter().map(|(t, x)| (t, x * 1e3)).collect();
            stroke.series.push(Series::new(d.label, s, look));
        }
    }
    legend.push(LegendEntry::new(limit_rule.label, limit_rule.look));
    // One legend, beside the panels: the same on both.
    load.legend = legend.clone();
    stroke.legend = legend;
    plot::draw(path, &[load, stroke], 1, 2)
}

/// The end of the load's t* axis: 2.5 times the latest peak at `speed` (6 for the 60 deg nose),
/// rounded up.
fn t_star_end(designs: &[&Design], speed: f64) -> f64 {
    let i = designs[0]
        .metrics
        .iter()
        .position(|m| m.u0 == speed)
        .unwrap_or(0);
    (2.5 * designs
        .iter()
        .filter_map(|d| d.metrics[i].t_star_global_max_body)
        .fold(1.0, f64::max))
    .ceil()
}

/// `(t*, value)` of a design at `u` up to `t_star_end`, sampled 200 times per h / U0.
fn series(
    spec: &ScenarioSpec,
    u: f64,
    t_star_end: f64,
    f: impl Fn(&gannet_core::projectile::Projectile, &Sample, f64) -> f64,
) -> Result<Vec<(f64, f64)>> {
    let mut sc = at_speed(spec, u).build()?;
    let h = sc.projectile.law().cone_height();
    sc.run.duration = t_star_end * h / u;
    let q = sc.projectile.force_scale(u);
    let p = sc.projectile.clone();
    let mut pts = vec![];
    simulate_sampled(&p, sc.entry, &sc.run, h / u / 200.0, &mut |s: &Sample| {
        pts.push((s.t * u / h, f(&p, s, q)))
    })?;
    Ok(pts)
}

/// The optimised design in rapier: a vertical drop at `speed` (the plugin's `vertical_drop`),
/// then oblique ones with bending joints, each against the 1-D model over the same time.
fn rapier_drops(
    a: &Args,
    spec: &ScenarioSpec,
    speed: f64,
    out: &Path,
) -> Result<serde_json::Value> {
    let dt = RAPIER_DT;
    let sc = at_speed(spec, speed).build()?;
    let chain = sc.projectile.chain().clone();
    let core = core_over(spec, a.rapier_duration);

    // Vertical, no bending: rapier against the core on the same projectile.
    let v = vertical_drop(
        SegmentedProjectileBuilder::from_scenario(&sc)?,
        sc.projectile.law().nose().beta_deg,
        &chain.masses,
        speed,
        dt,
        a.rapier_duration,
    )?;
    let v_global = v.samples.iter().map(|s| s.c_body).fold(0.0, f64::max);
    let core_v = core(speed)?.c_global_max_body.unwrap_or(f64::NAN);
    println!(
        "  vertical at {speed} m/s: C_global body rapier {v_global:.4} / 1-D {core_v:.4} ({:+.2} %)",
        100.0 * (v_global / core_v - 1.0)
    );
    let mut cases = vec![];
    for (sideways, file) in [
        (0.0, "rapier_axial.csv"),
        (a.sideways, "rapier_sideways.csv"),
    ] {
        if cases.len() == 1 && sideways == 0.0 {
            break;
        }
        cases.push(oblique(a, &sc, speed, sideways, &out.join(file), &core)?);
    }
    Ok(json!({
        "dt": dt,
        "duration": a.rapier_duration,
        "vertical": {
            "speed": speed,
            "c_global_max_body": v_global,
            "c_max_body": v.c_max_body,
            "core_c_global_max_body": core_v,
        },
        "oblique": cases,
    }))
}

/// The 1-D model's metrics of `spec` at a speed over `duration`.
fn core_over(spec: &ScenarioSpec, duration: f64) -> impl Fn(f64) -> Result<Metrics> + '_ {
    move |u| {
        let mut s = at_speed(spec, u);
        s.run.duration = duration;
        run_spec(&s)
    }
}

/// One oblique drop with bending joints: the nose `a.tilt` from vertical, moving at `speed`
/// along its axis plus `sideways` horizontally. Writes `csv` and returns its peaks beside the
/// 1-D model's at the axial speed. With a sideways velocity that is not the exact counterpart:
/// the hook's penetration (the tip's depth over cos(tilt)) then grows at `u_depth`, slower or
/// faster than the axial speed the law is given.
fn oblique(
    a: &Args,
    sc: &gannet_core::scenario::Scenario,
    speed: f64,
    sideways: f64,
    csv: &Path,
    core: &dyn Fn(f64) -> Result<Metrics>,
) -> Result<serde_json::Value> {
    let mut drop = launch(a, sc, speed, sideways)?;
    let peaks = fly(a, sc, &mut drop, csv)?;
    let (u_axial, u_depth) = (drop.u_axial, drop.u_depth);
    println!(
        "  {} deg from vertical, {speed} m/s along the axis + {sideways} m/s sideways ({u_axial:.3} m/s axial, penetration at {u_depth:.3} m/s), bending {} N m/rad:",
        a.tilt, a.bending
    );
    let m = core(u_axial)?;
    let c1 = m.c_global_max_body.unwrap_or(f64::NAN);
    print_oblique(&peaks, &m, u_axial);
    for warning in drop.water.warnings() {
        println!("    rapier: {warning}");
    }
    Ok(json!({
        "tilt_deg": a.tilt,
        "sideways": sideways,
        "axial_speed": u_axial,
        "penetration_speed": u_depth,
        "bending_stiffness": a.bending,
        "bending_damping": a.bending_damping,
        "c_global_max_body_axial": peaks.c_max,
        "t_star": peaks.c_t,
        "c_max_body_transverse": peaks.c_tr,
        "neck_shortening": peaks.short_max,
        "bend_rear_to_nose_deg": peaks.bend_max,
        "largest_link_bend_deg": peaks.link_max,
        "core_c_global_max_body": c1,
        "core_t_star_global_max_body": m.t_star_global_max_body,
        "core_max_neck_compression": m.max_neck_compression,
        "csv": csv,
    }))
}

/// An oblique drop in rapier before its first step: the world, the water, the projectile, and
/// the speeds its nose moves at.
struct ObliqueDrop {
    world: PhysicsWorld,
    water: WaterEntryHook,
    p: SegmentedProjectile,
    /// The speed along the axis (m/s), the one the law is given.
    u_axial: f64,
    /// The speed the hook's penetration grows at (m/s).
    u_depth: f64,
}

/// The projectile of `sc` with bending joints, its tip just above the water, tilted `a.tilt`
/// from vertical and moving at `speed` along its axis plus `sideways` horizontally.
fn launch(
    a: &Args,
    sc: &gannet_core::scenario::Scenario,
    speed: f64,
    sideways: f64,
) -> Result<ObliqueDrop> {
    let mut world = PhysicsWorld::default();
    world.integration_parameters.dt = RAPIER_DT;
    let g = sc.projectile.law().water().g;
    world.gravity = Vector::new(0.0, -g, 0.0);
    let mut water = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let tilt = a.tilt.to_radians();
    let dir = Vector::new(tilt.sin(), -tilt.cos(), 0.0);
    let vel = dir * speed + Vector::new(sideways, 0.0, 0.0);
    let u_axial = vel.dot(dir);
    let u_depth = -vel.y / tilt.cos();
    let p = SegmentedProjectileBuilder::from_scenario(sc)?
        .bending(a.bending, a.bending_damping)
        .tip_at(Vector::new(0.0, 1e-4, 0.0))
        .direction(dir)
        .velocity(vel)
        .cross_flow_drag(1.0)
        .build(&mut world, &mut water)?;
    Ok(ObliqueDrop {
        world,
        water,
        p,
        u_axial,
        u_depth,
    })
}

/// The largest values over an oblique drop after impact.
#[derive(Default)]
struct ObliquePeaks {
    /// The axial body load's peak and its t*.
    c_max: f64,
    c_t: f64,
    /// The transverse body load's peak.
    c_tr: f64,
    /// The neck's largest shortening (m).
    short_max: f64,
    /// The largest bend from the rear body to the nose, and of one link (deg).
    bend_max: f64,
    link_max: f64,
}

/// The drop stepped until `a.rapier_duration` after impact (or that and 10 ms without one),
/// each step after impact a row of `csv`; the peaks.
fn fly(
    a: &Args,
    sc: &gannet_core::scenario::Scenario,
    drop: &mut ObliqueDrop,
    csv: &Path,
) -> Result<ObliquePeaks> {
    let (dt, duration) = (RAPIER_DT, a.rapier_duration);
    let (u_axial, u_depth) = (drop.u_axial, drop.u_depth);
    let ObliqueDrop {
        world, water, p, ..
    } = drop;
    let chain = sc.projectile.chain();
    let n = chain.len();
    let h = sc.projectile.law().cone_height();
    let q = sc.projectile.force_scale(u_axial);
    let m1 = chain.masses[0];
    let length0 = (centre(world, p, n - 1) - centre(world, p, 0)).length();
    let mut v_prev = world.bodies[p.rear].linvel();
    let mut w = oblique_csv(csv)?;
    let (mut t_impact, mut t) = (None::<f64>, 0.0);
    let mut peaks = ObliquePeaks::default();
    while t_impact.is_none_or(|t0| t - t0 < duration) && t < duration + 0.01 {
        water.apply(world)?;
        world.step();
        t += dt;
        let v_now = world.bodies[p.rear].linvel();
        // What an accelerometer on the rear body reads, a - g: along its axis, against the entry.
        let s = (v_now - v_prev) / dt - world.gravity;
        v_prev = v_now;
        let d = water.diagnostics(p.nose).unwrap_or_default();
        if t_impact.is_none() && d.depth > 0.0 {
            t_impact = Some(t - d.depth / u_depth);
        }
        let Some(t0) = t_impact else { continue };
        let r = read_chain(world, p, n, s, length0);
        let c = m1 * r.axial / q;
        peaks.add(&r, c, (t - t0) * u_axial / h, m1 * r.transverse / q);
        w.write_record(
            [
                t - t0,
                (t - t0) * u_axial / h,
                d.depth,
                c,
                m1 * r.transverse / q,
                r.shortening,
                r.bend,
                r.link,
            ]
            .map(|x| format!("{x:.9e}")),
        )?;
    }
    w.flush()?;
    Ok(peaks)
}

/// The CSV of an oblique drop, its header written.
fn oblique_csv(csv: &Path) -> Result<csv::Writer<std::fs::File>> {
    let mut w =
        csv::Writer::from_path(csv).with_context(|| format!("writing {}", csv.display()))?;
    w.write_record([
        "t [s]",
        "t_star [1]",
        "depth [m]",
        "C_body_axial [1]",
        "C_body_transverse [1]",
        "neck_shortening [m]",
        "bend_rear_to_nose [deg]",
        "largest_link_bend [deg]",
    ])?;
    Ok(w)
}

/// What the rear body's accelerometer and the chain's shape read at one step.
struct ChainReading {
    /// The rear body's acceleration along its axis, against the entry, and across it (m/s^2).
    axial: f64,
    transverse: f64,
    /// The neck's shortening from `length0`, rear centre to nose centre (m).
    shortening: f64,
    /// The bend from the rear body to the nose, and the largest of one link (deg).
    bend: f64,
    link: f64,
}

/// The reading of `s`, the rear body's accelerometer, and of the shape of the chain of `n`
/// segments.
fn read_chain(
    world: &PhysicsWorld,
    p: &SegmentedProjectile,
    n: usize,
    s: Vector,
    length0: f64,
) -> ChainReading {
    let ax = axis(world, p, 0);
    let axial = -s.dot(ax);
    ChainReading {
        axial,
        transverse: (s + ax * axial).length(),
        shortening: length0 - (centre(world, p, n - 1) - centre(world, p, 0)).length(),
        bend: angle(ax, axis(world, p, n - 1)),
        link: (0..n - 1)
            .map(|i| angle(axis(world, p, i), axis(world, p, i + 1)))
            .fold(0.0, f64::max),
    }
}

impl ObliquePeaks {
    /// One step's reading, its axial load `c` at `t_star` and its transverse load `c_tr`.
    fn add(&mut self, r: &ChainReading, c: f64, t_star: f64, c_tr: f64) {
        if c > self.c_max {
            (self.c_max, self.c_t) = (c, t_star);
        }
        self.c_tr = self.c_tr.max(c_tr);
        self.short_max = self.short_max.max(r.shortening);
        self.bend_max = self.bend_max.max(r.bend);
        self.link_max = self.link_max.max(r.link);
    }
}

/// Segment `i`'s centre.
fn centre(w: &PhysicsWorld, p: &SegmentedProjectile, i: usize) -> Vector {
    w.bodies[p.segments[i]].translation()
}

/// Segment `i`'s axis (its own y) in the world.
fn axis(w: &PhysicsWorld, p: &SegmentedProjectile, i: usize) -> Vector {
    w.bodies[p.segments[i]]
        .position()
        .transform_vector(Vector::Y)
}

/// The angle between two unit vectors (deg).
fn angle(x: Vector, y: Vector) -> f64 {
    x.dot(y).clamp(-1.0, 1.0).acos().to_degrees()
}

/// The drop's peaks beside the 1-D model's `m` at `u_axial`.
fn print_oblique(peaks: &ObliquePeaks, m: &Metrics, u_axial: f64) {
    let &ObliquePeaks {
        c_max,
        c_t,
        c_tr,
        short_max,
        bend_max,
        link_max,
    } = peaks;
    let c1 = m.c_global_max_body.unwrap_or(f64::NAN);
    println!(
        "    C_global body (axial) rapier {c_max:.4} at t* = {c_t:.3} / 1-D at {u_axial:.3} m/s {c1:.4} at t* = {:.3} ({:+.2} %); neck shortening {:.3} / {:.3} mm",
        m.t_star_global_max_body.unwrap_or(f64::NAN),
        100.0 * (c_max / c1 - 1.0),
        short_max * 1e3,
        m.max_neck_compression * 1e3
    );
    println!(
        "    transverse body load C {c_tr:.4}; bending: rear body to nose up to {bend_max:.3} deg, one link up to {link_max:.3} deg"
    );
}
