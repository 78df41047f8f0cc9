//! Many runs at once: a sweep run in parallel, its CSV and the paper's figures drawn from it.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use gannet_core::chain::Chain;
use gannet_core::metrics::{self, Metrics};
use gannet_core::projectile::Projectile;
use gannet_core::scenario::{Scenario, SweepRun};
use gannet_core::simulate::{Sample, simulate, simulate_sampled};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

use gannet::plot::{self, Mark, Panel, Series};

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
        let s: Vec<String> = self
            .settings
            .iter()
            .filter(|(k, _)| !k.starts_with("entry."))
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
}

/// A swept field's short label: the declared symbol (`beta`), else the key's last part.
fn short(key: &str) -> &str {
    match gannet_core::parameters::ALL.iter().find(|q| q.key == key) {
        Some(q) => q.symbol,
        None => key.rsplit('.').next().unwrap_or(key),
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
pub fn write_csv(results: &[RunResult], path: &Path) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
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
    w.write_record(&head)?;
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
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}

/// `dE/E0 = (E_sprung - E_rigid) / E0` against the nose depth S (SPEC 4), the rigid run being
/// the same nose on one body of the same total mass. Sampled every 10 us and interpolated in S.
pub fn energy_difference(sc: &Scenario) -> Result<Vec<(f64, f64)>> {
    let p = &sc.projectile;
    let u0 = sc.entry.impact_speed(p.law().water().g);
    let e0 = p.initial_energy(u0);
    let every = 1e-5;
    let trace = |proj: &Projectile| -> Result<Vec<(f64, f64)>> {
        let mut v = vec![];
        simulate_sampled(proj, sc.entry, &sc.run, every, &mut |s: &Sample| {
            if s.t >= 0.0 {
                v.push((proj.depth(s.y), proj.energy(s.y).mechanical()));
            }
        })?;
        Ok(v)
    };
    let sprung = trace(p)?;
    let rigid = trace(&Projectile::new(
        Chain::rigid(p.chain().total_mass()),
        *p.law(),
    )?)?;
    // Energy at the first time a trace reaches depth s.
    let at = |tr: &[(f64, f64)], s: f64| -> Option<f64> {
        tr.windows(2)
            .find(|w| w[0].0 <= s && w[1].0 >= s && w[1].0 > w[0].0)
            .map(|w| {
                let a = (s - w[0].0) / (w[1].0 - w[0].0);
                w[0].1 + a * (w[1].1 - w[0].1)
            })
    };
    let top = sprung
        .iter()
        .map(|x| x.0)
        .fold(0.0, f64::max)
        .min(rigid.iter().map(|x| x.0).fold(0.0, f64::max));
    let n = 400;
    Ok((1..=n)
        .filter_map(|i| {
            let s = top * i as f64 / n as f64;
            Some((s, (at(&sprung, s)? - at(&rigid, s)?) / e0))
        })
        .collect())
}

/// The sweep's figures into `dir`: C_max against omega0 h/U0 (Fig. 7a), jerk against U0
/// (Fig. 10a), impulse against U0 (Fig. 9) and dE/E0 against depth (Fig. 8b).
pub fn figures(results: &[RunResult], dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)?;
    let mut designs: Vec<String> = vec![];
    for r in results {
        if !designs.contains(&r.design()) {
            designs.push(r.design());
        }
    }
    let curve = |f: &dyn Fn(&RunResult) -> Option<(f64, f64)>, only_sprung: bool| -> Vec<Series> {
        designs
            .iter()
            .enumerate()
            .filter_map(|(ci, d)| {
                let mut pts: Vec<(f64, f64)> = results
                    .iter()
                    .filter(|r| &r.design() == d && (!only_sprung || r.is_sprung()))
                    .filter_map(f)
                    .collect();
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                (!pts.is_empty()).then(|| Series {
                    label: d.clone(),
                    points: pts,
                    mark: Mark::LinePoints,
                    colour: ci,
                })
            })
            .collect()
    };
    let mut written = vec![];

    // Fig. 7a: sprung C_max body against omega0 h / U0, rigid designs as horizontal lines.
    let mut p7 = Panel {
        title: "Body peak force coefficient vs normalised eigenfrequency (Fig. 7a)".into(),
        x_label: "omega0 h / U0 (-)".into(),
        y_label: "C_max body (-)".into(),
        series: curve(
            &|r| Some((r.metrics.omega0_h_over_u0, r.metrics.c_max_body?)),
            true,
        ),
        ..Default::default()
    };
    for (ci, d) in designs.iter().enumerate() {
        let rigid: Vec<f64> = results
            .iter()
            .filter(|r| &r.design() == d && !r.is_sprung())
            .filter_map(|r| r.metrics.c_max_body)
            .collect();
        if !rigid.is_empty() {
            p7.hlines.push((
                format!("{d} (rigid)"),
                rigid.iter().sum::<f64>() / rigid.len() as f64,
                ci,
            ));
        }
    }
    let f = dir.join("fig7a_cmax_vs_omega.png");
    plot::draw(&f, &[p7], 1, 1)?;
    written.push(f);

    let p10 = Panel {
        title: "Body jerk vs impact speed (Fig. 10a)".into(),
        x_label: "U0 (m/s)".into(),
        y_label: "J* body (s/m, as the paper defines it)".into(),
        series: curve(&|r| Some((r.metrics.u0, r.metrics.jerk_star_body?)), false),
        log_y: true,
        ..Default::default()
    };
    let f = dir.join("fig10a_jerk_vs_speed.png");
    plot::draw(&f, &[p10], 1, 1)?;
    written.push(f);

    let p9 = Panel {
        title: "Impulse over 0.1 s vs impact speed (Fig. 9)".into(),
        x_label: "U0 (m/s)".into(),
        y_label: "I = int m1 f1 dt (N s)".into(),
        series: curve(&|r| Some((r.metrics.u0, r.metrics.impulse_body?)), false),
        ..Default::default()
    };
    let f = dir.join("fig9_impulse_vs_speed.png");
    plot::draw(&f, &[p9], 1, 1)?;
    written.push(f);

    // Fig. 8b: the energy difference of sprung runs, at most eight (the fastest first).
    let mut sprung: Vec<&RunResult> = results.iter().filter(|r| r.is_sprung()).collect();
    sprung.sort_by(|a, b| b.metrics.u0.total_cmp(&a.metrics.u0));
    let top_speed = sprung.first().map(|r| r.metrics.u0);
    let chosen: Vec<&RunResult> = sprung
        .into_iter()
        .filter(|r| Some(r.metrics.u0) == top_speed)
        .take(8)
        .collect();
    let curves: Result<Vec<Series>> = chosen
        .par_iter()
        .enumerate()
        .map(|(i, r)| {
            Ok(Series {
                label: format!("{} U0={}", r.design(), r.metrics.u0),
                points: energy_difference(&r.scenario)?,
                mark: Mark::Line,
                colour: i,
            })
        })
        .collect();
    let p8 = Panel {
        title: "Energy of the sprung projectile minus the rigid one (Fig. 8b)".into(),
        x_label: "nose depth S (m)".into(),
        y_label: "dE / E0 (-)".into(),
        series: curves?,
        ..Default::default()
    };
    let f = dir.join("fig8b_energy_vs_depth.png");
    plot::draw(&f, &[p8], 1, 1)?;
    written.push(f);
    Ok(written)
}
