//! An oblique entry in rapier: the paper's rigid 45 deg projectile, nose 20 deg from vertical,
//! moving along its axis at 3.1 m/s plus 1 m/s sideways. Writes a CSV of the nose's trajectory
//! and forces and a plot of both.
//!
//!     cargo run --release --example rapier_oblique -- --out out/rapier_oblique

use std::path::PathBuf;

use clap::Parser;
use gannet::plot::{self, Colour, Dash, Look, Panel, Rule, Series};
use gannet_core::presets::Spring;
use gannet_rapier::prelude::*;
use rapier3d_f64::prelude::*;

/// The paper's colour of the rigid projectile.
const RIGID: Colour = Colour::Palette(0);
#[derive(Parser)]
#[command(name = "rapier_oblique")]
struct Args {
    /// Output folder (CSV and PNG), made in a folder that exists [default: out/rapier_oblique, made
    /// with its parents].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Tilt of the nose from vertical, degrees.
    #[arg(long, default_value_t = 20.0, allow_negative_numbers = true)]
    tilt: f64,
    /// Cross-flow drag coefficient (0: off; an extension beyond the paper).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    cross_flow: f64,
}

/// An error as one line, exit code 2, as the `gannet` CLI does.
fn main() -> std::process::ExitCode {
    gannet::report::main(run)
}

fn run(a: Args) -> anyhow::Result<()> {
    let out = gannet::paths::output_folder_or("--out", a.out.as_deref(), "out/rapier_oblique")?;
    let mut world = PhysicsWorld::default();
    world.integration_parameters.dt = 1e-5;
    let mut water = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let t = a.tilt.to_radians();
    let dir = Vector::new(t.sin(), -t.cos(), 0.0);
    let v = dir * 3.1 + Vector::new(1.0, 0.0, 0.0);
    let p = SegmentedProjectileBuilder::paper(45.0, Spring::Rigid)?
        .tip_at(Vector::new(0.0, 1e-4, 0.0))
        .direction(dir)
        .velocity(v)
        .cross_flow_drag(a.cross_flow)
        .build(&mut world, &mut water)?;
    let mut w = csv::Writer::from_path(out.join("rapier_oblique.csv"))?;
    w.write_record([
        "t",
        "x_tip",
        "y_tip",
        "depth",
        "axial_velocity",
        "added_mass",
        "F_u",
        "F_d",
        "F_cross",
        "F_b",
        "submerged_volume",
        "angle_deg",
    ])?;
    let (mut traj, mut fu, mut fd, mut fb, mut fc) = (vec![], vec![], vec![], vec![], vec![]);
    // The nose body's origin is mid-cone: the tip is half the cone's height up its axis.
    let h = water
        .law(p.nose)
        .ok_or_else(|| anyhow::anyhow!("the nose is not attached"))?
        .cone_height();
    let tip_local = Vector::new(0.0, 0.5 * h, 0.0);
    for k in 0..20_000 {
        water.apply(&mut world)?;
        world.step();
        let b = &world.bodies[p.nose];
        let tip = b.position().transform_point(tip_local);
        let axis = b.position().transform_vector(Vector::Y);
        let d = water.diagnostics(p.nose).unwrap_or_default();
        let time = (k + 1) as f64 * 1e-5;
        let angle = axis.dot(-Vector::Y).clamp(-1.0, 1.0).acos().to_degrees();
        w.write_record(
            [
                time,
                tip.x,
                tip.y,
                d.depth,
                d.axial_velocity,
                d.added_mass,
                d.unsteady,
                d.drag,
                d.cross_flow,
                d.buoyancy,
                d.submerged_volume,
                angle,
            ]
            .map(|x| format!("{x:.9e}")),
        )?;
        traj.push((tip.x, tip.y));
        let ms = time * 1e3;
        fu.push((ms, d.unsteady));
        fd.push((ms, d.drag));
        fb.push((ms, d.buoyancy));
        fc.push((ms, d.cross_flow));
    }
    w.flush()?;
    let path = Panel {
        title: format!("Nose tip trajectory, {} deg from vertical", a.tilt),
        x_label: "x (m)".into(),
        y_label: "y (m), surface at 0".into(),
        series: vec![Series::new("tip", traj, Look::line(RIGID))],
        hlines: vec![Rule {
            label: "free surface".into(),
            at: 0.0,
            look: Look::line(Colour::Grey),
        }],
        ..Default::default()
    };
    let forces = Panel {
        title: "Water forces on the nose".into(),
        x_label: "t (ms)".into(),
        y_label: "force (N)".into(),
        // One projectile (rigid, blue): the forces by line style.
        series: vec![
            Series::new("F_u (unsteady)", fu, Look::line(RIGID)),
            Series::new("F_d (steady drag)", fd, Look::dashed(RIGID, Dash::Dashed)),
            Series::new("F_b (buoyancy)", fb, Look::dashed(RIGID, Dash::Dotted)),
            Series::new("cross-flow drag", fc, Look::dashed(RIGID, Dash::LongDash)),
        ],
        ..Default::default()
    };
    let png = out.join("rapier_oblique.png");
    plot::draw(&png, &[path, forces], 1, 2)?;
    println!(
        "wrote {} and {}",
        out.join("rapier_oblique.csv").display(),
        png.display()
    );
    Ok(())
}
