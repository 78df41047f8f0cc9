//! The hook's cost per step beside a bare rapier step: `cargo bench -p gannet-rapier --bench hook`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use gannet_rapier::prelude::*;
use rapier3d_f64::prelude::*;

/// A projectile of `n` bodies half-way into the water: upright (every buoyancy exact) or tilted
/// 20 deg (the cylinders' buoyancy clipped from meshes).
fn scene(n: usize, tilted: bool) -> (PhysicsWorld, WaterEntryHook) {
    let mut world = PhysicsWorld::default();
    world.integration_parameters.dt = 1e-5;
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let t = if tilted { 20f64.to_radians() } else { 0.0 };
    let dir = Vector::new(t.sin(), -t.cos(), 0.0);
    let mut b = SegmentedProjectileBuilder::new(60.0, 0.052)
        .nose_mass(0.064)
        .segment(0.5268, 0.25);
    for _ in 2..n {
        b = b.segment(0.01, 0.01);
    }
    if n > 1 {
        for _ in 1..n {
            b = b.link(8160.0 * (n - 1) as f64, 1.0);
        }
    } else {
        b = SegmentedProjectileBuilder::paper(60.0, Spring::Rigid).unwrap();
    }
    b.tip_at(dir * 0.05)
        .direction(dir)
        .velocity(dir * 3.0)
        .build(&mut world, &mut hook)
        .unwrap();
    hook.apply(&mut world).unwrap();
    world.step();
    (world, hook)
}

fn per_step(c: &mut Criterion) {
    for tilted in [false, true] {
        let path = if tilted { "clipped" } else { "exact" };
        let mut g = c.benchmark_group(format!("per step, {path} buoyancy"));
        for n in [1usize, 2, 20] {
            let (mut world, _) = scene(n, tilted);
            g.bench_with_input(BenchmarkId::new("bare world.step", n), &n, |b, _| {
                b.iter(|| world.step())
            });
            let (mut world, mut hook) = scene(n, tilted);
            g.bench_with_input(
                BenchmarkId::new("hook.apply + world.step", n),
                &n,
                |b, _| {
                    b.iter(|| {
                        hook.apply(black_box(&mut world)).unwrap();
                        world.step()
                    })
                },
            );
        }
        g.finish();
    }
}

criterion_group!(benches, per_step);
criterion_main!(benches);
