//! The paper's Figs. 7 to 10 over the runs of a sweep (or the paper's study): the peaks against
//! `omega0 h / U0`, the energy against the depth, the impulse and the jerk against `U0`; each
//! design drawn in the look [`super::style::Styler`] gives it. For a sweep of 3-D cases, the
//! peaks against each 3-D field it varies ([`peaks_vs`]).

use std::path::Path;

use anyhow::Result;
use gannet_core::declare::quantity::Quantity;
use gannet_core::metrics::Metrics;

use super::plot::{self, COLOURS, Colour, Dash, LegendEntry, Look, Marker, Panel, Rule, Series};
use super::style::Styler;
use crate::study::energy::EnergyTrace;
use crate::study::sweep::RunResult;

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
    // Only a sweep with rigid runs has their lines to name.
    let lines = if rigid.is_empty() {
        ""
    } else {
        ", rigid as lines"
    };
    let mut panels: Vec<Panel> = quantities
        .iter()
        .map(|&(name, y, get)| {
            let mut p = Panel {
                title: format!("{name} vs omega0 h / U0{lines} (Fig. 7)"),
                x_label: "omega0 h / U0 (-)".into(),
                y_label: y.into(),
                series: curves(&sprung, &st, &|r| {
                    Some((r.metrics.omega0_h_over_u0, get(&r.metrics)?))
                }),
                legend: legend.clone(),
                ..Default::default()
            };
            p.hlines = rigid_means(&rigid, &st, get);
            p
        })
        .collect();
    shared_x(&mut panels);
    plot::draw(path, &panels, 2, 2)
}

/// A horizontal line per rigid design at the mean of `get` over its runs (its speeds).
fn rigid_means(rigid: &[&RunResult], st: &Styler, get: fn(&Metrics) -> Option<f64>) -> Vec<Rule> {
    let mut seen: Vec<String> = vec![];
    let mut rules = vec![];
    for r in rigid {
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
            rules.push(Rule {
                label: String::new(),
                at: v.iter().sum::<f64>() / v.len() as f64,
                look: st.look(r, false),
            });
        }
    }
    rules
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

/// The peaks against the 3-D field `q` (one of [`gannet_core::scenario::THREE_D`]: a tilt, a
/// sideways speed, a bending stiffness, ...), for a sweep that varies it, where Figs. 7, 9 and
/// 10 put every value of it at one x: C_max of the body (a) and the nose (b), the body's J* (c,
/// log axis) and its impulse (d), one curve per run of the sweep's other settings. Not one of
/// the paper's figures: the paper has no 3-D entries.
pub fn peaks_vs(runs: &[&RunResult], q: &Quantity, path: &Path) -> Result<()> {
    type Get = fn(&Metrics) -> Option<f64>;
    let quantities: [(&str, &str, Get, bool); 4] = [
        ("a) body peak", "C_max body (-)", |m| m.c_max_body, false),
        ("b) nose peak", "C_max nose (-)", |m| m.c_max_nose, false),
        ("c) body jerk", "J* body (s/m)", |m| m.jerk_star_body, true),
        (
            "d) body impulse",
            "I = int m1 f1 dt (N s)",
            |m| m.impulse_body,
            false,
        ),
    ];
    let others = |r: &RunResult| format!("{} {}", r.spring(), r.label(|k| k != q.key));
    let mut keys: Vec<String> = vec![];
    for r in runs {
        if !keys.contains(&others(r)) {
            keys.push(others(r));
        }
    }
    let look = |i: usize| Look {
        colour: Colour::Palette(i % COLOURS),
        line: Some(Dash::ALL[(i / COLOURS) % Dash::ALL.len()]),
        marker: Some(Marker::nth(0)),
    };
    let legend: Vec<LegendEntry> = keys
        .iter()
        .enumerate()
        .map(|(i, k)| LegendEntry::new(k.clone(), look(i)))
        .collect();
    let mut panels: Vec<Panel> = quantities
        .iter()
        .map(|&(name, y, get, log_y)| Panel {
            title: format!("{name} vs {}", q.key),
            x_label: format!("{} ({})", q.key, q.unit),
            y_label: y.into(),
            series: keys
                .iter()
                .enumerate()
                .map(|(i, k)| {
                    let mine: Vec<&RunResult> =
                        runs.iter().copied().filter(|r| others(r) == *k).collect();
                    Series::new(k.clone(), points_over(&mine, q, get), look(i))
                })
                .collect(),
            log_y,
            legend: legend.clone(),
            ..Default::default()
        })
        .collect();
    shared_x(&mut panels);
    plot::draw(path, &panels, 2, 2)
}

/// `get` of each of `runs` against its value of the 3-D field `q`, in order of `q`.
fn points_over(
    runs: &[&RunResult],
    q: &Quantity,
    get: fn(&Metrics) -> Option<f64>,
) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = runs
        .iter()
        .filter_map(|r| Some((r.scenario.three_d.value(q)?, get(&r.metrics)?)))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts
}

/// The 3-D fields the runs take two values of at least: what [`peaks_vs`] has a figure of.
pub fn varied_three_d(runs: &[&RunResult]) -> Vec<&'static Quantity> {
    gannet_core::scenario::THREE_D
        .iter()
        .copied()
        .filter(|q| {
            let mut v: Vec<f64> = runs
                .iter()
                .filter_map(|r| r.scenario.three_d.value(q))
                .collect();
            v.sort_by(f64::total_cmp);
            v.dedup();
            v.len() > 1
        })
        .collect()
}

/// Fig. 8: the energy against the nose depth up to `depth_max`, over `E0`: a) kinetic + spring,
/// b) the sprung runs minus their rigid counterparts, c) kinetic, d) spring; grey lines at each
/// cone's `L_p` (in its line style). `traces` are the runs' (see
/// [`crate::study::energy::energy_traces`]), in the order of `runs`.
pub fn fig8(
    runs: &[&RunResult],
    traces: &[EnergyTrace],
    depth_max: f64,
    path: &Path,
) -> Result<()> {
    let st = Styler::new(runs);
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
            .zip(traces)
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
