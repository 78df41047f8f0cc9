//! Criterion benchmarks of the core: `cargo bench -p gannet-core`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use gannet_core::ode::OdeSystem;
use gannet_core::paper;
use gannet_core::prelude::*;
use gannet_core::presets::{CONE_ANGLES, IMPACT_SPEEDS};
use gannet_core::solver::SolverChoice;

/// A neck of `n` segments: the paper's rear body and 60 deg nose, with 50 g of neck between
/// them, the firm spring's 8.16 N/mm shared out in series (each link `(n - 1)` times stiffer),
/// each link damped at 5 % of the critical damping of a neck segment on it. The explicit solver's
/// step is bounded by the highest mode, `~2 sqrt(k_j / m_j)`, so the cost grows faster than N.
fn neck(n: usize) -> Projectile {
    let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
    let mut chain = presets::neck(60.0, Spring::Firm, 0.0, n, 0.05).unwrap();
    let c = 0.1 * (chain.stiffness[0] * chain.masses[1]).sqrt();
    chain.damping.fill(c);
    Projectile::new(chain, law).unwrap()
}

/// The targets' neck (docs/model.md section 4): the paper's rear body and 60 deg nose with 40 g of neck between
/// them, the firm spring and the paper's damper both shared in series over the N - 1 links.
fn shared_neck(n: usize) -> Projectile {
    let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
    Projectile::new(
        presets::neck(60.0, Spring::Firm, 10.0, n, 0.040).unwrap(),
        law,
    )
    .unwrap()
}

fn law(c: &mut Criterion) {
    let law = WaterEntryLaw::paper(Nose::paper(80.0), Water::default()).unwrap();
    let mut i = 0u32;
    c.bench_function("law evaluation", |b| {
        b.iter(|| {
            i = i.wrapping_add(1);
            // Depths on both sides of L_p (4.9 mm for 80 deg) and past the cone.
            let s = 1e-4 + (i % 128) as f64 * 1e-4;
            black_box(law.evaluate(black_box(s), black_box(5.0)))
        })
    });
}

fn drops(c: &mut Criterion) {
    let opts = RunOptions::default();
    for spring in [Spring::Rigid, Spring::Firm] {
        let p = paper::prototype(80.0, spring).unwrap();
        c.bench_function(&format!("0.1 s drop, 80 deg {spring:?}, 5.4 m/s"), |b| {
            b.iter(|| black_box(simulate(&p, Entry::Speed(5.4), &opts).unwrap()))
        });
    }
    let study: Vec<(Projectile, f64)> = CONE_ANGLES
        .iter()
        .flat_map(|&beta| {
            [Spring::Rigid, Spring::Firm, Spring::Soft]
                .into_iter()
                .flat_map(move |s| {
                    IMPACT_SPEEDS
                        .iter()
                        .map(move |&u| (paper::prototype(beta, s).unwrap(), u))
                })
        })
        .collect();
    let mut g = c.benchmark_group("paper study");
    g.sample_size(20);
    g.bench_function("90 runs, one thread", |b| {
        b.iter(|| {
            for (p, u) in &study {
                black_box(simulate(p, Entry::Speed(*u), &opts).unwrap());
            }
        })
    });
    g.finish();
}

fn chains(c: &mut Criterion) {
    let mut g = c.benchmark_group("chain drop, 10 ms at 3.1 m/s");
    g.sample_size(10);
    for solver in [SolverChoice::Explicit, SolverChoice::Implicit] {
        let opts = RunOptions {
            duration: 0.01,
            solver,
            ..Default::default()
        };
        for n in [100usize, 1000] {
            let p = neck(n);
            g.bench_with_input(BenchmarkId::new(solver.name(), n), &p, |b, p| {
                b.iter(|| black_box(simulate(p, Entry::Speed(3.1), &opts).unwrap()))
            });
        }
    }
    g.finish();
    // The targets: 0.1 s, the spring and the damper shared. The explicit solver's step falls as
    // 1/N here (N = 1000 does not finish in 10 minutes): it is measured at N = 10 and 100 only.
    let mut g = c.benchmark_group("shared neck, 0.1 s at 3.1 m/s");
    g.sample_size(10);
    for (solver, sizes) in [
        (SolverChoice::Explicit, &[10usize, 100][..]),
        (SolverChoice::Implicit, &[10, 100, 1000, 10_000][..]),
    ] {
        let opts = RunOptions {
            solver,
            ..Default::default()
        };
        for &n in sizes {
            let p = shared_neck(n);
            g.bench_with_input(BenchmarkId::new(solver.name(), n), &p, |b, p| {
                b.iter(|| black_box(simulate(p, Entry::Speed(3.1), &opts).unwrap()))
            });
        }
    }
    g.finish();
    // `auto` on the same drops: the solver it picks for each (its cost estimate is part of the
    // time, and negligible).
    let mut g = c.benchmark_group("auto");
    g.sample_size(10);
    for (name, p, duration) in [
        ("chain drop 10 ms, N = 100", neck(100), 0.01),
        ("chain drop 10 ms, N = 1000", neck(1000), 0.01),
        ("shared neck 0.1 s, N = 10", shared_neck(10), 0.1),
        ("shared neck 0.1 s, N = 1000", shared_neck(1000), 0.1),
        ("shared neck 0.2 ms, N = 10", shared_neck(10), 2e-4),
    ] {
        let opts = RunOptions {
            duration,
            solver: SolverChoice::Auto,
            ..Default::default()
        };
        g.bench_with_input(BenchmarkId::from_parameter(name), &p, |b, p| {
            b.iter(|| black_box(simulate(p, Entry::Speed(3.1), &opts).unwrap()))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("lowest 5 eigenfrequencies (tridiagonal bisection)");
    g.sample_size(10);
    for n in [1000usize, 10_000, 100_000] {
        // 40 g of neck, or 4 mg a segment where that is below a segment's least mass (1e-6 kg):
        // the bisection's cost does not depend on the masses.
        let neck_mass = 0.040_f64.max(4e-6 * n as f64);
        let chain = presets::neck(60.0, Spring::Firm, 10.0, n, neck_mass).unwrap();
        g.bench_with_input(BenchmarkId::from_parameter(n), &chain, |b, c| {
            b.iter(|| black_box(c.lowest_eigenfrequencies(5)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("right-hand side per segment count");
    for n in [2usize, 10, 100, 1000] {
        let p = if n == 2 {
            paper::prototype(60.0, Spring::Firm).unwrap()
        } else {
            neck(n)
        };
        let mut y = p.impact_state(3.1);
        y[n - 1] = 0.01;
        let mut dy = vec![0.0; y.len()];
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                p.rhs(0.0, black_box(&y), &mut dy);
                black_box(dy[0])
            })
        });
    }
    g.finish();
}

criterion_group!(benches, law, drops, chains);
criterion_main!(benches);
