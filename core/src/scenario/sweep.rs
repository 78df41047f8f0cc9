//! Sweep files (TOML): a base scenario and the fields to vary, each by its dotted path
//! (`nose.beta_deg`, `projectile.spring`, `entry.speed`), expanded into checked scenarios.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::declare::error::{Error, Result, invalid};
use crate::scenario::build::Scenario;
use crate::scenario::fit_table::inline_fit_table;
use crate::scenario::spec::{ScenarioSpec, parse_toml, table_error};
use crate::scenario::three_d::Engine;

/// Set `path` (dotted, e.g. `nose.beta_deg`) in a TOML table, creating the tables on the way.
///
/// A number in the path indexes a list the table already holds (from 0): with
/// `stiffness_profile = [1, 1, 1]` in `[projectile.neck]`, `projectile.neck.stiffness_profile.2`
/// is its last weight.
pub fn set_path(table: &mut toml::Table, path: &str, value: toml::Value) -> Result<()> {
    let parts: Vec<&str> = path.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(invalid(
            "sweep key",
            format!("{path:?}"),
            "a dotted path such as nose.beta_deg",
        ));
    }
    let (last, parents) = parts.split_last().expect("split gives one part at least");
    // `at` is where the walk is, `done` the parts of the path it has walked.
    let mut at = table;
    for (i, p) in parents.iter().enumerate() {
        // The parts walked, for a message (escaped: a quoted key may hold a newline, and a
        // message is one line); built only when one is needed, a sweep sets paths per run.
        let done = || parts[..=i].join(".").escape_debug().to_string();
        if parts[i + 1].parse::<usize>().is_ok() && !at.contains_key(*p) {
            return Err(invalid(
                "sweep key",
                format!("{path:?}"),
                format!(
                    "an index into a list the base gives: {} = [..] in the base",
                    done()
                ),
            ));
        }
        let entry = at
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        if let toml::Value::Array(list) = entry {
            // The next part indexes the list; it must be the last.
            return set_element(list, &parts[i + 1..], &done(), path, value);
        }
        at = match entry {
            toml::Value::Table(t) => t,
            other => {
                return Err(invalid(
                    "sweep key",
                    format!("{path:?}"),
                    format!(
                        "a path through tables or lists, but {} is {other}: leave it out of the base or give it as a table",
                        done()
                    ),
                ));
            }
        };
    }
    at.insert(last.to_string(), value);
    Ok(())
}

/// Set the element of `list` (at `done` in the path `path`) that `rest`, the rest of the path,
/// indexes: one index into the list, nothing after it.
fn set_element(
    list: &mut [toml::Value],
    rest: &[&str],
    done: &str,
    path: &str,
    value: toml::Value,
) -> Result<()> {
    let len = list.len();
    let slot = rest[0]
        .parse::<usize>()
        .ok()
        .filter(|_| rest.len() == 1)
        .and_then(|j| list.get_mut(j))
        .ok_or_else(|| {
            let allowed = match len {
                0 => format!("{done} is an empty list: give its elements in the base"),
                _ => format!("{done} is a list of {len}: {done}.0 .. {done}.{}", len - 1),
            };
            invalid("sweep key", format!("{path:?}"), allowed)
        })?;
    *slot = value;
    Ok(())
}

/// A sweep file: a base scenario and the fields to vary, and where its cases are dropped.
///
/// ```toml
/// engine = "1d"               # or "rapier": each case in the rapier3d scene
///
/// [base]                      # a scenario, as in a scenario file
/// nose = { beta_deg = 60 }
/// entry = { speed = 3.1 }
///
/// [grid]                      # every combination
/// "nose.beta_deg" = [45, 60, 80]
/// "projectile.spring" = ["rigid", "firm", "soft"]
///
/// [[cases]]                   # and/or a list of single runs, each over the grid's base
/// "entry.speed" = 5.4
/// ```
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// Where each case is dropped ([`Engine`]'s words), the 1-D model when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub engine: Option<String>,
    #[serde(default)]
    pub base: toml::Table,
    #[serde(default)]
    pub grid: BTreeMap<String, Vec<toml::Value>>,
    #[serde(default)]
    pub cases: Vec<BTreeMap<String, toml::Value>>,
}

/// The fields one run of a sweep sets, by path, with their values.
type Settings = Vec<(String, toml::Value)>;

/// One run of a sweep: the values it set, its scenario, and where it is dropped.
#[derive(Debug, Clone)]
pub struct SweepRun {
    pub settings: Vec<(String, toml::Value)>,
    pub scenario: Scenario,
    pub engine: Engine,
}

/// The most runs a sweep may expand to: every run holds its scenario and metrics (a few kB)
/// until the sweep's CSV is written.
pub const MAX_SWEEP_RUNS: usize = 100_000;

impl SweepSpec {
    /// Parse a sweep file's text that comes from no file: its base's `nose.fit_table`, if
    /// any, must be an absolute path.
    pub fn from_toml(text: &str) -> Result<Self> {
        Self::from_toml_in(text, None)
    }

    /// Parse a sweep file's text read in the folder `dir`: the fit table file its base names
    /// (`nose.fit_table`, relative to `dir`) is read once into the base.
    pub fn from_toml_in(text: &str, dir: Option<&Path>) -> Result<Self> {
        let mut spec: Self = parse_toml(text)?;
        inline_fit_table(&mut spec.base, dir)?;
        Ok(spec)
    }

    /// A sweep given as a table, not as text (a Python dict): an error names the field, with
    /// no line and column of a text its user did not write; its base's `nose.fit_table`, if
    /// any, must be an absolute path.
    pub fn from_table(t: toml::Table) -> Result<Self> {
        let mut spec = Self::deserialize(toml::Value::Table(t)).map_err(table_error)?;
        inline_fit_table(&mut spec.base, None)?;
        Ok(spec)
    }

    /// Where the sweep's cases are dropped: its `engine` (checked), the 1-D model if none.
    pub fn engine(&self) -> Result<Engine> {
        self.engine
            .as_deref()
            .map_or(Ok(Engine::OneD), Engine::parse)
    }

    /// The fields the sweep sets, each once, in the order its runs set them: the grid's,
    /// then each case's not yet named. The columns of every run's settings, so that a slice of
    /// the runs (a shard, a batch) has the columns of the whole, whichever cases it holds.
    pub fn keys(&self) -> Vec<String> {
        let mut keys: Vec<String> = self.grid.keys().cloned().collect();
        for k in self.cases.iter().flat_map(|c| c.keys()) {
            if !keys.contains(k) {
                keys.push(k.clone());
            }
        }
        keys
    }

    /// How many runs [`Self::expand`] makes: the product of the grid's lengths, times the cases.
    pub fn run_count(&self) -> f64 {
        let grid: f64 = self.grid.values().map(|v| v.len() as f64).product();
        grid * self.cases.len().max(1) as f64
    }

    /// Every run: the grid's combinations (the base alone if there is no grid) followed by
    /// each case applied over them. Fails on the first invalid run, naming it.
    pub fn expand(&self) -> Result<Vec<SweepRun>> {
        let n = self.run_count();
        if n > MAX_SWEEP_RUNS as f64 {
            return Err(invalid(
                "sweep",
                format!("{n} runs"),
                format!("at most {MAX_SWEEP_RUNS} runs; split the grid into several sweeps"),
            ));
        }
        let engine = self.engine()?;
        self.settings()?
            .into_iter()
            .map(|settings| self.run(settings, engine))
            .collect()
    }

    /// The runs of [`Self::expand`] whose indices are in `range` (clipped to the runs there
    /// are), in order, only those built and checked: one batch of a sweep split over workers.
    pub fn expand_range(&self, range: std::ops::Range<usize>) -> Result<Vec<SweepRun>> {
        // Clipped before the walk: a range far past the runs costs nothing.
        let n = self.run_count().min(MAX_SWEEP_RUNS as f64 + 1.0) as usize;
        self.expand_at(range.start..range.end.min(n))
    }

    /// The runs of [`Self::expand`] at `indices` (those past its last run left out, though
    /// walked: clip a long range first, as [`Self::expand_range`] does), in the order given, only
    /// those built and checked. Each run's settings are found from its index
    /// (`settings_at`), so that a batch costs its own runs, not the whole sweep's.
    pub fn expand_at(&self, indices: impl IntoIterator<Item = usize>) -> Result<Vec<SweepRun>> {
        let n = self.run_count();
        if n > MAX_SWEEP_RUNS as f64 {
            return self.expand();
        }
        let engine = self.engine()?;
        self.check_grid()?;
        indices
            .into_iter()
            .filter(|&i| i < n as usize)
            .map(|i| self.run(self.settings_at(i), engine))
            .collect()
    }

    /// Every list of the grid has a value.
    fn check_grid(&self) -> Result<()> {
        match self.grid.iter().find(|(_, v)| v.is_empty()) {
            // Escaped: a quoted key may hold a newline, and an error is one line.
            Some((key, _)) => Err(invalid(
                format!("grid.{}", key.escape_debug()),
                "[]",
                "at least one value",
            )),
            None => Ok(()),
        }
    }

    /// The values run `i` sets, as [`Self::settings`] orders the runs: the grid's combinations
    /// with its last key varying fastest, each with every case (faster still). The grid's
    /// lists must not be empty ([`Self::check_grid`]).
    fn settings_at(&self, i: usize) -> Settings {
        let cases = self.cases.len().max(1);
        let (mut combo, case) = (i / cases, i % cases);
        let mut picks: Settings = Vec::with_capacity(self.grid.len());
        for (key, values) in self.grid.iter().rev() {
            picks.push((key.clone(), values[combo % values.len()].clone()));
            combo /= values.len();
        }
        picks.reverse();
        if let Some(c) = self.cases.get(case) {
            picks.extend(c.iter().map(|(k, v)| (k.clone(), v.clone())));
        }
        picks
    }

    /// The values each run sets: every combination of the grid's, each with every case's.
    fn settings(&self) -> Result<Vec<Settings>> {
        let mut combos: Vec<Settings> = vec![vec![]];
        for (key, values) in &self.grid {
            if values.is_empty() {
                return Err(invalid(
                    format!("grid.{}", key.escape_debug()),
                    "[]",
                    "at least one value",
                ));
            }
            combos = combos
                .into_iter()
                .flat_map(|c| {
                    values.iter().map(move |v| {
                        let mut c = c.clone();
                        c.push((key.clone(), v.clone()));
                        c
                    })
                })
                .collect();
        }
        if !self.cases.is_empty() {
            combos = combos
                .into_iter()
                .flat_map(|c| {
                    self.cases.iter().map(move |case| {
                        let mut c = c.clone();
                        c.extend(case.iter().map(|(k, v)| (k.clone(), v.clone())));
                        c
                    })
                })
                .collect();
        }
        Ok(combos)
    }

    /// The run of the base with `settings` set, checked for `engine`; its error names the run.
    fn run(&self, settings: Settings, engine: Engine) -> Result<SweepRun> {
        let mut t = self.base.clone();
        for (k, v) in &settings {
            set_path(&mut t, k, v.clone())?;
        }
        let scenario = ScenarioSpec::from_table(t)
            .and_then(|s| s.build_for(engine))
            .map_err(|e| {
                let why = match e {
                    Error::Parse(m) | Error::Sweep(m) => m,
                    other => other.to_string(),
                };
                Error::Sweep(format!("run [{}]: {why}", label(&settings)))
            })?;
        Ok(SweepRun {
            settings,
            scenario,
            engine,
        })
    }
}

/// A run's settings as its error names them (`nose.beta_deg=45, entry.speed=-2`; `base` for the
/// base alone, a sweep without grid or cases), keys escaped: a quoted key may hold a newline,
/// and an error is one line.
fn label(settings: &Settings) -> String {
    if settings.is_empty() {
        return "base".into();
    }
    settings
        .iter()
        .map(|(k, v)| match v {
            toml::Value::Float(x) => {
                format!("{}={}", k.escape_debug(), crate::quantity::number(*x))
            }
            v => format!("{}={v}", k.escape_debug()),
        })
        .collect::<Vec<_>>()
        .join(", ")
}
