//! A five-segment bending neck entering obliquely: rear body, three neck segments and the 60 deg
//! nose on axial springs with bending springs, 20 deg from vertical. Writes a CSV of every
//! segment's position and the nose forces, and a plot.
//!
//!     cargo run --release --example rapier_neck -- --out out/rapier_neck

use std::path::PathBuf;

use clap::Parser;
use gannet::plot::{self, Colour, Dash, Look, Panel, Rule, Series};
use gannet_rapier::prelude::*;
use rapier3d_f64::prelude::*;

#[derive(Parser)]
#[command(name = "rapier_neck")]
struct Args {
    /// Output folder (CSV and PNG), made in a folder that exists [default: out/rapier_neck, made
    /// with its parents].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Bending stiffness of every link, N m/rad.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    bending: f64,
}

/// An error as one line, exit code 2, as the `gannet` CLI does.
fn main() -> std::process::ExitCode {
    gannet::report::main(run)
}

fn run(a: Args) -> anyhow::Result<()> {
    let out = gannet::paths::output_folder_or("--out", a.out.as_deref(), "out/rapier_neck")?;
    let mut world = PhysicsWorld::default();
    world.integration_parameters.dt = 1e-5;
    let mut water = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let tilt = 20f64.to_radians();
    let dir = Vector::new(tilt.sin(), -tilt.cos(), 0.0);
    // The firm spring shared in series over four links: 4 x 8160 N/m each.
    let p = SegmentedProjectileBuilder::new(60.0, 0.052)
        .segment(0.5268, 0.20)
        .segment(0.02, 0.02)
        .segment(0.02, 0.02)
        .segment(0.02, 0.02)
        .nose_mass(0.06428)
        .link(4.0 * 8160.0, 10.0)
        .link(4.0 * 8160.0, 10.0)
        .link(4.0 * 8160.0, 10.0)
        .link(4.0 * 8160.0, 10.0)
        .bending(a.bending, 0.05)
        .tip_at(Vector::new(0.0, 1e-4, 0.0))
        .direction(dir)
        .velocity(dir * 3.1 + Vector::new(0.5, 0.0, 0.0))
        .cross_flow_drag(1.0)
        .build(&mut world, &mut water)?;
    let mut w = csv::Writer::from_path(out.join("rapier_neck.csv"))?;
    let mut head = vec!["t".to_string()];
    for i in 1..=p.segments.len() {
        head.extend([format!("x_{i}"), format!("y_{i}")]);
    }
    head.extend(["depth", "added_mass", "F_u", "F_d", "F_b"].map(String::from));
    w.write_record(&head)?;
    let mut paths: Vec<Vec<(f64, f64)>> = vec![vec![]; p.segments.len()];
    let mut bend = vec![];
    for k in 0..30_000 {
        water.apply(&mut world)?;
        world.step();
        let t = (k + 1) as f64 * 1e-5;
        let mut row = vec![t];
        for (i, &h) in p.segments.iter().enumerate() {
            let c = world.bodies[h].translation();
            row.extend([c.x, c.y]);
            if k % 50 == 0 {
                paths[i].push((c.x, c.y));
            }
        }
        let d = water.diagnostics(p.nose).unwrap_or_default();
        row.extend([d.depth, d.added_mass, d.unsteady, d.drag, d.buoyancy]);
        w.write_record(row.iter().map(|x| format!("{x:.9e}")))?;
        // Angle between the rear body's axis and the nose's: how much the neck bends.
        let ax = |h: RigidBodyHandle| world.bodies[h].position().transform_vector(Vector::Y);
        let angle = ax(p.rear)
            .dot(ax(p.nose))
            .clamp(-1.0, 1.0)
            .acos()
            .to_degrees();
        bend.push((t * 1e3, angle));
    }
    w.flush()?;
    let traj = Panel {
        title: "Segment centres (every 0.5 ms)".into(),
        x_label: "x (m)".into(),
        y_label: "y (m), surface at 0".into(),
        series: paths
            .into_iter()
            .enumerate()
            .map(|(i, pts)| {
                // One spring, one colour (the firm spring's): the segments by line style.
                let look = Look::dashed(Colour::Palette(1), Dash::ALL[i % Dash::ALL.len()]);
                Series::new(format!("segment {}", i + 1), pts, look)
            })
            .collect(),
        hlines: vec![Rule {
            label: "free surface".into(),
            at: 0.0,
            look: Look::line(Colour::Grey),
        }],
        ..Default::default()
    };
    let angle = Panel {
        title: "Neck bending: angle between rear body and nose".into(),
        x_label: "t (ms)".into(),
        y_label: "angle (deg)".into(),
        series: vec![Series::new("", bend, Look::line(Colour::Palette(1)))],
        ..Default::default()
    };
    let png = out.join("rapier_neck.png");
    plot::draw(&png, &[traj, angle], 1, 2)?;
    println!(
        "wrote {} and {}",
        out.join("rapier_neck.csv").display(),
        png.display()
    );
    Ok(())
}
