//! Fit tables a scenario names: `nose.fit_table = "FILE"`, a file whose whole content is a
//! `[nose.fit_polynomials]` table ([`FitPolynomials`]), read once where the scenario is read
//! and put in the scenario inline, so that everything after (building, sweeping, packaging
//! an FMU) sees one self-contained scenario.

use std::io::Read;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::declare::error::{Error, Result, invalid};
use crate::model::fits::FitPolynomials;
use crate::scenario::spec::{MAX_FILE_BYTES, ScenarioSpec, parse_toml};

/// Where a scenario names its fit table file.
pub const FIT_TABLE_KEY: &str = "nose.fit_table";

/// A fit table file: `[nose.fit_polynomials]` and nothing else.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TableFile {
    nose: TableNose,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TableNose {
    fit_polynomials: FitPolynomials,
}

impl ScenarioSpec {
    /// Read the scenario file `path`: parsed, with a fit table it names
    /// (`nose.fit_table`) read relative to the file's folder. An error names the file.
    pub fn from_file(path: &Path) -> Result<Self> {
        let text = read_capped(path)
            .map_err(|e| Error::Parse(format!("cannot read {}: {e}", path.display())))?;
        let dir = path.parent().unwrap_or(Path::new(""));
        Self::from_toml_in(&text, Some(dir))
            .map_err(|e| Error::Parse(format!("in {}: {e}", path.display())))
    }

    /// Parse TOML text read from a file in the folder `dir` (`None` for text that comes from
    /// no file, where a relative `nose.fit_table` is an error): the fit table it names, if
    /// any, is read and put inline as `[nose.fit_polynomials]`.
    pub fn from_toml_in(text: &str, dir: Option<&Path>) -> Result<Self> {
        let mut spec: Self = parse_toml(text)?;
        spec.read_fit_table(dir)?;
        Ok(spec)
    }

    /// Replace `nose.fit_table` by the table the file it names holds (relative to `dir`).
    pub(super) fn read_fit_table(&mut self, dir: Option<&Path>) -> Result<()> {
        let Some(name) = self.nose.fit_table.take() else {
            return Ok(());
        };
        if self.nose.fit_polynomials.is_some() {
            return Err(one_table(&name));
        }
        let path = table_path(&name, dir)?;
        self.nose.fit_polynomials = Some(read_table(&name, &path)?);
        Ok(())
    }
}

/// The text of the file at `path`, read to at most one byte past [`MAX_FILE_BYTES`] (which
/// [`parse_toml`] then refuses): a device or a file that grows reports no size, and
/// `/dev/zero` would otherwise be read until memory runs out. For every TOML file a scenario,
/// a sweep or an experiment reads.
pub fn read_capped(path: &Path) -> std::io::Result<String> {
    let mut bytes = vec![];
    std::fs::File::open(path)?
        .take(MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)?;
    if bytes.len() > MAX_FILE_BYTES {
        // Too large, whatever it holds: the cut may have split a character, so the text is
        // not checked as UTF-8 (a lossy copy is at least as long) and the size is refused.
        return Ok(String::from_utf8_lossy(&bytes).into_owned());
    }
    String::from_utf8(bytes).map_err(|_| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        )
    })
}

/// In a scenario's TOML table (a sweep's or an experiment's `[base]`, read from a file in the
/// folder `dir`), replace `nose.fit_table` by the `[nose.fit_polynomials]` its file holds, so
/// that every scenario made from the table has it inline and none reads the file again.
pub fn inline_fit_table(table: &mut toml::Table, dir: Option<&Path>) -> Result<()> {
    let Some(toml::Value::Table(nose)) = table.get_mut("nose") else {
        return Ok(());
    };
    let Some(value) = nose.remove("fit_table") else {
        return Ok(());
    };
    let name = value
        .as_str()
        .ok_or_else(|| invalid(FIT_TABLE_KEY, &value, "a file name in quotes"))?;
    if nose.contains_key("fit_polynomials") {
        return Err(one_table(name));
    }
    let read = read_table(name, &table_path(name, dir)?)?;
    let inline =
        toml::Value::try_from(read).map_err(|e| Error::Parse(format!("{FIT_TABLE_KEY}: {e}")))?;
    nose.insert("fit_polynomials".into(), inline);
    Ok(())
}

/// The error of a scenario that names a fit table file `name` and gives one inline too.
fn one_table(name: &str) -> Error {
    invalid(
        FIT_TABLE_KEY,
        format!("{name:?}"),
        "absent when [nose.fit_polynomials] is given: one fit table per scenario",
    )
}

/// The file `name` means, from a scenario read in `dir`.
fn table_path(name: &str, dir: Option<&Path>) -> Result<PathBuf> {
    let p = Path::new(name);
    match dir {
        _ if p.is_absolute() => Ok(p.to_path_buf()),
        Some(d) => Ok(d.join(p)),
        None => Err(invalid(
            FIT_TABLE_KEY,
            format!("{name:?}"),
            "an absolute path here: this scenario was not read from a file, so a path relative to it means nothing",
        )),
    }
}

/// The fit table in the file at `path` (named `name` in the scenario), checked.
fn read_table(name: &str, path: &Path) -> Result<FitPolynomials> {
    let text = read_capped(path).map_err(|e| {
        invalid(
            FIT_TABLE_KEY,
            format!("{name:?}"),
            format!("a readable fit table file ({}: {e})", path.display()),
        )
    })?;
    let file: TableFile = parse_toml(&text).map_err(|e| {
        Error::Parse(format!(
            "fit table {} ({FIT_TABLE_KEY}): {}",
            path.display(),
            e.to_string().trim_start_matches("scenario file: ")
        ))
    })?;
    let table = file.nose.fit_polynomials;
    table.validate()?;
    Ok(table)
}
