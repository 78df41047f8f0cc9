//! A measured drop: the accelerometer's axial reading against time, and how to read it.

use serde::{Deserialize, Serialize};

use crate::error::{Result, input, io_message};

/// Where a column of a record is: by its header (CSV files) or by its 0-based index.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Column {
    /// The 0-based column index (the only form a MAT-file's matrix has).
    Index(usize),
    /// The column's header in a CSV file's first line.
    Header(String),
}

impl std::fmt::Display for Column {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Column::Index(i) => write!(f, "column {i}"),
            Column::Header(h) => write!(f, "column {h:?}"),
        }
    }
}

/// The unit of the force column: the sensor's specific force `g - a`, down positive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ForceUnit {
    /// In units of the scenario's `water.g` (`unit = "g"`).
    #[serde(rename = "g")]
    G,
    /// In m/s^2 (`unit = "m/s2"`).
    #[serde(rename = "m/s2")]
    MetersPerSecond2,
}

impl ForceUnit {
    /// Parse `g` or `m/s2`.
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim() {
            "g" => Some(ForceUnit::G),
            "m/s2" | "m/s^2" => Some(ForceUnit::MetersPerSecond2),
            _ => None,
        }
    }
}

/// How to read an experiment's records (`[record]` of the experiment file).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RecordFormat {
    /// The time column (s).
    pub time: Column,
    /// The force column: the sensor's specific force `g - a`, down positive.
    pub force: Column,
    /// The force column's unit.
    pub unit: ForceUnit,
    /// The segment that carries the sensor, 1 = the rear body (the paper's), N = the nose.
    pub sensor: usize,
}

impl Default for RecordFormat {
    /// Time in column 0, force in column 1, in g, on the rear body: the authors' layout.
    fn default() -> Self {
        RecordFormat {
            time: Column::Index(0),
            force: Column::Index(1),
            unit: ForceUnit::G,
            sensor: 1,
        }
    }
}

/// The most samples one record may hold (the authors' 4 s at 4032 Hz are 16 128).
pub const MAX_SAMPLES: usize = 10_000_000;

/// The most bytes a record file (or one decompressed MAT-file element) may hold.
pub const MAX_BYTES: u64 = 512 << 20;

/// One trial's record: strictly increasing times and the sensor's reading.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Where it came from: `file` or `file:variable`.
    pub source: String,
    /// Sample times (s), strictly increasing.
    pub time: Vec<f64>,
    /// The reading at each time, in `unit`.
    pub reading: Vec<f64>,
    /// The reading's unit.
    pub unit: ForceUnit,
}

impl Record {
    /// The reading in units of `g` (the scenario's `water.g`, m/s^2).
    pub fn reading_g(&self, g: f64) -> Vec<f64> {
        match self.unit {
            ForceUnit::G => self.reading.clone(),
            ForceUnit::MetersPerSecond2 => self.reading.iter().map(|a| a / g).collect(),
        }
    }

    /// The sample clock: the times of a regular clock if the record's times are one printed
    /// with rounding (every time within a quarter interval of the least-squares line through
    /// them), else the times as given.
    ///
    /// The authors' CSV files print times to the microsecond, so their 248.016 us interval
    /// reads as 248 or 249 us; the interval averages of the model need the true interval.
    pub fn clock(&self) -> Vec<f64> {
        let n = self.time.len();
        if n < 3 {
            return self.time.clone();
        }
        let mid = (n - 1) as f64 / 2.0;
        let mean_t = self.time.iter().sum::<f64>() / n as f64;
        let (mut sxy, mut sxx) = (0.0, 0.0);
        for (k, t) in self.time.iter().enumerate() {
            let x = k as f64 - mid;
            sxy += x * (t - mean_t);
            sxx += x * x;
        }
        let dt = sxy / sxx;
        let line = |k: usize| mean_t + (k as f64 - mid) * dt;
        let regular = self
            .time
            .iter()
            .enumerate()
            .all(|(k, t)| (t - line(k)).abs() <= 0.25 * dt);
        if regular {
            (0..n).map(line).collect()
        } else {
            self.time.clone()
        }
    }
}

/// The index of the first time that is not above its predecessor (or not finite).
pub fn first_non_increasing(time: &[f64]) -> Option<usize> {
    if let Some(i) = time.iter().position(|t| !t.is_finite()) {
        return Some(i);
    }
    (1..time.len()).find(|&i| time[i] <= time[i - 1])
}

/// Refuse a record with fewer than two samples; `place` names the file (and variable).
pub fn check_length(place: &str, n: usize) -> Result<()> {
    if n < 2 {
        return Err(input(format!(
            "{place}: {n} samples (record.time): a record needs at least 2"
        )));
    }
    if n > MAX_SAMPLES {
        return Err(input(format!(
            "{place}: {n} samples, above the limit of {MAX_SAMPLES}: trim the record"
        )));
    }
    Ok(())
}

/// The bytes of the record file `path`, at most [`MAX_BYTES`]: the read stops one byte past the
/// limit, so that a device or a file that grows (which report no size: `/dev/zero`) costs no
/// more memory than a file at the limit.
pub fn read_capped(path: &std::path::Path) -> Result<Vec<u8>> {
    use std::io::Read;
    let cannot = |e: std::io::Error| {
        input(format!(
            "{}: cannot read: {}",
            path.display(),
            io_message(&e)
        ))
    };
    let mut bytes = vec![];
    std::fs::File::open(path)
        .map_err(cannot)?
        .take(MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(input(format!(
            "{}: more than {MAX_BYTES} bytes, above the limit for a record file",
            path.display()
        )));
    }
    Ok(bytes)
}

/// Refuse a file larger than [`MAX_BYTES`] before reading it.
pub fn check_file_size(path: &std::path::Path) -> Result<()> {
    let meta = std::fs::metadata(path).map_err(|e| {
        input(format!(
            "{}: cannot read: {}",
            path.display(),
            io_message(&e)
        ))
    })?;
    if meta.len() > MAX_BYTES {
        return Err(input(format!(
            "{}: {} bytes, above the limit of {MAX_BYTES} for a record file",
            path.display(),
            meta.len()
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rounded_clock_is_made_regular() {
        let dt = 1.0 / 4032.0;
        let time: Vec<f64> = (0..100)
            .map(|k| ((-0.05 + k as f64 * dt) * 1e6).round() / 1e6)
            .collect();
        let r = Record {
            source: "x".into(),
            time,
            reading: vec![0.0; 100],
            unit: ForceUnit::G,
        };
        let c = r.clock();
        assert!(((c[1] - c[0]) - dt).abs() < 1e-9, "{}", c[1] - c[0]);
        assert_eq!(first_non_increasing(&[0.0, 1.0, 1.0]), Some(2));
        assert_eq!(first_non_increasing(&[0.0, f64::NAN]), Some(1));
    }
}
