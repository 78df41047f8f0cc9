//! Reading a record from a MATLAB 5 MAT-file: one matrix per trial, time and force in columns.
//!
//! Parsing is the `matfile` crate's (0.5): it reads the level-5 format the authors' files use,
//! zlib-compressed elements included, into typed column-major arrays, and it is the one
//! maintained pure-Rust reader of the format (checked on the authors' `SR45*.mat` files). What
//! it does not do is bound its memory: it inflates a compressed element to the end, so a small
//! file can claim gigabytes. [`check_element_sizes`] walks the file's top-level elements first
//! and inflates each compressed one into a counter (flate2, nothing kept), refusing any above
//! [`MAX_BYTES`]; only then is the file handed to `matfile`.

use std::io::Read;
use std::path::Path;

use crate::error::{Result, input};
use crate::record::{
    Column, MAX_BYTES, Record, RecordFormat, check_file_size, check_length, first_non_increasing,
    read_capped,
};

/// The tag of a compressed element (`miCOMPRESSED`).
const MI_COMPRESSED: u32 = 15;
/// The tag of an uncompressed matrix (`miMATRIX`).
const MI_MATRIX: u32 = 14;
/// The header's length: 116 bytes of text, 8 of subsystem offset, version and endian mark.
const HEADER: usize = 128;

/// Read matrix `variable` of the MAT-file `path`, its columns as `format` says.
pub fn read_mat(path: &Path, variable: &str, format: &RecordFormat) -> Result<Record> {
    let file = path.display().to_string();
    check_file_size(path)?;
    let bytes = read_capped(path)?;
    check_element_sizes(&file, &bytes)?;
    let mat = matfile::MatFile::parse(&bytes[..]).map_err(|e| {
        input(format!(
            "{file}: not a MATLAB 5 MAT-file that can be read: {e}"
        ))
    })?;
    let array = mat.find_by_name(variable).ok_or_else(|| {
        let names: Vec<&str> = mat.arrays().iter().map(|a| a.name()).collect();
        input(format!(
            "{file}: no variable {variable:?} (trials.variable); the file holds {}",
            if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            }
        ))
    })?;
    let place = format!("{file}:{variable}");
    let (rows, data) = matrix_columns(&place, array)?;
    let time = column(&place, &data, rows, &format.time, "record.time")?;
    let reading = column(&place, &data, rows, &format.force, "record.force")?;
    check_length(&place, rows)?;
    if let Some(i) = first_non_increasing(&time) {
        return Err(input(format!(
            "{place}: row {}: time {} s does not increase after {} s (record.time)",
            i + 1,
            time[i],
            time[i - 1]
        )));
    }
    Ok(Record {
        source: place,
        time,
        reading,
        unit: format.unit,
    })
}

/// The matrix's row count and its real values (column-major), or the error saying its shape.
fn matrix_columns(place: &str, array: &matfile::Array) -> Result<(usize, Vec<f64>)> {
    let size = array.size();
    if size.len() != 2 {
        return Err(input(format!(
            "{place}: a {}-dimensional array; a record is a matrix with one row per sample",
            size.len()
        )));
    }
    let data = match array.data() {
        matfile::NumericData::Double { real, imag: None } => real.clone(),
        matfile::NumericData::Single { real, imag: None } => {
            real.iter().map(|&v| f64::from(v)).collect()
        }
        other => {
            return Err(input(format!(
                "{place}: a matrix of {}; a record is real double (or single) numbers",
                kind(other)
            )));
        }
    };
    Ok((size[0], data))
}

/// The element type of a matrix, in words.
fn kind(data: &matfile::NumericData) -> &'static str {
    use matfile::NumericData as D;
    match data {
        D::Double { imag: Some(_), .. } | D::Single { imag: Some(_), .. } => "complex numbers",
        _ => "integers",
    }
}

/// Column `column` of a column-major matrix of `rows` rows; the row of a non-finite value is
/// named.
fn column(
    place: &str,
    data: &[f64],
    rows: usize,
    column: &Column,
    field: &str,
) -> Result<Vec<f64>> {
    let cols = data.len().checked_div(rows).unwrap_or(0);
    let j = match column {
        Column::Index(j) => *j,
        Column::Header(h) => {
            return Err(input(format!(
                "{place}: {field} = {h:?}: a MAT-file's matrix has no headers, give the 0-based column index"
            )));
        }
    };
    if j >= cols {
        return Err(input(format!(
            "{place}: a {rows}x{cols} matrix has no column {j} ({field})"
        )));
    }
    let values = data[j * rows..(j + 1) * rows].to_vec();
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        return Err(input(format!(
            "{place}: row {}: {} in column {j} is not a finite number ({field})",
            i + 1,
            values[i]
        )));
    }
    Ok(values)
}

/// Walk the top-level elements of a level-5 MAT-file and refuse one whose (inflated) size is
/// above [`MAX_BYTES`], or a file that is not one.
pub fn check_element_sizes(file: &str, bytes: &[u8]) -> Result<()> {
    check_element_sizes_within(file, bytes, MAX_BYTES)
}

/// [`check_element_sizes`] with the limit `limit` (bytes).
pub fn check_element_sizes_within(file: &str, bytes: &[u8], limit: u64) -> Result<()> {
    if bytes.len() < HEADER || !bytes.starts_with(b"MATLAB 5.0 MAT-file") {
        return Err(input(format!(
            "{file}: not a MATLAB 5 MAT-file (no \"MATLAB 5.0 MAT-file\" header)"
        )));
    }
    let little = match &bytes[126..128] {
        b"IM" => true,
        b"MI" => false,
        _ => {
            return Err(input(format!(
                "{file}: MAT-file header without its endian mark"
            )));
        }
    };
    let word = |at: usize| {
        let w: [u8; 4] = bytes[at..at + 4].try_into().expect("4 bytes");
        if little {
            u32::from_le_bytes(w)
        } else {
            u32::from_be_bytes(w)
        }
    };
    let mut at = HEADER;
    let mut index = 0;
    while at + 8 <= bytes.len() {
        let (kind, size) = (word(at), word(at + 4) as usize);
        let body = at + 8;
        if body + size > bytes.len() {
            return Err(input(format!(
                "{file}: element {index} claims {size} bytes, past the end of the file (truncated?)"
            )));
        }
        match kind {
            MI_COMPRESSED => check_inflated(file, index, &bytes[body..body + size], limit)?,
            MI_MATRIX => {}
            other => {
                return Err(input(format!(
                    "{file}: element {index} is of type {other}, not a matrix (14) or compressed (15)"
                )));
            }
        }
        at = body + size;
        if kind == MI_MATRIX {
            at = at.div_ceil(8) * 8;
        }
        index += 1;
    }
    Ok(())
}

/// Inflate a compressed element into a counter, refusing it past `limit` bytes.
fn check_inflated(file: &str, index: usize, zlib: &[u8], limit: u64) -> Result<()> {
    let mut decoder = flate2::read::ZlibDecoder::new(zlib).take(limit + 1);
    let n = std::io::copy(&mut decoder, &mut std::io::sink()).map_err(|e| {
        input(format!(
            "{file}: compressed element {index} does not inflate: {e}"
        ))
    })?;
    if n > limit {
        return Err(input(format!(
            "{file}: compressed element {index} inflates past the limit of {limit} bytes"
        )));
    }
    Ok(())
}
