//! `gannet fit`'s figures: for one setting of the trials (one drop height, say), every trial's
//! record against the fitted model, and the residuals in a panel under it.
//!
//! Time is in ms from the model's contact (each record shifted by its fitted contact time), the
//! specific force `(g - a)/g` in g, down positive, each record less its bias, as the paper's
//! Fig. 3 and appendix A show the drops. The records are the sample-interval values the fit
//! compared; the model is drawn as its instantaneous reading (a black line) and as the interval
//! means the fit compared them with (grey, dashed), so that a peak a few samples wide can be
//! judged on what was actually fitted.

use std::path::Path;

use anyhow::Result;
use gannet_fit::trace::Trace;

use super::plot::{self, Colour, Dash, Look, Panel, Rule, Series};

/// The time axis of both panels.
const TIME_AXIS: &str = "t - t_contact (ms)";

/// The records of one setting and the model they were fitted with.
#[derive(Debug, Clone)]
pub struct SettingTraces {
    /// What the trials share, `entry.height = 1 m`: the figure's title.
    pub setting: String,
    /// The trials' traces (their times relative to the model's contact).
    pub traces: Vec<Trace>,
    /// The RMS residual (g) of these trials.
    pub rms_g: f64,
}

/// `(t in ms, y)` pairs.
fn in_ms(t: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    t.iter().zip(y).map(|(t, y)| (1e3 * t, *y)).collect()
}

/// Draw `s`: the records against the model over the fit window, the residuals under it.
pub fn record_against_model(s: &SettingTraces, path: &Path) -> Result<()> {
    let Some(first) = s.traces.first() else {
        anyhow::bail!("{}: no trial to draw for {}", path.display(), s.setting);
    };
    let mut records: Vec<Series> = s
        .traces
        .iter()
        .enumerate()
        .map(|(i, t)| Series::new(&t.name, in_ms(&t.time_s, &t.data_g), Look::line(colour(i))))
        .collect();
    // Every trial's model is the same curve in time from contact: drawn once, on top.
    records.push(Series::new(
        "model, sample-interval means",
        in_ms(&first.time_s, &first.model_g),
        Look::dashed(Colour::Grey, Dash::Dashed),
    ));
    records.push(Series::new(
        "model (instantaneous)",
        in_ms(&first.fine_time_s, &first.fine_model_g),
        Look::line(Colour::Black),
    ));
    let x_range = Some((
        1e3 * first.fine_time_s[0],
        1e3 * first.fine_time_s[first.fine_time_s.len() - 1],
    ));
    let top = Panel {
        title: format!("Records against the model, {}", s.setting),
        x_label: TIME_AXIS.into(),
        y_label: "specific force g - a (g)".into(),
        series: records,
        x_range,
        ..Default::default()
    };
    let bottom = residuals(s, x_range);
    plot::draw(path, &[top, bottom], 2, 1)
}

/// The residuals of every trial of `s`, in the records' colours, over `x_range` (ms).
fn residuals(s: &SettingTraces, x_range: Option<(f64, f64)>) -> Panel {
    let series = s
        .traces
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let points = in_ms(&t.time_s, &t.residual_g);
            Series::new(&t.name, points, Look::line(colour(i)))
        })
        .collect();
    Panel {
        title: format!("Residuals, RMS {:.4} g", s.rms_g),
        x_label: TIME_AXIS.into(),
        y_label: "model - record (g)".into(),
        series,
        hlines: vec![Rule {
            label: "zero".into(),
            at: 0.0,
            look: Look::line(Colour::Black),
        }],
        x_range,
        ..Default::default()
    }
}

/// Trial `i`'s colour, the same in both panels.
fn colour(i: usize) -> Colour {
    Colour::Palette(i % plot::COLOURS)
}
