//! documentation/index.html, generated from a model's declaration: what the model is, its
//! equations with the paper's numbers, its variables, units and ranges.

use std::fmt::Write;

use super::token::guid;
use super::version::FmiVersion;
use super::xml::{self, esc};
use crate::model::ModelInfo;
use crate::model::variables::Kind;
use gannet_core::quantity::Range;

/// The paper the model comes from, as documentation/index.html cites it.
pub const PAPER: &str = "B. Boom, T. Truscott, F. E. Fish and E. Habtour, <em>Tuning body shape and stiffness to mitigate water-entry forces</em>";

/// Where the model is written up in full: a file of the gannet repository (an FMU is read
/// offline, so no URL).
pub const MODEL_DOC: &str = "docs/model.md";

/// One equation per row: the equation, what it is, the paper's equation number.
fn equations(h: &mut String, title: &str, rows: &[(&str, &str, &str)]) {
    let _ = writeln!(
        h,
        "<h3>{title}</h3>\n<table><tr><th>equation</th><th>what</th><th>paper</th></tr>"
    );
    for (eq, what, number) in rows {
        let _ = writeln!(
            h,
            "<tr><td><code>{eq}</code></td><td>{what}</td><td>{number}</td></tr>"
        );
    }
    let _ = writeln!(h, "</table>");
}

/// A row of an equations table: the equation, what it is, the paper's equation number.
type Row = (&'static str, &'static str, &'static str);

/// The nose's geometry.
const NOSE_GEOMETRY: &[Row] = &[
    (
        "R = d / 2,  h = R / tan(&beta;)",
        "base radius, cone height",
        "",
    ),
    (
        "A_b(S) = &pi; (min(S, h) tan(&beta;))<sup>2</sup>",
        "projected wetted area",
        "",
    ),
    (
        "V_s = &pi; tan<sup>2</sup>(&beta;) S<sup>3</sup> / 3",
        "submerged volume, 0 &lt;= S &lt; h",
        "(3.5)",
    ),
    (
        "V_s = &pi; tan<sup>2</sup>(&beta;) (S h<sup>2</sup> - 2 h<sup>3</sup> / 3)",
        "h &lt;= S &lt; h + h_body",
        "(3.5)",
    ),
    (
        "V_s = &pi; R<sup>2</sup> (h / 3 + h_body)",
        "S &gt;= h + h_body (the paper's third stage, corrected to be continuous)",
        "(3.5)",
    ),
];

/// The law: added mass and the forces.
const ADDED_MASS_AND_FORCES: &[Row] = &[
    (
        "C_ds = 3.4e-2 b<sup>3</sup> - 2.7e-1 b<sup>2</sup> + 8.5e-1 b - 3.8e-2",
        "steady drag coefficient, b = &beta; in radians",
        "(A 1)",
    ),
    (
        "L_p / h = 7.80e-5 B<sup>2</sup> - 3.77e-3 B + 8.63e-1",
        "peak depth over cone height, B = &beta; in degrees",
        "(A 2)",
    ),
    (
        "&kappa; = (8.17e-5 B<sup>2</sup> + 8.38e-3 B + 1.21e-1) tan<sup>3</sup>(&beta;)",
        "added-mass coefficient k times tan<sup>3</sup>(&beta;)",
        "(A 3), (3.8)",
    ),
    (
        "&tau; = 3.67e-4 B<sup>2</sup> - 5.19e-3 B + 8.92e-1",
        "decay rate past L_p",
        "(A 4)",
    ),
    (
        "m_a = &rho; &kappa; S<sup>3</sup>,  dm/dS = 3 &rho; &kappa; S<sup>2</sup>",
        "added mass, S &lt; L_p",
        "(3.8), (3.9)",
    ),
    (
        "dm/dS = 3 &rho; &kappa; L_p<sup>2</sup> exp(-&tau; u),  u = sqrt(S / L_p - 1)",
        "S &gt;= L_p",
        "(3.10)",
    ),
    (
        "m_a = &rho; &kappa; L_p<sup>3</sup> [1 + (6 / &tau;<sup>2</sup>) (1 - exp(-&tau; u) (&tau; u + 1))]",
        "its integral, S &gt;= L_p",
        "(3.11)-(3.13)",
    ),
    (
        "F_u = (dm/dS) v max(v, 0)",
        "unsteady force of the added mass's growth",
        "(3.1)",
    ),
    ("F_d = 0.5 &rho; C_ds A_b v |v|", "steady drag", "(3.3)"),
    ("F_b = &rho; g V_s", "buoyancy", "(3.3)"),
    (
        "F_h = F_u + F_d + F_b,  C_d = 2 (dm/dS) / (&rho; A_b) + C_ds",
        "the water's force on the nose less the added mass's inertia; the paper's total drag coefficient",
        "(3.3), (3.4)",
    ),
    (
        "(M + m_a) a = M g - F_h",
        "a rigid nose of mass M: the added mass has inertia, no weight",
        "(3.1), (3.6)",
    ),
];

/// The projectile of N segments.
const PROJECTILE: &[Row] = &[
    (
        "L_j = k_j e_j + c_j de_j/dt,  e_j = x_(j+1) - x_j",
        "link j between segments j and j + 1 (1 = rear body)",
        "(4.1), (B 1)",
    ),
    (
        "m_i a_i = m_i g + L_i - L_(i-1)",
        "segments i = 1 .. N - 1 (L_0 = L_N = 0)",
        "(4.1), (B 1)",
    ),
    (
        "(m_N + m_a(S)) a_N = m_N g - F_h - L_(N-1),  S = x_N",
        "the nose, the only wetted segment",
        "(B 1)",
    ),
    (
        "f_i = g - a_i",
        "specific force, what an accelerometer on segment i reads",
        "",
    ),
    (
        "C_body = m_1 f_1 / q,  q = 0.5 &rho; &pi; R<sup>2</sup> U0<sup>2</sup>",
        "the body's force coefficient",
        "section 3.2",
    ),
    ("C_nose = (m_N f_N - L_(N-1)) / q", "the nose's", "(4.5)"),
    ("t* = t U0 / h", "non-dimensional time", "section 3.2"),
    (
        "&omega;0 = sqrt(k (m_1 + m_2) / (m_1 m_2))",
        "eigenfrequency, N = 2",
        "(B 4)",
    ),
];

/// The model's equations in plain HTML: the law for every FMU, the chain for the projectile
/// (`segments` is `Some`).
fn model_html(h: &mut String, segments: Option<usize>) {
    let _ = writeln!(
        h,
        "<h2>The model</h2>\n<p>The water-entry force law of {PAPER}. Equation numbers are the paper's. \
         The full write-up (every equation, the conventions and signs, the errata and interpretations \
         with the evidence for each, the prototypes' data, what is and is not modelled) is the file \
         <code>{MODEL_DOC}</code> of the gannet repository.</p>\n\
         <p>Conventions: SI units, the half-angle &beta; in degrees. <code>S</code> is the depth of the nose tip below \
         the undisturbed surface; depth, velocity <code>v = dS/dt</code> and accelerations are positive downward; \
         the water's forces are positive upward. Out of the water (<code>S &lt;= 0</code>) there is no force. \
         The fits hold for cones of 10 to 80 deg; the law is axial only (no cross-flow force, moment or \
         rotational added mass, no air cushion or cavity).</p>"
    );
    equations(h, "Nose geometry", NOSE_GEOMETRY);
    equations(h, "Added mass and forces", ADDED_MASS_AND_FORCES);
    if let Some(n) = segments {
        equations(h, &format!("The projectile of {n} segment(s)"), PROJECTILE);
    }
}

/// What the FMU offers, as the documentation says it.
fn interfaces(version: FmiVersion) -> &'static str {
    match version {
        FmiVersion::Fmi2 => "FMI 2.0 model exchange and co-simulation",
        FmiVersion::Fmi3 => {
            "FMI 3.0 model exchange and co-simulation (instantiation token as the GUID)"
        }
    }
}

/// documentation/index.html of the FMU of FMI `version`: the model, its variables, units and
/// ranges.
pub fn documentation_of(version: FmiVersion, info: &ModelInfo, segments: Option<usize>) -> String {
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title>",
        info.identifier
    );
    let _ = writeln!(
        h,
        "<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}td,th{{border-bottom:1px solid #ccc;padding:2px 8px;text-align:left}}</style></head><body>"
    );
    let _ = writeln!(
        h,
        "<h1>{}</h1>\n<p>{}</p>\n{}",
        info.identifier,
        esc(&info.description),
        info.documentation
    );
    let _ = writeln!(
        h,
        "<p>GUID <code>{}</code>. {}; FMU state get/set and serialization supported.</p>",
        guid(info, segments),
        interfaces(version)
    );
    let e = info.experiment;
    let _ = writeln!(
        h,
        "<p>Default experiment: {} s to {} s, tolerance {}, step {} s.</p>",
        e.start, e.stop, e.tolerance, e.step
    );
    model_html(&mut h, segments);
    let _ = writeln!(
        h,
        "<h2>Variables</h2>\n<table><tr><th>name</th><th>causality</th><th>unit</th><th>range</th><th>start</th><th>description</th></tr>"
    );
    for v in &info.variables {
        let range = if v.range == Range::FINITE || v.kind == Kind::Boolean {
            String::new()
        } else {
            v.range.interval()
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            xml::causality(v.causality),
            v.unit.unwrap_or(""),
            range,
            v.start.map_or(String::new(), |s| s.to_string()),
            esc(&v.description)
        );
    }
    let _ = writeln!(h, "</table></body></html>");
    h
}

/// documentation/index.html of the FMI 2.0 FMU.
pub fn documentation(info: &ModelInfo, segments: Option<usize>) -> String {
    documentation_of(FmiVersion::Fmi2, info, segments)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::packages;

    /// The FMI 3.0 page is the 2.0 one but for the sentence naming the interfaces, as the
    /// packager wrote it before the version switch.
    #[test]
    fn the_fmi3_page_differs_from_the_fmi2_one_in_the_interfaces_alone() {
        for p in packages(2).unwrap() {
            let (info, n) = (p.model.info(), p.segments);
            let replaced = documentation(info, n).replace(
                "FMI 2.0 model exchange and co-simulation",
                "FMI 3.0 model exchange and co-simulation (instantiation token as the GUID)",
            );
            assert_eq!(documentation_of(FmiVersion::Fmi3, info, n), replaced);
        }
    }
}
