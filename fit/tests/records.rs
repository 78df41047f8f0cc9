//! Reading records: CSV and MAT-files (compressed and not), and every bad input named.

mod common;

use gannet_fit::record::{Column, ForceUnit, RecordFormat};
use gannet_fit::record_csv::read_csv;
use gannet_fit::record_mat::{check_element_sizes_within, read_mat};

fn format(time: Column, force: Column) -> RecordFormat {
    RecordFormat {
        time,
        force,
        unit: ForceUnit::G,
        sensor: 1,
    }
}

fn csv_error(name: &str, text: &str, f: &RecordFormat) -> String {
    let d = common::scratch("csv-errors");
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    let e = read_csv(&p, f).unwrap_err().to_string();
    assert!(!e.contains('\n'), "{e}");
    e
}

#[test]
fn csv_columns_by_header_and_by_index() {
    let d = common::scratch("csv");
    let p = d.join("a.csv");
    std::fs::write(&p, "t_s,axial_g,x\n0.0,0.5,9\n0.001,1.5,9\n0.002,2.5,9\n").unwrap();
    let r = read_csv(
        &p,
        &format(
            Column::Header("t_s".into()),
            Column::Header("axial_g".into()),
        ),
    )
    .unwrap();
    assert_eq!(r.time, vec![0.0, 0.001, 0.002]);
    assert_eq!(r.reading, vec![0.5, 1.5, 2.5]);
    let r = read_csv(&p, &format(Column::Index(0), Column::Index(2))).unwrap();
    assert_eq!(r.reading, vec![9.0; 3]);
    std::fs::write(&p, "0.0,9.81\n0.001,19.62\n").unwrap();
    let mut f = format(Column::Index(0), Column::Index(1));
    f.unit = ForceUnit::MetersPerSecond2;
    let r = read_csv(&p, &f).unwrap();
    assert_eq!(r.reading_g(9.81), vec![1.0, 2.0]);
}

#[test]
fn bad_csv_input_is_named_with_file_line_and_field() {
    let by_name = format(
        Column::Header("t_s".into()),
        Column::Header("axial_g".into()),
    );
    let e = csv_error("a.csv", "t_s,other\n0,1\n0.1,2\n", &by_name);
    assert!(
        e.contains("a.csv") && e.contains("\"axial_g\"") && e.contains("record.force"),
        "{e}"
    );
    let e = csv_error("b.csv", "t_s,axial_g\n0,1\n0.1,abc\n0.2,3\n", &by_name);
    assert!(
        e.contains("b.csv: line 3") && e.contains("\"abc\"") && e.contains("record.force"),
        "{e}"
    );
    let e = csv_error("c.csv", "t_s,axial_g\n0,1\n0.1,2\n0.1,3\n", &by_name);
    assert!(
        e.contains("c.csv: line 4") && e.contains("does not increase") && e.contains("record.time"),
        "{e}"
    );
    let e = csv_error(
        "d.csv",
        "0,1\n0.1,2\n",
        &format(Column::Index(0), Column::Index(5)),
    );
    assert!(
        e.contains("line 1") && e.contains("no column 5") && e.contains("record.force"),
        "{e}"
    );
    let missing = std::path::Path::new("/nonexistent/x.csv");
    let e = read_csv(missing, &by_name).unwrap_err().to_string();
    assert!(
        e.contains("/nonexistent/x.csv") && e.contains("cannot read"),
        "{e}"
    );
}

fn two_trials() -> Vec<(&'static str, usize, usize, Vec<f64>)> {
    let a: Vec<f64> = [0.0, 0.1, 0.2, 1.0, 2.0, 3.0].to_vec();
    let b: Vec<f64> = [
        0.0, 0.5, 1.0, 1.5, -1.0, -2.0, -3.0, -4.0, 7.0, 7.0, 7.0, 7.0,
    ]
    .to_vec();
    vec![("T1", 3, 2, a), ("T2", 4, 3, b)]
}

#[test]
fn mat_files_compressed_and_not_are_read() {
    let d = common::scratch("mat");
    for compressed in [false, true] {
        let p = d.join(format!("m{compressed}.mat"));
        std::fs::write(&p, common::mat_file(&two_trials(), compressed)).unwrap();
        let f = format(Column::Index(0), Column::Index(1));
        let r = read_mat(&p, "T2", &f).unwrap();
        assert_eq!(r.time, vec![0.0, 0.5, 1.0, 1.5]);
        assert_eq!(r.reading, vec![-1.0, -2.0, -3.0, -4.0]);
        assert!(r.source.ends_with(":T2"));
        let r = read_mat(&p, "T1", &f).unwrap();
        assert_eq!(r.reading, vec![1.0, 2.0, 3.0]);
    }
}

#[test]
fn bad_mat_files_are_named() {
    let d = common::scratch("mat-errors");
    let p = d.join("m.mat");
    std::fs::write(&p, common::mat_file(&two_trials(), true)).unwrap();
    let f = format(Column::Index(0), Column::Index(1));
    let e = read_mat(&p, "T3", &f).unwrap_err().to_string();
    assert!(
        e.contains("m.mat") && e.contains("\"T3\"") && e.contains("T1, T2"),
        "{e}"
    );
    let e = read_mat(&p, "T1", &format(Column::Index(0), Column::Index(2)))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("m.mat:T1") && e.contains("3x2") && e.contains("record.force"),
        "{e}"
    );
    let e = read_mat(
        &p,
        "T1",
        &format(Column::Index(0), Column::Header("axial".into())),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("0-based column index"), "{e}");
    // Times that do not increase, with the row.
    let q = d.join("n.mat");
    std::fs::write(
        &q,
        common::mat_file(&[("X", 3, 2, vec![0.0, 1.0, 1.0, 5.0, 5.0, 5.0])], false),
    )
    .unwrap();
    let e = read_mat(&q, "X", &f).unwrap_err().to_string();
    assert!(
        e.contains("n.mat:X: row 3") && e.contains("does not increase"),
        "{e}"
    );
    // Not a MAT-file; truncated.
    std::fs::write(&q, "t,a\n0,1\n").unwrap();
    let e = read_mat(&q, "X", &f).unwrap_err().to_string();
    assert!(
        e.contains("n.mat") && e.contains("not a MATLAB 5 MAT-file"),
        "{e}"
    );
    let bytes = common::mat_file(&two_trials(), true);
    std::fs::write(&q, &bytes[..bytes.len() - 20]).unwrap();
    let e = read_mat(&q, "T1", &f).unwrap_err().to_string();
    assert!(e.contains("n.mat") && e.contains("past the end"), "{e}");
    assert!(!e.contains('\n'));
}

#[test]
fn a_compressed_element_that_inflates_past_the_limit_is_refused() {
    let big = vec![0.0; 20_000];
    let bytes = common::mat_file(&[("Z", 10_000, 2, big)], true);
    assert!(bytes.len() < 2_000, "{} bytes", bytes.len());
    let e = check_element_sizes_within("z.mat", &bytes, 100_000)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("z.mat") && e.contains("inflates past the limit of 100000"),
        "{e}"
    );
    check_element_sizes_within("z.mat", &bytes, 1 << 20).unwrap();
}

#[test]
fn the_authors_mat_and_csv_files_agree() {
    let Some(dir) = common::drops_dir() else {
        return;
    };
    let f = format(Column::Index(0), Column::Index(1));
    let m = read_mat(&dir.join("SR45100.mat"), "SR451002", &f).unwrap();
    let c = read_csv(&dir.join("SR45100_2.csv"), &f).unwrap();
    assert_eq!(m.time.len(), c.time.len());
    for (a, b) in m.reading.iter().zip(&c.reading) {
        assert!((a - b).abs() < 1e-6, "{a} {b}");
    }
    let clock = m.clock();
    // About 4032 Hz, printed to the microsecond: the clock is the regular one behind it.
    let dt = clock[1] - clock[0];
    assert!((dt * 4032.0 - 1.0).abs() < 5e-3, "{dt}");
    assert!(clock.windows(2).all(|w| ((w[1] - w[0]) - dt).abs() < 1e-12));
}

/// A record file that never ends (`/dev/zero`, which reports no size; or a `.mat` link to it)
/// is read only to the record limit and refused in one line, as CSV and as a MAT-file, not
/// read until memory runs out (the CSV case found with the `experiment` fuzz target:
/// fuzz/regressions/experiment/csv-record-dev-zero; the MAT reader read alike).
#[test]
fn a_record_without_end_is_refused_at_the_limit() {
    let dev_zero = std::path::Path::new("/dev/zero");
    let f = format(Column::Index(0), Column::Index(1));
    for e in [
        read_csv(dev_zero, &f).unwrap_err().to_string(),
        read_mat(dev_zero, "x", &f).unwrap_err().to_string(),
    ] {
        assert!(!e.contains('\n'), "{e}");
        assert!(e.contains("/dev/zero: more than 536870912 bytes"), "{e}");
    }
}
