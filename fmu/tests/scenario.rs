//! SegmentedProjectile packaged from a scenario (`gannet fmu --scenario`): its N and every start
//! value are the core's build of the scenario, the binary takes them from resources/design.json
//! at instantiation, and the FMU run with them peaks as the core's drop.

mod common;

use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use common::{CS, Fmu, xml};
use gannet_core::scenario::{Scenario, ScenarioSpec};
use gannet_core::simulate::simulate;
use gannet_fmu::description;
use gannet_fmu::exports::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2SetupExperiment,
};
use gannet_fmu::fmi2::fmi2Status::fmi2OK;
use gannet_fmu::models::{Design, Package, design_package, from_token};

/// The scenario file of the neck in docs/fmu.md ("From a scenario file").
const NECK_FILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/neck.toml");

/// An 8-segment neck design with a linear stiffness profile, on a 45 deg nose of its own body
/// length, in water of its own density, dropped from a height, with one fit of its own and
/// tighter run settings.
const DESIGN: &str = r#"
[nose]
beta_deg = 45
h_body = 0.2
[nose.fit]
decay = 1.5
[water]
rho = 998
[entry]
height = 0.5
[projectile.neck]
segments = 8
mass = 0.04
stiffness = 8160
stiffness_profile = { linear = 2.0 }
damping = 10
[run]
duration = 0.05
rtol = 1e-8
output_interval = 5e-5
"#;

/// The rigid prototype (N = 1).
const RIGID: &str = "[nose]\nbeta_deg = 60\n[entry]\nspeed = 3.1\n";

fn spec(text: &str) -> ScenarioSpec {
    ScenarioSpec::from_toml(text).unwrap()
}

fn package(text: &str, source: &str) -> (Package, Vec<String>) {
    let (design, notes) = Design::from_scenario(&spec(text), source).unwrap();
    (design_package(design).unwrap(), notes)
}

/// The FMU's resources/ folder, written as `gannet fmu` zips it, in a scratch folder.
fn resources(name: &str, p: &Package) -> PathBuf {
    let dir = std::env::temp_dir()
        .join(format!("gannet-fmu-scenario-{}-{name}", std::process::id()))
        .join("resources");
    std::fs::create_dir_all(&dir).unwrap();
    for (file, text) in p.resources() {
        std::fs::write(dir.join(file), text).unwrap();
    }
    dir
}

fn uri(dir: &Path) -> CString {
    CString::new(format!("file://{}", dir.display())).unwrap()
}

/// The start values of modelDescription.xml, read back: name to start attribute.
fn starts(xml_text: &str) -> (xml::Element, HashMap<String, String>) {
    let root = xml::parse(xml_text).unwrap();
    let mut out = HashMap::new();
    for v in root.child("ModelVariables").all("ScalarVariable") {
        let name = v.attr("name").unwrap().to_string();
        let ty = &v.children[0];
        if let Some(s) = ty.attr("start") {
            out.insert(name, s.to_string());
        }
    }
    (root, out)
}

/// Every start value of the description is the core's build of the scenario.
fn check_starts(p: &Package, s: &Scenario, paper_fit: bool) {
    let (root, start) = starts(&p.model_description());
    let real = |name: &str| -> f64 {
        start
            .get(name)
            .unwrap_or_else(|| panic!("{name} has no start"))
            .parse()
            .unwrap()
    };
    let proj = &s.projectile;
    let chain = proj.chain();
    let n = chain.masses.len();
    // N: the GUID's, and one m[i] per segment.
    let guid = root.attr("guid").unwrap();
    assert!(guid.contains(&format!("-N{n}-")), "{guid}");
    assert!(
        start.contains_key(&format!("m[{n}]")) && !start.contains_key(&format!("m[{}]", n + 1))
    );
    let nose = proj.law().nose();
    let water = proj.law().water();
    for (name, want) in [
        ("beta_deg", nose.beta_deg),
        ("d", nose.diameter),
        ("h_body", nose.body_length),
        ("rho", water.rho),
        ("g", water.g),
        ("U0", s.entry.impact_speed(water.g)),
    ] {
        assert_eq!(real(name), want, "{name}");
    }
    for i in 0..n {
        assert_eq!(
            real(&format!("m[{}]", i + 1)),
            chain.masses[i],
            "m[{}]",
            i + 1
        );
    }
    for j in 0..n - 1 {
        assert_eq!(real(&format!("k[{}]", j + 1)), chain.stiffness[j]);
        assert_eq!(real(&format!("c[{}]", j + 1)), chain.damping[j]);
    }
    assert_eq!(start["use_prototype_masses"], "false");
    assert_eq!(start["use_paper_fit"], paper_fit.to_string());
    let f = proj.law().fits();
    for (name, want) in [
        ("C_ds", f.drag_coefficient),
        ("Lp_over_h", f.peak_depth_ratio),
        ("k_added_mass", f.added_mass_coefficient),
        ("tau", f.decay),
    ] {
        assert_eq!(real(name), want, "{name}");
    }
    let e = root.child("DefaultExperiment");
    let attr = |a: &str| -> f64 { e.attr(a).unwrap().parse().unwrap() };
    assert_eq!(attr("stopTime"), s.run.duration);
    assert_eq!(attr("tolerance"), s.run.tolerances.rtol);
    assert_eq!(attr("stepSize"), s.output_interval);
}

/// The first local maximum of C_body over a co-simulation of the whole run at the default
/// experiment's tolerance, every `h` seconds; its value and time.
fn fmu_c_max(f: &Fmu, tolerance: f64, stop: f64, h: f64) -> (f64, f64) {
    assert_eq!(f.init(0.0, Some(tolerance)), fmi2OK, "{:?}", f.log());
    let steps = (stop / h).round() as usize;
    let mut c = vec![f.get("C_body")];
    for k in 0..steps {
        assert_eq!(fmi2DoStep(f.c, k as f64 * h, h, 0), fmi2OK, "{:?}", f.log());
        c.push(f.get("C_body"));
    }
    // The core's rule: the first local maximum rising more than 1e-3 above the value at impact.
    let i = (1..c.len() - 1)
        .find(|&i| c[i] > c[0] + 1e-3 && c[i] > c[i - 1] && c[i] >= c[i + 1])
        .expect("a peak");
    (c[i], i as f64 * h)
}

/// The scenario FMU's peak against the core's: the co-simulation integrates with the core's
/// solver at the same relative tolerance, so what differs is the 1 us grid's reading of a
/// smooth maximum (about (omega dt)^2 / 8 relative, below 1e-7 for modes up to 1000 rad/s) and
/// the absolute tolerance (the co-simulation's is rtol / 1000, the core's run.atol): together
/// a few 1e-6 (measured: +1.6e-7 for examples/neck.toml, -1.9e-6 for the 8-segment design).
/// The run goes to `stop` (the run's duration by default); the peak must be within `tolerance`.
fn check_peak(name: &str, p: &Package, s: &Scenario, stop: Option<f64>, tolerance: f64) {
    let dir = resources(name, p);
    let f = Fmu::try_at(p, CS, &uri(&dir)).unwrap();
    let stop = stop.unwrap_or(s.run.duration);
    let (c, t) = fmu_c_max(&f, s.run.tolerances.rtol, stop, 1e-6);
    let m = simulate(&s.projectile, s.entry, &s.run).unwrap();
    let (core, core_t) = (m.c_max_body.unwrap(), m.t_max_body.unwrap());
    let rel = c / core - 1.0;
    println!(
        "{name}: FMU C_max body {c:.7} at {t:.6} s, core {core:.7} at {core_t:.6} s: {rel:+.2e}"
    );
    assert!(rel.abs() < tolerance, "{name}: {c} vs {core}");
    assert!((t - core_t).abs() < 2e-6, "{name}: {t} vs {core_t}");
}

#[test]
fn the_neck_example_packages_its_five_segments_and_peaks_as_the_core() {
    let text = std::fs::read_to_string(NECK_FILE).unwrap();
    let (p, notes) = package(&text, "neck.toml");
    assert!(notes.is_empty(), "{notes:?}");
    let s = spec(&text).build().unwrap();
    assert_eq!(p.segments, Some(5));
    check_starts(&p, &s, true);
    // The description and the documentation say where the start values come from.
    assert!(
        p.model_description()
            .contains("start values from the scenario neck.toml")
    );
    let html = p.documentation();
    assert!(html.contains("<code>neck.toml</code>: N = 5"), "{html}");
    check_peak("neck", &p, &s, None, 1e-5);
}

#[test]
fn a_neck_design_packages_its_eight_segments_and_peaks_as_the_core() {
    let (p, notes) = package(DESIGN, "design.toml");
    let s = spec(DESIGN).build().unwrap();
    assert_eq!(p.segments, Some(8));
    // The linear profile: the last link twice the first, the seven in series 8160 N/m.
    let k = &s.projectile.chain().stiffness;
    assert!((k[6] / k[0] - 2.0).abs() < 1e-12);
    assert!((1.0 / k.iter().map(|k| 1.0 / k).sum::<f64>() - 8160.0).abs() < 1e-9);
    check_starts(&p, &s, false);
    // The height is U0, the run's absolute tolerance not the co-simulation's: both said.
    assert!(
        notes
            .iter()
            .any(|n| n.contains("entry.height = 0.5 m") && n.contains("U0 = sqrt(2 g H)")),
        "{notes:?}"
    );
    assert!(
        notes
            .iter()
            .any(|n| n.contains("run.atol = 1e-10") && n.contains("1e-11")),
        "{notes:?}"
    );
    check_peak("design", &p, &s, None, 1e-5);
}

#[test]
fn a_rigid_scenario_is_the_one_segment_fmu() {
    let (p, _) = package(RIGID, "rigid.toml");
    let s = spec(RIGID).build().unwrap();
    assert_eq!(p.segments, Some(1));
    check_starts(&p, &s, true);
    // The rigid peak sits on the added mass's kink at S = L_p, where C_body's slope jumps: a
    // grid reads it low by up to its slope times the step, about 700 /s x 1 us = 7e-4 of a
    // C_max near 3, 2.4e-4 relative (measured: -9.9e-5).
    check_peak("rigid", &p, &s, Some(0.02), 3e-4);
}

#[test]
fn the_binary_takes_the_design_from_its_resources_and_the_host_overrides_it() {
    let text = std::fs::read_to_string(NECK_FILE).unwrap();
    let (p, _) = package(&text, "neck.toml");
    let dir = resources("binary", &p);
    let f = Fmu::try_at(&p, CS, &uri(&dir)).unwrap();
    // The start values are the design's before anything is set, and any can be set.
    assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    assert_eq!(f.get("m[2]"), 0.02);
    assert_eq!(f.get("k[4]"), 32640.0);
    assert_eq!(f.set("m[1]", 0.6), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK, "{:?}", f.log());
    assert_eq!(f.get("m[1]"), 0.6);
    // The GUID and the design belong together.
    let guid = description::guid(p.model.info(), p.segments);
    assert!(from_token(&guid, Some(&dir)).is_ok());
    // Without the design the GUID is refused, saying where the design should be.
    let empty =
        std::env::temp_dir().join(format!("gannet-fmu-scenario-{}-none", std::process::id()));
    std::fs::create_dir_all(&empty).unwrap();
    let log = Fmu::try_at(&p, CS, &uri(&empty))
        .err()
        .expect("refused")
        .join("\n");
    assert!(
        log.contains("resources/design.json") && log.contains("not found"),
        "{log}"
    );
    let e = from_token(&guid, None).err().unwrap();
    assert!(e.contains("gave no resource location"), "{e}");
    // An edited design is refused too (its GUID is another).
    let edited = std::fs::read_to_string(dir.join("design.json"))
        .unwrap()
        .replace("0.5268", "0.5269");
    let other = dir.parent().unwrap().join("edited");
    std::fs::create_dir_all(&other).unwrap();
    std::fs::write(other.join("design.json"), edited).unwrap();
    let e = from_token(&guid, Some(&other)).err().unwrap();
    assert!(e.contains("is not the GUID of the design"), "{e}");
    // A design that is no design is named.
    std::fs::write(other.join("design.json"), "{}").unwrap();
    let e = from_token(&guid, Some(&other)).err().unwrap();
    assert!(e.contains("design.json is not a gannet design"), "{e}");
    // A design without end (a device) is read only to the bound, and named.
    std::fs::remove_file(other.join("design.json")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", other.join("design.json")).unwrap();
    let e = from_token(&guid, Some(&other)).err().unwrap();
    assert!(e.contains("design.json is larger than 8 MiB"), "{e}");
    // The default FMUs need no resources, wherever the host says they are.
    let default = gannet_fmu::models::packages(5).unwrap().pop().unwrap();
    let g = description::guid(default.model.info(), Some(5));
    assert!(from_token(&g, Some(&empty)).is_ok() && from_token(&g, None).is_ok());
}

#[test]
fn resource_locations_read_as_hosts_write_them() {
    use gannet_fmu::models::resource_folder;
    for (uri, path) in [
        ("file:///tmp/a%20b/resources", Some("/tmp/a b/resources")),
        ("file://localhost/tmp/x/", Some("/tmp/x/")),
        ("file:/tmp/x", Some("/tmp/x")),
        ("/tmp/x/resources/", Some("/tmp/x/resources/")),
        ("file://LOCALHOST/tmp/x", Some("/tmp/x")),
        ("http://example.invalid/x", None),
        // Another machine's folder is no local folder on Unix.
        ("file://server/share/x", None),
        ("file:relative/x", None),
        ("", None),
    ] {
        assert_eq!(resource_folder(uri), path.map(PathBuf::from), "{uri}");
    }
}

#[test]
fn resource_locations_on_windows_read_as_windows_hosts_write_them() {
    use gannet_fmu::models::resources::windows_path;
    // (host, decoded path) as resource_folder splits a file: URI, and the Windows path.
    for (host, path, windows) in [
        ("", "/C:/Users/a b/resources", r"C:\Users\a b\resources"),
        ("", "/z:/tmp/x/", r"z:\tmp\x\"),
        ("server", "/share/x", r"\\server\share\x"),
        ("", "/tmp/x", r"\tmp\x"),
    ] {
        assert_eq!(windows_path(host, path), windows, "{host} {path}");
    }
}

#[test]
fn what_an_fmu_cannot_start_from_is_refused_naming_the_field() {
    let e = Design::from_scenario(
        &spec("[nose]\nbeta_deg = 60\n[water]\ng = 0\n[entry]\nheight = 1\n"),
        "still.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("entry.height") && e.contains("water.g = 0") && !e.contains('\n'),
        "{e}"
    );
    // The core's own refusals stay its own, naming the field.
    let e = Design::from_scenario(
        &spec("[nose]\nbeta_deg = 95\n[entry]\nspeed = 3\n"),
        "x.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("nose.beta_deg"), "{e}");
    // Solver settings are the host's: said, not refused.
    let (_, notes) = Design::from_scenario(
        &spec("[nose]\nbeta_deg = 60\n[entry]\nspeed = 3\n[run]\nmax_step = 1e-4\nsolver = \"implicit\"\nmax_samples = 100\n"),
        "x.toml",
    )
    .unwrap();
    for field in ["run.max_step", "run.solver", "run.max_samples"] {
        assert!(
            notes.iter().any(|n| n.starts_with(field)),
            "{field}: {notes:?}"
        );
    }
}
