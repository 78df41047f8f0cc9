//! Reading a record from a CSV file, with the `csv` crate.
//!
//! The first line is a header if any of its cells is not a number; columns are found by header
//! or by 0-based index. Every error names the file, the line and the field.

use std::path::Path;

use crate::error::{Result, input};
use crate::record::{
    Column, Record, RecordFormat, check_file_size, check_length, first_non_increasing, read_capped,
};

/// Read the time and force columns of `path` as `format` says.
pub fn read_csv(path: &Path, format: &RecordFormat) -> Result<Record> {
    let file = path.display().to_string();
    check_file_size(path)?;
    let bytes = read_capped(path)?;
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(&bytes[..]);
    let mut rows = reader.records();
    let mut time = vec![];
    let mut reading = vec![];
    let mut lines = vec![];
    let mut columns: Option<(usize, usize)> = None;
    for row in rows.by_ref() {
        let row = row.map_err(|e| input(format!("{file}: {e}")))?;
        let line = row.position().map_or(0, |p| p.line());
        let cols = match columns {
            Some(c) => c,
            None => {
                let is_header = row.iter().any(|c| c.parse::<f64>().is_err());
                let c = (
                    column_index(&file, &row, is_header, &format.time, "record.time")?,
                    column_index(&file, &row, is_header, &format.force, "record.force")?,
                );
                columns = Some(c);
                if is_header {
                    continue;
                }
                c
            }
        };
        time.push(cell(&file, &row, line, cols.0, "record.time")?);
        reading.push(cell(&file, &row, line, cols.1, "record.force")?);
        lines.push(line);
        if time.len() > crate::record::MAX_SAMPLES {
            check_length(&file, time.len())?;
        }
    }
    check_length(&file, time.len())?;
    if let Some(i) = first_non_increasing(&time) {
        return Err(input(format!(
            "{file}: line {}: time {} s does not increase after {} s (record.time)",
            lines[i],
            time[i],
            time[i - 1]
        )));
    }
    Ok(Record {
        source: file,
        time,
        reading,
        unit: format.unit,
    })
}

/// The index of `column` in the first line `row` (a header if `is_header`).
fn column_index(
    file: &str,
    row: &csv::StringRecord,
    is_header: bool,
    column: &Column,
    field: &str,
) -> Result<usize> {
    match column {
        Column::Index(i) => Ok(*i),
        Column::Header(name) if is_header => row.iter().position(|c| c == name).ok_or_else(|| {
            let have: Vec<&str> = row.iter().collect();
            input(format!(
                "{file}: line 1: no column {name:?} ({field}); the header has {}",
                have.join(", ")
            ))
        }),
        Column::Header(name) => Err(input(format!(
            "{file}: line 1: no header line to find column {name:?} in ({field}): give its 0-based index"
        ))),
    }
}

/// The number in column `i` of `row` (at `line`), or the error naming it.
fn cell(file: &str, row: &csv::StringRecord, line: u64, i: usize, field: &str) -> Result<f64> {
    let text = row.get(i).ok_or_else(|| {
        input(format!(
            "{file}: line {line}: no column {i} ({field}): the line has {} columns",
            row.len()
        ))
    })?;
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(input(format!(
            "{file}: line {line}: {text:?} in column {i} is not a finite number ({field})"
        ))),
    }
}
