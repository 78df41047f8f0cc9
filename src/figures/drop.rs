//! The figures of one drop: `simulate --plot`'s force coefficients and the law's forces against
//! `t*`, and `paper`'s rapier3d drop beside the core's. Each takes the sampled run (a
//! [`Traces`] of [`crate::study::series::record`]).

use std::path::Path;

use anyhow::Result;
use gannet_core::observe::law::{F_BUOYANCY, F_DRAG, F_UNSTEADY};
use gannet_core::observe::projectile::{C_BODY, C_NOSE, T_STAR};

use super::plot::{self, Colour, Dash, Look, Panel, Series};
use crate::study::series::Traces;

/// The time axis of every drop figure.
const T_STAR_AXIS: &str = "t* = t U0 / h (-)";

/// The columns [`coefficients_and_forces`] draws, to record with
/// [`crate::study::series::record`].
pub fn drop_columns() -> [&'static str; 6] {
    [
        T_STAR.quantity.name,
        C_BODY.quantity.name,
        C_NOSE.quantity.name,
        F_UNSTEADY.quantity.name,
        F_DRAG.quantity.name,
        F_BUOYANCY.quantity.name,
    ]
}

/// Two panels on the same `t*` range `[0, zoom]`, in the run's colour `c`: C_body and C_nose
/// (titled after the run, `title`), and the law's unsteady, drag and buoyancy forces on the nose.
pub fn coefficients_and_forces(
    tr: &Traces,
    title: &str,
    c: Colour,
    zoom: f64,
    path: &Path,
) -> Result<()> {
    let ts = T_STAR.quantity.name;
    let coefficients = Panel {
        title: format!("Force coefficients, {title}"),
        x_label: T_STAR_AXIS.into(),
        y_label: "C = F / (0.5 rho A U0^2) (-)".into(),
        series: vec![
            Series::new("C_body", tr.xy(ts, C_BODY.quantity.name), Look::line(c)),
            Series::new(
                "C_nose",
                tr.xy(ts, C_NOSE.quantity.name),
                Look::dashed(c, Dash::Dashed),
            ),
        ],
        x_range: Some((0.0, zoom)),
        ..Default::default()
    };
    let forces = Panel {
        title: "Hydrodynamic forces on the nose".into(),
        x_label: T_STAR_AXIS.into(),
        y_label: "force (N)".into(),
        series: vec![
            Series::new(
                "F_u (unsteady)",
                tr.xy(ts, F_UNSTEADY.quantity.name),
                Look::line(c),
            ),
            Series::new(
                "F_d (steady drag)",
                tr.xy(ts, F_DRAG.quantity.name),
                Look::dashed(c, Dash::Dashed),
            ),
            Series::new(
                "F_b (buoyancy)",
                tr.xy(ts, F_BUOYANCY.quantity.name),
                Look::dashed(c, Dash::Dotted),
            ),
        ],
        x_range: Some((0.0, zoom)),
        ..Default::default()
    };
    plot::draw(path, &[coefficients, forces], 1, 2)
}

/// `C_body(t*)` of the core's run (`core`, in the colour `c` of its spring) and of rapier3d's
/// (`rapier`, `(t*, C_body)` pairs), on `t*` in `[0, t_end]`.
pub fn rapier_vs_core(
    core: &Traces,
    rapier: Vec<(f64, f64)>,
    c: Colour,
    t_end: f64,
    path: &Path,
) -> Result<()> {
    let (t_star, c_body) = (T_STAR.quantity.name, C_BODY.quantity.name);
    let panel = Panel {
        title: "rapier3d + hook vs core: 60 deg, firm, 3.1 m/s".into(),
        x_label: T_STAR_AXIS.into(),
        y_label: "C_body (-)".into(),
        series: vec![
            Series::new(
                "core (Dormand-Prince, events)",
                core.xy(t_star, c_body),
                Look::line(c),
            ),
            Series::new(
                "rapier3d-f64, dt = 1e-5 s",
                rapier,
                Look::dashed(Colour::Black, Dash::Dashed),
            ),
        ],
        x_range: Some((0.0, t_end)),
        ..Default::default()
    };
    plot::draw(path, &[panel], 1, 1)
}
