//! What a real record adds to the model: when contact happened on the record's clock, the
//! accelerometer's bias, and which samples the fit compares.
//!
//! The model's contact is at `t = t0` on the record's clock (fitted per trial). The bias is
//! measured on the record's own free fall before contact and held fixed by default: inside the
//! slam window a free bias soaks up the model's misfit of the plateau after the peak.

use gannet_core::scenario::Scenario;

use crate::error::{Result, input};

/// The fit window's default start, relative to contact (s): 2 ms before it.
pub const WINDOW_START: f64 = -0.002;
/// The default window of a rigid body ends this many cone transit times `h / U0` after contact.
pub const WINDOW_TRANSITS: f64 = 3.0;
/// The default window of a sprung body ends at least this long after contact (s): its rear
/// body peaks 8 to 20 ms after contact.
pub const SPRUNG_WINDOW_END: f64 = 0.040;
/// Where the bias is measured by default, relative to contact (s): the free fall from 40 ms to
/// 3 ms before it.
pub const FREE_FALL: (f64, f64) = (-0.040, -0.003);
/// The slam is found where the record first rises through this fraction of the model's peak...
pub const ONSET_FRACTION: f64 = 0.3;
/// ...after at least this long (s) of quiet free fall, reading below a third of that level
/// (a record that starts with the body held at rest reads 1 g there, and a later knock on the
/// tank's floor follows no free fall).
pub const QUIET: f64 = 0.010;

/// How far (s) a fitted contact time may move from the one detected on its record's slam
/// ([`slam_half_rise`] less the model's own half-rise time): 3 ms either way. The detection
/// errs by the model's misfit of the rise, a fraction of the rise time: on the authors' 45
/// degree records the fitted contacts stay within 0.38 ms of the detected ones (0.47 ms with a
/// free bias, 0.93 ms with the rig's mount as a second body freed beside the law), and the
/// authors' own alignment puts contact within about 1 ms of their zero. The next thing a
/// contact time could slide onto is far beyond: those records show a knock of 2 to 40 g 0.19
/// to 0.24 s after contact. A contact on this bound is warned about in the report.
pub const CONTACT_SLACK: f64 = 0.003;

/// The fewest free-fall samples a measured bias needs.
pub const MIN_FREE_FALL_SAMPLES: usize = 10;

/// The default fit window (s, relative to contact): from [`WINDOW_START`] to `3 h / U0` for a
/// rigid body, to at least [`SPRUNG_WINDOW_END`] for a sprung one.
pub fn default_window(scenario: &Scenario) -> (f64, f64) {
    let law = scenario.projectile.law();
    let u0 = scenario.entry.impact_speed(law.water().g);
    let transits = WINDOW_TRANSITS * law.cone_height() / u0;
    let end = if scenario.projectile.segments() > 1 {
        transits.max(SPRUNG_WINDOW_END)
    } else {
        transits
    };
    (WINDOW_START, end)
}

/// The time at which `values` first rise through half of their largest value, on the way up to
/// it (linear between samples); `None` if the largest value is not positive.
pub fn half_rise_time(times: &[f64], values: &[f64]) -> Option<f64> {
    let (peak, top) =
        values
            .iter()
            .copied()
            .enumerate()
            .fold(
                (0, f64::NEG_INFINITY),
                |b, (i, v)| if v > b.1 { (i, v) } else { b },
            );
    if top.is_nan() || top <= 0.0 {
        return None;
    }
    let half = 0.5 * top;
    let mut j = peak;
    while j > 0 && values[j - 1] >= half {
        j -= 1;
    }
    if j == 0 {
        return Some(times[0]);
    }
    let (a, b) = (values[j - 1], values[j]);
    Some(times[j - 1] + (half - a) / (b - a) * (times[j] - times[j - 1]))
}

/// The record's half-rise time to its slamming peak: the first rise through `level` that
/// follows [`QUIET`] s of free fall below `level / 3`, the largest reading within `span` s
/// after that rise, and the time the readings rose through half of it on the way up.
pub fn slam_half_rise(times: &[f64], values: &[f64], level: f64, span: f64) -> Option<f64> {
    let low = level / 3.0;
    let quiet_before = |k: usize| {
        let mut j = k;
        while j > 0 && values[j] >= low {
            j -= 1;
        }
        let j0 = times.partition_point(|t| *t < times[j] - QUIET);
        let quiet = times[j] - times[j0] >= 0.9 * QUIET && values[j0..=j].iter().all(|v| *v < low);
        quiet.then_some(j)
    };
    let (onset, start) = (1..times.len())
        .filter(|&k| values[k] >= level && values[k - 1] < level)
        .find_map(|k| quiet_before(k).map(|j| (k, j)))?;
    let end = times
        .partition_point(|t| *t <= times[onset] + span)
        .max(onset + 1);
    half_rise_time(&times[start..end], &values[start..end])
}

/// The mean reading (g) over the free fall `[t0 + from, t0 + to]` of a record: its bias.
pub fn free_fall_bias(
    name: &str,
    clock: &[f64],
    reading_g: &[f64],
    t0: f64,
    free_fall: (f64, f64),
) -> Result<f64> {
    let (from, to) = (t0 + free_fall.0, t0 + free_fall.1);
    let (sum, n) = clock
        .iter()
        .zip(reading_g)
        .filter(|(t, _)| **t >= from && **t <= to)
        .fold((0.0, 0usize), |(s, n), (_, r)| (s + r, n + 1));
    if n < MIN_FREE_FALL_SAMPLES {
        return Err(input(format!(
            "{name}: {n} samples of free fall between {from:.4} and {to:.4} s (contact at about {t0:.4} s) to measure the bias on, need {MIN_FREE_FALL_SAMPLES}: give a record that starts before contact, or fit the bias"
        )));
    }
    Ok(sum / n as f64)
}

/// The samples whose interval starts inside `[t0 + window.0, t0 + window.1]`: `(first, count)`.
pub fn window_samples(clock: &[f64], t0: f64, window: (f64, f64)) -> (usize, usize) {
    let first = clock.partition_point(|t| *t < t0 + window.0);
    let end = clock.partition_point(|t| *t <= t0 + window.1);
    (first, end.saturating_sub(first))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slam_is_the_first_rise_after_quiet_free_fall() {
        // Held at rest (1 g), released, 30 ms of free fall, a slam to 2 g, later a 10 g knock.
        let dt = 2.5e-4;
        let times: Vec<f64> = (0..2000).map(|k| -0.3 + k as f64 * dt).collect();
        let values: Vec<f64> = times
            .iter()
            .map(|&t| match t {
                t if t < -0.03 => 1.0,
                t if t < 0.0 => 0.01,
                t if t < 0.004 => 0.01 + 2.0 * t / 0.004,
                t if t < 0.2 => 0.5,
                t if t < 0.201 => 10.0,
                _ => 0.5,
            })
            .collect();
        let t = slam_half_rise(&times, &values, 0.6, 0.03).unwrap();
        // Half of the 2.01 g peak is reached at 2 ms.
        assert!((t - 0.002).abs() < dt, "{t}");
        // Without free fall before it, nothing is a slam.
        assert!(slam_half_rise(&times[..1000], &values[..1000], 0.6, 0.03).is_none());
        let (first, n) = window_samples(&times, 0.0, (-0.002, 0.01));
        // Samples 2 ms before to 10 ms after contact (to a sample at either end).
        assert!(
            (times[first] + 0.002).abs() <= 1.01 * dt,
            "{}",
            times[first]
        );
        assert!((47..=49).contains(&n), "{n}");
    }
}
