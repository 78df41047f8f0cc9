//! `gannet fit`'s figures: for one setting of the trials (one drop height, say), every trial's
//! record against the fitted model, and the residuals in a panel under it.
//!
//! Time is in ms from the model's contact (each record shifted by its fitted contact time), the
//! specific force `(g - a)/g` in g, down positive, each record less its bias, as the paper's
//! Fig. 3 and appendix A show the drops. The records are the sample-interval values the fit
//! compared, each at the middle of its sample interval; the model is drawn as the interval means
//! the fit compared them with (a wide grey band) and as its instantaneous reading (a black line
//! on top of the band), so that a peak a few samples wide can be judged on what was actually
//! fitted.

use std::path::Path;

use anyhow::Result;
use gannet_fit::trace::Trace;

use super::plot::{self, Colour, LegendEntry, Look, Panel, Rule, Series};

/// The time axis of both panels.
const TIME_AXIS: &str = "t - t_contact (ms)";

/// The records of one setting and the model they were fitted with.
#[derive(Debug, Clone)]
pub struct SettingTraces {
    /// What the trials share and how the model was made, as a reader says it (`45 deg cone,
    /// drop height 1 m: the fitted model`): the figure's title.
    pub title: String,
    /// The trials' traces (their times relative to the model's contact).
    pub traces: Vec<Trace>,
    /// The RMS residual (g) of these trials.
    pub rms_g: f64,
}

/// `(t in ms, y)` pairs.
fn in_ms(t: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    t.iter().zip(y).map(|(t, y)| (1e3 * t, *y)).collect()
}

/// The middle of each sample interval (s) from the intervals' starts `t` (the last as long as
/// the one before): where a sample's mean over its interval belongs on the time axis.
fn midpoints(t: &[f64]) -> Vec<f64> {
    (0..t.len())
        .map(
            |k| match (t.get(k + 1), k.checked_sub(1).and_then(|j| t.get(j))) {
                (Some(next), _) => 0.5 * (t[k] + next),
                (None, Some(before)) => t[k] + 0.5 * (t[k] - before),
                (None, None) => t[k],
            },
        )
        .collect()
}

/// The interval means' band (px): wide enough to show around the records drawn over it, and
/// apart from the instantaneous line where a peak is narrower than a sample.
const MEAN_WIDTH: u32 = 7;
/// The instantaneous model's line (px): thin, on top of everything.
const MODEL_WIDTH: u32 = 1;

/// Draw `s`: the records against the model over the fit window, the residuals under it.
pub fn record_against_model(s: &SettingTraces, path: &Path) -> Result<()> {
    let Some(first) = s.traces.first() else {
        anyhow::bail!("{}: no trial to draw for {}", path.display(), s.title);
    };
    // Every trial's model is the same curve in time from contact, drawn once: the interval
    // means as a wide grey band under the records (it shows around them), the records, then
    // the instantaneous reading as a thin black line on top.
    let mut series = vec![
        Series::new(
            "model, mean over each sample interval",
            in_ms(&midpoints(&first.time_s), &first.model_g),
            Look::line(Colour::Grey),
        )
        .with_width(MEAN_WIDTH),
    ];
    series.extend(s.traces.iter().enumerate().map(|(i, t)| {
        let points = in_ms(&midpoints(&t.time_s), &t.data_g);
        Series::new(&t.name, points, Look::line(colour(i)))
    }));
    series.push(
        Series::new(
            "model, instantaneous",
            in_ms(&first.fine_time_s, &first.fine_model_g),
            Look::line(Colour::Black),
        )
        .with_width(MODEL_WIDTH),
    );
    let x_range = Some((
        1e3 * first.fine_time_s[0],
        1e3 * first.fine_time_s[first.fine_time_s.len() - 1],
    ));
    // The legend lists the records first, then the model's two curves.
    let n = series.len();
    let legend: Vec<LegendEntry> = series[1..n - 1]
        .iter()
        .chain([&series[0], &series[n - 1]])
        .map(|s| LegendEntry {
            width: s.width,
            ..LegendEntry::new(s.label.clone(), s.look)
        })
        .collect();
    let top = Panel {
        title: s.title.clone(),
        x_label: TIME_AXIS.into(),
        y_label: "specific force g - a (g)".into(),
        series,
        x_range,
        legend,
        ..Default::default()
    };
    let bottom = residuals(s, x_range);
    plot::draw(path, &[top, bottom], 2, 1)
}

/// The residuals of every trial of `s`, in the records' colours, over `x_range` (ms), with a
/// grey rule at zero (unlabelled: the axis says what zero is).
fn residuals(s: &SettingTraces, x_range: Option<(f64, f64)>) -> Panel {
    let series = s
        .traces
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let points = in_ms(&midpoints(&t.time_s), &t.residual_g);
            Series::new(&t.name, points, Look::line(colour(i)))
        })
        .collect();
    Panel {
        title: format!("Residuals (model - record), RMS {:.4} g", s.rms_g),
        x_label: TIME_AXIS.into(),
        y_label: "model - record (g)".into(),
        series,
        hlines: vec![Rule {
            label: String::new(),
            at: 0.0,
            look: Look::line(Colour::Grey),
        }],
        x_range,
        ..Default::default()
    }
}

/// Trial `i`'s colour, the same in both panels.
fn colour(i: usize) -> Colour {
    Colour::Palette(i % plot::COLOURS)
}
