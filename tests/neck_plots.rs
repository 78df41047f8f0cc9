//! The neck study's plots: an 8-segment neck run, its three PNGs, and the data they draw
//! checked against the model (link forces, the energy ledger, the eigenfrequencies).

mod common;

use std::path::{Path, PathBuf};

use gannet::neck_plots::{self, MAX_LINK_ROWS, MAX_TIMES, NeckHistory};
use gannet_core::neck::NeckSpec;
use gannet_core::observe::{self, Instant};
use gannet_core::prelude::*;
use gannet_core::simulate::{Sample, simulate_sampled};

const U0: f64 = 3.1;
const EVERY: f64 = 1e-4;

/// The paper's 60 deg firm prototype with an 8-segment neck of 40 g (`NeckSpec::uniform`).
fn neck(segments: usize) -> Projectile {
    let chain = NeckSpec::uniform(segments, 0.04).chain(60.0).unwrap();
    let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
    Projectile::new(chain, law).unwrap()
}

/// A run's samples `(t, y, dy)`, the history the plots keep of it and its metrics.
struct Run {
    p: Projectile,
    states: Vec<(f64, Vec<f64>, Vec<f64>)>,
    history: NeckHistory,
    metrics: Metrics,
}

fn run(segments: usize) -> Run {
    let p = neck(segments);
    let mut history = NeckHistory::new(&p, U0);
    let mut states = vec![];
    let sim = simulate_sampled(
        &p,
        Entry::Speed(U0),
        &RunOptions::default(),
        EVERY,
        &mut |s: &Sample| {
            states.push((s.t, s.y.to_vec(), s.dy.to_vec()));
            history.record(&p, s);
        },
    )
    .unwrap();
    Run {
        metrics: sim.metrics(),
        p,
        states,
        history,
    }
}

fn out_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The size of a blank PNG as large as `path`'s: a drawn one compresses far worse.
fn blank_png_size(path: &Path, dir: &Path) -> u64 {
    use plotters::prelude::*;
    let b = std::fs::read(path).unwrap();
    // PNG: 8-byte signature, then the IHDR chunk: length, "IHDR", width, height.
    let dim = |at: usize| u32::from_be_bytes(b[at..at + 4].try_into().unwrap());
    let (w, h) = (dim(16), dim(20));
    let blank = dir.join("blank.png");
    let root = BitMapBackend::new(&blank, (w, h)).into_drawing_area();
    root.fill(&WHITE).unwrap();
    root.present().unwrap();
    drop(root);
    std::fs::metadata(&blank).unwrap().len()
}

#[test]
fn an_eight_segment_neck_gets_its_three_plots() {
    let r = run(8);
    let dir = out_dir("neck-plots");
    let base = dir.join("neck8.png");
    let title = "beta = 60 deg, 8 segments, U0 = 3.1 m/s";
    let files = neck_plots::neck_study_plots(&r.p, &r.history, &base, title).unwrap();
    assert_eq!(files.len(), 3);
    for f in &files {
        assert!(common::is_png(f), "{}", f.display());
        let (size, blank) = (std::fs::metadata(f).unwrap().len(), blank_png_size(f, &dir));
        assert!(
            size > 4 * blank,
            "{}: {size} bytes, blank {blank}",
            f.display()
        );
    }
    assert_eq!(
        files[0].file_name().unwrap(),
        "neck8_link_forces.png",
        "named after the base"
    );
}

#[test]
fn the_heat_map_draws_each_links_spring_and_damper_force() {
    let r = run(8);
    let h = &r.history;
    let c = r.p.chain();
    let n = r.p.segments();
    assert_eq!((h.links, h.rows), (7, 7), "a row per link");
    // Every sample after impact is kept (0.1 s at 1e-4 s is far below MAX_TIMES).
    let after: Vec<_> = r.states.iter().filter(|s| s.0 >= 0.0).collect();
    assert_eq!(h.samples.len(), after.len());
    let mut peak_force = 0.0_f64;
    let mut largest_compression = 0.0_f64;
    for (s, (t, y, _)) in h.samples.iter().zip(after) {
        assert_eq!(s.t, *t);
        assert!((s.t_star - t * U0 / r.p.law().cone_height()).abs() < 1e-12);
        for j in 0..h.links {
            assert_eq!(s.link[j], j);
            // Compression x_j - x_{j+1} (shortening positive) and its rate v_j - v_{j+1}:
            // L_j = k_j e_j + c_j de_j/dt = -(k_j compression_j + c_j rate_j), tension positive.
            let compression = y[j] - y[j + 1];
            let rate = y[n + j] - y[n + j + 1];
            let want = -(c.stiffness[j] * compression + c.damping[j] * rate);
            assert!(
                (s.link_force[j] - want).abs() <= 1e-12 * want.abs().max(1.0),
                "t {t} link {}: {} vs {want}",
                j + 1,
                s.link_force[j]
            );
            assert_eq!(s.compression[j], compression);
            peak_force = peak_force.max(want.abs());
            largest_compression = largest_compression.max(compression);
        }
    }
    assert_eq!(h.peak_link_force(), peak_force);
    // The sampled compressions against the run's max_compression (located on the dense
    // solution, between samples): never above it, and within a few per cent at 1e-4 s.
    let m = r.metrics.max_compression;
    assert!(m > 0.0 && largest_compression <= m * (1.0 + 1e-9));
    assert!(
        largest_compression > 0.95 * m,
        "{largest_compression} vs {m}"
    );
    // The CSV carries the same numbers, one column per link.
    let cols = observe::columns(n);
    let (t, y, dy) = &r.states[200];
    let at = Instant::new(&r.p, U0, *t, y, dy);
    for j in 0..n - 1 {
        let name = format!("compression[{}]", j + 1);
        let col = cols.iter().find(|c| c.name() == name).expect(&name);
        assert_eq!(col.header(), format!("{name} [m]"));
        assert_eq!(col.value(&at), y[j] - y[j + 1]);
    }
}

#[test]
fn the_energy_parts_sum_to_the_ledger() {
    let r = run(8);
    let h = &r.history;
    let e0 = r.p.initial_energy(U0);
    assert_eq!(h.e0, e0);
    let mut neck_seen = 0.0_f64;
    for (s, (t, y, dy)) in h.samples.iter().zip(r.states.iter().filter(|s| s.0 >= 0.0)) {
        let (parts, came_in) = neck_plots::energy_parts(&s.energy, e0);
        let held_and_spent: f64 = parts.iter().sum();
        // The ledger closes to about 1e-6 E0 (docs/model.md section 5): so do the parts drawn.
        assert!(
            (held_and_spent - came_in).abs() < 1e-6,
            "t {}: parts {held_and_spent} vs in {came_in}",
            s.t
        );
        // And the gap is the ledger's own residual, as the CSV reports it.
        let at = Instant::new(&r.p, U0, *t, y, dy);
        let residual = (observe::projectile::LEDGER_RESIDUAL.value)(&at) / e0;
        assert!(
            (held_and_spent - came_in - residual).abs() < 1e-12,
            "t {}",
            s.t
        );
        // The kinetic parts are the kinetic energy.
        let e = &s.energy;
        let k = e.kinetic_body + e.kinetic_neck + e.kinetic_head;
        assert!((k - e.kinetic).abs() <= 1e-14 * e.kinetic);
        neck_seen = neck_seen.max(e.kinetic_neck);
    }
    assert!(neck_seen > 0.0);
    assert!(h.ledger_residual() <= 1e-6);
}

#[test]
fn the_mode_plot_shows_the_reported_eigenfrequencies() {
    let r = run(8);
    let path = out_dir("neck-plots").join("modes8.png");
    let modes = neck_plots::mode_shapes(r.p.chain(), &path, "8 segments").unwrap();
    let m = &r.metrics;
    assert_eq!(modes.len(), m.eigenfrequencies.len());
    assert_eq!(modes[0].omega, m.omega0);
    for (mode, w) in modes.iter().zip(&m.eigenfrequencies) {
        assert_eq!(mode.omega, *w);
        assert!((mode.hertz() - w / std::f64::consts::TAU).abs() < 1e-12 * w);
        assert_eq!(mode.shape.len(), 8);
    }
    assert!(common::is_png(&path));
}

#[test]
fn a_long_neck_keeps_a_bounded_history() {
    // 1000 segments and more than 2 * MAX_TIMES samples of a compression pulse moving up the
    // neck: the rows are groups of links holding each group's most loaded one, the instants are
    // thinned (once).
    let p = neck(1000);
    let n = p.segments();
    let mut h = NeckHistory::new(&p, U0);
    let count = 2 * MAX_TIMES + 100;
    let mut dy = vec![0.0; p.state_len()];
    for k in 0..count {
        let mut y = p.state_at(0.0, U0);
        let j0 = (n - 2) - k * (n - 2) / count;
        // Link j0 shortened by 1 um: segment j0 + 1 pushed up.
        for x in &mut y[j0 + 1..n] {
            *x -= 1e-6;
        }
        p.derivatives(&y, &mut dy);
        h.record(
            &p,
            &Sample {
                t: k as f64 * EVERY,
                y: &y,
                dy: &dy,
            },
        );
    }
    assert_eq!(h.rows, MAX_LINK_ROWS);
    assert!(h.samples.len() <= 2 * MAX_TIMES && h.samples.len() >= MAX_TIMES);
    let dt = h.samples[1].t - h.samples[0].t;
    assert!(
        h.samples
            .windows(2)
            .all(|w| (w[1].t - w[0].t - dt).abs() < 1e-12)
    );
    for s in &h.samples {
        let k = (s.t / EVERY).round() as usize;
        let j0 = (n - 2) - k * (n - 2) / count;
        let row = h.row_of(j0);
        assert_eq!(s.link[row], j0);
        assert!((s.compression[row] - 1e-6).abs() < 1e-15);
        let k_j = p.chain().stiffness[j0];
        assert!((s.link_force[row] + k_j * 1e-6).abs() < 1e-9 * k_j);
    }
    let path = out_dir("neck-plots").join("neck1000_link_forces.png");
    neck_plots::link_force_heatmap(&h, &path, "1000 segments, a synthetic pulse").unwrap();
    assert!(common::is_png(&path));
}

#[test]
fn a_bad_path_is_an_error_that_names_it() {
    let r = run(3);
    let base = Path::new("/nonexistent-folder/run.png");
    let e = neck_plots::neck_study_plots(&r.p, &r.history, base, "3 segments")
        .unwrap_err()
        .to_string();
    assert!(e.contains("/nonexistent-folder/run_link_forces.png"), "{e}");
}

/// `cargo test --release --test neck_plots -- --ignored` draws the plots of four necks into
/// `target/neck-plots-demo/`, to look at: 8, 40 and 200 segments with 40 g of neck, and 40
/// segments with 400 g and a soft neck (1740 N/m), whose compression waves take longer to cross
/// it than the slam lasts (60 deg, 3.1 m/s, sampled every 10 us).
#[test]
#[ignore = "writes demo PNGs into target/neck-plots-demo"]
fn demo_plots() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .unwrap()
        .join("neck-plots-demo");
    std::fs::create_dir_all(&dir).unwrap();
    let heavy = |segments: usize| {
        let mut spec = NeckSpec::uniform(segments, 0.4);
        spec.stiffness = gannet_core::scenario::PerLink::All(1740.0);
        let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
        Projectile::new(spec.chain(60.0).unwrap(), law).unwrap()
    };
    for (name, p, neck_desc) in [
        ("neck8", neck(8), "40 g"),
        ("neck40", neck(40), "40 g"),
        ("neck200", neck(200), "40 g"),
        ("heavy_soft_neck40", heavy(40), "400 g, 1740 N/m"),
    ] {
        let h = NeckHistory::run(&p, Entry::Speed(U0), &RunOptions::default(), 1e-5).unwrap();
        let title = format!(
            "beta = 60 deg, {} segments ({neck_desc}), U0 = {U0} m/s",
            p.segments()
        );
        let base = dir.join(format!("{name}.png"));
        for f in neck_plots::neck_study_plots(&p, &h, &base, &title).unwrap() {
            println!("{}", f.display());
        }
    }
}
