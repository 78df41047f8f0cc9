//! One drop of the 60 deg nose at 3.1 m/s on a neck of N segments (the firm spring and the
//! paper's damper shared in series over the links, 40 g of neck), no output requested: what
//! the memory figure of docs/benchmarks.md ("Long necks") measures.
//!
//! ```sh
//! cargo run --release -p gannet-core --example neck_drop -- 10000 implicit 0.1
//! /usr/bin/time -v target/release/examples/neck_drop 10000 implicit 0.1
//! ```

use gannet_core::prelude::*;
use gannet_core::solver::SolverChoice;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).map_or(Ok(1000), |s| s.parse()).expect("N");
    let solver = SolverChoice::parse(args.get(2).map_or("auto", String::as_str))?;
    let duration: f64 = args
        .get(3)
        .map_or(Ok(0.1), |s| s.parse())
        .expect("duration (s)");
    let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default())?;
    let p = Projectile::new(presets::neck(60.0, Spring::Firm, 10.0, n, 0.040)?, law)?;
    let opts = RunOptions {
        duration,
        solver,
        ..Default::default()
    };
    let t = std::time::Instant::now();
    let m = simulate(&p, Entry::Speed(3.1), &opts)?;
    println!(
        "N {n} {solver:?}: {:.1} ms, {} steps, {} rhs; C_max body {:?} at t* {:?}, global {:?} at t* {:?}, nose {:?}; ledger {:.1e}; omega0 {:.3}",
        t.elapsed().as_secs_f64() * 1e3,
        m.steps,
        m.rhs_evals,
        m.c_max_body,
        m.t_star_max_body,
        m.c_global_max_body,
        m.t_star_global_max_body,
        m.c_max_nose,
        m.ledger_max_residual,
        m.omega0,
    );
    Ok(())
}
