//! Target `record_csv`: a record file's bytes through `gannet fit`'s CSV reader, with one of a
//! few `[record]` layouts (the first byte chooses). Accepted: a record as
//! [`check_record`] says. Refused: one line.

use gannet_fit::record::{Column, ForceUnit, MAX_SAMPLES, Record, RecordFormat};
use gannet_fit::record_csv::read_csv;

use crate::bytes::Bytes;
use crate::{check, scratch};

pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    let Some(format) = format(&mut b) else {
        return;
    };
    let path = scratch::file("record.csv", b.rest());
    match read_csv(&path, &format) {
        Ok(r) => check_record("record_csv", &r),
        Err(e) => check::one_line("record_csv", &e.to_string()),
    }
}

/// One of the layouts an experiment's `[record]` gives: the authors' (columns 0 and 1 in g),
/// by header, other columns in m/s^2, a column past any line.
pub fn format(b: &mut Bytes) -> Option<RecordFormat> {
    let header = |s: &str| Column::Header(s.to_string());
    let (time, force, unit) = match b.below(4)? {
        0 => (Column::Index(0), Column::Index(1), ForceUnit::G),
        1 => (header("t_s"), header("axial_g"), ForceUnit::G),
        2 => (
            Column::Index(2),
            Column::Index(0),
            ForceUnit::MetersPerSecond2,
        ),
        _ => (Column::Index(usize::MAX), header(""), ForceUnit::G),
    };
    Some(RecordFormat {
        time,
        force,
        unit,
        sensor: 1,
    })
}

/// An accepted record: at least two samples and at most [`MAX_SAMPLES`], one reading per
/// time, times finite and strictly increasing, readings finite, and the sample clock the fit
/// runs on finite and as long.
pub fn check_record(what: &str, r: &Record) {
    let n = r.time.len();
    assert!((2..=MAX_SAMPLES).contains(&n), "{what}: {n} samples");
    assert_eq!(r.reading.len(), n, "{what}: readings and times");
    check::finite(what, &r.time);
    check::finite(what, &r.reading);
    assert!(
        r.time.windows(2).all(|w| w[0] < w[1]),
        "{what}: times that do not increase"
    );
    let clock = r.clock();
    assert_eq!(clock.len(), n, "{what}: the clock's length");
    check::finite(&format!("{what}: the clock"), &clock);
}
