//! FMI call costs through the exported C functions: `cargo bench -p gannet-fmu`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use gannet_fmu::exports::*;
use gannet_fmu::fmi2::*;
use gannet_fmu::models::packages;

// The tests' minimal host (callbacks capturing the log), shared rather than written again.
#[path = "../tests/common/mod.rs"]
mod common;

/// An initialized instance of the `n`-segment projectile (`kind` 0 = ME, 1 = CS).
fn instance(n: usize, kind: i32) -> common::Fmu {
    let f = common::Fmu::new(&packages(n).unwrap().pop().unwrap(), kind);
    assert_eq!(f.init(0.0, None), fmi2Status::fmi2OK);
    f
}

fn derivatives(c: &mut Criterion) {
    let mut g = c.benchmark_group("fmi2SetContinuousStates + fmi2GetDerivatives");
    for n in [2usize, 50] {
        let host = instance(n, 0);
        let fmu = host.c;
        fmi2EnterContinuousTimeMode(fmu);
        let nx = 2 * n + 4;
        let mut x = vec![0.0; nx];
        unsafe { fmi2GetContinuousStates(fmu, x.as_mut_ptr(), nx) };
        x[n - 1] = 0.01;
        let mut dx = vec![0.0; nx];
        g.bench_with_input(BenchmarkId::new("N", n), &n, |b, _| {
            b.iter(|| unsafe {
                fmi2SetContinuousStates(fmu, x.as_ptr(), nx);
                fmi2GetDerivatives(fmu, dx.as_mut_ptr(), nx);
                black_box(dx[nx - 5])
            })
        });
    }
    g.finish();
}

fn do_step(c: &mut Criterion) {
    // One 1e-4 s step at the slam (60 deg firm, 3.1 m/s), restored each time from an FMU state.
    let host = instance(2, 1);
    let fmu = host.c;
    for k in 0..30 {
        fmi2DoStep(fmu, k as f64 * 1e-4, 1e-4, 1);
    }
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    unsafe { fmi2GetFMUstate(fmu, &mut st) };
    c.bench_function(
        "fmi2DoStep 1e-4 s at the slam (with fmi2SetFMUstate)",
        |b| {
            b.iter(|| {
                fmi2SetFMUstate(fmu, st);
                black_box(fmi2DoStep(fmu, 3e-3, 1e-4, 1))
            })
        },
    );
    c.bench_function("fmi2SetFMUstate alone", |b| {
        b.iter(|| black_box(fmi2SetFMUstate(fmu, st)))
    });
    fmi2FreeInstance(fmu);
}

criterion_group!(benches, derivatives, do_step);
criterion_main!(benches);
