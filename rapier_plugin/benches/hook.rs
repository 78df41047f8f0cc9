//! The hook's cost per step beside a bare rapier step: `cargo bench -p gannet-rapier --bench hook`.
//!
//! A bench binary rather than criterion because what is asked is a ratio, and on a shared
//! machine the speed drifts by tens of percent between criterion's benchmarks, which run one
//! after the other. Here the variants run interleaved, in rounds: each round times one whole
//! entry of every variant, in a rotating order, so a drift hits all of them alike; the table
//! gives the medians over the rounds of the time per step and of each round's ratio.
//!
//! An entry is the first 10 ms at 3 m/s from the moment the tip touches the water (the slam,
//! when the added mass changes, then the cone wet and the body entering), rebuilt untimed for
//! each round. Beside the bare step and the hook, a third variant sets one user force on every
//! body each step: rapier's own cost of any per-step force (its `get_mut` marks the body
//! modified, and a modified body makes the next step re-group the solver's interactions), the
//! floor under any force hook.

use std::hint::black_box;
use std::time::{Duration, Instant};

use gannet_rapier::prelude::*;
use rapier3d_f64::prelude::*;

/// Steps per entry: 10 ms at dt = 1e-5 s (the 60 deg cone is wet after 5 ms at 3 m/s).
const ENTRY_STEPS: usize = 1000;

#[derive(Clone, Copy, PartialEq)]
enum Variant {
    Bare,
    UserForce,
    Hook,
    HookClipped,
}

/// A projectile of `n` bodies with its tip at the surface, upright or 20 deg from vertical.
fn scene(n: usize, tilted: bool, variant: Variant) -> (PhysicsWorld, WaterEntryHook) {
    let mut world = PhysicsWorld::default();
    world.integration_parameters.dt = 1e-5;
    let mut hook = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    hook.clip_every_collider(variant == Variant::HookClipped);
    let t = if tilted { 20f64.to_radians() } else { 0.0 };
    let dir = Vector::new(t.sin(), -t.cos(), 0.0);
    let b = if n == 1 {
        SegmentedProjectileBuilder::paper(60.0, Spring::Rigid).unwrap()
    } else {
        let mut b = SegmentedProjectileBuilder::new(60.0, 0.052)
            .nose_mass(0.064)
            .segment(0.5268, 0.25);
        for _ in 2..n {
            b = b.segment(0.01, 0.01);
        }
        for _ in 1..n {
            b = b.link(8160.0 * (n - 1) as f64, 1.0);
        }
        b
    };
    b.tip_at(Vector::ZERO)
        .direction(dir)
        .velocity(dir * 3.0)
        .build(&mut world, &mut hook)
        .unwrap();
    (world, hook)
}

/// The time of one whole entry of `variant`, per step.
fn entry(n: usize, tilted: bool, variant: Variant) -> Duration {
    let (mut world, mut hook) = scene(n, tilted, variant);
    let handles: Vec<_> = world.bodies.iter().map(|(h, _)| h).collect();
    let start = Instant::now();
    for _ in 0..ENTRY_STEPS {
        match variant {
            Variant::Bare => {}
            Variant::UserForce => {
                for &h in &handles {
                    let b = world.bodies.get_mut(h).unwrap();
                    b.reset_forces(false);
                    b.add_force(Vector::Y * 1e-3, true);
                }
            }
            Variant::Hook | Variant::HookClipped => hook.apply(black_box(&mut world)).unwrap(),
        }
        world.step();
    }
    start.elapsed() / ENTRY_STEPS as u32
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

fn micros(d: f64) -> String {
    if d >= 1000.0 {
        format!("{:.3} ms", d / 1000.0)
    } else {
        format!("{d:.3} us")
    }
}

fn main() {
    // `cargo bench` passes `--bench`; a filter such as `tilted` or `n=20` selects rows.
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let budget = Duration::from_secs(8); // per scene
    println!(
        "| scene | bare step | user force + step | hook.apply + step | hook vs bare | hook vs user force | clipped + step |"
    );
    println!("|---|---|---|---|---|---|---|");
    for tilted in [false, true] {
        for n in [1usize, 2, 20] {
            let name = format!("{} n={n}", if tilted { "tilted 20 deg" } else { "upright" });
            if !filter.is_empty() && !filter.iter().any(|f| name.contains(f.as_str())) {
                continue;
            }
            let mut variants = vec![Variant::Bare, Variant::UserForce, Variant::Hook];
            if tilted {
                variants.push(Variant::HookClipped);
            }
            for &v in &variants {
                entry(n, tilted, v); // warm up
            }
            let mut times: Vec<Vec<f64>> = vec![vec![]; variants.len()];
            let started = Instant::now();
            let mut round = 0;
            while round < 5 || (started.elapsed() < budget && round < 400) {
                for k in 0..variants.len() {
                    let i = (k + round) % variants.len();
                    let per_step = entry(n, tilted, variants[i]).as_secs_f64() * 1e6;
                    times[i].push(per_step);
                }
                round += 1;
            }
            let ratio = |a: usize, b: usize| {
                let r: Vec<f64> = times[a].iter().zip(&times[b]).map(|(x, y)| x / y).collect();
                100.0 * (median(r) - 1.0)
            };
            let med: Vec<f64> = times.iter().map(|t| median(t.clone())).collect();
            let clipped = if tilted { micros(med[3]) } else { "-".into() };
            println!(
                "| {name} ({round} rounds) | {} | {} | {} | {:+.1} % | {:+.1} % | {clipped} |",
                micros(med[0]),
                micros(med[1]),
                micros(med[2]),
                ratio(2, 0),
                ratio(2, 1),
            );
        }
    }
}
