//! Target `experiment`: an experiment file's text through `gannet fit`'s reader (its `[base]`
//! by the core's scenario rules, `[record]`, `[[trials]]`, each trial's scenario built), then
//! the records of its first trials. The scratch folder holds `r.csv` and `r.mat`, small valid
//! records that the seeds name. Accepted: each record as
//! [`check_record`] says. Refused: one line.

use gannet_fit::Experiment;

use crate::record_csv::check_record;
use crate::{check, scratch};

/// The most trials' records of one fuzzed experiment read.
const MOST_RECORDS: usize = 4;

/// The record the seeds name as `r.csv`: a free fall at 1 g then a slam, every 0.25 ms.
const RECORD_CSV: &str = "t_s,axial_g\n0,1\n0.00025,1\n0.0005,0.4\n0.00075,-3\n0.001,-1\n";

pub fn run(data: &[u8]) {
    let Some(text) = check::text(data) else {
        return;
    };
    records();
    let path = scratch::folder().join("experiment.toml");
    let e = match Experiment::from_toml(text, &path) {
        Ok(e) => e,
        Err(e) => return check::one_line("experiment", &e.to_string()),
    };
    for i in 0..e.trials.len().min(MOST_RECORDS) {
        match e.read_record(i) {
            Ok(r) => check_record("experiment", &r),
            Err(e) => check::one_line("experiment", &e.to_string()),
        }
    }
}

/// Write the records the seeds name into the scratch folder (once).
fn records() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        scratch::file("r.csv", RECORD_CSV.as_bytes());
        // The record_mat seed without its two bytes of layout and variable choice.
        scratch::file(
            "r.mat",
            &include_bytes!("../corpus/record_mat/authors-layout-x")[2..],
        );
    });
}
