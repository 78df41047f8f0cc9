//! `gannet sweep FILE --shard K/N`: the shards' rows, from the first to the last, are the
//! unsharded results.csv's rows, each run once, and a bad shard is refused in one line.

mod common;

use std::path::Path;
use std::process::{Command, Output};

use common::scratch;

fn gannet(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gannet"))
        .args(args)
        .output()
        .expect("gannet runs")
}

/// The sweep of examples/sweep.toml (27 runs) into `out`, with `extra` flags; its CSV lines.
fn sweep(out: &Path, extra: &[&str]) -> Vec<String> {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/sweep.toml");
    let out_s = out.to_str().unwrap();
    let mut args = vec!["sweep", file, "--out", out_s, "--no-plots"];
    args.extend(extra);
    let o = gannet(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
    text.lines().map(String::from).collect()
}

#[test]
fn the_shards_rows_are_the_unsharded_rows_each_once() {
    let dir = scratch("sweep_shard");
    let all = sweep(&dir.join("all"), &[]);
    assert_eq!(all.len(), 1 + 27);
    for n in [1, 4, 27] {
        let mut joined = vec![];
        for k in 1..=n {
            let shard = format!("{k}/{n}");
            let rows = sweep(&dir.join(format!("s{k}of{n}")), &["--shard", &shard]);
            // Each shard has the header and a slice of 27 / n runs, rounded either way.
            assert_eq!(rows[0], all[0], "{shard}'s header");
            assert!(
                (rows.len() - 1).abs_diff(27 / n) <= 1,
                "{shard}: {}",
                rows.len()
            );
            joined.extend(rows.into_iter().skip(1));
        }
        assert_eq!(joined, all[1..], "{n} shards");
    }
}

#[test]
fn bad_shards_are_refused_in_one_line() {
    let dir = scratch("sweep_shard_bad");
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/sweep.toml");
    let out = dir.join("out");
    for (shard, says) in [
        ("0/4", "K/N with whole numbers"),
        ("5/4", "K/N with whole numbers"),
        ("2", "K/N with whole numbers"),
        ("1/28", "at most as many slices as the sweep has runs, 27"),
    ] {
        let o = gannet(&[
            "sweep",
            file,
            "--out",
            out.to_str().unwrap(),
            "--shard",
            shard,
        ]);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(2), "{shard}: {err}");
        assert_eq!(err.lines().count(), 1, "{shard}: {err}");
        assert!(
            err.contains("--shard") && err.contains(says),
            "{shard}: {err}"
        );
    }
}
