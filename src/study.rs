//! Many runs at once: a sweep run in parallel, its CSV and the paper's figures drawn from it.
//!
//! The figures follow the paper's convention: one colour per spring (rigid blue, firm orange,
//! soft green), one line style per cone angle (the bluntest solid), and a marker for whatever
//! else a sweep varies; the legend names each once (springs, cones, the rest) instead of every
//! combination. When a sweep varies more than these can tell apart, every design gets a look
//! of its own and the legend lists the designs.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use gannet_core::chain::Chain;
use gannet_core::metrics::{self, Metrics};
use gannet_core::parameters::BETA;
use gannet_core::presets::Spring;
use gannet_core::projectile::Projectile;
use gannet_core::scenario::{SPRING_KEY, Scenario, SweepRun};
use gannet_core::simulate::{Sample, Simulation, simulate};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

use gannet::plot::{
    self, COLOURS, Colour, Dash, LegendEntry, Look, Marker, Panel, Rule, Series, Shape,
};

/// One finished run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The swept fields and their values, as text.
    pub settings: Vec<(String, String)>,
    pub scenario: Scenario,
    pub metrics: Metrics,
}

impl RunResult {
    fn setting(&self, key: &str) -> Option<&str> {
        self.settings
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The label of the design, without the entry (what a curve over U0 shares).
    pub fn design(&self) -> String {
        self.label(|k| !k.starts_with("entry."))
    }

    /// The swept settings that `keep` keeps, as `symbol=value`.
    fn label(&self, keep: impl Fn(&str) -> bool) -> String {
        let s: Vec<String> = self
            .settings
            .iter()
            .filter(|(k, _)| keep(k))
            .map(|(k, v)| format!("{}={}", short(k), v.trim_matches('"')))
            .collect();
        if s.is_empty() {
            "base".into()
        } else {
            s.join(" ")
        }
    }

    pub fn is_sprung(&self) -> bool {
        self.scenario.projectile.segments() > 1
    }

    /// What the run's colour stands for: its spring (or its custom chain).
    fn spring(&self) -> String {
        spring_name(&self.scenario)
    }

    /// What else the design varies, beyond its spring, its cone and its entry.
    fn rest(&self) -> String {
        self.label(|k| !k.starts_with("entry.") && k != BETA.key && k != SPRING_KEY)
    }
}

/// A swept field's short label: the declared symbol (`beta`), else the key's last part.
fn short(key: &str) -> &str {
    match gannet_core::parameters::ALL.iter().find(|q| q.key == key) {
        Some(q) => q.symbol,
        None => key.rsplit('.').next().unwrap_or(key),
    }
}

/// What a run's spring is called in a legend: the paper's spring with its stiffness, or the
/// custom chain.
fn spring_name(sc: &Scenario) -> String {
    match &sc.spring {
        Some(s) => s.describe(),
        None => format!(
            "custom chain, {} segment{}",
            sc.projectile.segments(),
            if sc.projectile.segments() == 1 {
                ""
            } else {
                "s"
            }
        ),
    }
}

/// The paper's colour of a spring: rigid blue, firm orange, soft green; any other (a custom
/// stiffness or chain) the next palette colours, in the order of `others`.
pub fn spring_colour(spring: Option<&Spring>, others: &[String]) -> Colour {
    match spring {
        Some(Spring::Rigid) => Colour::Palette(0),
        Some(Spring::Firm) => Colour::Palette(1),
        Some(Spring::Soft) => Colour::Palette(2),
        _ => {
            let name = spring.map(|s| s.describe());
            let i = name
                .and_then(|n| others.iter().position(|o| *o == n))
                .unwrap_or(0);
            Colour::Palette(3 + i % (COLOURS - 3))
        }
    }
}

/// The look of every design of a figure, and the legend that explains them.
pub struct Styler {
    springs: Vec<(String, Colour)>,
    /// Descending: the bluntest cone is solid, as in the paper.
    cones: Vec<f64>,
    rest: Vec<String>,
    /// Every design by its own look, when the convention cannot tell them apart.
    designs: Option<Vec<(String, Look)>>,
}

/// The shapes a line's points carry, by what else a design varies (the first also marks the
/// points of a curve of a few runs).
const POINT: Marker = Marker {
    shape: Shape::Circle,
    filled: true,
};

impl Styler {
    pub fn new(runs: &[&RunResult]) -> Self {
        let mut springs: Vec<(String, Option<Spring>)> = vec![];
        let mut cones: Vec<f64> = vec![];
        let mut rest: Vec<String> = vec![];
        for r in runs {
            if !springs.iter().any(|(n, _)| *n == r.spring()) {
                springs.push((r.spring(), r.scenario.spring));
            }
            if !cones.contains(&r.metrics.beta_deg) {
                cones.push(r.metrics.beta_deg);
            }
            if !rest.contains(&r.rest()) {
                rest.push(r.rest());
            }
        }
        // The paper's springs first, in their order, then the others as they come.
        let rank = |s: &Option<Spring>| match s {
            Some(Spring::Rigid) => 0,
            Some(Spring::Firm) => 1,
            Some(Spring::Soft) => 2,
            _ => 3,
        };
        springs.sort_by_key(|(_, s)| rank(s));
        let others: Vec<String> = springs
            .iter()
            .filter(|(_, s)| rank(s) == 3)
            .map(|(n, _)| n.clone())
            .collect();
        let springs: Vec<(String, Colour)> = springs
            .iter()
            .map(|(n, s)| {
                let c = match s {
                    Some(_) => spring_colour(s.as_ref(), &others),
                    None => {
                        let i = others.iter().position(|o| o == n).unwrap_or(0);
                        Colour::Palette(3 + i % (COLOURS - 3))
                    }
                };
                (n.clone(), c)
            })
            .collect();
        cones.sort_by(|a, b| b.total_cmp(a));
        let mut st = Styler {
            springs,
            cones,
            rest,
            designs: None,
        };
        let fits = st.springs.len() <= COLOURS
            && st.cones.len() <= Dash::ALL.len()
            && st.rest.len() <= Marker::COUNT;
        if !fits {
            // One look per design: within a spring's colour, line styles then markers.
            let mut designs: Vec<(String, Look)> = vec![];
            let mut per_colour: Vec<(Colour, usize)> = vec![];
            for r in runs {
                let d = format!("{} {}", r.spring(), r.design());
                if designs.iter().any(|(n, _)| *n == d) {
                    continue;
                }
                let c = st.colour(&r.spring());
                let k = match per_colour.iter_mut().find(|(pc, _)| *pc == c) {
                    Some((_, k)) => {
                        *k += 1;
                        *k
                    }
                    None => {
                        per_colour.push((c, 0));
                        0
                    }
                };
                let n = Dash::ALL.len();
                let look = Look {
                    colour: c,
                    line: Some(Dash::ALL[k % n]),
                    marker: Some(Marker::nth(k / n)),
                };
                designs.push((d, look));
            }
            st.designs = Some(designs);
        }
        st
    }

    fn colour(&self, spring: &str) -> Colour {
        self.springs
            .iter()
            .find(|(n, _)| n == spring)
            .map_or(Colour::Black, |(_, c)| *c)
    }

    fn dash(&self, beta: f64) -> Dash {
        let i = self.cones.iter().position(|&c| c == beta).unwrap_or(0);
        Dash::ALL[i % Dash::ALL.len()]
    }

    fn rest_marker(&self, rest: &str) -> Option<Marker> {
        if self.rest.len() < 2 {
            return None;
        }
        let i = self.rest.iter().position(|r| r == rest).unwrap_or(0);
        // The circle marks a curve's points already: the others start after it.
        Some(Marker::nth(i))
    }

    /// The look of `r`'s design; `points` marks the data points (a curve of a few runs).
    pub fn look(&self, r: &RunResult, points: bool) -> Look {
        if let Some(d) = &self.designs {
            let name = format!("{} {}", r.spring(), r.design());
            let look = d
                .iter()
                .find(|(n, _)| *n == name)
                .map_or(Look::line(Colour::Black), |(_, l)| *l);
            return if points || self.designs.as_ref().is_some_and(|d| d.len() > 5) {
                look
            } else {
                look.with_marker(None)
            };
        }
        let marker = self
            .rest_marker(&r.rest())
            .or(if points { Some(POINT) } else { None });
        Look {
            colour: self.colour(&r.spring()),
            line: Some(self.dash(r.metrics.beta_deg)),
            marker,
        }
    }

    /// The legend: each spring, each cone and each other setting once (or every design).
    pub fn legend(&self) -> Vec<LegendEntry> {
        if let Some(d) = &self.designs {
            return d
                .iter()
                .map(|(n, l)| LegendEntry::new(n.clone(), *l))
                .collect();
        }
        let mut e: Vec<LegendEntry> = self
            .springs
            .iter()
            .map(|(n, c)| LegendEntry::new(n.clone(), Look::line(*c)))
            .collect();
        e.extend(self.cones.iter().map(|&b| {
            LegendEntry::new(
                format!("beta = {b} deg"),
                Look::dashed(Colour::Black, self.dash(b)),
            )
        }));
        if self.rest.len() > 1 {
            e.extend(self.rest.iter().map(|r| {
                LegendEntry::new(
                    r.clone(),
                    Look::points(Colour::Black, self.rest_marker(r).unwrap_or(POINT)),
                )
            }));
        }
        e
    }
}

/// Run every scenario in parallel, with a progress bar on a terminal.
pub fn run_all(runs: Vec<SweepRun>) -> Result<Vec<RunResult>> {
    let bar = ProgressBar::new(runs.len() as u64);
    if std::io::stdout().is_terminal() && std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, eta {eta}")
                .expect("a valid template"),
        );
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    let out: Result<Vec<RunResult>> = runs
        .into_par_iter()
        .map(|r| {
            let m = simulate(&r.scenario.projectile, r.scenario.entry, &r.scenario.run);
            bar.inc(1);
            let settings = r
                .settings
                .iter()
                .map(|(k, v)| (k.clone(), v.to_string()))
                .collect::<Vec<_>>();
            let metrics = m.with_context(|| {
                format!(
                    "run {}",
                    settings
                        .iter()
                        .map(|(k, v)| format!("{k}={v}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })?;
            Ok(RunResult {
                settings,
                scenario: r.scenario,
                metrics,
            })
        })
        .collect();
    bar.finish_and_clear();
    out
}

/// One CSV row of metrics per run: the swept fields, then every metric the core declares
/// ([`gannet_core::metrics::ALL`]), headed with its unit; a metric the run has not got is empty.
/// The folder of `path` must exist.
pub fn write_csv(results: &[RunResult], path: &Path) -> Result<()> {
    let file = gannet::paths::create(path)?;
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(file));
    let keys: Vec<String> = results
        .first()
        .map(|r| r.settings.iter().map(|(k, _)| k.clone()).collect())
        .unwrap_or_default();
    let mut head: Vec<String> = keys.clone();
    head.push("peak_kind_body".into());
    head.extend(
        metrics::ALL
            .iter()
            .map(|m| format!("{} [{}]", m.quantity.name, m.quantity.unit)),
    );
    let fail = |e: csv::Error| anyhow!("writing {}: {e}", path.display());
    w.write_record(&head).map_err(fail)?;
    for r in results {
        let m = &r.metrics;
        let mut row: Vec<String> = keys
            .iter()
            .map(|k| r.setting(k).unwrap_or("").trim_matches('"').to_string())
            .collect();
        row.push(m.peak_kind_body.name().into());
        row.extend(
            metrics::ALL
                .iter()
                .map(|q| (q.value)(m).map_or(String::new(), |x| format!("{x:.9e}"))),
        );
        w.write_record(&row).map_err(fail)?;
    }
    w.flush()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// The energy terms of a run against the nose depth, over `E0` (docs/model.md section 5), up to `depth_max`.
pub struct EnergyTrace {
    /// `(S, value)` of `(E_kinetic + E_spring) / E0`.
    pub total: Vec<(f64, f64)>,
    pub kinetic: Vec<(f64, f64)>,
    pub spring: Vec<(f64, f64)>,
    /// `spring` for a sprung run; empty for a rigid one (whose spring energy is 0).
    pub spring_if_sprung: Vec<(f64, f64)>,
    /// `dE / E0 = (E_sprung - E_rigid) / E0`, the rigid run being the same nose on one body of
    /// the same total mass (empty for a rigid run).
    pub difference: Vec<(f64, f64)>,
    /// The deepest nose depth reached (m).
    pub reached: f64,
}

/// How long an energy run may take to reach its depth (s).
const ENERGY_RUN_LIMIT: f64 = 2.0;
/// The most points an energy trace keeps.
const ENERGY_POINTS: usize = 20_000;

/// `(S, kinetic, spring)` (m, J, J) at one instant.
type EnergyAt = (f64, f64, f64);

/// [`EnergyAt`] from impact until the nose passes `depth_max`, every 10 us, and the deepest
/// depth reached.
fn energy_samples(p: &Projectile, sc: &Scenario, depth_max: f64) -> Result<(Vec<EnergyAt>, f64)> {
    let every = 1e-5;
    // At most ENERGY_POINTS points, however slow the descent.
    let step = depth_max / ENERGY_POINTS as f64;
    let mut sim = Simulation::new(p.clone(), sc.entry, sc.run.tolerances)?;
    let mut v: Vec<EnergyAt> = vec![];
    let mut deepest: f64 = 0.0;
    let mut t = 0.0;
    while deepest < depth_max && t < ENERGY_RUN_LIMIT {
        t += 0.01;
        sim.advance_to(
            t,
            Some((every, &mut |s: &Sample| {
                let d = p.depth(s.y);
                let next = v.last().map_or(0.0, |l| l.0 + step);
                if s.t >= 0.0 && d <= depth_max && d >= deepest && d >= next {
                    let e = p.energy(s.y);
                    v.push((d, e.kinetic, e.spring));
                }
                deepest = deepest.max(d);
            })),
        )?;
    }
    Ok((v, deepest.min(depth_max)))
}

/// The run's [`EnergyTrace`].
pub fn energy_trace(sc: &Scenario, depth_max: f64) -> Result<EnergyTrace> {
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let e0 = p.initial_energy(u0);
    let (s, reached) = energy_samples(p, sc, depth_max)?;
    let over = |f: fn(&EnergyAt) -> f64| -> Vec<(f64, f64)> {
        s.iter().map(|x| (x.0, f(x) / e0)).collect()
    };
    let mut trace = EnergyTrace {
        total: over(|x| x.1 + x.2),
        kinetic: over(|x| x.1),
        spring: over(|x| x.2),
        spring_if_sprung: vec![],
        difference: vec![],
        reached,
    };
    if p.segments() > 1 {
        trace.spring_if_sprung = trace.spring.clone();
        let rigid = Projectile::new(Chain::rigid(p.chain().total_mass()), *p.law())?;
        let (r, r_reached) = energy_samples(&rigid, sc, depth_max)?;
        // The rigid run's energy where it reached depth `d` (its depth only grows).
        let at = |d: f64| -> Option<f64> {
            let i = r.partition_point(|x| x.0 < d);
            let (a, b) = (r.get(i.checked_sub(1)?)?, r.get(i)?);
            let w = if b.0 > a.0 {
                (d - a.0) / (b.0 - a.0)
            } else {
                0.0
            };
            Some(a.1 + w * (b.1 - a.1))
        };
        trace.difference = s
            .iter()
            .filter_map(|x| Some((x.0, (x.1 + x.2 - at(x.0)?) / e0)))
            .collect();
        trace.reached = reached.min(r_reached);
    }
    Ok(trace)
}

/// Curves of one quantity over the runs: one per design, its points ordered in x.
fn curves(
    runs: &[&RunResult],
    st: &Styler,
    f: &dyn Fn(&RunResult) -> Option<(f64, f64)>,
) -> Vec<Series> {
    let mut designs: Vec<String> = vec![];
    for r in runs {
        let d = format!("{} {}", r.spring(), r.design());
        if !designs.contains(&d) {
            designs.push(d);
        }
    }
    designs
        .iter()
        .filter_map(|d| {
            let mine: Vec<&&RunResult> = runs
                .iter()
                .filter(|r| format!("{} {}", r.spring(), r.design()) == *d)
                .collect();
            let mut pts: Vec<(f64, f64)> = mine.iter().filter_map(|r| f(r)).collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            (!pts.is_empty()).then(|| Series::new(d.clone(), pts, st.look(mine[0], true)))
        })
        .collect()
}

/// The x range of all panels: the union of their data.
fn shared_x(panels: &mut [Panel]) {
    let xs = panels
        .iter()
        .flat_map(|p| p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0)))
        .filter(|x| x.is_finite());
    let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    if lo.is_finite() && hi > lo {
        let pad = 0.03 * (hi - lo);
        for p in panels {
            p.x_range = Some((lo - pad, hi + pad));
        }
    }
}

/// The runs' impact speeds (m/s), each once and in order: `2.2, 3.1, 5.4`.
fn speeds(runs: &[&RunResult]) -> String {
    let mut u: Vec<f64> = runs.iter().map(|r| r.metrics.u0).collect();
    u.sort_by(f64::total_cmp);
    u.dedup();
    u.into_iter()
        .map(gannet_core::quantity::number)
        .collect::<Vec<_>>()
        .join(", ")
}

/// Fig. 7: C_max and t*_max of the body (a, b) and the nose (c, d) against `omega0 h / U0`, the
/// sprung runs as curves over U0 and the rigid ones as horizontal lines (the mean over U0).
pub fn fig7(runs: &[&RunResult], path: &Path) -> Result<()> {
    let st = Styler::new(runs);
    let sprung: Vec<&RunResult> = runs.iter().copied().filter(|r| r.is_sprung()).collect();
    let rigid: Vec<&RunResult> = runs.iter().copied().filter(|r| !r.is_sprung()).collect();
    type Get = fn(&Metrics) -> Option<f64>;
    let quantities: [(&str, &str, Get); 4] = [
        ("a) body peak", "C_max body (-)", |m| m.c_max_body),
        ("b) body peak time", "t*_max body (-)", |m| {
            m.t_star_max_body
        }),
        ("c) nose peak", "C_max nose (-)", |m| m.c_max_nose),
        ("d) nose peak time", "t*_max nose (-)", |m| {
            m.t_star_max_nose
        }),
    ];
    // The rigid lines are a mean over the rigid runs' speeds: the legend says which.
    let mut legend = st.legend();
    if let Some(r) = rigid.first() {
        legend.push(LegendEntry::new(
            format!("rigid (lines): mean over U0 = {} m/s", speeds(&rigid)),
            st.look(r, false),
        ));
    }
    let mut panels: Vec<Panel> = quantities
        .iter()
        .map(|&(name, y, get)| {
            let mut p = Panel {
                title: format!("{name} vs omega0 h / U0, rigid as lines (Fig. 7)"),
                x_label: "omega0 h / U0 (-)".into(),
                y_label: y.into(),
                series: curves(&sprung, &st, &|r| {
                    Some((r.metrics.omega0_h_over_u0, get(&r.metrics)?))
                }),
                legend: legend.clone(),
                ..Default::default()
            };
            let mut seen: Vec<String> = vec![];
            for r in &rigid {
                let d = r.design();
                if seen.contains(&d) {
                    continue;
                }
                seen.push(d.clone());
                let v: Vec<f64> = rigid
                    .iter()
                    .filter(|o| o.design() == d)
                    .filter_map(|o| get(&o.metrics))
                    .collect();
                if !v.is_empty() {
                    p.hlines.push(Rule {
                        label: String::new(),
                        at: v.iter().sum::<f64>() / v.len() as f64,
                        look: st.look(r, false),
                    });
                }
            }
            p
        })
        .collect();
    shared_x(&mut panels);
    plot::draw(path, &panels, 2, 2)
}

/// Fig. 9: the impulse over its window (the paper's 0.1 s) against U0.
pub fn fig9(runs: &[&RunResult], path: &Path) -> Result<()> {
    let st = Styler::new(runs);
    let mut windows: Vec<String> = runs
        .iter()
        .filter_map(|r| r.metrics.impulse_window)
        .map(gannet_core::quantity::number)
        .collect();
    windows.dedup();
    let window = match windows.as_slice() {
        [w] => format!("{w} s"),
        _ => "each run's impulse_window".into(),
    };
    let p = Panel {
        title: format!("Impulse over {window} vs impact speed (Fig. 9)"),
        x_label: "U0 (m/s)".into(),
        y_label: "I = int m1 f1 dt (N s)".into(),
        series: curves(runs, &st, &|r| {
            Some((r.metrics.u0, r.metrics.impulse_body?))
        }),
        legend: st.legend(),
        ..Default::default()
    };
    plot::draw(path, &[p], 1, 1)
}

/// Fig. 10: the normalised jerk of the body (a) and the nose (b) against U0, on log axes.
pub fn fig10(runs: &[&RunResult], path: &Path) -> Result<()> {
    let st = Styler::new(runs);
    let panel = |title: &str, y: &str, get: fn(&Metrics) -> Option<f64>| Panel {
        title: format!("{title} (Fig. 10)"),
        x_label: "U0 (m/s)".into(),
        y_label: y.into(),
        series: curves(runs, &st, &|r| Some((r.metrics.u0, get(&r.metrics)?))),
        log_y: true,
        legend: st.legend(),
        ..Default::default()
    };
    let mut panels = [
        panel(
            "a) body jerk vs impact speed",
            "J* body (s/m, as the paper defines it)",
            |m| m.jerk_star_body,
        ),
        panel(
            "b) nose jerk vs impact speed",
            "J* nose (s/m, as the paper defines it)",
            |m| m.jerk_star_nose,
        ),
    ];
    shared_x(&mut panels);
    plot::draw(path, &panels, 1, 2)
}

/// Fig. 8: the energy against the nose depth up to `depth_max`, over `E0`: a) kinetic + spring,
/// b) the sprung runs minus their rigid counterparts, c) kinetic, d) spring; grey lines at each
/// cone's `L_p` (in its line style).
pub fn fig8(runs: &[&RunResult], depth_max: f64, path: &Path) -> Result<()> {
    let st = Styler::new(runs);
    let traces: Vec<EnergyTrace> = runs
        .par_iter()
        .map(|r| energy_trace(&r.scenario, depth_max))
        .collect::<Result<_>>()?;
    let reached = traces.iter().map(|t| t.reached).fold(depth_max, f64::min);
    let mut lp: Vec<Rule> = vec![];
    for r in runs {
        let (b, at) = (r.metrics.beta_deg, r.metrics.peak_depth);
        if !lp.iter().any(|l| l.at == at) {
            lp.push(Rule {
                label: format!("L_p of beta = {b} deg"),
                at,
                look: Look::dashed(Colour::Grey, st.dash(b)),
            });
        }
    }
    let u0 = speeds(runs);
    let mut legend = st.legend();
    legend.extend(lp.iter().map(|l| LegendEntry::new(l.label.clone(), l.look)));
    let panel = |title: &str, y: &str, pick: fn(&EnergyTrace) -> &Vec<(f64, f64)>| Panel {
        title: format!("{title}, U0 = {u0} m/s (Fig. 8)"),
        x_label: "nose depth S (m)".into(),
        y_label: y.into(),
        series: runs
            .iter()
            .zip(&traces)
            .filter(|(_, t)| !pick(t).is_empty())
            .map(|(r, t)| {
                Series::new(
                    format!("{} {}", r.spring(), r.design()),
                    pick(t).clone(),
                    st.look(r, false),
                )
            })
            .collect(),
        vlines: lp.clone(),
        x_range: Some((0.0, reached)),
        legend: legend.clone(),
        ..Default::default()
    };
    let panels = [
        panel("a) kinetic + spring energy", "(E_k + E_s) / E0 (-)", |t| {
            &t.total
        }),
        panel("b) sprung minus rigid", "dE / E0 (-)", |t| &t.difference),
        panel("c) kinetic energy", "E_k / E0 (-)", |t| &t.kinetic),
        panel("d) spring energy", "E_s / E0 (-)", |t| &t.spring_if_sprung),
    ];
    plot::draw(path, &panels, 2, 2)
}

/// The sweep's figures into `dir`: Figs. 7 (a-d), 9 and 10 (a, b) over every run, and Fig. 8
/// over the runs at the highest impact speed, down to the deepest body end.
pub fn figures(results: &[RunResult], dir: &Path) -> Result<Vec<PathBuf>> {
    let all: Vec<&RunResult> = results.iter().collect();
    let mut written = vec![];
    let f = dir.join("fig7_peaks_vs_omega.png");
    fig7(&all, &f)?;
    written.push(f);
    let f = dir.join("fig9_impulse_vs_speed.png");
    fig9(&all, &f)?;
    written.push(f);
    let f = dir.join("fig10_jerk_vs_speed.png");
    fig10(&all, &f)?;
    written.push(f);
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
    fig8(&fast, depth, &f)?;
    written.push(f);
    Ok(written)
}
