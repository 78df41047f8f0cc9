//! The experiment file: a base scenario, how to read the records, and the trials.
//!
//! ```toml
//! [base]                            # a scenario in the core's own format
//! projectile.spring = "rigid"
//! nose.beta_deg = 45
//! water.rho = 997
//! [record]
//! time = "t_s"                      # column header, or 0-based index (MAT-files: index)
//! force = "axial_g"                 # the sensor's specific force (g - a), down positive
//! unit = "g"                        # or "m/s2"
//! sensor = 1                        # 1 = rear body (the default), N = nose
//! folder = "records"                # optional: the records' folder, relative to this file
//! [[trials]]
//! file = "SR45100_1.csv"            # relative to the folder (default: the experiment file's)
//! "entry.height" = 1.0              # scenario keys that differ for this trial, dotted
//! [[trials]]
//! file = "SR45100.mat"
//! variable = "SR451002"             # the matrix of this trial
//! "entry.height" = 1.0
//! ```
//!
//! Every trial's scenario is checked by the core's own scenario reader when the file is read,
//! so an unknown key is refused by the same rules as in a scenario file.

use std::path::{Path, PathBuf};

use gannet_core::scenario::fit_table::{inline_fit_table, read_capped};
use gannet_core::scenario::spec::MAX_FILE_BYTES;
use gannet_core::scenario::{ScenarioSpec, set_path};

use crate::error::{Result, input, io_message, one_line};
use crate::record::{Column, ForceUnit, Record, RecordFormat};

/// One trial: its record and the scenario keys that differ from the base.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialSpec {
    /// The record's file as the experiment names it.
    pub file: String,
    /// The record's path, resolved against the experiment file's folder.
    pub path: PathBuf,
    /// The matrix of a MAT-file.
    pub variable: Option<String>,
    /// Dotted scenario keys and their values, e.g. `("entry.height", 1.0)`.
    pub settings: Vec<(String, toml::Value)>,
}

/// A whole experiment file.
#[derive(Debug, Clone, PartialEq)]
pub struct Experiment {
    /// The file it was read from (for messages and relative paths).
    pub path: PathBuf,
    /// `[base]`: a scenario table.
    pub base: toml::Table,
    /// `[record]`.
    pub record: RecordFormat,
    /// `[[trials]]`, in order.
    pub trials: Vec<TrialSpec>,
}

impl Experiment {
    /// Read and check an experiment file.
    pub fn from_file(path: &Path) -> Result<Self> {
        let text = read_capped(path).map_err(|e| {
            input(format!(
                "{}: cannot read: {}",
                path.display(),
                io_message(&e)
            ))
        })?;
        if text.len() > MAX_FILE_BYTES {
            return Err(input(format!(
                "{}: more than {} MiB, above the limit for an experiment file",
                path.display(),
                MAX_FILE_BYTES >> 20
            )));
        }
        Self::from_toml(&text, path)
    }

    /// Parse experiment `text`, as if read from `path` (its folder anchors the records).
    pub fn from_toml(text: &str, path: &Path) -> Result<Self> {
        let file = path.display().to_string();
        let top: toml::Table = toml::from_str(text).map_err(|e| toml_error(&file, text, e))?;
        if let Some(k) = top
            .keys()
            .find(|k| !["base", "record", "trials"].contains(&k.as_str()))
        {
            return Err(input(format!(
                "{file}: unknown table {k:?} (an experiment has [base], [record] and [[trials]])"
            )));
        }
        let mut base = match top.get("base") {
            Some(toml::Value::Table(t)) => t.clone(),
            Some(_) => return Err(input(format!("{file}: base: a table of scenario keys"))),
            None => toml::Table::new(),
        };
        // A fit table the base names (`nose.fit_table`) is read relative to the experiment.
        inline_fit_table(&mut base, path.parent())
            .map_err(|e| input(format!("{file}: [base]: {}", core_message(&e))))?;
        ScenarioSpec::from_table(base.clone())
            .map_err(|e| input(format!("{file}: [base]: {}", core_message(&e))))?;
        let mut record_table = match top.get("record") {
            Some(toml::Value::Table(t)) => t.clone(),
            Some(_) => return Err(input(format!("{file}: record: a table"))),
            None => toml::Table::new(),
        };
        let folder = record_table.remove("folder");
        let record = record_format(&file, &record_table)?;
        let here = path.parent().unwrap_or(Path::new("."));
        let dir = &records_folder(&file, here, folder.as_ref())?;
        let trials = match top.get("trials") {
            Some(toml::Value::Array(list)) if !list.is_empty() => list
                .iter()
                .enumerate()
                .map(|(i, t)| trial(&file, dir, i, t))
                .collect::<Result<Vec<_>>>()?,
            _ => {
                return Err(input(format!(
                    "{file}: trials: no [[trials]]: list at least one record"
                )));
            }
        };
        let e = Experiment {
            path: path.to_path_buf(),
            base,
            record,
            trials,
        };
        for i in 0..e.trials.len() {
            e.check_trial(i)?;
        }
        Ok(e)
    }

    /// Trial `i`'s scenario table: the base with the trial's settings.
    pub fn trial_table(&self, i: usize) -> Result<toml::Table> {
        let mut t = self.base.clone();
        for (k, v) in &self.trials[i].settings {
            set_path(&mut t, k, v.clone()).map_err(|e| {
                input(format!(
                    "{}: trials[{i}] {k:?}: {}",
                    self.path.display(),
                    core_message(&e)
                ))
            })?;
        }
        Ok(t)
    }

    /// A name for trial `i` in messages: `experiment.toml: trials[i] (file[:variable])`.
    pub fn trial_name(&self, i: usize) -> String {
        let t = &self.trials[i];
        let var = t
            .variable
            .as_ref()
            .map_or(String::new(), |v| format!(":{v}"));
        format!("{}: trials[{i}] ({}{var})", self.path.display(), t.file)
    }

    /// Read trial `i`'s record.
    pub fn read_record(&self, i: usize) -> Result<Record> {
        let t = &self.trials[i];
        match &t.variable {
            Some(v) => crate::record_mat::read_mat(&t.path, v, &self.record),
            None => crate::record_csv::read_csv(&t.path, &self.record),
        }
        .map_err(|e| input(format!("{}: {e}", self.trial_name(i))))
    }

    /// Check that trial `i`'s scenario builds (its keys are known and in range).
    fn check_trial(&self, i: usize) -> Result<()> {
        let table = self.trial_table(i)?;
        ScenarioSpec::from_table(table)
            .and_then(|s| s.build())
            .map_err(|e| input(format!("{}: {}", self.trial_name(i), core_message(&e))))?;
        Ok(())
    }
}

/// A core error's text without the core's "scenario file:" prefix, on one line.
pub fn core_message(e: &gannet_core::Error) -> String {
    match e {
        gannet_core::Error::Parse(m) => one_line(m),
        other => one_line(&other.to_string()),
    }
}

/// A TOML error in one line: the file, the line and what is wrong.
fn toml_error(file: &str, text: &str, e: toml::de::Error) -> crate::error::FitError {
    let line = e
        .span()
        .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
    let at = line.map_or(String::new(), |l| format!(" line {l}:"));
    input(format!("{file}:{at} {}", one_line(e.message())))
}

/// Where the authors' own records can be had, for the message about a missing folder.
pub const AUTHORS_DATA: &str = "the rigid cones' drops of Boom, Truscott, Fish & Habtour (2025), \
\"Dataset: Tuning body shape and stiffness to reduce water slamming forces\", v1.0.0, \
github.com/Illimited-Lab/TwoBodyConeImpactData";

/// The records' folder: `[record] folder`, relative to the experiment file's folder `here`, or
/// `here` itself. A folder that is not there is refused at once (every trial would fail),
/// naming it and where the authors' data can be downloaded.
fn records_folder(file: &str, here: &Path, folder: Option<&toml::Value>) -> Result<PathBuf> {
    let Some(v) = folder else {
        return Ok(here.to_path_buf());
    };
    let name = v.as_str().ok_or_else(|| {
        input(format!(
            "{file}: record.folder = {v}: a folder (string), relative to the experiment file"
        ))
    })?;
    let dir = here.join(name);
    if !dir.is_dir() {
        return Err(input(format!(
            "{file}: record.folder = {name:?}: {} is not a folder (no such folder); put the records there \
             (for the authors' measured drops: download {AUTHORS_DATA})",
            dir.display()
        )));
    }
    Ok(dir)
}

/// `[record]`: time, force, unit, sensor (`folder` is taken out before); nothing else.
fn record_format(file: &str, t: &toml::Table) -> Result<RecordFormat> {
    let mut f = RecordFormat::default();
    for (k, v) in t {
        let field = format!("record.{k}");
        match k.as_str() {
            "time" => f.time = column(file, &field, v)?,
            "force" => f.force = column(file, &field, v)?,
            "unit" => {
                f.unit = v.as_str().and_then(ForceUnit::parse).ok_or_else(|| {
                    input(format!("{file}: {field} = {v}: allowed: \"g\" or \"m/s2\""))
                })?
            }
            "sensor" => {
                f.sensor = v
                    .as_integer()
                    .filter(|s| *s >= 1)
                    .map(|s| s as usize)
                    .ok_or_else(|| {
                        input(format!(
                            "{file}: {field} = {v}: the segment that carries the sensor, 1 (rear body) to N (nose)"
                        ))
                    })?
            }
            _ => {
                return Err(input(format!(
                    "{file}: unknown field {field} (allowed: time, force, unit, sensor, folder)"
                )));
            }
        }
    }
    Ok(f)
}

/// A column given as a header (string) or a 0-based index (integer).
fn column(file: &str, field: &str, v: &toml::Value) -> Result<Column> {
    match v {
        toml::Value::String(s) => Ok(Column::Header(s.clone())),
        toml::Value::Integer(i) if *i >= 0 => Ok(Column::Index(*i as usize)),
        _ => Err(input(format!(
            "{file}: {field} = {v}: a column header (string) or a 0-based index"
        ))),
    }
}

/// One `[[trials]]` table: `file`, `variable` and dotted scenario keys.
fn trial(file: &str, dir: &Path, i: usize, v: &toml::Value) -> Result<TrialSpec> {
    let t = v
        .as_table()
        .ok_or_else(|| input(format!("{file}: trials[{i}]: a table")))?;
    let record = t.get("file").and_then(|f| f.as_str()).ok_or_else(|| {
        input(format!(
            "{file}: trials[{i}].file: missing (the record's file)"
        ))
    })?;
    let variable = match t.get("variable") {
        None => None,
        Some(toml::Value::String(s)) => Some(s.clone()),
        Some(other) => {
            return Err(input(format!(
                "{file}: trials[{i}].variable = {other}: the name of a matrix"
            )));
        }
    };
    let is_mat = record.to_ascii_lowercase().ends_with(".mat");
    if let (false, Some(v)) = (is_mat, &variable) {
        return Err(input(format!(
            "{file}: trials[{i}].variable = {v:?}: applies only to MAT-files (.mat), and {record} is read as CSV; allowed: no variable for a CSV record (its columns are record.time and record.force)"
        )));
    }
    if is_mat && variable.is_none() {
        return Err(input(format!(
            "{file}: trials[{i}].variable: missing (the matrix of this trial in {record})"
        )));
    }
    let mut settings = vec![];
    for (k, v) in t {
        if k != "file" && k != "variable" {
            flatten(k, v, &mut settings);
        }
    }
    Ok(TrialSpec {
        file: record.to_string(),
        path: dir.join(record),
        variable,
        settings,
    })
}

/// Dotted keys for a value that TOML may have nested (`entry.height = 1` is `{entry = {height = 1}}`).
fn flatten(prefix: &str, v: &toml::Value, out: &mut Vec<(String, toml::Value)>) {
    match v {
        toml::Value::Table(t) => {
            for (k, v) in t {
                flatten(&format!("{prefix}.{k}"), v, out);
            }
        }
        other => out.push((prefix.to_string(), other.clone())),
    }
}
