//! What a neck study looks at (N > 2 segments; N = 2 works too): the force in every link
//! against `t*` (a heat map), the energy held in each part of the chain and spent by each loss
//! over the run, and the lowest mode shapes of the free-free chain with their frequencies. PNG
//! files (plotters).
//!
//! The data come from a run kept by [`NeckHistory`] (the study wing's) and the chain's modes
//! ([`Chain::lowest_modes`]); nothing here runs a simulation.
//!
//! The figures follow the project's conventions: `t* = t U0 / h` on the time axis, every axis
//! labelled with its unit, legends beside the plot area (never over the data), the heat map's
//! colour bar labelled with its quantity and unit, and [`crate::plot`]'s palette, fonts, tick
//! labels and legends, with a fixed colour per part of the chain.

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow};
use gannet_core::chain::{Chain, Mode, REPORTED_MODES};
use gannet_core::projectile::{Energy, Projectile};
use plotters::coord::Shift;
use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::plot::{
    self, AXIS_SIZE, BAND_OPACITY, COLOURS, Chart2d, Colour, Dash, FONT, LABEL_SIZE, LegendEntry,
    Look, MARKER_RADIUS, Marker, Shape, TITLE_SIZE, axis_ticks, canvas, describe_axes, draw_legend,
    err, frame, integer_tick, legend_width, present,
};
use crate::study::neck::NeckHistory;

/// Where the three plots of a neck study go: beside `base` (the command's own PNG), named after
/// its stem: `run.png` gives `run_link_forces.png`, `run_energy.png`, `run_modes.png`.
pub fn neck_plot_paths(base: &Path) -> [PathBuf; 3] {
    let stem = base
        .file_stem()
        .map_or_else(|| "neck".into(), |s| s.to_string_lossy().into_owned());
    let dir = base.parent().unwrap_or(Path::new(""));
    ["link_forces", "energy", "modes"].map(|what| dir.join(format!("{stem}_{what}.png")))
}

/// The three plots of a neck study of `p` and its run `history`, beside `base` (see
/// [`neck_plot_paths`]); `title` names the design (the command's own title). Returns the files
/// written.
pub fn neck_study_plots(
    p: &Projectile,
    history: &NeckHistory,
    base: &Path,
    title: &str,
) -> Result<Vec<PathBuf>> {
    let [forces, energy, modes] = neck_plot_paths(base);
    link_force_heatmap(history, &forces, title)?;
    chain_energy(history, &energy, title)?;
    mode_shapes(p.chain(), &modes, title)?;
    Ok(vec![forces, energy, modes])
}

// ---------------------------------------------------------------------------------------------
// Drawing helpers: what plot.rs does not draw itself (a figure's title, a legend beside a chart
// at its plot area's top); the palette, fonts, tick labels and legends are plot.rs's.

/// The height of a figure's title band (px).
const FIGURE_TITLE: u32 = 34;

/// Write the figure's `title` across the top of `root`; returns the area below it.
fn titled<'a>(
    root: &DrawingArea<BitMapBackend<'a>, Shift>,
    title: &str,
) -> Result<DrawingArea<BitMapBackend<'a>, Shift>> {
    root.titled(title, (FONT, TITLE_SIZE + 2)).map_err(err)
}

/// A value in a caption or a legend: four significant digits.
fn value(v: f64) -> String {
    plot::significant(v, 4)
}

/// Draw `entries` in `side`, the area beside `chart`, top-aligned with its plot area.
fn legend_beside<DB: DrawingBackend>(
    side: &DrawingArea<DB, Shift>,
    chart: &Chart2d<DB>,
    entries: &[LegendEntry],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let (_, rows) = chart.plotting_area().get_pixel_range();
    draw_legend(side, entries, rows.start + 8 - side.get_base_pixel().1)
}

// ---------------------------------------------------------------------------------------------
// (a) The link forces along the neck against t*.

/// A diverging colour map for a signed quantity, `x` in [-1, 1]: blue for compression (< 0),
/// white at 0, red for tension (> 0) (ColorBrewer's RdBu, reversed).
fn diverging(x: f64) -> RGBColor {
    const STOPS: [(f64, (f64, f64, f64)); 5] = [
        (-1.0, (5.0, 48.0, 97.0)),
        (-0.5, (67.0, 147.0, 195.0)),
        (0.0, (247.0, 247.0, 247.0)),
        (0.5, (214.0, 96.0, 77.0)),
        (1.0, (103.0, 0.0, 31.0)),
    ];
    let x = x.clamp(-1.0, 1.0);
    let k = STOPS
        .windows(2)
        .position(|w| x <= w[1].0)
        .unwrap_or(STOPS.len() - 2);
    let ((x0, a), (x1, b)) = (STOPS[k], STOPS[k + 1]);
    let f = (x - x0) / (x1 - x0);
    let mix = |p: f64, q: f64| (p + f * (q - p)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The slam's window: `t*` up to this many times that of the largest `|L_j|`.
pub const SLAM_WINDOW: f64 = 3.0;

/// The heat map of the link forces `L_j` (N, tension positive) along the neck (link 1 at the
/// body, N - 1 at the head) against `t*`, on a symmetric colour scale with its colour bar: (a)
/// the whole run and, below it on the same scale, (b) the slam, up to [`SLAM_WINDOW`] times the
/// `t*` of the largest force (left out when that is most of the run). Each pixel shows the
/// nearest kept instant; a long neck's rows show each group's most loaded link.
pub fn link_force_heatmap(h: &NeckHistory, path: &Path, title: &str) -> Result<()> {
    if h.samples.is_empty() || h.links == 0 {
        return Err(anyhow!("{}: no link forces to draw", path.display()));
    }
    let t_end = h.samples.last().map_or(1.0, |s| s.t_star).max(1e-12);
    let slam = SLAM_WINDOW * h.peak_link_force_t_star();
    let zoom = (slam > 0.0 && slam < 0.7 * t_end).then_some(slam);
    let (width, panel_h, bar_w) = (1000u32, 480u32, 150u32);
    let panels = if zoom.is_some() { 2 } else { 1 };
    let root = canvas(path, (width, FIGURE_TITLE + panels * panel_h))?;
    let figure = titled(&root, &format!("Link forces along the neck, {title}"))?;
    let (main, side) = figure.split_horizontally(width - bar_w);
    let peak = h.peak_link_force();
    let scale = if peak > 0.0 { peak } else { 1.0 };
    let areas = main.split_evenly((panels as usize, 1));
    let whole = if zoom.is_some() {
        "a) The whole run"
    } else {
        ""
    };
    let rows_a = heat_panel(&areas[0], h, whole, t_end, scale)?;
    let mut rows = rows_a.clone();
    if let Some(t) = zoom {
        let caption = format!(
            "b) The slam: t* up to {SLAM_WINDOW} times that of the largest |L_j| (t* = {})",
            value(t / SLAM_WINDOW)
        );
        rows.end = heat_panel(&areas[1], h, &caption, t, scale)?.end;
    }
    let label = "link force L_j (N), tension > 0, compression < 0";
    colour_bar(&side, rows, scale, label)?;
    present(&root, path)
}

/// One heat map of `h` over `t*` in `[0, t_end]` in `area`; returns its plot area's pixel rows.
fn heat_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    h: &NeckHistory,
    caption: &str,
    t_end: f64,
    scale: f64,
) -> Result<std::ops::Range<i32>>
where
    DB::ErrorType: 'static,
{
    let links = h.links as f64;
    let mut chart = frame(area, caption)
        .build_cartesian_2d(0.0..t_end, 0.5..links + 0.5)
        .map_err(err)?;
    paint_cells(&chart, h, scale)?;
    let y_label = format!("link j (1 = body side, {} = head side)", h.links);
    let x_tick = axis_ticks(chart.x_range());
    let y_tick = axis_ticks(chart.y_range());
    let mut mesh = chart.configure_mesh();
    describe_axes(&mut mesh, T_STAR, &y_label);
    mesh.disable_mesh().x_label_formatter(&x_tick);
    if h.links <= 20 {
        mesh.y_labels(h.links).y_label_formatter(&integer_tick);
    } else {
        mesh.y_label_formatter(&y_tick);
    }
    mesh.draw().map_err(err)?;
    Ok(chart.plotting_area().get_pixel_range().1)
}

/// Fill the chart's plot area pixel by pixel with the nearest kept cell's colour.
fn paint_cells<DB: DrawingBackend>(chart: &Chart2d<DB>, h: &NeckHistory, scale: f64) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let area = chart.plotting_area().strip_coord_spec();
    let (w, ht) = area.dim_in_pixel();
    let (x, y) = (chart.x_range(), chart.y_range());
    let t_of: Vec<f64> = h.samples.iter().map(|s| s.t_star).collect();
    for px in 0..w {
        let t = x.start + (px as f64 + 0.5) / w as f64 * (x.end - x.start);
        let k = nearest(&t_of, t);
        let s = &h.samples[k];
        for py in 0..ht {
            // Pixel rows run down, links up: link coordinate j + 1 in [0.5, N - 0.5].
            let link = y.end - (py as f64 + 0.5) / ht as f64 * (y.end - y.start);
            let j = ((link - 0.5).floor().max(0.0) as usize).min(h.links - 1);
            let c = diverging(s.link_force[h.row_of(j)] / scale);
            area.draw_pixel((px as i32, py as i32), &c).map_err(err)?;
        }
    }
    Ok(())
}

/// The index of the value of ascending `xs` nearest to `x`.
fn nearest(xs: &[f64], x: f64) -> usize {
    let i = xs.partition_point(|&v| v < x);
    if i == 0 {
        0
    } else if i == xs.len() {
        xs.len() - 1
    } else if x - xs[i - 1] <= xs[i] - x {
        i - 1
    } else {
        i
    }
}

/// A vertical colour bar for `[-scale, scale]` in `area`, spanning the image's pixel rows
/// `rows` (the plot area's), with ticks and the rotated `label`.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    rows: std::ops::Range<i32>,
    scale: f64,
    label: &str,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let (x0, x1) = (14, 38);
    let base = area.get_base_pixel().1;
    let (top, bottom) = (rows.start - base, rows.end - base);
    let span = (bottom - top).max(1) as f64;
    for py in top..bottom {
        let v = 1.0 - 2.0 * (py - top) as f64 / span;
        area.draw(&PathElement::new(vec![(x0, py), (x1, py)], diverging(v)))
            .map_err(err)?;
    }
    area.draw(&Rectangle::new(
        [(x0, top), (x1, bottom)],
        BLACK.stroke_width(1),
    ))
    .map_err(err)?;
    let axis: RangedCoordf64 = (-scale..scale).into();
    let font = (FONT, LABEL_SIZE)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let label_of = axis_ticks(-scale..scale);
    for v in axis.key_points(9) {
        let py = bottom - ((v + scale) / (2.0 * scale) * span).round() as i32;
        area.draw(&PathElement::new(vec![(x1, py), (x1 + 5, py)], BLACK))
            .map_err(err)?;
        area.draw(&Text::new(label_of(&v), (x1 + 8, py), font.clone()))
            .map_err(err)?;
    }
    let (w, _) = area.dim_in_pixel();
    let desc = (FONT, AXIS_SIZE)
        .into_font()
        .transform(FontTransform::Rotate270)
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        label.to_string(),
        (w as i32 - 22, (top + bottom) / 2),
        desc,
    ))
    .map_err(err)?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// (b) The energy held in each part of the chain and spent by each loss.

/// One term of the energy ledger: its label, colour and value.
struct Part {
    label: &'static str,
    colour: Colour,
    value: fn(&Energy) -> f64,
}

/// The ledger's terms, stacked in this order from the bottom: what the chain and the water hold,
/// then what the losses have taken. They sum to `E0 + W_gravity` (docs/model.md section 5).
const PARTS: [Part; 9] = [
    Part {
        label: "E_k,1: rear body, kinetic",
        colour: Colour::Palette(0),
        value: |e| e.kinetic_body,
    },
    Part {
        label: "E_k,neck: neck segments, kinetic",
        colour: Colour::Palette(1),
        value: |e| e.kinetic_neck,
    },
    Part {
        label: "E_k,N: head, kinetic",
        colour: Colour::Palette(2),
        value: |e| e.kinetic_head,
    },
    Part {
        label: "E_s: springs",
        colour: Colour::Palette(3),
        value: |e| e.spring,
    },
    Part {
        label: "E_w: water, 0.5 m_a v_N^2",
        colour: Colour::Palette(8),
        value: |e| e.water,
    },
    Part {
        label: "W_c: dissipated, dampers",
        colour: Colour::Palette(4),
        value: |e| e.dissipated_dampers,
    },
    Part {
        label: "D_u: dissipated, unsteady term",
        colour: Colour::Palette(5),
        value: |e| e.dissipated_unsteady,
    },
    Part {
        label: "W_d: work against drag",
        colour: Colour::Palette(6),
        value: |e| e.work_drag,
    },
    Part {
        label: "W_b: work against buoyancy",
        colour: Colour::Palette(7),
        value: |e| e.work_buoyancy,
    },
];

/// The parts of the chain itself (drawn as lines in the lower panel, on their own scale: the rear
/// body's kinetic energy, most of `E0`, would flatten them).
const CHAIN_PARTS: [usize; 4] = [1, 2, 3, 5];

/// The ledger's parts at one instant over `E0`, bottom first, and what came in,
/// `(E0 + W_gravity) / E0`.
pub fn energy_parts(e: &Energy, e0: f64) -> ([f64; 9], f64) {
    (
        PARTS.each_ref().map(|p| (p.value)(e) / e0),
        (e0 + e.work_gravity) / e0,
    )
}

/// Two panels against `t*`: (a) the whole ledger stacked over `E0` (the rear body's, the neck
/// segments' and the head's kinetic energy, the springs', the water's, then the dampers', the
/// unsteady term's, drag's and buoyancy's shares) under the line of what came in,
/// `E0 + W_gravity`; (b) the neck's own parts (its segments' and the head's kinetic energy, the
/// springs' and the dampers') as lines on their own scale. Parts that stay zero are left out.
pub fn chain_energy(h: &NeckHistory, path: &Path, title: &str) -> Result<()> {
    if h.samples.is_empty() {
        return Err(anyhow!("{}: no energy to draw", path.display()));
    }
    let series: Vec<LedgerAt> = h
        .samples
        .iter()
        .map(|s| {
            let (parts, came_in) = energy_parts(&s.energy, h.e0);
            (s.t_star, parts, came_in)
        })
        .collect();
    let shown: Vec<usize> = (0..PARTS.len())
        .filter(|&k| series.iter().any(|s| s.1[k] != 0.0))
        .collect();
    let mut legend: Vec<LegendEntry> = shown
        .iter()
        .rev()
        .map(|&k| LegendEntry::band(PARTS[k].label, PARTS[k].colour))
        .collect();
    legend.insert(0, LegendEntry::new("E0 + W_g: what came in", CAME_IN));
    let lines: Vec<usize> = CHAIN_PARTS
        .into_iter()
        .filter(|k| shown.contains(k))
        .collect();
    let lower_legend: Vec<LegendEntry> = lines
        .iter()
        .map(|&k| LegendEntry::new(PARTS[k].label, Look::line(PARTS[k].colour)))
        .collect();
    let legend_w = legend_width(&legend).max(legend_width(&lower_legend));
    let (panel_w, panel_h) = (820u32, 420u32);
    let root = canvas(path, (panel_w + legend_w, FIGURE_TITLE + 2 * panel_h))?;
    let figure = titled(
        &root,
        &format!("Energy of the chain and the water, {title}"),
    )?;
    let (upper, lower) = figure.split_vertically(panel_h);
    let caption_a = format!(
        "a) The ledger over E0: held, then spent (closes to {:.1e} E0)",
        h.ledger_residual()
    );
    let (plot, side) = upper.split_horizontally(panel_w);
    let chart = stacked_ledger(&plot, &caption_a, &series, &shown)?;
    legend_beside(&side, &chart, &legend)?;
    let caption_b = "b) The neck's own parts over E0 (the rear body's kinetic energy left out)";
    let (plot, side) = lower.split_horizontally(panel_w);
    let chart = chain_lines(&plot, caption_b, &series, &lines)?;
    legend_beside(&side, &chart, &lower_legend)?;
    present(&root, path)
}

/// The ledger at one kept instant: `t*`, the parts over `E0` (bottom first) and what came in,
/// `(E0 + W_gravity) / E0` (see [`energy_parts`]).
type LedgerAt = (f64, [f64; 9], f64);

/// The look of what came in, `E0 + W_gravity`.
const CAME_IN: Look = Look::dashed(Colour::Black, Dash::Dashed);

/// The `t*` the ledger ends at.
fn t_end(series: &[LedgerAt]) -> f64 {
    series.last().map_or(1.0, |s| s.0).max(1e-12)
}

/// The parts `shown` stacked as bands over `t*`, under the dashed line of what came in.
fn stacked_ledger<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    series: &[LedgerAt],
    shown: &[usize],
) -> Result<Chart2d<'a, DB>>
where
    DB::ErrorType: 'static,
{
    let top = series
        .iter()
        .map(|s| s.2.max(s.1.iter().sum()))
        .fold(0.0, f64::max);
    let mut chart = energy_chart(area, caption, t_end(series), (0.0, 1.05 * top.max(1e-12)))?;
    let mut below = vec![0.0; series.len()];
    for &k in shown {
        let above: Vec<f64> = below.iter().zip(series).map(|(b, s)| b + s.1[k]).collect();
        let mut outline: Vec<(f64, f64)> = series.iter().map(|s| s.0).zip(above.clone()).collect();
        outline.extend(series.iter().map(|s| s.0).zip(below.iter().copied()).rev());
        chart
            .draw_series(std::iter::once(Polygon::new(
                outline,
                PARTS[k].colour.rgb().mix(BAND_OPACITY).filled(),
            )))
            .map_err(err)?;
        below = above;
    }
    let came_in: Vec<(f64, f64)> = series.iter().map(|s| (s.0, s.2)).collect();
    let (on, off) = Dash::Dashed.pattern().unwrap_or((9, 5));
    chart
        .draw_series(std::iter::once(DashedPathElement::new(
            came_in,
            on,
            off,
            CAME_IN.colour.rgb().stroke_width(2),
        )))
        .map_err(err)?;
    Ok(chart)
}

/// The parts `lines` as lines over `t*`, on their own scale.
fn chain_lines<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    series: &[LedgerAt],
    lines: &[usize],
) -> Result<Chart2d<'a, DB>>
where
    DB::ErrorType: 'static,
{
    let peak = series
        .iter()
        .flat_map(|s| lines.iter().map(move |&k| s.1[k]))
        .fold(0.0, f64::max);
    let mut chart = energy_chart(area, caption, t_end(series), (0.0, 1.05 * peak.max(1e-12)))?;
    for &k in lines {
        let pts: Vec<(f64, f64)> = series.iter().map(|s| (s.0, s.1[k])).collect();
        chart
            .draw_series(LineSeries::new(pts, PARTS[k].colour.rgb().stroke_width(2)))
            .map_err(err)?;
    }
    Ok(chart)
}

/// The time axis's description.
const T_STAR: &str = "t* = t U0 / h (-)";

/// An energy panel: `t*` against energy over `E0`, labelled.
fn energy_chart<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    t_end: f64,
    (y0, y1): (f64, f64),
) -> Result<Chart2d<'a, DB>>
where
    DB::ErrorType: 'static,
{
    let mut chart = frame(area, caption)
        .build_cartesian_2d(0.0..t_end, y0..y1)
        .map_err(err)?;
    let (fx, fy) = (axis_ticks(chart.x_range()), axis_ticks(chart.y_range()));
    let mut mesh = chart.configure_mesh();
    describe_axes(&mut mesh, T_STAR, "energy / E0 (-)");
    mesh.x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .draw()
        .map_err(err)?;
    Ok(chart)
}

// ---------------------------------------------------------------------------------------------
// (c) The lowest mode shapes of the free-free chain.

/// The lowest modes of `chain` (up to [`REPORTED_MODES`], the frequencies a run reports): each
/// segment's displacement, scaled to a largest one of 1, against the segment (1 = rear body,
/// N = head), with each mode's frequency in Hz and rad/s in the legend. The modes are the
/// undamped ones, `K u = omega^2 M u` (paper (B 2)); the rigid motion is left out.
pub fn mode_shapes(chain: &Chain, path: &Path, title: &str) -> Result<Vec<Mode>> {
    let modes = chain.lowest_modes(REPORTED_MODES);
    if modes.is_empty() {
        return Err(anyhow!(
            "{}: a rigid projectile has no modes to draw",
            path.display()
        ));
    }
    let n = chain.len();
    let marked = n <= 40;
    let legend = mode_legend(&modes, marked);
    let legend_w = legend_width(&legend);
    let (panel_w, panel_h) = (820u32, 460u32);
    let root = canvas(path, (panel_w + legend_w, FIGURE_TITLE + panel_h))?;
    let figure = titled(
        &root,
        &format!("Lowest modes of the free-free chain (undamped), {title}"),
    )?;
    let (plot, side) = figure.split_horizontally(panel_w);
    let pad = if n > 1 { 0.02 * (n - 1) as f64 } else { 0.5 };
    let mut chart = frame(&plot, "")
        .build_cartesian_2d(1.0 - pad..n as f64 + pad, -1.08..1.08)
        .map_err(err)?;
    let (fx, fy) = (axis_ticks(chart.x_range()), axis_ticks(chart.y_range()));
    let x_label = format!("segment i (1 = rear body, {n} = head)");
    let mut mesh = chart.configure_mesh();
    describe_axes(&mut mesh, &x_label, "displacement u_i / max |u| (-)");
    mesh.y_label_formatter(&fy);
    if n <= 20 {
        mesh.x_labels(n).x_label_formatter(&integer_tick);
    } else {
        mesh.x_label_formatter(&fx);
    }
    mesh.draw().map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            vec![(1.0 - pad, 0.0), (n as f64 + pad, 0.0)],
            Colour::Grey.rgb().stroke_width(1),
        ))
        .map_err(err)?;
    draw_modes(&mut chart, &modes, &legend, marked)?;
    legend_beside(&side, &chart, &legend)?;
    present(&root, path)?;
    Ok(modes)
}

/// The dot on each segment of a mode's line.
const MODE_DOT: Marker = Marker {
    shape: Shape::Circle,
    filled: true,
};

/// A legend line per mode, with its frequency in Hz and rad/s (the first is the omega0 a run
/// reports); a dot on each segment when `marked`.
fn mode_legend(modes: &[Mode], marked: bool) -> Vec<LegendEntry> {
    modes
        .iter()
        .enumerate()
        .map(|(a, m)| {
            let name = if a == 0 {
                "mode 1 (omega0)".to_string()
            } else {
                format!("mode {}", a + 1)
            };
            let label = format!("{name}: {} Hz, {} rad/s", value(m.hertz()), value(m.omega));
            let look =
                Look::line(Colour::Palette(a % COLOURS)).with_marker(marked.then_some(MODE_DOT));
            LegendEntry::new(label, look)
        })
        .collect()
}

/// Each mode's shape, scaled to a largest displacement of 1, in its legend entry's colour.
fn draw_modes<DB: DrawingBackend>(
    chart: &mut Chart2d<DB>,
    modes: &[Mode],
    legend: &[LegendEntry],
    marked: bool,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    for (m, entry) in modes.iter().zip(legend) {
        let c = entry.look.colour.rgb();
        let pts: Vec<(f64, f64)> = m
            .unit_peak_shape()
            .into_iter()
            .enumerate()
            .map(|(i, u)| ((i + 1) as f64, u))
            .collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
            .map_err(err)?;
        if marked {
            let dot = |p| Circle::new(p, MARKER_RADIUS, c.filled());
            chart
                .draw_series(pts.iter().copied().map(dot))
                .map_err(err)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_have_four_digits() {
        assert_eq!(value(1000.0), "1000");
        assert_eq!(value(0.30000000000000004), "0.3");
        assert_eq!(value(61.2345), "61.23");
        assert_eq!(value(2.5e-6), "2.5e-6");
        assert_eq!(value(-150.0), "-150");
        assert_eq!(value(0.0), "0");
    }

    #[test]
    fn the_colour_map_is_white_at_zero_and_blue_for_compression() {
        assert_eq!(diverging(0.0), RGBColor(247, 247, 247));
        let c = diverging(-1.0);
        assert!(c.2 > c.0, "{c:?}");
        let t = diverging(1.0);
        assert!(t.0 > t.2, "{t:?}");
    }

    #[test]
    fn nearest_picks_the_closest_instant() {
        let xs = [0.0, 1.0, 2.0];
        assert_eq!(nearest(&xs, -1.0), 0);
        assert_eq!(nearest(&xs, 0.6), 1);
        assert_eq!(nearest(&xs, 1.4), 1);
        assert_eq!(nearest(&xs, 5.0), 2);
    }

    #[test]
    fn paths_sit_beside_the_base() {
        let [a, b, c] = neck_plot_paths(Path::new("out/run.png"));
        assert_eq!(a, Path::new("out/run_link_forces.png"));
        assert_eq!(b, Path::new("out/run_energy.png"));
        assert_eq!(c, Path::new("out/run_modes.png"));
    }
}
