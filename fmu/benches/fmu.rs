//! FMI call costs through the exported C functions: `cargo bench -p gannet-fmu`.

use std::ffi::{CString, c_void};
use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use gannet_fmu::exports::*;
use gannet_fmu::fmi2::*;
use gannet_fmu::models::shipped;

unsafe extern "C" fn quiet(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    _: fmi2String,
) {
}

fn instance(n: usize, kind: i32) -> fmi2Component {
    let m = shipped(n).unwrap().pop().unwrap();
    let guid = CString::new(gannet_fmu::description::guid(m.model.info(), m.segments)).unwrap();
    let cb = fmi2CallbackFunctions {
        // SAFETY: the logger is never called with more than its fixed arguments here (no errors).
        logger: Some(unsafe {
            std::mem::transmute::<
                *const c_void,
                unsafe extern "C" fn(
                    fmi2ComponentEnvironment,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    ...
                ),
            >(quiet as *const c_void)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let c = unsafe {
        fmi2Instantiate(
            c"bench".as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
    fmi2EnterInitializationMode(c);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
    c
}

fn derivatives(c: &mut Criterion) {
    let mut g = c.benchmark_group("fmi2SetContinuousStates + fmi2GetDerivatives");
    for n in [2usize, 50] {
        let fmu = instance(n, 0);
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
        fmi2FreeInstance(fmu);
    }
    g.finish();
}

fn do_step(c: &mut Criterion) {
    // One 1e-4 s step at the slam (60 deg firm, 3.1 m/s), restored each time from an FMU state.
    let fmu = instance(2, 1);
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
