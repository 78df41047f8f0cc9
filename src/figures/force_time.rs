//! The paper's force-time figures (Figs. 4 and 6): a grid for the body and one for the nose, a
//! row per cone and a column per speed, each panel the springs' C against `t*`, drawn from the
//! runs of [`crate::study::force_time::force_time_cases`].

use std::path::Path;

use anyhow::Result;
use gannet_core::observe::projectile::{C_BODY, C_NOSE, T_STAR};

use super::plot::{self, Look, Panel, Series};
use super::style::spring_colour;
use crate::study::force_time::ForceTimeCase;

/// The body's and the nose's panel of one case, on `t*` in `[0, t_end]`.
fn panels(case: &ForceTimeCase, t_end: f64) -> (Panel, Panel) {
    let (beta, u) = (case.beta, case.u0);
    let mut body = Panel {
        title: format!("body, beta = {beta} deg, U0 = {u} m/s"),
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "C_body (-)".into(),
        x_range: Some((0.0, t_end)),
        ..Default::default()
    };
    let mut nose = Panel {
        title: format!("nose, beta = {beta} deg, U0 = {u} m/s"),
        y_label: "C_nose (-)".into(),
        ..body.clone()
    };
    let (t_star, c_body, c_nose) = (
        T_STAR.quantity.name,
        C_BODY.quantity.name,
        C_NOSE.quantity.name,
    );
    for (spring, ts) in &case.runs {
        let look = Look::line(spring_colour(Some(spring), &[]));
        body.series
            .push(Series::new(spring.label(), ts.xy(t_star, c_body), look));
        nose.series
            .push(Series::new(spring.label(), ts.xy(t_star, c_nose), look));
    }
    (body, nose)
}

/// The body's grid into `body_path` and the nose's into `nose_path`: `cases` cone by cone,
/// `speeds` cases a row, every panel on `t*` in `[0, t_end]`.
pub fn force_time_grids(
    cases: &[ForceTimeCase],
    speeds: usize,
    t_end: f64,
    body_path: &Path,
    nose_path: &Path,
) -> Result<()> {
    let (body, nose): (Vec<Panel>, Vec<Panel>) = cases.iter().map(|c| panels(c, t_end)).unzip();
    let rows = cases.len() / speeds.max(1);
    plot::draw(body_path, &body, rows, speeds)?;
    plot::draw(nose_path, &nose, rows, speeds)
}
