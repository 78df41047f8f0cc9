//! A rapier scene whose nose force comes from WaterEntryForce.fmu, loaded through the `fmi`
//! crate, beside the same drop with the native hook.
//!
//!     cargo run --release -- fmu --out out/fmu
//!     cargo run --release --example rapier_fmu -- --fmu out/fmu/WaterEntryForce.fmu --json

use std::path::PathBuf;

use clap::Parser;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::traits::FmiImport;
use gannet_core::law::HydroForces;
use gannet_core::presets::{self, Spring};
use gannet_rapier::drop::{DropResult, vertical_drop};
use gannet_rapier::prelude::SegmentedProjectileBuilder;
use gannet_rapier::wetted::ForceLaw;

#[derive(Parser)]
struct Args {
    /// WaterEntryForce.fmu (package it with `cargo run --release -- fmu --out out/fmu`).
    #[arg(long, default_value = "out/fmu/WaterEntryForce.fmu")]
    fmu: PathBuf,
    #[arg(long, default_value_t = 80.0)]
    cone: f64,
    #[arg(long, default_value = "rigid")]
    spring: String,
    #[arg(long, default_value_t = 3.1)]
    speed: f64,
    #[arg(long, default_value_t = 1e-5)]
    dt: f64,
    #[arg(long)]
    json: bool,
}

/// The FMU as the hook's force law: inputs depth and velocity, outputs the law's forces.
struct FmuLaw {
    instance: InstanceCS,
    inputs: [u32; 2],
    outputs: [u32; 7],
}

impl ForceLaw for FmuLaw {
    fn forces(&mut self, depth: f64, velocity: f64) -> HydroForces {
        let mut o = [0.0; 7];
        let ok = self
            .instance
            .set_real(&self.inputs, &[depth, velocity])
            .is_ok()
            && self.instance.get_real(&self.outputs, &mut o).is_ok();
        if !ok {
            return HydroForces {
                hydro: f64::NAN,
                ..Default::default()
            };
        }
        HydroForces {
            added_mass: o[0],
            dm_ds: o[1],
            unsteady: o[2],
            drag: o[3],
            buoyancy: o[4],
            hydro: o[5],
            wetted_area: o[6],
            ..Default::default()
        }
    }
}

/// An error as one line, exit code 2, as the `gannet` CLI does.
fn main() -> std::process::ExitCode {
    match run(Args::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

/// The law of the FMU `a.fmu` for the cone `a.cone`: instantiated for co-simulation and
/// initialised, with the value references the hook reads and writes.
fn fmu_law(a: &Args) -> anyhow::Result<FmuLaw> {
    if !a.fmu.is_file() {
        // The hint names a folder of the project's, never one derived from a path that may be
        // the filesystem's root.
        anyhow::bail!(
            "{} not found: package the FMUs with `cargo run --release -- fmu --out out/fmu`, \
             then pass --fmu out/fmu/WaterEntryForce.fmu",
            a.fmu.display()
        );
    }
    let import: Fmi2Import = fmi::import::from_path(&a.fmu)?;
    let vr = |name: &str| -> anyhow::Result<u32> {
        import
            .model_description()
            .model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
            .ok_or_else(|| anyhow::anyhow!("{name} is not a variable of {}", a.fmu.display()))
    };
    let mut instance = import.instantiate_cs("rapier-nose", false, true)?;
    instance.setup_experiment(None, 0.0, None)?;
    instance.enter_initialization_mode()?;
    instance.set_real(&[vr("beta_deg")?], &[a.cone])?;
    instance.exit_initialization_mode()?;
    Ok(FmuLaw {
        inputs: [vr("depth")?, vr("velocity")?],
        outputs: [
            vr("added_mass")?,
            vr("dm_dS")?,
            vr("F_unsteady")?,
            vr("F_drag")?,
            vr("F_buoyancy")?,
            vr("F_hydro")?,
            vr("wetted_area")?,
        ],
        instance,
    })
}

fn run(a: Args) -> anyhow::Result<()> {
    let law = fmu_law(&a)?;
    let spring = Spring::parse("--spring", &a.spring)?;
    let chain = presets::prototype(a.cone, spring, presets::PAPER_DAMPING)?;
    let build = || SegmentedProjectileBuilder::paper(a.cone, spring);
    let fmu = vertical_drop(
        build()?.law(law),
        a.cone,
        &chain.masses,
        a.speed,
        a.dt,
        0.03,
    )?;
    let native = vertical_drop(build()?, a.cone, &chain.masses, a.speed, a.dt, 0.03)?;
    print_peaks(&fmu, &native, a.json);
    Ok(())
}

/// The FMU's body peak beside the native hook's, as text or one JSON object.
fn print_peaks(fmu: &DropResult, native: &DropResult, json: bool) {
    let dev = (fmu.c_max_body.unwrap_or(f64::NAN) - native.c_max_body.unwrap_or(f64::NAN))
        / native.c_max_body.unwrap_or(f64::NAN);
    if json {
        println!(
            "{}",
            serde_json::json!({
                "c_max_body": fmu.c_max_body, "t_star_max_body": fmu.t_star_max_body,
                "c_max_body_native_hook": native.c_max_body, "t_star_max_body_native_hook": native.t_star_max_body,
                "relative_difference": dev,
            })
        );
    } else {
        println!(
            "C_max body: FMU {:?}, native hook {:?} (difference {:.2e})",
            fmu.c_max_body, native.c_max_body, dev
        );
    }
}
