//! The checked-in modelDescription.xml files are what the generator writes, and GUIDs follow
//! the description.

mod common;

use common::xml;
use gannet_fmu::description::guid;
use gannet_fmu::description3;
use gannet_fmu::models::{self, packages};

#[test]
fn checked_in_descriptions_match_the_generator() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription");
    for m in packages(2).unwrap() {
        let path = format!("{root}/{}/modelDescription.xml", m.identifier());
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            on_disk == m.model_description(),
            "{path} differs from the generator: run `cargo run --release -- fmu --descriptions modelDescription` and commit"
        );
    }
}

#[test]
fn guid_is_a_stable_hash_of_the_description() {
    let a = models::segmented_projectile(2);
    let b = models::segmented_projectile(2);
    assert_eq!(
        guid(a.info(), Some(2)),
        guid(b.info(), Some(2)),
        "same FMU, same GUID"
    );
    let c = models::segmented_projectile(5);
    assert_ne!(
        guid(a.info(), Some(2)),
        guid(c.info(), Some(5)),
        "changed FMU, new GUID"
    );
    assert_ne!(
        guid(a.info(), Some(2)),
        guid(models::water_entry_force().info(), None)
    );
    // The binary recognises its own GUIDs and nothing else.
    for n in [1, 2, 5, 50] {
        let m = models::segmented_projectile(n);
        let g = guid(m.info(), Some(n));
        assert_eq!(
            models::from_guid(&g).map(|m| m.info().variables.len()),
            Some(m.info().variables.len())
        );
        let mut bad = g.clone();
        bad.replace_range(g.len() - 3..g.len() - 1, "00");
        assert!(models::from_guid(&bad).is_none() || bad == g);
    }
    assert!(models::from_guid("{not-ours}").is_none());
    assert!(models::from_guid("{gannet-SegmentedProjectile-N0-00}").is_none());
}

#[test]
fn descriptions_declare_what_fmpy_checks() {
    for n in [1, 2, 5] {
        for m in packages(n).unwrap() {
            let x = m.model_description();
            // XSD element order.
            let order = [
                "<ModelExchange",
                "<CoSimulation",
                "<UnitDefinitions",
                "<LogCategories",
                "<DefaultExperiment",
                "<ModelVariables",
                "<ModelStructure",
            ];
            let pos: Vec<usize> = order
                .iter()
                .map(|e| x.find(e).unwrap_or_else(|| panic!("{e} missing")))
                .collect();
            assert!(pos.windows(2).all(|w| w[0] < w[1]), "element order {pos:?}");
            // Every unit used is defined.
            for u in x
                .split("unit=\"")
                .skip(1)
                .map(|s| &s[..s.find('"').unwrap()])
            {
                assert!(
                    x.contains(&format!("<Unit name=\"{u}\">")),
                    "unit {u} undefined"
                );
            }
            assert!(
                x.contains("canGetAndSetFMUstate=\"true\"")
                    && x.contains("canSerializeFMUstate=\"true\"")
            );
        }
    }
}

#[test]
fn documentation_cites_the_paper_and_shows_the_model() {
    for n in [1, 2, 5] {
        for m in packages(n).unwrap() {
            let id = m.identifier();
            let html = m.documentation();
            // The paper, its authors and title; the write-up by its file in the repository.
            for s in [
                "Boom",
                "Truscott",
                "Fish",
                "Habtour",
                "Tuning body shape and stiffness to mitigate water-entry forces",
                "<code>docs/model.md</code>",
            ] {
                assert!(html.contains(s), "{id}: {s} missing");
            }
            // The law's equations with the paper's numbers, for both models.
            for s in [
                "m_a = &rho; &kappa; S<sup>3</sup>",
                "dm/dS = 3 &rho; &kappa; L_p<sup>2</sup> exp(-&tau; u)",
                "F_d = 0.5 &rho; C_ds A_b v |v|",
                "V_s = &pi; R<sup>2</sup> (h / 3 + h_body)",
                "(3.10)",
                "(A 1)",
            ] {
                assert!(html.contains(s), "{id}: {s} missing");
            }
            // The chain only where there is one.
            let chain = html.contains("(m_N + m_a(S)) a_N = m_N g - F_h - L_(N-1)");
            assert_eq!(chain, id == "SegmentedProjectile", "{id}: chain equations");
            if chain {
                assert!(html.contains(&format!("The projectile of {n} segment(s)")));
            }
            // Plain HTML: no script, every table closed, nothing unescaped from the equations.
            assert!(!html.contains("<script"), "{id}: no JS");
            assert_eq!(
                html.matches("<table>").count(),
                html.matches("</table>").count(),
                "{id}: tables"
            );
            assert_eq!(
                html.matches("<tr>").count(),
                html.matches("</tr>").count(),
                "{id}: rows"
            );
            assert!(html.trim_end().ends_with("</html>"));
        }
    }
}

#[test]
fn descriptions_are_well_formed_xml_with_each_section_once() {
    for n in [1, 2, 5] {
        for m in packages(n).unwrap() {
            let id = m.identifier();
            for (version, text) in [
                ("2.0", m.model_description()),
                (
                    "3.0",
                    description3::model_description(m.model.info(), m.segments),
                ),
            ] {
                let root = xml::parse(&text)
                    .unwrap_or_else(|e| panic!("{id} N = {n}, FMI {version}: {e}"));
                assert_eq!(root.name, "fmiModelDescription");
                assert_eq!(root.attr("fmiVersion"), Some(version));
                for section in ["ModelVariables", "ModelStructure", "DefaultExperiment"] {
                    root.child(section);
                }
                // Every model variable, and in 3.0 time and the event indicators.
                let vars = root.child("ModelVariables").children.len();
                let extra = if version == "3.0" {
                    1 + m.model.info().event_indicators
                } else {
                    0
                };
                assert_eq!(
                    vars,
                    m.model.info().variables.len() + extra,
                    "{id} {version}"
                );
            }
        }
    }
}

#[test]
fn the_reader_refuses_what_is_not_well_formed() {
    let ok = xml::parse(r#"<?xml version="1.0"?><a x="1 &amp; 2"><!-- c --><b/><c y='3'></c></a>"#)
        .unwrap();
    assert_eq!(ok.attr("x"), Some("1 & 2"));
    assert_eq!(ok.child("c").attr("y"), Some("3"));
    for bad in [
        "<a><b></a></b>",
        "<a>",
        "<a/><b/>",
        "<a x=1/>",
        "</a>",
        r#"<a x="1" x="2"/>"#,
    ] {
        assert!(xml::parse(bad).is_err(), "{bad}");
    }
}
