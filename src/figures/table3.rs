//! The paper's Fig. 5: `C_max` (a) and `t*_max` (b) against the cone angle, from the rows of
//! Table 3 as [`gannet_core::paper::table3`] computed them, beside the paper's model column and
//! its experiment.

use std::path::Path;

use anyhow::Result;
use gannet_core::metrics::PeakKind;
use gannet_core::paper::{self, PaperValue, Table3Result, Table3Row};

use super::plot::{self, Colour, LegendEntry, Look, Marker, Panel, Series, Shape};

/// This model's colour.
const OURS: Colour = Colour::Palette(0);

/// The experiment's marker (mean, with its standard deviation as an error bar).
const EXPERIMENT: Marker = Marker {
    shape: Shape::Triangle,
    filled: true,
};

/// The kinds of this model's values the figure tells apart, in the legend's order.
const KINDS: [PeakKind; 2] = [PeakKind::LocalMaximum, PeakKind::AtPeakDepth];

/// The kinds of the paper's model column, in the legend's order.
const PAPER_VALUES: [PaperValue; 2] = [PaperValue::Peak, PaperValue::Transition];

/// One of our values, by how it was found: a filled circle for a local maximum, a hollow one
/// otherwise.
fn kind_marker(k: PeakKind) -> Marker {
    Marker {
        shape: Shape::Circle,
        filled: k == PeakKind::LocalMaximum,
    }
}

/// One of the paper's model values: a square, filled where it is a peak, hollow where it is a
/// transition value.
fn paper_marker(v: PaperValue) -> Marker {
    Marker {
        shape: Shape::Square,
        filled: v == PaperValue::Peak,
    }
}

/// A kind of our value in words (the text and JSON keep the code names).
fn in_words(k: PeakKind) -> &'static str {
    match k {
        PeakKind::LocalMaximum => "first local maximum",
        PeakKind::AtPeakDepth => "value at S = L_p",
        PeakKind::NotReached => "not reached",
    }
}

/// Both panels' legend: this model and only the kinds some point is of, the paper's model's two
/// kinds, the experiment.
fn legend(rows: &[Table3Result]) -> Vec<LegendEntry> {
    let mut legend = vec![LegendEntry::new(
        format!("this model, rigid, {} m/s", paper::TABLE3_SPEED),
        Look::line(OURS),
    )];
    for k in KINDS {
        if rows.iter().any(|r| r.peak_kind == k) {
            legend.push(LegendEntry::new(
                format!("  {}", in_words(k)),
                Look::points(OURS, kind_marker(k)),
            ));
        }
    }
    for v in PAPER_VALUES {
        legend.push(LegendEntry::new(
            format!("paper's model: {}", v.name()),
            Look::points(Colour::Black, paper_marker(v)),
        ));
    }
    legend.push(LegendEntry::new(
        "experiment (mean, sd)",
        Look::points(Colour::Grey, EXPERIMENT),
    ));
    legend
}

/// The paper's value of a quantity in one row of Table 3: its model's, and its experiment's
/// mean and standard deviation where measured.
type PaperColumn = fn(&Table3Row) -> (f64, Option<(f64, f64)>);

/// One quantity of Table 3: its panel's title and axis, whether on a log axis, our value, and
/// the paper's (the model's, and the experiment's mean and standard deviation where measured).
struct Quantity {
    title: &'static str,
    y_label: &'static str,
    log_y: bool,
    ours: fn(&Table3Result) -> f64,
    paper: PaperColumn,
}

/// The series of one quantity: our curve, our points by kind, the paper's model by kind and the
/// experiment with its error bars.
fn series(rows: &[Table3Result], q: &Quantity) -> Vec<Series> {
    let mut series = vec![Series::new(
        "",
        rows.iter().map(|r| (r.beta_deg, (q.ours)(r))).collect(),
        Look::line(OURS),
    )];
    for k in KINDS {
        series.push(Series::new(
            "",
            rows.iter()
                .filter(|r| r.peak_kind == k)
                .map(|r| (r.beta_deg, (q.ours)(r)))
                .collect(),
            Look::points(OURS, kind_marker(k)),
        ));
    }
    for v in PAPER_VALUES {
        series.push(Series::new(
            "",
            paper::TABLE3
                .iter()
                .filter(|t| paper::paper_value(t.beta_deg) == v)
                .map(|t| (t.beta_deg, (q.paper)(t).0))
                .collect(),
            Look::points(Colour::Black, paper_marker(v)),
        ));
    }
    let measured: Vec<(f64, (f64, f64))> = paper::TABLE3
        .iter()
        .filter_map(|t| Some((t.beta_deg, (q.paper)(t).1?)))
        .collect();
    series.push(Series {
        label: String::new(),
        points: measured.iter().map(|&(b, (m, _))| (b, m)).collect(),
        look: Look::points(Colour::Grey, EXPERIMENT),
        y_err: measured.iter().map(|&(_, (_, sd))| sd).collect(),
        width: super::plot::LINE_WIDTH,
    });
    series
}

/// Fig. 5: C_max (a) and t*_max (b) against the cone angle: this model (rigid, 2.2 m/s, marked
/// by how each value was found), the paper's model column (filled where it is a peak, hollow
/// where it is a transition value) and the experiment with its standard deviation.
pub fn fig5(rows: &[Table3Result], path: &Path) -> Result<()> {
    let quantities = [
        Quantity {
            title: "a) peak force coefficient",
            y_label: "C_max (-)",
            log_y: true,
            ours: |r| r.c_max,
            paper: |t| (t.c_max_model, t.c_max_experiment),
        },
        Quantity {
            title: "b) time of the peak",
            y_label: "t*_max (-)",
            log_y: false,
            ours: |r| r.t_star_max,
            paper: |t| (t.t_star_model, t.t_star_experiment),
        },
    ];
    let legend = legend(rows);
    let panels = quantities.map(|q| Panel {
        title: format!("{} (Fig. 5, Table 3)", q.title),
        x_label: "cone half-angle beta (deg)".into(),
        y_label: q.y_label.into(),
        series: series(rows, &q),
        x_range: Some((5.0, 85.0)),
        log_y: q.log_y,
        legend: legend.clone(),
        ..Default::default()
    });
    plot::draw(path, &panels, 1, 2)
}
