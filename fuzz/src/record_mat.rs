//! Target `record_mat`: a MATLAB 5 MAT-file's bytes through `gannet fit`'s MAT reader (the
//! memory guard, then the `matfile` crate), with one of a few `[record]` layouts and variable
//! names (the first two bytes choose). Accepted: a record as
//! [`check_record`] says. Refused: one line.

use gannet_fit::record_mat::read_mat;

use crate::bytes::Bytes;
use crate::record_csv::{check_record, format};
use crate::{check, scratch};

/// The names a trial's `variable` gives: the seeds' matrix, the authors' style, none.
const VARIABLES: [&str; 3] = ["x", "SR451002", ""];

pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    let (Some(format), Some(v)) = (format(&mut b), b.below(VARIABLES.len())) else {
        return;
    };
    let path = scratch::file("record.mat", b.rest());
    match read_mat(&path, VARIABLES[v], &format) {
        Ok(r) => check_record("record_mat", &r),
        Err(e) => check::one_line("record_mat", &e.to_string()),
    }
}
