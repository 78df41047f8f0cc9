//! A fit table that a scenario names (`nose.fit_table = "FILE"`, relative to the scenario file)
//! reaches every reader of scenario files: `simulate`, `sweep`, `optimize`, `fmu --scenario`
//! and the rapier builder, and gives the same drop as the table's values written out as
//! `[nose.fit]`.

mod common;

use std::path::Path;
use std::process::Command;

use common::scratch;
use gannet_core::fits::{PAPER_ADDED_MASS_COEFFICIENT, PAPER_PEAK_DEPTH_RATIO, polynomial};
use gannet_core::scenario::ScenarioSpec;

const BETA: f64 = 60.0;
/// The paper's (A 4) with its constant raised from 0.892 to 1.2: a decay the paper's
/// polynomial does not give, so that a reader that ignores the table is caught.
const DECAY: [f64; 3] = [3.67e-4, -5.19e-3, 1.2];

fn gannet(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_gannet"))
        .args(args)
        .output()
        .expect("gannet runs");
    assert!(
        o.status.success(),
        "gannet {args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

/// A folder with `tables/fits.toml` (the raised decay, the paper's other polynomials) and two
/// scenarios of the firm 60 deg prototype at 3.1 m/s: `table.toml` names the table,
/// `inline.toml` gives its values at 60 deg as `[nose.fit]`.
fn scenarios(name: &str) -> std::path::PathBuf {
    let d = scratch(name);
    std::fs::create_dir_all(d.join("tables")).unwrap();
    let list = |c: &[f64]| format!("{c:?}");
    std::fs::write(
        d.join("tables/fits.toml"),
        format!(
            "[nose.fit_polynomials]\npeak_depth_ratio = {}\nadded_mass_coefficient = {}\ndecay = {}\n",
            list(&PAPER_PEAK_DEPTH_RATIO),
            list(&PAPER_ADDED_MASS_COEFFICIENT),
            list(&DECAY)
        ),
    )
    .unwrap();
    let common = "[entry]\nspeed = 3.1\n[projectile]\nspring = \"firm\"\n";
    std::fs::write(
        d.join("table.toml"),
        format!("{common}[nose]\nbeta_deg = {BETA}\nfit_table = \"tables/fits.toml\"\n"),
    )
    .unwrap();
    std::fs::write(
        d.join("inline.toml"),
        format!(
            "{common}[nose]\nbeta_deg = {BETA}\n[nose.fit]\ndecay = {}\n",
            polynomial(&DECAY, BETA)
        ),
    )
    .unwrap();
    d
}

fn metric(json: &str, key: &str) -> f64 {
    let v: serde_json::Value = serde_json::from_str(json).unwrap();
    v[key].as_f64().unwrap_or_else(|| panic!("{key} in {json}"))
}

fn simulate(scenario: &Path) -> String {
    gannet(&[
        "simulate",
        "--scenario",
        scenario.to_str().unwrap(),
        "--json",
    ])
}

#[test]
fn simulate_and_sweep_read_the_table_relative_to_their_file() {
    let d = scenarios("fit-table-simulate");
    let table = metric(&simulate(&d.join("table.toml")), "c_max_body");
    let inline = metric(&simulate(&d.join("inline.toml")), "c_max_body");
    let paper = metric(
        &gannet(&["simulate", "--cone", "60", "--speed", "3.1", "--json"]),
        "c_max_body",
    );
    assert_eq!(
        table, inline,
        "the table's values, written out, give the same drop"
    );
    assert!(
        (table - paper).abs() > 1e-3 * paper,
        "{table} vs the paper's {paper}"
    );

    // A sweep file in another folder names the same table relative to itself.
    std::fs::create_dir_all(d.join("sweeps")).unwrap();
    std::fs::write(
        d.join("sweeps/sweep.toml"),
        "[base]\nnose = { beta_deg = 60, fit_table = \"../tables/fits.toml\" }\n\
         projectile = { spring = \"firm\" }\nentry = { speed = 3.1 }\n\
         [grid]\n\"projectile.damping\" = [10.0]\n",
    )
    .unwrap();
    let out = d.join("sweep-out");
    gannet(&[
        "sweep",
        d.join("sweeps/sweep.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let mut rows = csv::Reader::from_path(out.join("results.csv")).unwrap();
    let header = rows.headers().unwrap().clone();
    let column = header.iter().position(|h| h == "c_max_body [1]").unwrap();
    let row = rows.records().next().unwrap().unwrap();
    let swept: f64 = row[column].parse().unwrap();
    assert!(
        (swept - table).abs() <= 1e-9 * table,
        "{swept} vs simulate's {table}"
    );
}

#[test]
fn optimize_builds_its_designs_with_the_table() {
    let d = scenarios("fit-table-optimize");
    let run = |scenario: &str| {
        let out = d.join(format!("opt-{scenario}"));
        let json = gannet(&[
            "optimize",
            "--scenario",
            d.join(scenario).to_str().unwrap(),
            "--vary",
            "projectile.damping=5..20",
            "--minimize",
            "c_max_body",
            "--max-evaluations",
            "12",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]);
        metric(&json, "objective")
    };
    assert_eq!(run("table.toml"), run("inline.toml"));
}

#[test]
fn an_fmu_of_the_scenario_carries_the_tables_fits() {
    let d = scenarios("fit-table-fmu");
    let out = d.join("fmu");
    gannet(&[
        "fmu",
        "--scenario",
        d.join("table.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let file = std::fs::File::open(out.join("SegmentedProjectile.fmu")).unwrap();
    let mut archive = zip::ZipArchive::new(file).unwrap();
    let design: serde_json::Value =
        serde_json::from_reader(archive.by_name("resources/design.json").unwrap()).unwrap();
    let decay = design["fits"]["decay"].as_f64().unwrap();
    assert_eq!(decay, polynomial(&DECAY, BETA), "{design}");
}

#[test]
fn the_rapier_builder_takes_the_scenarios_fits() {
    use gannet_rapier::prelude::*;
    use rapier3d_f64::prelude::*;
    let d = scenarios("fit-table-rapier");
    let scenario = ScenarioSpec::from_file(&d.join("table.toml"))
        .unwrap()
        .build()
        .unwrap();
    let mut world = PhysicsWorld::default();
    let mut water = WaterEntryHook::new(Water::surface(Vector::ZERO, Vector::Y));
    let projectile = SegmentedProjectileBuilder::from_scenario(&scenario)
        .unwrap()
        .build(&mut world, &mut water)
        .unwrap();
    let law = water.law(projectile.nose).unwrap();
    assert_eq!(law.fits(), scenario.projectile.law().fits());
    assert_eq!(law.fits().decay, polynomial(&DECAY, BETA));
}
