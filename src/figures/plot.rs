//! PNG line charts (plotters), one or a grid of panels per file, with labelled axes and units.
//!
//! A series is drawn with a [`Look`]: a colour, a line style and a marker. The figures follow the
//! paper's convention (one colour per spring, one line style per cone angle) so that no two
//! series of a panel look alike; the legend is drawn beside the plot area, never over the data
//! (one legend for the whole figure when every panel has the same). A logarithmic axis is
//! labelled at its powers of ten, `10³`.

use std::path::Path;
use std::sync::Once;

use anyhow::{Result, anyhow};
use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::coord::ranged1d::Ranged;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::FontStyle;

/// A colour: one of the palette's (the first three are the paper's rigid, firm and soft
/// springs: blue, orange, green), or black and grey for references.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Colour {
    Palette(usize),
    Black,
    Grey,
}

/// The palette (matplotlib's tab10 without its grey): the paper's figures use its first three.
const PALETTE: [RGBColor; 9] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// How many distinct palette colours there are.
pub const COLOURS: usize = PALETTE.len();

impl Colour {
    pub(crate) fn rgb(self) -> RGBColor {
        match self {
            Colour::Palette(i) => PALETTE[i % PALETTE.len()],
            Colour::Black => BLACK,
            Colour::Grey => RGBColor(127, 127, 127),
        }
    }
}

/// A line style.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    Solid,
    Dashed,
    Dotted,
    LongDash,
    DenseDash,
}

impl Dash {
    /// Every style, in the order they are handed out.
    pub const ALL: [Dash; 5] = [
        Dash::Solid,
        Dash::Dashed,
        Dash::Dotted,
        Dash::LongDash,
        Dash::DenseDash,
    ];

    /// Dash and gap lengths in pixels; `None` for a solid line.
    pub(crate) fn pattern(self) -> Option<(u32, u32)> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some((9, 5)),
            Dash::Dotted => Some((2, 4)),
            Dash::LongDash => Some((18, 5)),
            Dash::DenseDash => Some((4, 3)),
        }
    }
}

/// A marker shape, drawn filled or hollow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    Circle,
    Square,
    Triangle,
    Diamond,
    InvertedTriangle,
    Cross,
    Plus,
}

impl Shape {
    pub const ALL: [Shape; 7] = [
        Shape::Circle,
        Shape::Square,
        Shape::Triangle,
        Shape::Diamond,
        Shape::InvertedTriangle,
        Shape::Cross,
        Shape::Plus,
    ];
}

/// A marker: its shape, and whether it is filled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Marker {
    pub shape: Shape,
    pub filled: bool,
}

impl Marker {
    /// The `i`-th of the distinct markers (every shape filled, then every shape hollow).
    pub fn nth(i: usize) -> Marker {
        let n = Shape::ALL.len();
        Marker {
            shape: Shape::ALL[i % n],
            filled: (i / n) % 2 == 0,
        }
    }

    /// How many distinct markers [`Marker::nth`] hands out.
    pub const COUNT: usize = 2 * Shape::ALL.len();
}

/// How a series (or a legend entry) is drawn: a colour, a line (or none) and a marker (or none).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Look {
    pub colour: Colour,
    pub line: Option<Dash>,
    pub marker: Option<Marker>,
}

impl Look {
    /// A solid line.
    pub const fn line(colour: Colour) -> Look {
        Look {
            colour,
            line: Some(Dash::Solid),
            marker: None,
        }
    }

    pub const fn dashed(colour: Colour, dash: Dash) -> Look {
        Look {
            colour,
            line: Some(dash),
            marker: None,
        }
    }

    /// Markers alone.
    pub const fn points(colour: Colour, marker: Marker) -> Look {
        Look {
            colour,
            line: None,
            marker: Some(marker),
        }
    }

    pub fn with_marker(mut self, marker: Option<Marker>) -> Look {
        self.marker = marker;
        self
    }
}

/// One labelled curve.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub look: Look,
    /// Symmetric error bars in y, one per point (empty: none).
    pub y_err: Vec<f64>,
    /// The line's width (px).
    pub width: u32,
}

/// The width (px) of a series' line unless it says otherwise, and of a legend's sample line.
pub const LINE_WIDTH: u32 = 2;

impl Series {
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, look: Look) -> Self {
        Series {
            label: label.into(),
            points,
            look,
            y_err: vec![],
            width: LINE_WIDTH,
        }
    }

    /// The same series drawn `width` px wide (its legend entry too).
    pub fn with_width(mut self, width: u32) -> Self {
        self.width = width;
        self
    }
}

/// One line of a legend: a label and the look it stands for (a colour alone is drawn as a solid
/// line of it, a line style alone in black), or a filled box of the colour for a band.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendEntry {
    pub label: String,
    pub look: Look,
    /// Drawn as a filled box of the look's colour: a band of a stacked plot.
    pub band: bool,
    /// The sample line's width (px).
    pub width: u32,
}

impl LegendEntry {
    pub fn new(label: impl Into<String>, look: Look) -> Self {
        LegendEntry {
            label: label.into(),
            look,
            band: false,
            width: LINE_WIDTH,
        }
    }

    /// A band of a stacked plot, filled with `colour` (at [`BAND_OPACITY`]).
    pub fn band(label: impl Into<String>, colour: Colour) -> Self {
        LegendEntry {
            band: true,
            ..LegendEntry::new(label, Look::line(colour))
        }
    }
}

/// How opaque a band of a stacked plot (and its legend box) is drawn.
pub const BAND_OPACITY: f64 = 0.85;

/// A horizontal or vertical reference line.
#[derive(Debug, Clone)]
pub struct Rule {
    pub label: String,
    pub at: f64,
    pub look: Look,
}

/// One panel.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Horizontal reference lines at `y`.
    pub hlines: Vec<Rule>,
    /// Vertical reference lines at `x`.
    pub vlines: Vec<Rule>,
    pub log_y: bool,
    /// The x range; by default the data's. The panels of a grid share theirs.
    pub x_range: Option<(f64, f64)>,
    /// The legend; when empty, one entry per labelled series and reference line.
    pub legend: Vec<LegendEntry>,
}

impl Panel {
    /// The legend drawn for this panel.
    pub fn legend_entries(&self) -> Vec<LegendEntry> {
        if !self.legend.is_empty() {
            return self.legend.clone();
        }
        let series = self
            .series
            .iter()
            .filter(|s| !s.label.is_empty())
            .map(|s| LegendEntry {
                width: s.width,
                ..LegendEntry::new(s.label.clone(), s.look)
            });
        let rules = self
            .hlines
            .iter()
            .chain(&self.vlines)
            .filter(|r| !r.label.is_empty())
            .map(|r| LegendEntry::new(r.label.clone(), r.look));
        series.chain(rules).collect()
    }
}

/// The font family every figure is drawn in (see [`fonts`]).
pub(crate) const FONT: &str = "sans-serif";
/// Font sizes (px): a panel's caption, tick and legend labels, axis descriptions.
pub(crate) const TITLE_SIZE: u32 = 18;
pub(crate) const LABEL_SIZE: u32 = 14;
pub(crate) const AXIS_SIZE: u32 = 16;

/// plotters draws text with ab_glyph and needs a font registered once: DejaVu Sans, shipped by
/// the `dejavu` crate so that no system font is needed.
fn fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

pub(crate) fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("{e}")
}

/// A white PNG canvas of `size` at `path`, with the fonts registered. The file is created first,
/// so that a path that cannot be written is an error naming it (plotters would report its own
/// Debug text at the end); the folder must exist.
pub(crate) fn canvas(
    path: &Path,
    size: (u32, u32),
) -> Result<DrawingArea<BitMapBackend<'_>, Shift>> {
    fonts();
    crate::output::paths::create(path)?;
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    Ok(root)
}

/// Write the canvas `root` of [`canvas`] to its file at `path`.
pub(crate) fn present(root: &DrawingArea<BitMapBackend<'_>, Shift>, path: &Path) -> Result<()> {
    root.present()
        .map_err(|e| anyhow!("writing {}: {e}", path.display()))
}

/// `10` with `n` as a superscript: `10³`, `10⁻²`.
pub fn power_of_ten(n: i32) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::from("10");
    if n < 0 {
        s.push('⁻');
    }
    for d in n.unsigned_abs().to_string().bytes() {
        s.push(SUP[(d - b'0') as usize]);
    }
    s
}

/// `v` to `digits` significant digits, without trailing zeros; outside 1e-4 to 1e6 in powers of
/// ten, `2.5e-6`.
pub(crate) fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let d = digits.max(1) - 1;
    let r: f64 = format!("{v:.d$e}").parse().unwrap_or(v);
    let a = r.abs();
    if !(1e-4..1e6).contains(&a) {
        let e = a.log10().floor() as i32;
        let m = r / 10f64.powi(e);
        let m: f64 = format!("{m:.d$}").parse().unwrap_or(m);
        return format!("{m}e{e}");
    }
    format!("{r}")
}

/// A tick label: the value to six significant digits, without trailing zeros.
fn tick(v: f64) -> String {
    significant(v, 6)
}

/// The tick labels of an axis spanning `range`: [`tick`], with a value that is zero but for
/// rounding (`3.5e-18` on an axis from -1 to 1) written 0.
pub(crate) fn axis_ticks(range: std::ops::Range<f64>) -> impl Fn(&f64) -> String {
    let span = (range.end - range.start).abs();
    move |v: &f64| tick(if v.abs() < 1e-9 * span { 0.0 } else { *v })
}

/// `v` if it is a whole number (but for rounding).
fn whole(v: f64) -> Option<f64> {
    ((v - v.round()).abs() < 1e-9).then(|| v.round())
}

/// Ticks only at whole numbers (indices: segments, links); none between them.
pub(crate) fn integer_tick(v: &f64) -> String {
    whole(*v).map_or_else(String::new, |n| format!("{n}"))
}

/// The panel's y value as plotted: its logarithm on a log axis.
fn y_of(p: &Panel, y: f64) -> Option<f64> {
    if !y.is_finite() {
        return None;
    }
    if p.log_y {
        (y > 0.0).then(|| y.log10())
    } else {
        Some(y)
    }
}

/// The plotted bounds: x (the panel's range or the data's), y (padded; on a log axis, whole
/// decades).
fn bounds(p: &Panel) -> ((f64, f64), (f64, f64)) {
    let in_x = |x: f64| p.x_range.is_none_or(|(a, b)| x >= a && x <= b);
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for s in &p.series {
        for (i, &(x, y)) in s.points.iter().enumerate() {
            if !x.is_finite() || !in_x(x) {
                continue;
            }
            let e = s.y_err.get(i).copied().unwrap_or(0.0);
            for v in [y - e, y + e] {
                if let Some(v) = y_of(p, v) {
                    x0 = x0.min(x);
                    x1 = x1.max(x);
                    y0 = y0.min(v);
                    y1 = y1.max(v);
                }
            }
        }
    }
    for r in &p.hlines {
        if let Some(v) = y_of(p, r.at) {
            y0 = y0.min(v);
            y1 = y1.max(v);
        }
    }
    if let Some((a, b)) = p.x_range {
        (x0, x1) = (a, b);
    } else if x1 > x0 && p.series.iter().any(|s| s.look.marker.is_some()) {
        // Room for the markers at the ends.
        let pad = 0.03 * (x1 - x0);
        (x0, x1) = (x0 - pad, x1 + pad);
    }
    if !x0.is_finite() || !x1.is_finite() {
        (x0, x1) = (0.0, 1.0);
    }
    if !y0.is_finite() {
        (y0, y1) = (0.0, 1.0);
    }
    if x1 <= x0 {
        let w = if x0 == 0.0 { 1.0 } else { 0.05 * x0.abs() };
        (x0, x1) = (x0 - w, x1 + w);
    }
    if p.log_y {
        let (lo, hi) = (y0.floor(), y1.ceil());
        return ((x0, x1), (lo, if hi > lo { hi } else { lo + 1.0 }));
    }
    if y1 <= y0 {
        let w = if y0 == 0.0 { 1.0 } else { 0.05 * y0.abs() };
        (y0, y1) = (y0 - w, y1 + w);
    }
    let pad = 0.05 * (y1 - y0);
    ((x0, x1), (y0 - pad, y1 + pad))
}

/// A marker's radius (px).
pub(crate) const MARKER_RADIUS: i32 = 5;

/// Draw marker `m` centred at pixel `(x, y)` of `area`.
fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    m: Marker,
    c: RGBColor,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let r = MARKER_RADIUS;
    let style = if m.filled {
        c.filled()
    } else {
        c.stroke_width(2)
    };
    let poly = |pts: Vec<(i32, i32)>| -> Result<()> {
        let pts: Vec<(i32, i32)> = pts.into_iter().map(|(a, b)| (x + a, y + b)).collect();
        if m.filled {
            area.draw(&Polygon::new(pts, style)).map_err(err)
        } else {
            let mut closed = pts.clone();
            closed.push(pts[0]);
            area.draw(&PathElement::new(closed, style)).map_err(err)
        }
    };
    match m.shape {
        Shape::Circle => area.draw(&Circle::new((x, y), r, style)).map_err(err),
        Shape::Square => poly(vec![(-r, -r), (r, -r), (r, r), (-r, r)]),
        Shape::Triangle => poly(vec![(0, -r - 1), (r + 1, r), (-r - 1, r)]),
        Shape::InvertedTriangle => poly(vec![(0, r + 1), (r + 1, -r), (-r - 1, -r)]),
        Shape::Diamond => poly(vec![(0, -r - 1), (r + 1, 0), (0, r + 1), (-r - 1, 0)]),
        Shape::Cross | Shape::Plus => {
            let s = c.stroke_width(2);
            let arms = if m.shape == Shape::Cross {
                [((-r, -r), (r, r)), ((-r, r), (r, -r))]
            } else {
                [((-r, 0), (r, 0)), ((0, -r), (0, r))]
            };
            for ((a, b), (cx, cy)) in arms {
                area.draw(&PathElement::new(vec![(x + a, y + b), (x + cx, y + cy)], s))
                    .map_err(err)?;
            }
            Ok(())
        }
    }
}

/// Draw a line through pixel points `pts` of `area` with `dash`.
fn draw_line<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pts: Vec<(i32, i32)>,
    dash: Dash,
    c: RGBColor,
    width: u32,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let style = c.stroke_width(width);
    match dash.pattern() {
        None => area.draw(&PathElement::new(pts, style)).map_err(err),
        Some((on, off)) => area
            .draw(&DashedPathElement::new(pts, on, off, style))
            .map_err(err),
    }
}

const LEGEND_ROW: i32 = 20;

/// The width in pixels of a legend with these entries.
pub(crate) fn legend_width(entries: &[LegendEntry]) -> u32 {
    let chars = entries
        .iter()
        .map(|e| e.label.chars().count())
        .max()
        .unwrap_or(0);
    (56 + 8 * chars as u32).max(110)
}

/// Draw the legend's entries, top-aligned at pixel row `top` of `area`.
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    top: i32,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let font = (FONT, LABEL_SIZE).into_font().color(&BLACK);
    for (i, e) in entries.iter().enumerate() {
        let y = top + LEGEND_ROW * i as i32;
        let c = e.look.colour.rgb();
        if e.band {
            let fill = c.mix(BAND_OPACITY).filled();
            area.draw(&Rectangle::new([(8, y - 6), (38, y + 6)], fill))
                .map_err(err)?;
        } else {
            // An entry that stands for a colour alone is drawn as a solid line of it.
            let line = match (e.look.line, e.look.marker) {
                (None, None) => Some(Dash::Solid),
                (l, _) => l,
            };
            if let Some(d) = line {
                draw_line(area, vec![(6, y), (40, y)], d, c, e.width)?;
            }
            if let Some(m) = e.look.marker {
                draw_marker(area, (23, y), m, c)?;
            }
        }
        area.draw(&Text::new(
            e.label.clone(),
            (48, y - LABEL_SIZE as i32 / 2 - 1),
            font.clone(),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// Which points of a series carry its marker: all of a short series, about a dozen of a long one.
fn marked(n: usize) -> usize {
    if n <= 40 { 1 } else { n.div_ceil(12) }
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &Panel) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let ((x0, x1), (y0, y1)) = bounds(p);
    let chart = frame(area, &p.title)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    draw_chart(chart, p, (x0, x1), (y0, y1))
}

/// The frame of a chart in `area`: its `caption` (none if empty) and the room for the tick labels
/// and axis descriptions.
pub(crate) fn frame<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
) -> ChartBuilder<'a, 'b, DB> {
    let mut b = ChartBuilder::on(area);
    if !caption.is_empty() {
        b.caption(caption, (FONT, TITLE_SIZE));
    }
    b.margin(12).x_label_area_size(45).y_label_area_size(72);
    b
}

/// Describe a chart's axes, `x` and `y` (each with its unit), in the figures' fonts.
pub(crate) fn describe_axes<X: Ranged, Y: Ranged, DB: DrawingBackend>(
    mesh: &mut MeshStyle<'_, '_, X, Y, DB>,
    x: &str,
    y: &str,
) {
    mesh.x_desc(x)
        .y_desc(y)
        .label_style((FONT, LABEL_SIZE))
        .axis_desc_style((FONT, AXIS_SIZE));
}

type XCoord = plotters::coord::types::RangedCoordf64;

/// A chart with linear axes.
pub(crate) type Chart2d<'a, DB> = ChartContext<'a, DB, Cartesian2d<XCoord, XCoord>>;

fn draw_chart<DB: DrawingBackend>(
    mut chart: Chart2d<DB>,
    p: &Panel,
    xs: (f64, f64),
    (y0, y1): (f64, f64),
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    if p.log_y {
        let area = chart.plotting_area();
        let light = RGBColor(225, 225, 225).stroke_width(1);
        for d in y0 as i32..y1 as i32 {
            for m in 2..10 {
                let y = d as f64 + (m as f64).log10();
                area.draw(&PathElement::new(vec![(xs.0, y), (xs.1, y)], light))
                    .map_err(err)?;
            }
        }
    }
    let x_tick = axis_ticks(xs.0..xs.1);
    let y_tick = axis_ticks(y0..y1);
    let mut mesh = chart.configure_mesh();
    describe_axes(&mut mesh, &p.x_label, &p.y_label);
    mesh.x_label_formatter(&x_tick);
    // A log axis holds log10(y), from one whole decade to another: a tick at every decade (or
    // every other one), labelled 10^n, and light lines at 2..9 of each decade drawn by hand.
    let decade = |v: &f64| whole(*v).map_or_else(String::new, |n| power_of_ten(n as i32));
    if p.log_y {
        mesh.y_labels((y1 - y0) as usize + 1)
            .y_label_formatter(&decade)
            .light_line_style(WHITE);
    } else {
        mesh.y_label_formatter(&y_tick);
    }
    mesh.draw().map_err(err)?;
    draw_data(&chart, p, xs)
}

/// The series, error bars and reference lines, in the chart's plot area (clipped to it).
fn draw_data<DB: DrawingBackend>(chart: &Chart2d<DB>, p: &Panel, xs: (f64, f64)) -> Result<()>
where
    DB::ErrorType: 'static,
{
    draw_rules(chart, p, xs)?;
    for s in &p.series {
        draw_series(chart, p, s, xs)?;
    }
    Ok(())
}

/// The pixel of a data point `(x, y)` in the chart's plot area (its own origin, top left).
fn pixel_of<'c, DB: DrawingBackend>(
    chart: &'c Chart2d<DB>,
) -> impl Fn(f64, f64) -> (i32, i32) + 'c {
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let origin = (xr.start, yr.start);
    move |x: f64, y: f64| {
        let (a, b) = chart.backend_coord(&(x, y));
        (a - origin.0, b - origin.1)
    }
}

/// The horizontal and vertical reference lines within `[x0, x1]` and the y range.
fn draw_rules<DB: DrawingBackend>(
    chart: &Chart2d<DB>,
    p: &Panel,
    (x0, x1): (f64, f64),
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let y_range = chart.y_range();
    let area = chart.plotting_area().strip_coord_spec();
    let px = pixel_of(chart);
    // A grey rule is a reference (1 px); a coloured one stands for data (a rigid run's value).
    let width = |r: &Rule| if r.look.colour == Colour::Grey { 1 } else { 2 };
    for r in &p.hlines {
        if let Some(y) = y_of(p, r.at).filter(|y| y_range.contains(y)) {
            let d = r.look.line.unwrap_or(Dash::Solid);
            let pts = vec![px(x0, y), px(x1, y)];
            draw_line(&area, pts, d, r.look.colour.rgb(), width(r))?;
            // A rule that stands for a design carries its marker too, every tenth of the width.
            if let Some(m) = r.look.marker {
                for k in 0..10 {
                    let x = x0 + (k as f64 + 0.5) / 10.0 * (x1 - x0);
                    draw_marker(&area, px(x, y), m, r.look.colour.rgb())?;
                }
            }
        }
    }
    for r in &p.vlines {
        if r.at >= x0 && r.at <= x1 {
            let d = r.look.line.unwrap_or(Dash::Solid);
            let pts = vec![px(r.at, y_range.start), px(r.at, y_range.end)];
            draw_line(&area, pts, d, r.look.colour.rgb(), width(r))?;
        }
    }
    Ok(())
}

/// One series: its error bars, its line (split where it leaves the y range) and its markers,
/// within `[x0, x1]`.
fn draw_series<DB: DrawingBackend>(
    chart: &Chart2d<DB>,
    p: &Panel,
    s: &Series,
    (x0, x1): (f64, f64),
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let y_range = chart.y_range();
    let area = chart.plotting_area().strip_coord_spec();
    let px = pixel_of(chart);
    let inside = |x: f64, y: f64| x >= x0 && x <= x1 && y >= y_range.start && y <= y_range.end;
    let c = s.look.colour.rgb();
    let pts: Vec<(usize, f64, f64)> = s
        .points
        .iter()
        .enumerate()
        .filter_map(|(i, &(x, y))| Some((i, x, y_of(p, y)?)))
        .filter(|&(_, x, _)| x.is_finite() && x >= x0 && x <= x1)
        .collect();
    draw_error_bars(chart, p, s, &pts)?;
    if let Some(d) = s.look.line {
        // Clip in y by splitting the line where it leaves the plot area.
        let mut run: Vec<(i32, i32)> = vec![];
        for &(_, x, y) in &pts {
            if y >= y_range.start && y <= y_range.end {
                run.push(px(x, y));
            } else if !run.is_empty() {
                draw_line(&area, std::mem::take(&mut run), d, c, s.width)?;
            }
        }
        if run.len() > 1 {
            draw_line(&area, run, d, c, s.width)?;
        }
    }
    if let Some(m) = s.look.marker {
        // Markers alone are the data (a scatter): every point; on a line, a dozen.
        let every = if s.look.line.is_none() {
            1
        } else {
            marked(pts.len())
        };
        for &(_, x, y) in pts.iter().step_by(every) {
            if inside(x, y) {
                draw_marker(&area, px(x, y), m, c)?;
            }
        }
    }
    Ok(())
}

/// The error bars of the points `pts` (`(index, x, y)`) of `s`, capped, clipped to the y range.
fn draw_error_bars<DB: DrawingBackend>(
    chart: &Chart2d<DB>,
    p: &Panel,
    s: &Series,
    pts: &[(usize, f64, f64)],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let y_range = chart.y_range();
    let area = chart.plotting_area().strip_coord_spec();
    let px = pixel_of(chart);
    let style = s.look.colour.rgb().stroke_width(1);
    for &(i, x, _) in pts {
        let Some(&e) = s.y_err.get(i).filter(|e| **e > 0.0) else {
            continue;
        };
        let (Some(lo), Some(hi)) = (y_of(p, s.points[i].1 - e), y_of(p, s.points[i].1 + e)) else {
            continue;
        };
        let (lo, hi) = (lo.max(y_range.start), hi.min(y_range.end));
        let (a, b) = (px(x, lo), px(x, hi));
        area.draw(&PathElement::new(vec![a, b], style))
            .map_err(err)?;
        for end in [a, b] {
            let cap = vec![(end.0 - 4, end.1), (end.0 + 4, end.1)];
            area.draw(&PathElement::new(cap, style)).map_err(err)?;
        }
    }
    Ok(())
}

/// Draw `panels` in a `rows x cols` grid into a PNG at `path`, each legend beside its panel, or
/// one legend at the right of the figure when every panel has the same.
///
/// The folder of `path` must exist (see [`crate::paths::output_file`]); nothing is created but
/// the file.
pub fn draw(path: &Path, panels: &[Panel], rows: usize, cols: usize) -> Result<()> {
    let legends: Vec<Vec<LegendEntry>> = panels.iter().map(Panel::legend_entries).collect();
    let shared = legends.len() > 1 && legends.windows(2).all(|w| w[0] == w[1]);
    let (panel_w, panel_h) = (640u32, 440u32);
    let each = if shared {
        0
    } else {
        legends.iter().map(|l| legend_width(l)).max().unwrap_or(0)
    };
    let right = if shared { legend_width(&legends[0]) } else { 0 };
    if panels.is_empty() {
        return Err(anyhow!("{}: no panel to draw", path.display()));
    }
    let width = cols as u32 * (panel_w + each) + right;
    let longest = legends.iter().map(Vec::len).max().unwrap_or(0) as u32;
    let height = (rows as u32 * panel_h).max(LEGEND_ROW as u32 * longest + 60);
    let root = canvas(path, (width, height))?;
    let (grid, side) = root.split_horizontally(width - right);
    if shared && !legends[0].is_empty() {
        draw_legend(&side, &legends[0], 50)?;
    }
    let (grid, _) = grid.split_vertically(rows as u32 * panel_h);
    for ((a, p), legend) in grid
        .split_evenly((rows, cols))
        .iter()
        .zip(panels)
        .zip(&legends)
    {
        if shared || legend.is_empty() {
            draw_panel(a, p)?;
        } else {
            let (w, _) = a.dim_in_pixel();
            let (chart, side) = a.split_horizontally(w - each);
            draw_panel(&chart, p)?;
            draw_legend(&side, legend, 50)?;
        }
    }
    present(&root, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powers_of_ten_are_superscripts() {
        assert_eq!(power_of_ten(3), "10³");
        assert_eq!(power_of_ten(-12), "10⁻¹²");
        assert_eq!(power_of_ten(0), "10⁰");
    }

    #[test]
    fn ticks_are_short() {
        assert_eq!(tick(1000.0), "1000");
        assert_eq!(tick(0.30000000000000004), "0.3");
        assert_eq!(tick(2.5e-6), "2.5e-6");
        assert_eq!(tick(0.0), "0");
        assert_eq!(significant(61.2345, 4), "61.23");
        assert_eq!(significant(-150.0, 4), "-150");
        assert_eq!(significant(2.5e-6, 4), "2.5e-6");
        assert_eq!(significant(1.23456e-7, 4), "1.235e-7");
    }

    #[test]
    fn whole_numbers_alone_are_ticked() {
        assert_eq!(integer_tick(&3.0000000001), "3");
        assert_eq!(integer_tick(&2.5), "");
        assert_eq!(axis_ticks(-1.0..1.0)(&-2.2e-16), "0");
    }

    #[test]
    fn a_log_axis_spans_whole_decades() {
        let p = Panel {
            series: vec![Series::new(
                "a",
                vec![(1.0, 3e2), (2.0, 4e5)],
                Look::line(Colour::Black),
            )],
            log_y: true,
            ..Default::default()
        };
        assert_eq!(bounds(&p).1, (2.0, 6.0));
    }

    #[test]
    fn markers_are_distinct() {
        let m: Vec<Marker> = (0..Marker::COUNT).map(Marker::nth).collect();
        for (i, a) in m.iter().enumerate() {
            assert!(!m[..i].contains(a));
        }
    }
}
