//! Turning an experiment's trials into the fit's prepared trials and its starting point.

use gannet_core::scenario::Scenario;
use rayon::prelude::*;

use crate::error::{Result, input};
use crate::experiment::Experiment;
use crate::model::TrialModel;
use crate::nuisance::{
    ONSET_FRACTION, QUIET, default_window, free_fall_bias, half_rise_time, slam_half_rise,
};
use crate::parameters::{FreeParameter, field_value, set_field};
use crate::problem::{Point, PreparedTrial};
use crate::record::Record;

/// What the preparation needs from the options.
#[derive(Debug, Clone, PartialEq)]
pub struct Preparation<'a> {
    /// The free parameters.
    pub free: &'a [FreeParameter],
    /// Fields held at given values.
    pub fixed: &'a [(String, f64)],
    /// The fit window relative to contact (s); `None`: [`default_window`] per trial.
    pub window: Option<(f64, f64)>,
    /// Where the bias is measured, relative to contact (s).
    pub free_fall: (f64, f64),
    /// Whether the bias is free (then a record without free fall starts from 0).
    pub fit_bias: bool,
}

/// The solver tolerances a fit runs the core at, unless the experiment's scenario gives its
/// own `run.rtol` / `run.atol`. An interval mean differences the sensor's velocity over one
/// sample interval, `(v_k+1 - v_k) / (g dt)`, which amplifies the solver's velocity error by
/// `1 / (g dt)`, about 400 at 4032 Hz: at the core's everyday tolerances that is 1e-4 g of
/// noise, enough to make the difference Jacobian wrong by tens of per cent; at these it is
/// about 1e-6 g. (Tighter still, 1e-10 and 1e-13, the core fails with a step-size underflow
/// where the law's two kinks coincide, `L_p = h`.)
pub const FIT_TOLERANCES: [(&str, f64); 2] = [("run.rtol", 1e-9), ("run.atol", 1e-12)];

/// Every trial's model: the base, the trial's settings, the fit's tolerances and the fixed
/// fields.
pub fn trial_models(exp: &Experiment, fixed: &[(String, f64)]) -> Result<Vec<TrialModel>> {
    (0..exp.trials.len())
        .map(|i| {
            let mut table = exp.trial_table(i)?;
            let run = table.get("run").and_then(|r| r.as_table());
            let given: Vec<bool> = FIT_TOLERANCES
                .iter()
                .map(|(k, _)| run.is_some_and(|r| r.contains_key(&k[4..])))
                .collect();
            for ((field, v), given) in FIT_TOLERANCES.iter().zip(given) {
                if !given {
                    set_field(&mut table, field, *v)?;
                }
            }
            for (f, v) in fixed {
                set_field(&mut table, f, *v)
                    .map_err(|e| input(format!("{}: --fix {e}", exp.trial_name(i))))?;
            }
            Ok(TrialModel {
                table,
                sensor: exp.record.sensor - 1,
                name: exp.trial_name(i),
            })
        })
        .collect()
}

/// The free parameters' starting values: each one's `initial`, else the first trial's
/// scenario value (the paper's polynomial for the law's fit values) if inside the bounds, else
/// the middle of the bounds.
pub fn initial_globals(first: &TrialModel, free: &[FreeParameter]) -> Result<Vec<f64>> {
    let scenario = first.scenario(&[], &[])?;
    Ok(free
        .iter()
        .map(|p| {
            let v = p
                .initial
                .or_else(|| field_value(&first.table, &p.field, &scenario));
            match v {
                Some(v) if v >= p.lower && v <= p.upper => v,
                _ => p.middle(),
            }
        })
        .collect())
}

/// Prepare every trial (in parallel): its record, window, contact estimate and bias.
pub fn prepare_trials(
    exp: &Experiment,
    models: Vec<TrialModel>,
    globals: &[f64],
    prep: &Preparation<'_>,
) -> Result<(Vec<PreparedTrial>, Point)> {
    let fields: Vec<String> = prep.free.iter().map(|p| p.field.clone()).collect();
    let records = read_records(exp, MAX_EXPERIMENT_SAMPLES)?;
    let out: Vec<(PreparedTrial, f64, f64)> = models
        .into_par_iter()
        .zip(records)
        .enumerate()
        .map(|(i, (m, r))| prepare_trial(exp, i, m, r, &fields, globals, prep))
        .collect::<Result<_>>()?;
    let prepared: Vec<(&PreparedTrial, f64)> = out.iter().map(|(t, t0, _)| (t, *t0)).collect();
    check_window_inside(&prepared, prep.window)?;
    let mut point = Point {
        globals: globals.to_vec(),
        t0: vec![],
        bias: vec![],
    };
    let trials = out
        .into_iter()
        .map(|(t, t0, b)| {
            point.t0.push(t0);
            point.bias.push(b);
            t
        })
        .collect();
    Ok((trials, point))
}

/// The most samples all of an experiment's records may hold together: a fit keeps each record's
/// clock and reading (16 bytes a sample), so this bounds its memory at about 500 MB however many
/// records an experiment lists. The authors' 35 records of the 45 degree cone hold 0.56 million.
pub const MAX_EXPERIMENT_SAMPLES: usize = 30_000_000;

/// Every trial's record, read one after the other so that at most one record is being read at
/// a time and the total is refused as soon as it passes `limit` ([`MAX_EXPERIMENT_SAMPLES`]).
fn read_records(exp: &Experiment, limit: usize) -> Result<Vec<Record>> {
    let mut total = 0;
    let mut records = Vec::with_capacity(exp.trials.len());
    for i in 0..exp.trials.len() {
        let record = exp.read_record(i)?;
        total += record.time.len();
        if total > limit {
            return Err(input(format!(
                "{}: the records up to this one hold {total} samples, above the limit of \
                 {limit} for all of an experiment's records together: fit fewer \
                 trials at once, or trim the records to the drops",
                record.source
            )));
        }
        records.push(record);
    }
    Ok(records)
}

/// Refuse a fit window that runs past either end of a record (around its detected contact),
/// naming the first such record and the window every record holds.
fn check_window_inside(trials: &[(&PreparedTrial, f64)], given: Option<(f64, f64)>) -> Result<()> {
    let span = |t: &PreparedTrial, t0: f64| (t.clock[0] - t0, t.clock[t.clock.len() - 1] - t0);
    let (from, to) = trials.iter().fold((f64::MIN, f64::MAX), |(a, b), (t, t0)| {
        let (s, e) = span(t, *t0);
        (a.max(s), b.min(e))
    });
    for (t, t0) in trials {
        let (start, end) = span(t, *t0);
        let (a, b) = t.window;
        let past = if b > end {
            format!(
                "runs to {b} s after contact, past the record's end at {:.4} s ({end:.4} s after its contact at {t0:.4} s)",
                t.clock[t.clock.len() - 1]
            )
        } else if a < start {
            format!(
                "starts {a} s from contact, before the record's start at {:.4} s ({start:.4} s from its contact at {t0:.4} s)",
                t.clock[0]
            )
        } else {
            continue;
        };
        let window = match given {
            Some(_) => format!("--window {a}..{b}"),
            None => format!("the default fit window {a:.4}..{b:.4}"),
        };
        return Err(input(format!(
            "{}: {window} {past}; allowed: a window every record holds, within {from:.4}..{to:.4} s",
            t.model.name
        )));
    }
    Ok(())
}

/// The default window, ended at the record's end if the record stops before it: a record a
/// little shorter than the default is still fitted (the report says so), where a `--window` the
/// user gave is refused past the end.
fn shortened_to_record(window: (f64, f64), clock: &[f64], t0: f64) -> (f64, f64) {
    let end = clock[clock.len() - 1] - t0;
    (window.0, window.1.min(end))
}

/// One trial: `(prepared, t0, bias)`.
fn prepare_trial(
    exp: &Experiment,
    i: usize,
    model: TrialModel,
    record: Record,
    fields: &[String],
    globals: &[f64],
    prep: &Preparation<'_>,
) -> Result<(PreparedTrial, f64, f64)> {
    let scenario = model.scenario(fields, globals)?;
    let g = scenario.projectile.law().water().g;
    let clock = record.clock();
    let reading_g = record.reading_g(g);
    let window = prep.window.unwrap_or_else(|| default_window(&scenario));
    let slam = model_slam(&model, &scenario, &clock)?;
    check_sampling(&model.name, &clock, &slam)?;
    let t0 = contact_estimate(&model.name, &slam, &clock, &reading_g, window)?;
    let bias = match free_fall_bias(&model.name, &clock, &reading_g, t0, prep.free_fall) {
        Ok(b) => b,
        Err(_) if prep.fit_bias => 0.0,
        Err(e) => return Err(e),
    };
    let window = match prep.window {
        Some(w) => w,
        None => shortened_to_record(window, &clock, t0),
    };
    let spec = &exp.trials[i];
    let mut trial = PreparedTrial {
        model,
        file: spec.file.clone(),
        variable: spec.variable.clone(),
        settings: spec.settings.clone(),
        clock,
        reading_g,
        window,
        samples: (0, 0),
        selected_for: t0,
        detected_t0: t0,
    };
    trial.select(t0);
    if trial.samples.1 < 2 {
        return Err(input(format!(
            "{}: fewer than 2 samples in the fit window [{:.4}, {:.4}] s around contact at {t0:.4} s",
            trial.model.name,
            t0 + window.0,
            t0 + window.1
        )));
    }
    Ok((trial, t0, bias))
}

/// The model's slam, what the record is searched for: its specific force from contact over
/// the default window (whatever part of the slam the fit window compares, and however long it
/// is: over a long one the model's largest reading need not be the slam), on a grid of a
/// quarter of the record's sample interval.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelSlam {
    /// The model's largest reading (g).
    pub peak_g: f64,
    /// When it comes (s after contact).
    pub peak_time: f64,
    /// When the model first rises through half of it (s after contact).
    pub half_rise: f64,
    /// How long after the record's rise its slamming peak is looked for (s): the default
    /// window's length, or twice the model's time to peak if longer; never the fit window's,
    /// which may reach a later knock on the tank.
    pub search_span: f64,
}

/// The model's slam for a record on `clock`.
pub fn model_slam(model: &TrialModel, scenario: &Scenario, clock: &[f64]) -> Result<ModelSlam> {
    let n = clock.len();
    let step = 0.25 * (clock[n - 1] - clock[0]) / (n - 1) as f64;
    let horizon = default_window(scenario).1;
    let count = ((horizon / step).ceil().max(2.0) as usize).min(MODEL_GRID);
    let step = horizon / count as f64;
    let grid: Vec<f64> = (0..=count).map(|k| k as f64 * step).collect();
    let f = model.specific_force_g(scenario, &grid)?;
    let (at, peak_g) = f
        .iter()
        .copied()
        .enumerate()
        .fold((0, 0.0), |b, (i, v)| if v > b.1 { (i, v) } else { b });
    let Some(half_rise) = half_rise_time(&grid, &f) else {
        return Err(input(format!(
            "{}: the model reads no force in the {:.4} s after contact",
            model.name, horizon
        )));
    };
    Ok(ModelSlam {
        peak_g,
        peak_time: grid[at],
        half_rise,
        search_span: horizon.max(2.0 * grid[at]),
    })
}

/// The most points of the model's curve [`model_slam`] searches (a record in the wrong time
/// unit would otherwise ask for millions).
const MODEL_GRID: usize = 20_000;

/// The fewest sample intervals the model's rise from contact to its peak must span for the
/// record to show the slam (and for a contact time to be fitted to it).
const SAMPLES_ON_THE_RISE: f64 = 3.0;

/// Refuse a record whose samples are too far apart to show the model's slam: most often a time
/// column in ms read as seconds.
fn check_sampling(name: &str, clock: &[f64], slam: &ModelSlam) -> Result<()> {
    let n = clock.len();
    let dt = (clock[n - 1] - clock[0]) / (n - 1) as f64;
    if dt * SAMPLES_ON_THE_RISE <= slam.peak_time {
        return Ok(());
    }
    Err(input(format!(
        "{name}: record.time: samples every {dt:.4} s (times {:.4} to {:.4} s), but the model's slam peaks {:.2} ms after contact: fewer than {SAMPLES_ON_THE_RISE} samples on its rise; the time column looks like it is not in seconds (give it in s)",
        clock[0],
        clock[n - 1],
        1e3 * slam.peak_time
    )))
}

/// A first contact time on the record's clock: the record's half-rise time to its slamming
/// peak less the model's half-rise time to its own.
pub fn contact_estimate(
    name: &str,
    slam: &ModelSlam,
    clock: &[f64],
    reading_g: &[f64],
    window: (f64, f64),
) -> Result<f64> {
    let level = ONSET_FRACTION * slam.peak_g;
    if let Some(d) = slam_half_rise(clock, reading_g, level, slam.search_span) {
        return Ok(d - slam.half_rise);
    }
    let (at, top) = reading_g
        .iter()
        .enumerate()
        .fold(
            (0, f64::NEG_INFINITY),
            |b, (i, v)| if *v > b.1 { (i, *v) } else { b },
        );
    Err(input(format!(
        "{name}: no slam found in the record (times {:.4} to {:.4} s): it never rises through {level:.3} g ({ONSET_FRACTION} of the model's peak of {:.3} g) after {QUIET} s of free fall below a third of that (its largest reading is {top:.3} g, at {:.4} s: check record.force and record.unit, and that the record starts {QUIET} s or more before contact); the fit window {:.4}..{:.4} s is placed around the slam found",
        clock[0],
        clock[clock.len() - 1],
        slam.peak_g,
        clock[at],
        window.0,
        window.1
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_past_the_experiments_sample_limit_are_refused_before_the_rest_is_read() {
        let dir = std::env::temp_dir().join(format!("gannet-fit-limit-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let record: String = (0..100)
            .map(|k| format!("{},1\n", k as f64 * 1e-3))
            .collect();
        for name in ["a.csv", "b.csv"] {
            std::fs::write(dir.join(name), &record).unwrap();
        }
        // The third record does not exist: refusing at the second, it is never opened.
        let text = "[base]\nnose.beta_deg = 45\n[record]\n\
                    [[trials]]\nfile = \"a.csv\"\nentry.speed = 2\n\
                    [[trials]]\nfile = \"b.csv\"\nentry.speed = 3\n\
                    [[trials]]\nfile = \"missing.csv\"\nentry.speed = 4\n";
        let exp = Experiment::from_toml(text, &dir.join("exp.toml")).unwrap();
        let e = read_records(&exp, 150).unwrap_err().to_string();
        assert!(
            e.contains("b.csv") && e.contains("200 samples") && e.contains("limit of 150"),
            "{e}"
        );
        assert!(!e.contains('\n'));
        // Within the limit, every record is read, in the trials' order.
        let e = read_records(&exp, 1000).unwrap_err().to_string();
        assert!(e.contains("missing.csv"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
