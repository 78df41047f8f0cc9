//! `gannet optimize`'s figure: the objective over the search, and the best design's C_body(t*)
//! beside the paper's rigid projectile and firm spring on the same nose.

use std::path::Path;

use anyhow::Result;
use gannet_core::quantity::Quantity;

use super::plot::{self, Colour, Look, Marker, Panel, Series, Shape};

/// The designs tried, as `(evaluation, objective)` points.
#[derive(Debug, Default)]
pub struct SearchHistory {
    /// The designs that met the constraints.
    pub feasible: Vec<(f64, f64)>,
    /// The others.
    pub infeasible: Vec<(f64, f64)>,
    /// The best feasible objective so far, from the first feasible design on.
    pub running: Vec<(f64, f64)>,
}

/// One design's C_body(t*) curve.
pub struct Curve {
    /// What the legend calls it.
    pub label: String,
    /// `(t*, C_body)`.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub look: Look,
}

/// What the figure draws.
pub struct Search<'a> {
    /// The metric minimised.
    pub objective: &'a Quantity,
    /// The designs tried.
    pub history: SearchHistory,
    /// The best design's cone (deg).
    pub beta: f64,
    /// The impact speed of the curves, when the search was over given speeds (m/s).
    pub speed: Option<f64>,
    /// The best design's curve, then the paper's.
    pub curves: Vec<Curve>,
}

/// Both panels side by side into `path`.
pub fn draw(s: &Search, path: &Path) -> Result<()> {
    plot::draw(path, &[history_panel(s), curves_panel(s)], 1, 2)
}

/// The objective against the evaluations: every design tried (the feasible ones filled, the
/// others hollow) and the best feasible so far; on a log axis when the objectives span more
/// than two decades (all positive).
fn history_panel(s: &Search) -> Panel {
    let SearchHistory {
        feasible,
        infeasible,
        running,
    } = &s.history;
    let q = s.objective;
    let ys = || feasible.iter().chain(infeasible).map(|&(_, y)| y);
    let (lo, hi) = ys().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    let log_y = lo > 0.0 && hi / lo > 100.0;
    // The figures write a pure number's unit `-`.
    let unit = match q.unit {
        "1" | "" => "-",
        u => u,
    };
    let dot = |filled| Marker {
        shape: Shape::Circle,
        filled,
    };
    let mut series = vec![];
    if !feasible.is_empty() {
        series.push(Series::new(
            "design tried, feasible",
            feasible.clone(),
            Look::points(Colour::Grey, dot(true)),
        ));
    }
    if !infeasible.is_empty() {
        series.push(Series::new(
            "design tried, infeasible",
            infeasible.clone(),
            Look::points(Colour::Palette(3), dot(false)),
        ));
    }
    series.push(Series::new(
        "best feasible so far",
        running.clone(),
        Look::line(Colour::Black),
    ));
    Panel {
        title: format!("{} over the search", q.name),
        x_label: "design (evaluation)".into(),
        y_label: format!("{} ({unit})", q.name),
        series,
        log_y,
        ..Default::default()
    }
}

/// The curves against t*, the axis from its first value to a round one past the last.
fn curves_panel(s: &Search) -> Panel {
    let beta = s.beta;
    let mut curves = Panel {
        title: match s.speed {
            Some(u) => format!("C_body of the best design, beta = {beta} deg, U0 = {u} m/s"),
            None => format!("C_body of the best design, beta = {beta} deg"),
        },
        x_label: "t* = t U0 / h (-)".into(),
        y_label: "C_body (-)".into(),
        series: s
            .curves
            .iter()
            .map(|c| Series::new(c.label.clone(), c.points.clone(), c.look))
            .collect(),
        ..Default::default()
    };
    let ts = curves
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|q| q.0));
    let (t0, t1) = ts.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
        (a.min(t), b.max(t))
    });
    if t0.is_finite() && t1 > t0 {
        curves.x_range = Some((t0.min(0.0).floor(), t1.ceil()));
    }
    curves
}
